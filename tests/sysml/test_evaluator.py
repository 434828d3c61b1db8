"""The parametric evaluator on the test-only spring-mass project."""

from __future__ import annotations

import math
from pathlib import Path

import pytest

from mrdamper.sysml import criteria
from mrdamper.sysml.assembly import assemble
from mrdamper.sysml.elements import (
    Binding,
    Block,
    ConstraintBlock,
    ConstraintUsage,
    Parameter,
    Requirement,
    ValueProperty,
)
from mrdamper.sysml.evaluator import Evaluator, NodeStatus
from mrdamper.verify.run import verify
from mrdamper.verify.verdicts import Status, judge


def test_the_spring_mass_project_gives_one_pass_one_fail_and_one_error(springmass: Path):
    run = verify(springmass)
    status = {v.id: v.status for v in run.verdicts}
    assert status == {"REQ-T-000": Status.ERROR, "REQ-T-001": Status.PASS, "REQ-T-002": Status.FAIL,
                      "REQ-T-003": Status.ERROR}
    by_id = {v.id: v for v in run.verdicts}
    expected = math.sqrt(40_000 / 250) / (2 * math.pi)
    assert by_id["REQ-T-001"].value == pytest.approx(expected, rel=1e-12)
    assert by_id["REQ-T-001"].margin == pytest.approx(expected - 1.5, rel=1e-12)
    assert by_id["REQ-T-002"].value == pytest.approx(100 * 250 * 9.81 / 40_000, rel=1e-12)  # in cm
    assert "always fails" in by_id["REQ-T-003"].message


def test_units_are_converted_at_every_binding(springmass: Path):
    run = verify(springmass)
    freq = run.evaluation.nodes["PAR-FREQ"]
    assert {i.parameter: i.value for i in freq.inputs} == {"stiffness": 40_000.0, "mass": 250.0}
    assert {i.source for i in freq.inputs} == {"Oscillator.stiffness", "Oscillator.mass"}


def test_an_error_reaches_every_requirement_downstream_and_never_becomes_a_number(springmass: Path):
    run = verify(springmass, overrides={"Oscillator.mass": float("nan")})
    status = {v.id: v.status for v in run.verdicts}
    assert status["REQ-T-001"] is Status.ERROR and status["REQ-T-002"] is Status.ERROR
    assert all(v.value is None for v in run.verdicts if v.status is Status.ERROR)


def _model_returning(value: float):
    def solver(x: float) -> dict[str, float]:
        return {"y": value * x, "z": x}

    return assemble("t", [
        Block(id="B", values=[ValueProperty(name="x", unit="m", default=2.0)]),
        ConstraintBlock(id="C", function=solver, parameters=[Parameter(name="x", unit="m"),
                                                             Parameter(name="y", direction="out", unit="m"),
                                                             Parameter(name="z", direction="out", unit="m")]),
        ConstraintUsage(id="U", type="C", bindings=[Binding(parameter="x", value="B.x")]),
    ])[0]


def test_a_nan_output_is_an_error_of_its_value_and_not_of_its_siblings():
    result = Evaluator().evaluate(_model_returning(float("nan")))
    assert result.values["U.y"].status is NodeStatus.ERROR and result.values["U.y"].value is None
    assert "not a number" in result.values["U.y"].message
    assert result.values["U.z"].status is NodeStatus.OK and result.values["U.z"].value == 2.0


def test_a_nan_output_is_not_cached_so_it_runs_again():
    evaluator = Evaluator()
    model = _model_returning(float("nan"))
    first, second = evaluator.evaluate(model), evaluator.evaluate(model)
    assert not first.nodes["U"].cached and not second.nodes["U"].cached
    assert second.values["U.y"].status is NodeStatus.ERROR


def test_an_infinite_output_is_judged_not_errored():
    model = _model_returning(float("inf"))
    model_req = Requirement(id="R", text="y shall stay below 5 m.", level="system", verified_by=["U"],
                            criterion=criteria.parse("U.y <= 5 m"))
    model, _ = assemble("t", [*(model.element(n) for n in ("B", "C", "U")), model_req])
    verdict = judge(model, Evaluator().evaluate(model))[0]
    assert verdict.status is Status.FAIL and "+inf" in verdict.message and verdict.value is None


def test_a_repeated_evaluation_is_served_from_the_cache_with_provenance():
    model = _model_returning(3.0)
    evaluator = Evaluator()
    first = evaluator.evaluate(model)
    second = evaluator.evaluate(model)
    assert not first.nodes["U"].cached and second.nodes["U"].cached
    assert second.values["U.y"].value == 6.0 and second.values["U.y"].source == "U"
    changed = evaluator.evaluate(model, overrides={"B.x": 5.0})
    assert not changed.nodes["U"].cached and changed.values["U.y"].value == 15.0


def test_a_missing_input_value_leaves_the_requirement_not_verified(springmass: Path):
    run = verify(springmass)
    assert run.evaluation.nodes["PAR-FREQ"].status is NodeStatus.OK
    model = _model_returning(1.0)
    model.element("B.x").default = None
    result = Evaluator().evaluate(model)
    assert result.nodes["U"].status is NodeStatus.UNAVAILABLE


def test_a_variant_changes_the_verdicts(springmass: Path):
    status = {v.id: v.status for v in verify(springmass, "soft").verdicts}
    assert status["REQ-T-001"] is Status.FAIL


def test_verdicts_without_chains_differ_only_in_the_chain(springmass: Path):
    run = verify(springmass, overrides={"Oscillator.mass": 300.0})
    full = judge(run.project.model, run.evaluation)
    brief = judge(run.project.model, run.evaluation, chains=False)
    assert any(v.chain for v in full) and not any(v.chain for v in brief)
    for verdict in full:
        verdict.chain = []
    assert full == brief
