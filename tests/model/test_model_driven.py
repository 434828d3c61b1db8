"""Every value a simulation uses comes from the model: roads, scenario domains, variants as data."""

from __future__ import annotations

import json
import math

import pytest

from mrdamper.cli import main
from mrdamper.sysml.elements import ConstraintUsage
from mrdamper.sysml.evaluator import Evaluator
from mrdamper.verify.project import load_project
from mrdamper.verify.run import verify

STEP_CASE = "AN-OL-STEP-PASSIVE"


def test_the_step_road_block_sets_the_simulated_step_and_the_metrics_against_it():
    base = verify(None, "thesis")
    doubled = verify(None, "thesis", overrides={"Road.Step.height": 0.15})
    travel = [run.evaluation.values[f"{STEP_CASE}.max_travel"].value for run in (base, doubled)]
    assert travel[1] == pytest.approx(2 * travel[0], rel=1e-9)  # the passive car is linear
    road = doubled.evaluation.nodes[STEP_CASE].series["road_m"]
    assert road[-1] == pytest.approx(0.15)
    assert doubled.evaluation.values[f"{STEP_CASE}.overshoot_pct"].value == pytest.approx(
        base.evaluation.values[f"{STEP_CASE}.overshoot_pct"].value, rel=1e-9)


def test_every_case_reads_its_road_from_a_road_block():
    project = load_project(None, "thesis")
    for case in project.analyses:
        binding = case.binding("road")
        if binding is not None:
            assert project.model.kind(binding.value) == "block" and binding.value.startswith("Road.")


def test_every_comparison_runs_its_two_cases_on_one_road_record():
    # a review found REQ-SYS-012 comparing a 20 s passive run with a 10 s MR one (35 % for 20 %)
    model = load_project(None, "optimized").model
    usages = {usage.id: usage for usage in model.elements(ConstraintUsage)}

    def scenario(case: ConstraintUsage) -> tuple:
        bindings = {b.parameter: b.value for b in case.bindings}
        return bindings.get("road"), case.constants.get("duration"), case.constants.get("dt")

    compared = 0
    for usage in usages.values():
        bindings = {b.parameter: b.value for b in usage.bindings}
        if not usage.type.startswith("Improvement"):
            continue
        baseline, candidate = (usages[bindings[side].rsplit(".", 1)[0]] for side in ("baseline", "candidate"))
        assert scenario(baseline) == scenario(candidate), (usage.id, baseline.id, candidate.id)
        assert scenario(baseline)[0] is not None, usage.id
        compared += 1
    assert compared >= 9


@pytest.mark.parametrize(("old", "new", "words"), [
    ("bindings: {road: Road.Sine}", "bindings: {road: Road.Pothole}", "unknown element 'Road.Pothole'"),
    ("bindings: {damper: DamperModel.Passive}", "bindings: {damper: DamperModel.Pothole}",
     "unknown element 'DamperModel.Pothole'"),
    ("constants: {duration: 60 s}\n    bindings: {damper", "constants: {duration: -5 s}\n    bindings: {damper",
     "duration: must be positive"),
    ("constants: {duration: 60 s}\n    bindings: {damper",
     "constants: {duration: 60 s, dt: 90 s}\n    bindings: {damper", "needs dt < duration"),
])
def test_a_bad_scenario_value_exits_2_naming_the_line_it_is_written_on(builtin_copy, tmp_path, capsys, old, new, words):
    root = builtin_copy
    path = root / "analyses" / "open_loop.yaml"
    text = path.read_text()
    assert old in text
    path.write_text(text.replace(old, new, 1))
    line = next(i for i, row in enumerate(path.read_text().splitlines(), 1) if new.split("{")[1][:12] in row)
    code = main(["verify", "--project", str(root), "--out", str(tmp_path / "out")])
    err = capsys.readouterr().err
    assert code == 2 and words in err
    assert f"{path}:{line}:" in err
    assert err.count("\n") == 1, err  # a duration out of its domain is not also said to break dt < duration
    assert not (tmp_path / "out").exists()


def test_a_variant_written_only_in_yaml_verifies(builtin_copy):
    root = builtin_copy
    (root / "variants" / "heavy.yaml").write_text(
        "variant: heavy\n"
        "doc: the optimized damper under a 10 % heavier body\n"
        "extends: optimized\n"
        "values:\n"
        "  QuarterCar.SprungMass.mass: {value: 2750 kg, source: sprung mass +10 %}\n")
    run = verify(root, "heavy")
    reference = verify(None, "optimized")
    assert run.project.variant == "heavy"
    assert run.evaluation.values["QuarterCar.SprungMass.mass"].value == 2750.0
    mass_dependent = "AN-OL-ISO.weighted_rms_accel"
    assert run.evaluation.values[mass_dependent].value != reference.evaluation.values[mass_dependent].value
    assert (run.evaluation.values["PAR-FORCE-SAT-ON.force"].value
            == reference.evaluation.values["PAR-FORCE-SAT-ON.force"].value)


def test_a_variant_value_outside_the_envelope_fails_req_cmp_004_by_its_distance(builtin_copy, tmp_path, capsys):
    # a review found REQ-CMP-004 unable to fail: the values' bounds refused such a variant at load (exit 2)
    root = builtin_copy
    path = root / "variants" / "thesis.yaml"
    path.write_text(path.read_text().replace("{value: 1.3 mm,", "{value: 2.5 mm,"))
    code = main(["verify", "--project", str(root), "--variant", "thesis", "--json", "--out", str(tmp_path / "out")])
    rows = {row["id"]: row for row in json.loads(capsys.readouterr().out)["requirements"]}
    assert code == 1 and rows["REQ-CMP-004"]["status"] == "FAIL"
    assert rows["REQ-CMP-004"]["value"] == pytest.approx(-0.5, rel=1e-9)  # mm: 0.5 mm beyond the 2 mm gap


def test_the_envelope_is_the_model_s_for_the_verdict_and_the_optimizer():
    from model.variants import LIMIT_VALUES, design_limits  # noqa: PLC0415

    model = load_project(None, "thesis").model
    narrower = Evaluator().evaluate(model, {"MRDamper.Geometry.gap_max": 1.2e-3}).values
    assert narrower["PAR-ENVELOPE.min_margin"].value == pytest.approx(1.2e-3 - 1.3e-3, rel=1e-9)
    paths = [path for path, _ in LIMIT_VALUES.values()]
    limits = dict(zip(paths, (2.0, 1.5, 1.5, 0.08, 12e6, 0.6, 1600.0, 1.6, 0.28), strict=True))

    def read(path: str, unit: str) -> float:  # the model's values and the requirements' thresholds, in SI
        if path == "MRDamper.Geometry.gap_max":
            return 1.2e-3
        return limits[path] if path in limits else model.element(path).default

    read_limits = design_limits(read)
    assert read_limits.envelope_m[3] == (0.8e-3, 1.2e-3)  # (low, high) of g, the fourth variable
    assert (read_limits.steel_polarization_t, read_limits.fluid_volume_fraction) == (1.6, 0.28)  # the B-H circuit's


@pytest.mark.parametrize("setting", ["Controller.lag", "Controller.max_current", "Controller.skyhook_damping"])
def test_the_controller_settings_of_the_model_reach_the_realizable_controller(setting):
    base = verify(None, "optimized")
    changed = verify(None, "optimized", overrides={setting: base.evaluation.values[setting].value * 0.5})
    value = "AN-SKY-STEP.weighted_rms_accel"
    assert changed.evaluation.values[value].value != base.evaluation.values[value].value


def test_the_driver_mapping_cancels_out_of_the_designed_damper():
    # the designed damper's law is built per ampere of its coil: volts per amp only relabels the command
    base = verify(None, "optimized")
    setting = "Controller.volts_per_amp"
    changed = verify(None, "optimized", overrides={setting: base.evaluation.values[setting].value * 0.5})
    for case in ("AN-SKY-STEP", "AN-SKY-ISO"):
        value = f"{case}.weighted_rms_accel"
        assert changed.evaluation.values[value].value == pytest.approx(base.evaluation.values[value].value, rel=1e-9)


def test_a_damper_model_value_reaches_the_simulation():
    path = "DamperModel.BoucWenThesis.c0a_ns_per_m"
    base = verify(None, "optimized")
    changed = verify(None, "optimized", overrides={path: 2 * base.evaluation.values[path].value})
    value = "AN-OL-STEP-BW.peak_force"
    assert changed.evaluation.values[value].value != base.evaluation.values[value].value


def test_the_optimized_design_takes_its_force_targets_from_the_model_values(builtin_copy, tmp_path, monkeypatch):
    monkeypatch.setenv("MRDAMPER_CACHE_DIR", str(tmp_path / "cache"))
    root = builtin_copy
    (root / "variants" / "stiffer.yaml").write_text(
        "variant: stiffer\n"
        "doc: the optimized damper for a corner asking for more off-state damping\n"
        "extends: optimized\n"
        "values:\n"
        "  QuarterCar.damping_ratio_min: {value: 0.28, source: a stiffer ride}\n")
    base, stiffer = verify(root, "optimized"), verify(root, "stiffer")
    ratio = "PAR-REALISED-DAMPING.ratio_off"
    for run, target in ((base, 0.25), (stiffer, 0.28)):  # the optimizer meets each corner's own limit
        assert target <= run.evaluation.values[ratio].value <= target * 1.05 + 1e-9
    gap = "MRDamper.Geometry.Gap.thickness"
    assert stiffer.evaluation.values[gap].value != base.evaluation.values[gap].value



def test_the_realizable_cases_simulate_the_designed_damper_at_its_design_forces():
    values = verify(None, "optimized").evaluation.values
    law = {name: values[f"PAR-DESIGNED-DAMPER.{name}"].value
           for name in ("viscous_damping", "field_force_half", "field_force_full")}
    velocity = values["MRDamper.design_velocity"].value
    assert law["viscous_damping"] * velocity == pytest.approx(values["PAR-FORCE-OFF.force"].value, rel=1e-9)
    assert law["viscous_damping"] * velocity + law["field_force_full"] == pytest.approx(
        values["PAR-FORCE-SAT-ON.force"].value, rel=1e-9)
    assert 0.5 * law["field_force_full"] < law["field_force_half"] < law["field_force_full"]  # saturating


@pytest.mark.parametrize("path", ["MRDamper.Geometry.Gap.thickness", "MRDamper.Fluid.viscosity",
                                  "MRDamper.pre_yield_velocity"])
def test_a_design_value_reaches_the_realizable_controller_cases(path):
    base = verify(None, "optimized")
    changed = verify(None, "optimized", overrides={path: base.evaluation.values[path].value * 1.1})
    for case in ("AN-SKY-STEP", "AN-SKY-SINE"):
        value = f"{case}.weighted_rms_accel"
        assert changed.evaluation.values[value].value != base.evaluation.values[value].value


def test_the_band_limited_skyhook_is_cut_at_the_cars_crossover_in_every_realizable_case():
    base = verify(None, "optimized")
    mass, spring = "QuarterCar.SprungMass.mass", "QuarterCar.Spring.stiffness"
    heavier = verify(None, "optimized", overrides={mass: base.evaluation.values[mass].value * 1.1})
    for run in (base, heavier):
        values = run.evaluation.values
        corner = values["PAR-SKYHOOK-BAND.corner"].value
        assert corner == pytest.approx(math.sqrt(2.0 * values[spring].value / values[mass].value) / (2 * math.pi),
                                       rel=1e-12)
        for case in ("AN-SKY-STEP", "AN-SKY-SINE", "AN-SKY-ISO"):
            inputs = {r.parameter: r.value for r in run.evaluation.nodes[case].inputs}
            assert inputs["controller"] == "skyhook-lowpass" and inputs["skyhook_corner"] == corner
    assert heavier.evaluation.values["PAR-SKYHOOK-BAND.corner"].value < base.evaluation.values[
        "PAR-SKYHOOK-BAND.corner"].value


def test_the_optimized_design_keeps_the_package_its_requirement_states(builtin_copy, tmp_path, monkeypatch):
    monkeypatch.setenv("MRDAMPER_CACHE_DIR", str(tmp_path / "cache"))
    component = builtin_copy / "requirements" / "component.yaml"
    text = component.read_text()
    assert text.count('"PAR-ENVELOPE.outer_diameter <= 80 mm"') == 1
    component.write_text(text.replace('"PAR-ENVELOPE.outer_diameter <= 80 mm"',
                                      '"PAR-ENVELOPE.outer_diameter <= 78 mm"'))
    run = verify(builtin_copy, "optimized")
    diameter = run.evaluation.values["PAR-ENVELOPE.outer_diameter"].value
    assert 0.077 < diameter <= 0.078 + 1e-12  # m: the search was held to the new limit, and used it
    verdict = next(v for v in run.verdicts if v.id == "REQ-CMP-005")
    assert verdict.status.value == "PASS"


MATERIALS = {"MRDamper.Electromagnet.Core.relative_permeability": 800.0,
             "MRDamper.Electromagnet.Core.saturation_polarization": 1.7, "MRDamper.Fluid.volume_fraction": 0.28}
# the B-H circuit's readers: the on-state force, the current for the required force, the designed damper's law
# and both sides of the FEM cross-check
MATERIAL_READERS = ("PAR-FORCE-SAT-ON.force", "PAR-CURRENT-FOR-FORCE.current", "PAR-DESIGNED-DAMPER.field_force_half",
                    "AN-MAG-2A.network_force", "AN-MAG-2A.fem_force")


@pytest.mark.parametrize("path", sorted(MATERIALS))
def test_the_model_s_steel_and_fluid_are_the_b_h_circuit_s(path: str):
    # a review found these values dead: the circuit took the solver's default steel and fluid
    model = load_project(None, "optimized").model
    evaluator = Evaluator()
    base = evaluator.evaluate(model).values
    moved = evaluator.evaluate(model, {path: MATERIALS[path]}).values
    for reader in MATERIAL_READERS:
        assert moved[reader].value != pytest.approx(base[reader].value, rel=1e-6), (path, reader)


def test_the_coil_s_fill_factor_sets_its_current_density():
    model = load_project(None, "optimized").model
    evaluator = Evaluator()
    density = "PAR-ENVELOPE.coil_current_density"
    base = evaluator.evaluate(model).values[density].value
    thinner = evaluator.evaluate(model, {"MRDamper.Electromagnet.Coil.fill_factor": 0.5}).values[density].value
    assert thinner == pytest.approx(base * 0.6 / 0.5, rel=1e-12)  # N I / (k (R - Rc) z)


@pytest.mark.parametrize(("raw", "words"), [("0.0013", "0.0013 has no unit; write it with one (e.g. '0.0013 m')"),
                                            ("1.3 mm", None)])
def test_a_number_of_a_dimensional_value_takes_its_unit(builtin_copy, tmp_path, capsys, raw, words):
    # a review found 0.0013 read as 1.3 mm (and 1.3 as 1.3 m) where a robustness study asks for the unit
    path = builtin_copy / "variants" / "bare.yaml"
    path.write_text(f"variant: bare\nextends: thesis\nvalues:\n  MRDamper.Geometry.Gap.thickness: {{value: {raw}, "
                    "source: s}\n")
    code = main(["check", "--project", str(builtin_copy), "--variant", "bare"])
    err = capsys.readouterr().err
    if words is None:
        assert code == 0, err
    else:
        assert code == 2 and err == f"error: {path}:4: MRDamper.Geometry.Gap.thickness: {words}\n"


def test_the_analytical_demand_drives_over_the_step_the_simulation_drives_over():
    # a review found it read the step's height alone: a ramp or a later step moved only the simulated side
    model = load_project(None, "optimized").model
    evaluator = Evaluator()
    base = evaluator.evaluate(model).values
    moved = evaluator.evaluate(model, {"Road.Step.jump_treatment": "ramp", "Road.Step.step_time": 1.0}).values
    for values in (base, moved):
        assert values["AN-DEMAND-LINEAR.peak_force_time"].value == pytest.approx(
            values["AN-OL-STEP-BW.peak_force_time"].value, abs=1.5e-3)
    assert moved["AN-DEMAND-LINEAR.peak_force_time"].value == pytest.approx(
        base["AN-DEMAND-LINEAR.peak_force_time"].value + 1.005, abs=1.5e-3)  # 1 s later, the ramp's 10 ms half
    assert moved["AN-DEMAND-LINEAR.peak_force"].value != base["AN-DEMAND-LINEAR.peak_force"].value


def test_the_settling_band_is_the_model_s_in_the_open_and_the_closed_loop():
    # a review found the 2 % of REQ-SYS-011 and REQ-SYS-019 only in metrics.settling_time_s's default
    from mrdamper.solvers import metrics  # noqa: PLC0415

    model = load_project(None, "optimized").model
    evaluator = Evaluator()
    base = evaluator.evaluate(model)
    wider = evaluator.evaluate(model, {"QuarterCar.settling_band": 5.0}).values  # percent
    for case in ("AN-OL-STEP-PASSIVE", "AN-OL-STEP-BW", "AN-PID-STEP"):
        series = base.nodes[case].series
        for values, band in ((base.values, 0.02), (wider, 0.05)):
            expected = metrics.settling_time_s(series["t"], series["sprung_displacement_m"], 0.075, band=band)
            assert values[f"{case}.settling_time"].value == pytest.approx(expected, rel=1e-12), (case, band)
        assert wider[f"{case}.settling_time"].value < base.values[f"{case}.settling_time"].value, case


def test_zero_needs_no_unit_but_in_a_scale_with_an_offset():
    from mrdamper.errors import UnitError  # noqa: PLC0415
    from mrdamper.sysml.units import constant_value  # noqa: PLC0415

    assert constant_value(0, "N*s/m") == 0.0 and constant_value(0.25, "") == 0.25
    with pytest.raises(UnitError, match="0 has no unit"):
        constant_value(0, "degC")  # 0 degC is 273.15 K


def test_req_cmp_004_states_the_envelope_the_model_holds():
    import re  # noqa: PLC0415

    project = load_project(None, "thesis")
    text = next(r for r in project.requirements if r.id == "REQ-CMP-004").text
    stated = {symbol: (float(low), float(high)) for symbol, low, high in re.findall(r"(Rc|R|L|g|t) ([\d.]+)-([\d.]+)",
                                                                                  text)}
    names = {"R": "piston_radius", "Rc": "core_radius", "L": "pole_length", "g": "gap", "t": "cylinder_thickness"}
    held = {symbol: tuple(round(1e3 * project.model.element(f"MRDamper.Geometry.{name}_{end}").default, 9)
                          for end in ("min", "max")) for symbol, name in names.items()}
    assert stated == held  # mm
