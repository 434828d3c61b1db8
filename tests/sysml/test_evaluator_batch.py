"""The evaluator's batch path: the same results as one evaluation per sample, one batch call per node."""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from typing import Any

import numpy as np
import pytest

from mrdamper.errors import ModelError
from mrdamper.sysml.assembly import assemble
from mrdamper.sysml.elements import (
    Binding,
    Block,
    ConstraintBlock,
    ConstraintUsage,
    Outcome,
    Parameter,
    ValueProperty,
)
from mrdamper.sysml.evaluator import Evaluation, Evaluator, NodeStatus
from mrdamper.sysml.graph import SystemModel


def _square(x: float) -> dict[str, float]:
    if x < 0.0:
        raise ValueError("x must not be negative")
    return {"y": x * x}


class Batch:
    """A batch function of :func:`_square` that records its calls (and can fail as a whole)."""

    def __init__(self, fail: bool = False) -> None:
        self.calls: list[list[float]] = []
        self.fail = fail

    def __call__(self, calls: Sequence[Mapping[str, Any]]) -> list[Any]:
        self.calls.append([c["x"] for c in calls])
        if self.fail:
            raise RuntimeError("the whole batch fails")
        out: list[Any] = []
        for call in calls:
            try:
                out.append(_square(**call))
            except ValueError as err:
                out.append(err)
        return out


def _model(batch: Batch | None) -> SystemModel:
    """B.x -> U (y = x^2, batched) -> V (y = U.y^2, not batched)."""
    def params() -> list[Parameter]:
        return [Parameter(name="x", unit="m"), Parameter(name="y", direction="out", unit="m")]

    return assemble("t", [
        Block(id="B", values=[ValueProperty(name="x", unit="m", default=2.0)]),
        ConstraintBlock(id="C", function=_square, batch_function=batch, parameters=params()),
        ConstraintBlock(id="D", function=_square, parameters=params()),
        ConstraintUsage(id="U", type="C", bindings=[Binding(parameter="x", value="B.x")]),
        ConstraintUsage(id="V", type="D", bindings=[Binding(parameter="x", value="U.y")]),
    ])[0]


SAMPLES = [{"B.x": 1.0}, {"B.x": 3.0}, {"B.x": -1.0}, {"B.x": 1.0}, {"B.x": math.nan}]


def _summary(evaluation: Evaluation) -> dict[str, tuple[NodeStatus, float | None]]:
    return {path: (record.status, record.value) for path, record in evaluation.values.items()
            if path.startswith(("U.", "V."))}


@pytest.mark.parametrize("fail", [False, True], ids=["batched", "batch-fails-runs-one-by-one"])
def test_a_batch_gives_what_one_evaluation_per_sample_gives(fail: bool):
    batch = Batch(fail=fail)
    together = Evaluator().evaluate_batch(_model(batch), SAMPLES)
    alone = [Evaluator().evaluate(_model(None), sample) for sample in SAMPLES]
    assert [_summary(e) for e in together] == [_summary(e) for e in alone]
    assert together[1].values["V.y"].value == 81.0
    negative = together[2].nodes["U"]
    assert negative.status is NodeStatus.ERROR and "must not be negative" in negative.message
    assert together[4].nodes["U"].status is NodeStatus.ERROR  # a NaN input never reaches the function
    assert batch.calls == [[1.0, 3.0, -1.0]]  # one call for the node, equal inputs once, the NaN kept out
    # x = -1 fails alone too, which explains the batch's failure: no fallback is reported
    assert {e.nodes["U"].batch_fallback for e in together} == {""}
    assert {e.nodes["V"].batch_fallback for e in together} == {""}  # no batch function


def test_a_batch_function_that_fails_on_good_samples_is_reported():
    together = Evaluator().evaluate_batch(_model(Batch(fail=True)), [*SAMPLES[:2], SAMPLES[4]])
    assert [e.values["U.y"].value for e in together[:2]] == [1.0, 9.0]  # computed one by one
    assert [e.nodes["U"].batch_fallback for e in together] == ["RuntimeError: the whole batch fails"] * 2 + [""]


def test_what_a_batch_function_computed_is_not_cached_and_what_ran_one_by_one_is():
    """A batch function's result may depend on the batch (a solver started from its first sample):
    no later evaluation is served it from a shared cache."""
    batch = Batch()
    evaluator = Evaluator()
    evaluator.evaluate_batch(_model(batch), SAMPLES[:3])
    again = evaluator.evaluate_batch(_model(batch), SAMPLES[:3])
    assert [e.nodes["U"].cached for e in again] == [False, False, False]
    assert [e.nodes["V"].cached for e in again] == [True, True, False]  # no batch function; the error not cached
    assert batch.calls == [[1.0, 3.0, -1.0]] * 2
    assert again[2].nodes["U"].status is NodeStatus.ERROR
    alone = evaluator.evaluate(_model(batch), SAMPLES[1])
    assert not alone.nodes["U"].cached and evaluator.evaluate(_model(batch), SAMPLES[1]).nodes["U"].cached


def test_a_batch_function_of_the_wrong_length_is_not_trusted():
    model = _model(None)
    model.element("C").batch_function = lambda calls: [{"y": 0.0}]  # one result for any batch
    results = Evaluator().evaluate_batch(model, SAMPLES[:2])
    assert [e.values["U.y"].value for e in results] == [1.0, 9.0]
    assert {e.nodes["U"].batch_fallback for e in results} == {"returned 1 result for 2 calls"}


@pytest.mark.parametrize("keep", [True, False])
def test_an_evaluator_that_keeps_no_series_keeps_the_values_alone(keep: bool):
    model = _model(None)
    model.element("D").function = lambda x: Outcome(values={"y": x}, series={"t": np.arange(3.0)}, measures={"y": "t"})
    evaluator = Evaluator(keep_series=keep)
    first = evaluator.evaluate_batch(model, SAMPLES[:2])
    node = first[1].nodes["V"]
    assert node.outputs == {"y": 9.0}
    assert (set(node.series), node.measures) == (({"t"}, {"y": "t"}) if keep else (set(), {}))
    assert set(evaluator.evaluate(model, SAMPLES[1]).nodes["V"].series) == ({"t"} if keep else set())


class ReferencedBatch(Batch):
    """A :class:`Batch` that also takes the node's call in a reference evaluation."""

    def __init__(self) -> None:
        super().__init__()
        self.references: list[Mapping[str, Any] | None] = []

    def __call__(self, calls: Sequence[Mapping[str, Any]], reference: Mapping[str, Any] | None = None) -> list[Any]:
        self.references.append(reference)
        return super().__call__(calls)


def test_a_batch_function_that_takes_a_reference_gets_the_nodes_call_in_it_even_for_one_sample():
    batch = ReferencedBatch()
    model = _model(batch)
    nominal = Evaluator().evaluate(model, {"B.x": 5.0})
    assert batch.calls == []  # one sample and no reference: the plain function
    results = Evaluator().evaluate_batch(model, SAMPLES[:2], reference=nominal)
    alone = Evaluator().evaluate_batch(model, SAMPLES[1:2], reference=nominal)
    assert batch.calls == [[1.0, 3.0], [3.0]] and batch.references == [{"x": 5.0}, {"x": 5.0}]
    assert [e.values["V.y"].value for e in results] == [1.0, 81.0] and alone[0].values["V.y"].value == 81.0
    Evaluator().evaluate_batch(model, SAMPLES[:2])
    assert batch.references[-1] is None  # no reference evaluation


def test_a_reference_evaluation_without_the_nodes_success_gives_an_empty_call():
    batch = ReferencedBatch()
    model = _model(batch)
    failed = Evaluator().evaluate(model, {"B.x": -5.0})  # U fails there
    Evaluator().evaluate_batch(model, SAMPLES[:2], reference=failed)
    assert batch.references == [{}]


def test_a_batch_function_with_a_reference_that_raises_runs_its_samples_one_by_one():
    batch = ReferencedBatch()
    batch.fail = True
    model = _model(batch)
    nominal = Evaluator().evaluate(model, {"B.x": 5.0})
    alone = Evaluator().evaluate_batch(model, SAMPLES[1:2], reference=nominal)
    assert alone[0].values["U.y"].value == 9.0 and batch.references == [{"x": 5.0}]
    assert alone[0].nodes["U"].batch_fallback == "RuntimeError: the whole batch fails"


class _Clock:
    """A stand-in for ``time.perf_counter`` that only the constraint function advances (1 s a call)."""

    def __init__(self) -> None:
        self.now = 0.0

    def perf_counter(self) -> float:
        return self.now


def test_samples_with_equal_inputs_split_the_one_computation_time(monkeypatch: pytest.MonkeyPatch):
    import mrdamper.sysml.evaluator as evaluator_module  # noqa: PLC0415

    clock = _Clock()
    monkeypatch.setattr(evaluator_module, "time", clock)

    def timed_square(x: float) -> dict[str, float]:
        clock.now += 1.0
        return _square(x)

    model = assemble("t", [
        Block(id="B", values=[ValueProperty(name="x", unit="m", default=2.0)]),
        ConstraintBlock(id="C", function=timed_square, parameters=[Parameter(name="x", unit="m"),
                                                                   Parameter(name="y", direction="out", unit="m")]),
        ConstraintUsage(id="U", type="C", bindings=[Binding(parameter="x", value="B.x")]),
    ])[0]
    evaluations = Evaluator().evaluate_batch(model, [{"B.x": 1.0}, {"B.x": 3.0}, {"B.x": 1.0}, {"B.x": 1.0}])
    assert clock.now == 2.0  # x = 1 computed once for its three samples, x = 3 once
    assert [e.nodes["U"].seconds for e in evaluations] == pytest.approx([1 / 3, 1.0, 1 / 3, 1 / 3])
    assert sum(e.nodes["U"].seconds for e in evaluations) == pytest.approx(clock.now)


def _constant_model(constant: str) -> SystemModel:
    return assemble("t", [
        ConstraintBlock(id="C", function=_square, parameters=[Parameter(name="x", unit="m"),
                                                              Parameter(name="y", direction="out", unit="m")]),
        ConstraintUsage(id="U", type="C", constants={"x": constant}),
    ])[0]


@pytest.mark.parametrize(("constant", "expected"), [
    ("300 mm", 0.09),
    ("3 s", "U: constant x: '3 s': cannot convert s to m ([time] vs [length])"),
    ("3 furlongz", "U: constant x: '3 furlongz': unknown unit 'furlongz'"),
    ("three m", "U: constant x: 'three m' is not a number followed by a unit"),
], ids=["converted", "wrong-unit", "unknown-unit", "not-a-quantity"])
def test_a_constant_and_its_unit_error_reach_every_sample_of_a_batch(constant: str, expected: float | str) -> None:
    evaluations = Evaluator().evaluate_batch(_constant_model(constant), [{}, {}, {}])
    for evaluation in evaluations:
        result = evaluation.nodes["U"]
        if isinstance(expected, str):
            assert result.status is NodeStatus.ERROR
            assert result.message.startswith(expected), result.message
        else:
            assert result.status is NodeStatus.OK
            assert result.outputs["y"] == pytest.approx(expected, rel=1e-15)


def test_a_constant_is_converted_once_for_a_whole_batch(monkeypatch: pytest.MonkeyPatch) -> None:
    from mrdamper.sysml import node_plan  # noqa: PLC0415

    calls = []
    convert = node_plan.constant_value
    monkeypatch.setattr(node_plan, "constant_value", lambda *a: calls.append(a) or convert(*a))
    evaluations = Evaluator().evaluate_batch(_constant_model("300 mm"), [{}, {}, {}, {}])
    assert [e.nodes["U"].outputs["y"] for e in evaluations] == [pytest.approx(0.09, rel=1e-15)] * 4
    assert calls == [("300 mm", "m")]


def test_a_usage_of_a_missing_block_names_the_block() -> None:
    model, issues = assemble("t", [ConstraintUsage(id="U", type="Nope")])
    assert issues  # the dangling type is reported by assembly, and the evaluator says what it lacks
    with pytest.raises(ModelError, match="U: its block Nope is not in the model"):
        Evaluator().inputs(model, "U", {})
    assert Evaluator().evaluate(model).nodes["U"].message == "its block Nope is not in the model"
