"""The chance-constrained design (mrdamper.solvers.robust_design), tested alone."""

from __future__ import annotations

import dataclasses
from pathlib import Path

import numpy as np
import pytest
import yaml

from mrdamper.errors import ParameterError
from mrdamper.solvers import design_limits, optimization
from mrdamper.solvers import robust_design as rd
from mrdamper.sysml.units import parse_quantity

STUDY = Path(__file__).resolve().parents[2] / "robustness" / "default.yaml"
GEOMETRY = {"MRDamper.Geometry.Piston.radius": "piston_radius_m", "MRDamper.Geometry.Piston.core_radius":
            "core_radius_m", "MRDamper.Geometry.Piston.pole_length": "pole_length_m",
            "MRDamper.Geometry.Gap.thickness": "gap_m", "MRDamper.Geometry.Cylinder.thickness": "cylinder_thickness_m"}
PATHS = {"piston_radius": "R", "core_radius": "Rc", "pole_length": "L", "gap": "g", "cylinder_thickness": "t",
         "coil_width": "z", "rod_radius": "r"}


def _si(text: str) -> float:
    q = parse_quantity(text)
    return float(q.to_base_units().magnitude)


def test_the_default_tolerances_are_those_of_the_default_study() -> None:
    study = yaml.safe_load(STUDY.read_text())
    inputs, tol = study["inputs"], rd.DEFAULT_TOLERANCES
    for path, name in GEOMETRY.items():
        assert getattr(tol, name) == pytest.approx(_si(inputs[path]["tolerance"]) / 3), path
    assert tol.viscosity_relative == pytest.approx(_si(inputs["MRDamper.Fluid.viscosity"]["relative_tolerance"]) / 3)
    yield_spread = inputs["MRDamper.Fluid.yield_scale"]["relative_tolerance"]
    assert tol.yield_stress_relative == pytest.approx(_si(yield_spread) / 3)
    heating = inputs["MRDamper.Electromagnet.Coil.max_current"]
    assert tol.coil_temperature_rise_k == tuple(_si(t) for t in heating["temperature_rise"])
    assert tol.copper_coefficient_per_k == pytest.approx(_si(heating["coefficient"]))
    rho = {tuple(c["inputs"]): c["rho"] for c in study["correlations"]}
    assert tol.radius_gap_correlation == rho[("MRDamper.Geometry.Piston.radius", "MRDamper.Geometry.Gap.thickness")]
    assert tol.fluid_correlation == rho[("MRDamper.Fluid.viscosity", "MRDamper.Fluid.yield_scale")]


def test_the_sampled_spread_has_the_stated_sigmas_and_correlations() -> None:
    tol = rd.DEFAULT_TOLERANCES
    spread = rd.sample_spread(tol, 20000, seed=1, max_current_a=2.0)
    assert spread.offsets_m[:, 0].std() == pytest.approx(tol.piston_radius_m, rel=0.03)
    assert spread.offsets_m[:, 3].std() == pytest.approx(tol.gap_m, rel=0.03)
    assert np.corrcoef(spread.offsets_m[:, 0], spread.offsets_m[:, 3])[0, 1] == pytest.approx(-0.55, abs=0.02)
    assert np.corrcoef(spread.viscosity_factor, spread.yield_factor)[0, 1] == pytest.approx(0.39, abs=0.02)
    assert spread.current_a.max() <= 2.0 and spread.current_a.min() >= 2.0 / (1 + 0.00393 * 60)


def test_tightening_moves_every_limit_inward_by_its_shift() -> None:
    problem = optimization.saturation_aware_problem()
    names = optimization.evaluate(optimization.optimized_geometry(), problem).margins
    shifts = dict.fromkeys(names, 0.0) | {"off_state_force_N": 100.0, "on_state_force_N": 50.0,
                                          "outer_diameter_m": 0.4e-3, "gap_m_bound": 10e-6}
    tight = rd.tightened(problem, shifts)
    assert tight.min_off_state_force_n == problem.min_off_state_force_n + 100.0
    assert tight.max_off_state_force_n == pytest.approx(1.05 * (problem.min_off_state_force_n + 100.0))
    assert tight.min_on_state_force_n == problem.min_on_state_force_n + 50.0
    assert tight.max_outer_diameter_m == pytest.approx(79.6e-3)
    low, high = problem.bounds["gap_m"]
    assert tight.bounds["gap_m"] == pytest.approx((low + 10e-6, high - 10e-6))
    with pytest.raises(ParameterError, match="no room"):
        rd.tightened(problem, shifts | {"gap_m_bound": 1.0})


def test_the_robust_design_meets_each_constraint_with_high_probability_but_the_package() -> None:
    # with the network's leakage the 3-sigma problem has no design inside the 80 mm package (docs/robustness.md):
    # the search returns the least violation, which keeps every other constraint at P >= 0.99
    design = rd.robust_design()
    violated = {name for name, margin in design.result.best.margins.items() if margin < -1e-9}
    assert "outer_diameter_m" in violated
    below = {name for name, fraction in design.pass_fraction.items() if fraction < 0.99}
    assert below == {"outer_diameter_m"}, design.pass_fraction
    problem = optimization.saturation_aware_problem()
    spread = rd.sample_spread(rd.DEFAULT_TOLERANCES, 400, seed=7, max_current_a=2.0)
    optimum = rd.sampled_margins(optimization.optimized_geometry(), problem, spread)
    robust = rd.sampled_margins(design.geometry, problem, spread)
    assert np.mean(optimum["outer_diameter_m"] >= 0.0) < 0.7  # it sits on the 80 mm package limit
    for name in ("off_state_force_N", "on_state_force_N", "steel_flux_density_T", "coil_current_density_A_per_mm2"):
        assert np.mean(robust[name] >= 0.0) >= np.mean(optimum[name] >= 0.0)


def test_the_generator_gives_every_geometry_value_in_metres() -> None:
    values = rd.generated_geometry(PATHS)
    best = rd.robust_design().geometry
    assert set(values) == set(PATHS.values())
    assert values["g"] == (best.gap_m, "m", rd.SOURCE)
    assert values["r"][0] == pytest.approx(best.core_radius_m / 2)
    with pytest.raises(ParameterError, match="rod_radius"):
        rd.generated_geometry({k: v for k, v in PATHS.items() if k != "rod_radius"})


def test_impossible_tolerances_are_refused_by_name() -> None:
    with pytest.raises(ParameterError, match="gap_m"):
        dataclasses.replace(rd.DEFAULT_TOLERANCES, gap_m=-1e-6)
    with pytest.raises(ParameterError, match="coil_temperature_rise_k"):
        dataclasses.replace(rd.DEFAULT_TOLERANCES, coil_temperature_rise_k=(60.0, 0.0))


@pytest.mark.parametrize(("rise_k", "fits"), [((0.0, 60.0), False), ((0.0, 30.0), True), ((0.0, 0.0), True)])
def test_the_package_is_lost_to_a_warm_coil_on_a_driver_without_voltage_headroom(rise_k, fits) -> None:
    # the default study's coil runs 0-60 K above 20 C on a driver sized for 2 A cold; with half that
    # rise (or a current-regulated driver: no rise reaches the current) the 3-sigma design fits 80 mm
    tolerances = dataclasses.replace(rd.DEFAULT_TOLERANCES, coil_temperature_rise_k=rise_k)
    design = rd.chance_constrained_design(tolerances=tolerances)
    violated = {name for name, margin in design.result.best.margins.items() if margin < -1e-9}
    below = {name for name, fraction in design.pass_fraction.items() if fraction < 0.99}
    if fits:
        assert violated == set() and below == set(), (violated, design.pass_fraction)
        assert optimization.outer_diameter(design.geometry) <= design_limits.MAX_OUTER_DIAMETER_M
    else:
        assert "outer_diameter_m" in violated and below == {"outer_diameter_m"}
