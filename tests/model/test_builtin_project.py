"""The built-in MR damper project end to end: load, full rule set, verdicts on both variants."""

from __future__ import annotations

import json
import math
from pathlib import Path

import pytest

from mrdamper.cli import main
from mrdamper.export import report_set
from mrdamper.solvers import optimization, valve
from mrdamper.solvers.calibration import default_calibration
from mrdamper.solvers.fluid import CarlsonFluid
from mrdamper.sysml.rules import validate
from mrdamper.verify.project import load_project
from mrdamper.verify.run import verify
from mrdamper.verify.verdicts import Status


@pytest.fixture(scope="module")
def optimized():
    return verify(None, "optimized")


@pytest.fixture(scope="module")
def thesis():
    return verify(None, "thesis")


def test_the_builtin_project_validates_with_the_full_rule_set_without_errors():
    project = load_project(None, "optimized", full_rules=True)
    errors = [f for f in validate(project.model, full=True) if f.severity == "error"]
    assert errors == []


def test_every_leaf_requirement_has_a_criterion_and_a_verifier_and_every_requirement_a_shall(optimized):
    model = optimized.project.model
    for req in optimized.project.requirements:
        assert " shall " in req.text, req.id
        if not model.derived_children(req.id):
            assert req.criterion is not None and model.verified_by(req.id), req.id


# The optimized design meets every requirement it states: each own criterion with a positive
# margin, the damper's force, flux and envelope targets, the network's agreement with the field
# solution, and the realizable controller's comfort and road-holding targets on every road.
# (REQ-SYS-003, the off-state damping ratio c / c_crit, is met since the optimizer reads
# (4.6)-(4.7) that way too.)
def test_the_optimized_variant_meets_every_requirement(optimized):
    status = {v.id: v.status for v in optimized.verdicts}
    short = {v.id for v in optimized.verdicts if v.margin is not None and v.margin < 0}  # own criterion missed
    assert not any(s is Status.ERROR for s in status.values())
    assert short == set()
    assert all(s is Status.PASS for s in status.values()), status
    assert status["REQ-CMP-020"] is Status.PASS  # the network within 5 % of the field solution
    margins = {v.id: v.margin for v in optimized.verdicts}
    assert margins["REQ-CMP-031"] > 0  # road holding on the 3.3 Hz sine under the band-limited skyhook


def test_the_thesis_variant_fails_where_its_core_saturates(thesis):
    status = {v.id: v.status for v in thesis.verdicts}
    assert status["REQ-DMP-002"] is Status.FAIL  # 2150 N is not reachable once the steel saturates
    assert status["REQ-CMP-003"] is Status.FAIL  # the core carries more than 1.5 T
    assert status["REQ-DMP-003"] is Status.FAIL  # about 1221 N cannot cover the simulated 1418 N demand
    # 829.1 N (Table 4.1) meets the thesis's 826 N but not 959 N, (4.6) read as c / c_crit
    assert status["REQ-DMP-001"] is Status.FAIL
    assert status["REQ-SYS-010"] is Status.PASS  # the dynamics do not depend on the damper geometry
    assert status["REQ-STK-001"] is Status.FAIL  # the failure reaches the stakeholder need


def test_the_parametric_chain_equals_the_valve_solver_on_the_thesis_geometry(thesis):
    values = thesis.evaluation.values
    fit = default_calibration()
    geometry = fit.geometry(piston_radius_m=0.021, core_radius_m=0.009, pole_length_m=0.0145, gap_m=0.0013,
                            cylinder_thickness_m=0.010)
    fluid = CarlsonFluid(viscosity_pa_s=fit.viscosity_pa_s, yield_scale=fit.yield_scale)
    for state, current in (("OFF", 0.0), ("ON", 2.0)):
        expected = valve.damper_force(geometry, current, 0.5, fluid=fluid).total_n
        assert values[f"PAR-FORCE-{state}.force"].value == pytest.approx(expected, rel=1e-12)
    assert values["PAR-B-ON.gap"].value == pytest.approx(1.3039, rel=1e-9)  # the calibration target


def test_the_optimized_geometry_comes_from_the_optimizer_not_from_typed_numbers(optimized):
    best = optimization.optimized_geometry()
    values = optimized.evaluation.values
    assert values["MRDamper.Geometry.Piston.radius"].value == best.piston_radius_m
    assert values["MRDamper.Geometry.Gap.thickness"].value == best.gap_m


def test_cli_exits_1_on_the_thesis_variant_and_names_the_failing_ids(tmp_path: Path, capsys):
    code = main(["verify", "--variant", "thesis", "--out", str(tmp_path / "out"), "--json"])
    data = json.loads(capsys.readouterr().out)
    failing = {r["id"] for r in data["requirements"] if r["status"] == "FAIL"}
    assert code == 1 and {"REQ-DMP-002", "REQ-CMP-003"} <= failing
    # the report folder's kind names exactly what a verification of the built-in project writes
    assert {p.name for p in (tmp_path / "out").iterdir()} == report_set.REPORT_FOLDER.names


def test_raising_a_threshold_beyond_reach_fails_it_and_its_parents(builtin_copy: Path, tmp_path: Path, capsys):
    path = builtin_copy / "requirements" / "damper.yaml"
    path.write_text(path.read_text().replace('"PAR-FORCE-OFF.force >= 959 N"', '"PAR-FORCE-OFF.force >= 5000 N"'))
    code = main(["verify", "--project", str(builtin_copy), "--out", str(tmp_path / "out"), "--json"])
    rows = {r["id"]: r for r in json.loads(capsys.readouterr().out)["requirements"]}
    assert code == 1
    assert rows["REQ-DMP-001"]["status"] == "FAIL" and rows["REQ-DMP-001"]["margin"] < 0
    for parent in rows["REQ-DMP-001"]["derived_from"]:
        assert rows[parent]["status"] == "FAIL"
    assert rows["REQ-STK-001"]["status"] == "FAIL"


def test_a_nan_solver_input_gives_error_not_pass():
    run = verify(None, "optimized", overrides={"MRDamper.Fluid.relative_permeability": math.nan})
    status = {v.id: v.status for v in run.verdicts}
    assert status["REQ-DMP-001"] is Status.ERROR  # off-state force runs through the fluid permeability
    assert status["REQ-STK-001"] is Status.ERROR
    assert run.evaluation.values["PAR-FORCE-OFF.force"].value is None


def _close(a, b, path="") -> list[str]:
    """Where two JSON documents differ: structure exactly, numbers to 1e-6 relative."""
    if isinstance(a, dict) and isinstance(b, dict):
        if set(a) != set(b):
            return [f"{path}: keys {sorted(set(a) ^ set(b))}"]
        return [d for k in a for d in _close(a[k], b[k], f"{path}.{k}")]
    if isinstance(a, list) and isinstance(b, list):
        if len(a) != len(b):
            return [f"{path}: length {len(a)} != {len(b)}"]
        return [d for i, (x, y) in enumerate(zip(a, b, strict=True)) for d in _close(x, y, f"{path}[{i}]")]
    if isinstance(a, float) or isinstance(b, float):
        numbers = isinstance(a, int | float) and isinstance(b, int | float)
        ok = numbers and math.isclose(a, b, rel_tol=1e-6, abs_tol=1e-9)
        return [] if ok else [f"{path}: {a!r} != {b!r}"]
    return [] if a == b else [f"{path}: {a!r} != {b!r}"]


def test_the_traceability_json_matches_the_committed_golden_baseline(optimized):
    """reports/traceability.json is the golden file; refresh it with `mrdamper verify --update-baseline`."""
    from mrdamper.export import traceability

    golden = json.loads((Path(__file__).parents[2] / "reports" / "traceability.json").read_text())
    current = json.loads(traceability.render_json(
        traceability.matrix(optimized.project.name, optimized.project.variant, optimized.verdicts)))
    assert _close(current, golden) == []
