"""The chance-constrained design (mrdamper.solvers.robust_design), tested alone."""

from __future__ import annotations

import dataclasses
import shutil
from pathlib import Path

import numpy as np
import pytest

from model import design_tolerances
from model.design_tolerances import study_tolerances
from mrdamper.errors import LoadError, ParameterError, SolverError
from mrdamper.robust import document
from mrdamper.robust.document import load_study
from mrdamper.sysml import disk_cache
from mrdamper.solvers import design_limits, optimization
from mrdamper.solvers import robust_design as rd
from mrdamper.verify.project import load_project

STUDY = Path(__file__).resolve().parents[2] / "robustness" / "default.yaml"
GEOMETRY = {"MRDamper.Geometry.Piston.radius": "piston_radius_m", "MRDamper.Geometry.Piston.core_radius":
            "core_radius_m", "MRDamper.Geometry.Piston.pole_length": "pole_length_m",
            "MRDamper.Geometry.Gap.thickness": "gap_m", "MRDamper.Geometry.Cylinder.thickness": "cylinder_thickness_m"}
PATHS = {"piston_radius": "R", "core_radius": "Rc", "pole_length": "L", "gap": "g", "cylinder_thickness": "t",
         "coil_width": "z", "rod_radius": "r"}


#: the tolerances of the built-in project's default study, as the robust variant reads them
TOLERANCES = study_tolerances()


def test_the_design_reads_the_default_study_as_the_study_loader_does() -> None:
    project = load_project(generate=False)
    study = load_study(STUDY, project.model)
    nominal = {spec.path: 1.0 for spec in study.inputs}  # only the fluid's spreads are relative: of 1
    sigma = {spec.path: m.parameters()["sigma"] for spec, m in zip(study.inputs, study.marginals(nominal),
                                                                   strict=True) if "sigma" in m.parameters()}
    for path, name in GEOMETRY.items():
        assert project.model.element(path).unit == "m"
        assert getattr(TOLERANCES, name) == pytest.approx(sigma[path], rel=1e-12), path
    assert TOLERANCES.viscosity_relative == pytest.approx(sigma["MRDamper.Fluid.viscosity"], rel=1e-12)
    assert TOLERANCES.yield_stress_relative == pytest.approx(sigma["MRDamper.Fluid.yield_scale"], rel=1e-12)
    heating = next(m for spec, m in zip(study.inputs, study.marginals(nominal | {
        "MRDamper.Electromagnet.Coil.max_current": 2.0}), strict=True) if spec.kind == "coil-heating").parameters()
    assert TOLERANCES.coil_temperature_rise_k == (heating["temperature_rise_low_K"], heating["temperature_rise_high_K"])
    assert TOLERANCES.copper_coefficient_per_k == pytest.approx(heating["coefficient_per_K"])
    rho = {frozenset(c["inputs"]): c["rho"] for c in study.correlations}
    assert TOLERANCES.radius_gap_correlation == rho[frozenset(("MRDamper.Geometry.Piston.radius",
                                                               "MRDamper.Geometry.Gap.thickness"))]
    assert TOLERANCES.fluid_correlation == rho[frozenset(("MRDamper.Fluid.viscosity", "MRDamper.Fluid.yield_scale"))]
    assert design_tolerances.TOLERANCE_SIGMAS == document.TOLERANCE_SIGMAS


def test_the_sampled_spread_has_the_stated_sigmas_and_correlations() -> None:
    tol = TOLERANCES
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


def test_the_robust_design_meets_every_constraint_with_high_probability() -> None:
    # the 3-sigma problem fits the 80 mm package once the coil heating is not counted against the
    # margins it only raises (a review's finding of 2026-12-25: before, the package was lost)
    design = rd.robust_design(TOLERANCES)
    assert design.settled and design.iterations == 4
    problem = optimization.saturation_aware_problem()
    spread = rd.sample_spread(TOLERANCES, rd.DEFAULT_SAMPLES, rd.DEFAULT_SEED, problem.max_current_a)
    own = rd.margin_shifts(design.geometry, problem, spread, 3.0)  # the design meets its own shifts
    for name, shift in design.shifts.items():
        if name not in rd.UNCHECKED:
            assert own[name] <= 1.05 * shift + 1e-12, (name, own[name], shift)
    violated = {name for name, margin in design.result.best.margins.items() if margin < -1e-9}
    assert violated == set()
    below = {name for name, fraction in design.pass_fraction.items() if fraction < 0.99}
    assert below == set(), design.pass_fraction
    assert optimization.outer_diameter(design.geometry) <= design_limits.MAX_OUTER_DIAMETER_M
    problem = optimization.saturation_aware_problem()
    spread = rd.sample_spread(TOLERANCES, 400, seed=7, max_current_a=2.0)
    optimum = rd.sampled_margins(optimization.optimized_geometry(), problem, spread)
    robust = rd.sampled_margins(design.geometry, problem, spread)
    assert np.mean(optimum["outer_diameter_m"] >= 0.0) < 0.7  # it sits on the 80 mm package limit
    for name in ("off_state_force_N", "on_state_force_N", "steel_flux_density_T", "coil_current_density_A_per_mm2"):
        assert np.mean(robust[name] >= 0.0) >= np.mean(optimum[name] >= 0.0)


def test_the_generator_gives_every_geometry_value_in_metres() -> None:
    values = rd.generated_geometry(PATHS, TOLERANCES)
    best = rd.robust_design(TOLERANCES).geometry
    assert set(values) == set(PATHS.values())
    assert values["g"] == (best.gap_m, "m", rd.SOURCE)
    assert values["r"][0] == pytest.approx(best.core_radius_m / 2)
    with pytest.raises(ParameterError, match="rod_radius"):
        rd.generated_geometry({k: v for k, v in PATHS.items() if k != "rod_radius"}, TOLERANCES)


def test_impossible_tolerances_are_refused_by_name() -> None:
    with pytest.raises(ParameterError, match="gap_m"):
        dataclasses.replace(TOLERANCES, gap_m=-1e-6)
    with pytest.raises(ParameterError, match="coil_temperature_rise_k"):
        dataclasses.replace(TOLERANCES, coil_temperature_rise_k=(60.0, 0.0))


@pytest.mark.parametrize("rise_k", [(0.0, 30.0), (0.0, 0.0)])
def test_a_cooler_coil_also_gives_a_design_inside_the_package(rise_k) -> None:
    # the default study's coil runs 0-60 K above 20 C on a driver sized for 2 A cold; with half that
    # rise, or a current-regulated driver (no rise reaches the current), the 3-sigma design fits too
    tolerances = dataclasses.replace(TOLERANCES, coil_temperature_rise_k=rise_k)
    design = rd.chance_constrained_design(tolerances=tolerances)
    assert design.settled
    violated = {name for name, margin in design.result.best.margins.items() if margin < -1e-9}
    below = {name for name, fraction in design.pass_fraction.items() if fraction < 0.99}
    assert violated == set() and below == set(), (violated, design.pass_fraction)
    assert optimization.outer_diameter(design.geometry) <= design_limits.MAX_OUTER_DIAMETER_M


def test_a_margin_the_warm_coil_raises_is_shifted_for_a_cold_coil() -> None:
    # the steel's margin grows as a warm coil takes less current: its spread is taken at the cold
    # end, where the old formula counted the heating against it (0.126 T against about 0.025 T)
    problem = optimization.saturation_aware_problem()
    design = rd.robust_design(TOLERANCES)
    spread = rd.sample_spread(TOLERANCES, 200, seed=5, max_current_a=2.0)
    shifts = rd.margin_shifts(design.geometry, problem, spread, 3.0)
    cold = rd.sampled_margins(design.geometry, problem, spread.cold())["steel_flux_density_T"]
    warm = rd.sampled_margins(design.geometry, problem, spread)["steel_flux_density_T"]
    nominal = optimization.evaluate(design.geometry, problem).margins["steel_flux_density_T"]
    assert shifts["steel_flux_density_T"] == pytest.approx(max(0.0, nominal - cold.mean()) + 3.0 * cold.std(ddof=1))
    assert shifts["steel_flux_density_T"] < 0.5 * 3.0 * warm.std(ddof=1)
    force = rd.sampled_margins(design.geometry, problem, spread)["on_state_force_N"]
    on = optimization.evaluate(design.geometry, problem).margins["on_state_force_N"]
    assert shifts["on_state_force_N"] == pytest.approx(max(0.0, on - force.mean()) + 3.0 * force.std(ddof=1))


def test_an_edit_of_the_default_study_redesigns_the_robust_variant(tmp_path: Path,
                                                                   monkeypatch: pytest.MonkeyPatch) -> None:
    from model import variants  # noqa: PLC0415

    optimized = load_project(variant="optimized").model
    stand_in = {path: (optimized.element(path).default, "m", "stand-in") for path in variants.GEOMETRY_PATHS.values()}
    seen: list[rd.Tolerances] = []

    def design(paths: dict, tolerances: rd.Tolerances, *args: object) -> dict:
        seen.append(tolerances)
        return stand_in

    root = tmp_path / "project"  # a copy of the built-in project, whose model reads its own study
    for folder in ("model", "requirements", "analyses", "robustness", "variants"):
        shutil.copytree(STUDY.parents[1] / folder, root / folder, ignore=shutil.ignore_patterns("__pycache__"))
    monkeypatch.setattr(rd, "generated_geometry", design)
    monkeypatch.setenv(disk_cache.CACHE_ENV, str(tmp_path / "cache"))
    for gap in ("40 um", "40 um", "41 um"):
        (root / "robustness" / "default.yaml").write_text(STUDY.read_text().replace("tolerance: 13.7 um",
                                                                                    f"tolerance: {gap}"))
        load_project(root, variant="robust")
    assert [t.gap_m for t in seen] == [pytest.approx(40e-6 / 3), pytest.approx(41e-6 / 3)]  # the second from the cache
    assert dataclasses.replace(seen[0], gap_m=TOLERANCES.gap_m) == TOLERANCES


@pytest.mark.parametrize(("old", "new", "message"), [
    ("    tolerance: 0.2 mm\n    source: \"ISO 2768-1:1989 class m, linear 6-30 mm: +/-0.2 mm (pole length)\"\n",
     "    half_width: 0.2 mm\n    source: x\n", "Piston.pole_length: the robust design takes a normal or"),
    ("relative_tolerance: 17.9 %", "tolerance: 0.02 Pa*s", "Fluid.viscosity: the robust design needs one of "
     "relative_sigma, relative_tolerance"),
    ("tolerance: 7.5 um", "relative_tolerance: 0.023 %", "Piston.radius: the robust design needs one of sigma, "
     "tolerance"),
    ("tolerance: 13.7 um", "tolerance: 13.7 um\n    mean: 1.6 mm", "Gap.thickness: the robust design samples around"),
    ("temperature_rise: [0 K, 60 K]", "temperature_rise: [0 degC, 60 degC]", "°C has an offset"),
])
def test_a_study_the_robust_design_cannot_read_is_named(tmp_path: Path, old: str, new: str, message: str) -> None:
    study = tmp_path / "default.yaml"
    text = STUDY.read_text()
    assert old in text
    study.write_text(text.replace(old, new.replace("half_width", "distribution: uniform\n    half_width")
                                  if "half_width" in new else new))
    with pytest.raises(LoadError, match=message) as raised:
        study_tolerances(study)
    assert raised.value.file == str(study) or str(study) in str(raised.value)


# the sizes each machining tolerance of the default study is for: ISO tables give a tolerance per
# size range ("over a up to and including b"), which the source of each input names
SIZES_OF = {
    "MRDamper.Geometry.Piston.radius": {"piston diameter": lambda v: 2 * v["R"]},
    "MRDamper.Geometry.Gap.thickness": {"bore": lambda v: 2 * (v["R"] + v["g"]),
                                        "piston diameter": lambda v: 2 * v["R"]},
    "MRDamper.Geometry.Piston.core_radius": {"core diameter": lambda v: 2 * v["Rc"]},
    "MRDamper.Geometry.Piston.pole_length": {"pole length": lambda v: v["L"]},
    "MRDamper.Geometry.Cylinder.thickness": {"wall": lambda v: v["t"]},
}


@pytest.mark.parametrize("variant", ["optimized", "robust"])
def test_each_machining_tolerance_is_that_of_the_design_s_size_range(variant: str) -> None:
    import re  # noqa: PLC0415

    import yaml  # noqa: PLC0415

    inputs = yaml.safe_load(STUDY.read_text())["inputs"]
    model = load_project(variant=variant).model
    mm = {name: 1e3 * model.element(path).default for name, path in (
        ("R", "MRDamper.Geometry.Piston.radius"), ("g", "MRDamper.Geometry.Gap.thickness"),
        ("Rc", "MRDamper.Geometry.Piston.core_radius"), ("L", "MRDamper.Geometry.Piston.pole_length"),
        ("t", "MRDamper.Geometry.Cylinder.thickness"))}
    for path, sizes in SIZES_OF.items():
        low, high = map(float, re.search(r"(\d+)-(\d+) mm", inputs[path]["source"]).groups())
        for what, size in sizes.items():
            assert low < size(mm) <= high, f"{variant}: {what} {size(mm):.2f} mm is outside {path}'s {low:g}-{high:g}"


def test_a_margin_that_is_not_finite_in_many_samples_is_an_error_not_a_zero_shift() -> None:
    # a sample that is not a geometry gets -inf margins; they used to be dropped without a count,
    # and a margin without finite samples got a shift of 0
    problem = optimization.saturation_aware_problem()
    broken = dataclasses.replace(TOLERANCES, core_radius_m=0.05)  # Rc beyond R in about half the samples
    spread = rd.sample_spread(broken, 40, seed=3, max_current_a=2.0)
    with pytest.raises(SolverError, match="more than a tenth of the 40 samples"):
        rd.margin_shifts(optimization.optimized_geometry(), problem, spread, 3.0)


def test_the_cold_end_is_the_current_at_the_low_end_of_the_rise() -> None:
    warm = dataclasses.replace(TOLERANCES, coil_temperature_rise_k=(20.0, 60.0))
    spread = rd.sample_spread(warm, 200, seed=2, max_current_a=2.0)
    assert spread.cold_current_a == pytest.approx(2.0 / (1 + 0.00393 * 20.0))
    assert spread.cold_current_a >= spread.current_a.max()
    assert np.all(spread.cold().current_a == spread.cold_current_a)


def test_a_design_that_did_not_settle_is_no_variant(monkeypatch: pytest.MonkeyPatch) -> None:
    # two iterations leave the default loop unsettled, over the package: the generator refuses it
    unsettled = rd.chance_constrained_design(tolerances=TOLERANCES, iterations=2)
    assert not unsettled.settled
    monkeypatch.setattr(rd, "robust_design", lambda *args: unsettled)
    with pytest.raises(SolverError, match="did not settle in 2 iterations.*outer_diameter_m"):
        rd.generated_geometry(PATHS, TOLERANCES)


@dataclasses.dataclass
class _Optimum:
    """What the loop reads of an optimization: its geometry (here a design's name)."""

    geometry: str


def test_the_shifts_only_grow_so_two_designs_that_trade_margins_cannot_cycle(monkeypatch: pytest.MonkeyPatch) -> None:
    # design X has a wide spread of margin a, design Y of margin b, and each is the optimum for the
    # shifts the other needs: replacing the shifts by the new design's would go X, Y, X, ... unsettled;
    # keeping the larger of each settles on a design (Z) optimized for both shifts at once
    spreads = {"X": {"a": 1.0, "b": 0.4}, "Y": {"a": 0.4, "b": 1.0}, "Z": {"a": 0.5, "b": 0.5}}

    def optimum(*, problem: dict[str, float], **_: object) -> _Optimum:
        a, b = problem["a"], problem["b"]  # the fake tightened problem is the shifts themselves
        return _Optimum("Y" if a > b else "X" if a < b else "Z")

    monkeypatch.setattr(optimization, "optimized_geometry", lambda *args: "X")
    monkeypatch.setattr(rd, "tightened", lambda problem, shifts: dict(shifts))
    monkeypatch.setattr(optimization, "optimize", optimum)
    monkeypatch.setattr(rd, "margin_shifts", lambda geometry, *args, **kwargs: dict(spreads[geometry]))
    monkeypatch.setattr(rd, "sampled_margins", lambda geometry, *args, **kwargs: {"a": np.ones(3), "b": np.ones(3)})
    design = rd.chance_constrained_design(tolerances=TOLERANCES, samples=8)
    assert design.settled and design.iterations == 2 and design.geometry == "Z"
    assert design.shifts == {"a": 1.0, "b": 1.0}
