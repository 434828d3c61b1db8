"""The reluctance network against the field solution in the model: model/magnetics_check.py,
analyses/magnetics.yaml and REQ-CMP-020."""

from __future__ import annotations

import pytest

from mrdamper.errors import ParameterError
from mrdamper.solvers import valve
from mrdamper.solvers.calibration import default_calibration, thesis_geometry
from mrdamper.solvers.fem import solve_axisymmetric
from mrdamper.solvers.fluid import CarlsonFluid
from mrdamper.solvers.geometry import DamperGeometry
from mrdamper.sysml.units import parse_quantity
from mrdamper.verify.project import load_project
from mrdamper.verify.run import verify
from mrdamper.verify.verdicts import Status

CURRENTS_A = (0.5, 1.0, 2.0)


@pytest.fixture(scope="module")
def project():
    return load_project(None, "thesis")


def _inputs(geometry: DamperGeometry, current: float) -> dict[str, float]:
    fit = default_calibration()
    return {"piston_radius": geometry.piston_radius_m, "core_radius": geometry.core_radius_m,
            "pole_length": geometry.pole_length_m, "gap": geometry.gap_m,
            "cylinder_thickness": geometry.cylinder_thickness_m, "coil_width": geometry.coil_width_m,
            "turns": geometry.coil_turns, "rod_radius": geometry.effective_rod_radius_m,
            "viscosity": fit.viscosity_pa_s, "yield_scale": fit.yield_scale, "current": current, "velocity": 0.5,
            "steel_permeability": 1600.0, "steel_polarization": 2.0, "volume_fraction": 0.32}


def test_the_cross_check_puts_the_b_h_network_beside_the_field_solution(project):
    check = project.model.element("MagneticsCrossCheck").function
    geometry, fit = thesis_geometry(), default_calibration()
    out = check(**_inputs(geometry, 2.0))
    fluid = CarlsonFluid(viscosity_pa_s=fit.viscosity_pa_s, yield_scale=fit.yield_scale)
    network = valve.damper_force(geometry, 2.0, 0.5, fluid=fluid, magnetic_model="nonlinear")
    field = solve_axisymmetric(geometry, 2.0, fluid=fluid, check_convergence=False)
    assert out["network_gap_flux_density"] == pytest.approx(network.gap_flux_density_t, rel=1e-12)
    assert out["fem_gap_flux_density"] == pytest.approx(field.gap_flux_density_t, rel=1e-12)
    assert out["network_force"] == pytest.approx(network.total_n, rel=1e-12)
    assert out["fem_force"] == pytest.approx(field.force_on_n, rel=1e-12)
    assert out["fem_steel_section_max"] == pytest.approx(field.steel_section_max_t, rel=1e-12)
    expected = 100.0 * abs(network.gap_flux_density_t / field.gap_flux_density_t - 1.0)
    assert out["gap_deviation"] == pytest.approx(expected, rel=1e-12)
    # the network's fringe and window paths (docs/fem.md) keep it within 5 % of the field solution at 2 A,
    # where the field solution shows a real leakage
    assert out["gap_deviation"] <= 5.0 and out["leakage_fraction"] > 0.1


def test_a_batch_of_designs_gives_each_design_its_own_cross_check(project):
    block = project.model.element("MagneticsCrossCheck")
    base = _inputs(thesis_geometry(), 2.0)
    calls = [base, {**base, "gap": base["gap"] + 5e-5}, {**base, "current": 25.0}, {**base, "piston_radius": 0.0194}]
    batch = block.batch_function(calls)
    assert isinstance(batch[2], ParameterError) and batch[2].element == "current_a"  # that sample's error alone
    for call, together in zip(calls[:2] + calls[3:], batch[:2] + batch[3:], strict=True):
        alone = block.function(**call)
        assert together.keys() == alone.keys()
        for name, value in alone.items():  # the same Newton tolerance from another start
            assert together[name] == pytest.approx(value, rel=1e-8, abs=1e-12), name
    assert batch[1]["fem_gap_flux_density"] < batch[0]["fem_gap_flux_density"]  # a wider gap carries less flux


def test_from_a_reference_design_each_design_gets_the_same_bits_in_any_batch(project):
    block = project.model.element("MagneticsCrossCheck")
    base = _inputs(thesis_geometry(), 1.0)
    calls = [{**base, "gap": base["gap"] + 3e-5}, {**base, "piston_radius": 0.0194}, {**base, "viscosity": 0.2}]
    forward = block.batch_function(calls, reference=base)
    backward = block.batch_function(calls[::-1], reference=base)
    alone = [block.batch_function([call], reference=base)[0] for call in calls]
    assert forward == backward[::-1] == alone  # a design's result depends on it and the reference alone
    cold = [block.function(**call) for call in calls]
    for together, plain in zip(forward, cold, strict=True):
        for name in ("fem_gap_flux_density", "fem_force", "fem_steel_section_max", "leakage_fraction"):
            assert together[name] == pytest.approx(plain[name], rel=1e-8), name
    other = block.batch_function(calls, reference={**base, "current": 0.9})
    assert other != forward  # the start is the reference's: another reference, other low bits
    # a reference that did not succeed (empty) or that fails (25 A): every design solved from A = 0
    assert block.batch_function(calls, reference={}) == cold
    assert block.batch_function(calls[::-1], reference={**base, "current": 25.0}) == cold[::-1]


def test_the_worst_deviation_is_the_largest_of_the_three(project):
    worst = project.model.element("WorstDeviation").function
    for values in ((1.0, 3.0, 2.0), (3.0, 1.0, 2.0), (1.0, 2.0, 3.0)):
        assert worst(low=values[0], mid=values[1], high=values[2]) == {"worst": 3.0}


def test_the_cases_cross_check_the_variant_geometry_at_half_one_and_two_amperes(project):
    cases = [a for a in project.analyses if a.type == "MagneticsCrossCheck"]
    currents = sorted(parse_quantity(str(c.constants["current"])).to("A").magnitude for c in cases)
    assert currents == list(CURRENTS_A)
    block = project.model.element("MagneticsCrossCheck")
    assert block.defaults["gap"] == "MRDamper.Geometry.Gap.thickness"  # the variant's geometry
    requirement = next(r for r in project.requirements if r.id == "REQ-CMP-020")
    assert requirement.criterion.value == "AN-MAG-WORST.worst"
    assert set(project.model.verified_by("REQ-CMP-020")) == {c.id for c in cases} | {"AN-MAG-WORST"}
    assert "REQ-DMP-002" in project.model.derived_from("REQ-CMP-020")


def test_a_current_beyond_the_field_solver_range_is_refused_naming_it(project):
    check = project.model.element("MagneticsCrossCheck").function
    with pytest.raises(ParameterError) as err:
        check(**_inputs(thesis_geometry(), 25.0))
    assert err.value.element == "current_a"


@pytest.mark.slow
def test_the_verdict_is_the_worst_measured_deviation_of_the_variant():
    run = verify(None, "thesis")
    verdict = next(v for v in run.verdicts if v.id == "REQ-CMP-020")
    check = run.project.model.element("MagneticsCrossCheck").function
    deviations = [check(**_inputs(thesis_geometry(), i))["gap_deviation"] for i in CURRENTS_A]
    print("thesis geometry, |B_network / B_fem - 1| at 0.5, 1, 2 A (%):", [f"{d:.2f}" for d in deviations])
    assert verdict.value == pytest.approx(max(deviations), rel=1e-9)
    assert verdict.status is (Status.PASS if max(deviations) <= 5.0 else Status.FAIL)


def test_a_variant_can_judge_the_on_state_circuit_by_the_field_solution(builtin_copy):
    (builtin_copy / "variants" / "optimized-fem.yaml").write_text(
        "variant: optimized-fem\n"
        "doc: the optimized damper judged by the field solution\n"
        "extends: optimized\n"
        "values:\n"
        "  MRDamper.Electromagnet.magnetics: {value: fem, source: docs/fem.md}\n")
    fast = verify(builtin_copy, "optimized").evaluation.values
    field = verify(builtin_copy, "optimized-fem").evaluation.values
    assert field["PAR-FORCE-SAT-ON.force"].value == pytest.approx(field["AN-MAG-2A.fem_force"].value, rel=1e-12)
    assert field["PAR-FORCE-SAT-ON.gap_flux_density"].value == pytest.approx(
        field["AN-MAG-2A.fem_gap_flux_density"].value, rel=1e-12)
    assert fast["PAR-FORCE-SAT-ON.force"].value == pytest.approx(fast["AN-MAG-2A.network_force"].value, rel=1e-12)
    # the network's steel densities are its links' section values, the FEM's its sections' means: within 5 %
    assert field["PAR-FORCE-SAT-ON.steel_max"].value == pytest.approx(fast["PAR-FORCE-SAT-ON.steel_max"].value,
                                                                      rel=0.05)


def test_an_unknown_magnetics_choice_is_bad_input(builtin_copy, tmp_path, capsys):
    from mrdamper.cli import main

    path = builtin_copy / "variants" / "optimized.yaml"
    path.write_text(path.read_text() + "values:\n  MRDamper.Electromagnet.magnetics: {value: femm, source: typo}\n")
    assert main(["verify", "--project", str(builtin_copy), "--out", str(tmp_path / "out")]) == 2
    err = capsys.readouterr().err
    assert "femm" in err and "optimized.yaml" in err


def test_with_the_field_solution_chosen_the_current_for_the_force_is_the_field_solution_s():
    # a review found REQ-DMP-005 on the reluctance network whatever MRDamper.Electromagnet.magnetics said
    from mrdamper.sysml.evaluator import Evaluator  # noqa: PLC0415

    from model.damper_design import geometry_of, materials_of  # noqa: PLC0415
    from model.structure import GEOMETRY_PATHS  # noqa: PLC0415

    model = load_project(None, "optimized").model
    values = Evaluator().evaluate(model, {"MRDamper.Electromagnet.magnetics": "fem"}).values
    current = values["PAR-CURRENT-FOR-FORCE.current"].value
    network = Evaluator().evaluate(model).values["PAR-CURRENT-FOR-FORCE.current"].value
    required = values["PAR-REQUIRED-FORCE.force_on"].value

    def value(path: str) -> float:
        return values[path].value if path in values else model.element(path).default

    paths = {**GEOMETRY_PATHS, "turns": "MRDamper.Electromagnet.Coil.turns"}
    geometry = geometry_of(**{name: value(path) for name, path in paths.items()})
    steel, fluid = materials_of(value("MRDamper.Fluid.viscosity"), value("MRDamper.Fluid.yield_scale"), 1600.0, 2.0,
                                0.32)

    def field_force(amperes: float) -> float:
        return solve_axisymmetric(geometry, amperes, steel=steel, fluid=fluid, check_convergence=False).force_on_n

    assert current != network and abs(current / network - 1.0) < 0.01
    assert field_force(current) >= required > field_force(current - 1e-6)
