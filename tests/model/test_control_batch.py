"""The closed-loop cases' batch functions: the calls on one road with one controller run in one
compiled kernel call, with the same outcomes as one call at a time (bit for bit: the same kernel
on the same inputs, each variant on its own); a call whose inputs fail is returned as its error."""

from __future__ import annotations

import math

import numpy as np
import pytest

from mrdamper.errors import ParameterError, SolverError
from mrdamper.robust.batch import nominal
from mrdamper.solvers import quarter_car
from mrdamper.sysml.evaluator import NodeStatus

BLOCKS = ("ClosedLoopResponse", "ClosedLoopStepResponse", "SemiActiveBenefit")


@pytest.fixture(scope="module")
def base():
    return nominal(None, None)


def _calls(base, block_id: str) -> list[dict]:
    """The built-in project's calls of a block, as its nominal evaluation made them."""
    found = [{i.parameter: i.value for i in result.inputs} for node, result in sorted(base.evaluation.nodes.items())
             if base.project.model.element(node).type == block_id and result.status is NodeStatus.OK]
    assert found, block_id
    return found


def _same(together, alone) -> None:
    assert together.values.keys() == alone.values.keys()
    for name, value in alone.values.items():
        assert together.values[name] == value or (math.isnan(value) and math.isnan(together.values[name])), name
    assert together.series.keys() == alone.series.keys()
    for name, series in alone.series.items():
        np.testing.assert_array_equal(together.series[name], series, err_msg=name)


@pytest.mark.parametrize("block_id", BLOCKS)
def test_a_batch_gives_every_call_its_own_outcome_bit_for_bit(base, block_id: str) -> None:
    block = base.project.model.element(block_id)
    calls = _calls(base, block_id)
    first = calls[0]
    calls += [{**first, "sprung_mass": 1.1 * first["sprung_mass"]},
              {**first, "tire_stiffness": 0.9 * first["tire_stiffness"]}]
    together = block.batch_function(calls)
    assert len(together) == len(calls)
    for call, outcome in zip(calls, together, strict=True):
        _same(outcome, block.function(**call))
    accel = [outcome.values["weighted_rms_accel"] for outcome in together]
    assert accel[-2] != accel[0] != accel[-1]  # each call its own inputs


def _outcome_or_error(function, call: dict):  # noqa: ANN001, ANN202
    try:
        return function(**call)
    except Exception as err:  # noqa: BLE001 - compared with the batch's
        return err


def _same_or_same_error(together, alone) -> None:  # noqa: ANN001
    if isinstance(alone, Exception):
        assert type(together) is type(alone) and str(together) == str(alone)
    else:
        _same(together, alone)


def _short(call: dict) -> dict:
    return {**call, "duration": 1.0}


def _mixed(base, block_id: str) -> list[dict]:
    """Calls that differ in what one kernel call must share: controllers, damper models, roads, grids."""
    calls = [_short(c) for c in _calls(base, block_id)[:3]]
    first = calls[0]
    if block_id == "SemiActiveBenefit":
        mixed = [{**c, "controller": name} for c in calls
                 for name in ("skyhook", "groundhook-onoff", "skyhook-lowpass")]
    else:
        mixed = [{**c, "controller": name, "sprung_mass": 1.05 * c["sprung_mass"]} for c in calls
                 for name in ("skyhook", "lqr", "pid")]
        mixed += [{**first, "damper": {"kind": "passive"}, "controller": "none"}, {**first, "damper": {"kind": "dahl"}}]
    return calls + mixed + [{**first, "dt": 0.5 * first["dt"]}, {**first, "duration": 0.5}]


@pytest.mark.parametrize("block_id", ["ClosedLoopResponse", "SemiActiveBenefit"])
def test_a_mixed_batch_gives_every_call_its_own_outcome(base, block_id: str) -> None:
    block = base.project.model.element(block_id)
    calls = _mixed(base, block_id)
    together = block.batch_function(calls)
    for call, outcome in zip(calls, together, strict=True):
        _same_or_same_error(outcome, _outcome_or_error(block.function, call))
    assert not any(isinstance(outcome, Exception) for outcome in together)


BAD = {  # one wrong input each, met at a different stage: the run's keywords, the road, the controller, the kernel
    "car": {"sprung_mass": -1.0},
    "road and car": {"sprung_mass": -1.0, "road": {"kind": "washboard"}},
    "road": {"road": {"kind": "washboard"}},
    "controller": {"max_force": -5.0},
    "diverging run": {"tire_stiffness": 1e12},
}


@pytest.mark.parametrize("wrong", list(BAD))
@pytest.mark.parametrize("block_id", BLOCKS)
def test_a_call_with_impossible_inputs_is_its_own_error_and_the_others_are_computed(base, block_id: str,
                                                                                   wrong: str) -> None:
    block = base.project.model.element(block_id)
    good = _short(_calls(base, block_id)[0])
    bad = {**good, **BAD[wrong], "road": {**good["road"], **BAD[wrong].get("road", {})}}
    alone = _outcome_or_error(block.function, bad)
    assert isinstance(alone, Exception), wrong
    for calls in ([good, bad, good], [bad]):  # in a group with good calls, and alone in its group
        together = block.batch_function(calls)
        for call, outcome in zip(calls, together, strict=True):
            _same_or_same_error(outcome, alone if call is bad else block.function(**good))


def _on_sine(base, block_id: str, controller: str) -> dict:
    return {**_short(next(c for c in _calls(base, block_id) if c["road"]["kind"] == "sine")), "controller": controller}


@pytest.mark.parametrize("block_id", ["ClosedLoopResponse", "SemiActiveBenefit"])
def test_an_mr_run_that_diverges_is_its_own_error_wherever_it_sits_in_its_kernel_call(base, block_id: str) -> None:
    """The actuator's inverse model divides by a coefficient of the diverged state: inside the
    kernel's prange that must give a non-finite state, not an exception a worker thread loses
    (which left that run's record unwritten and came back as an ordinary outcome)."""
    block = base.project.model.element(block_id)
    good = _on_sine(base, block_id, "skyhook")
    bad = {**good, "tire_stiffness": 1e12}
    alone = _outcome_or_error(block.function, bad)
    assert isinstance(alone, SolverError)
    expected = block.function(**good)
    for calls in ([good, good, bad], [good, bad, good], [bad, good, good, good], [good, good, good, bad]):
        for call, outcome in zip(calls, block.batch_function(calls), strict=True):
            _same_or_same_error(outcome, alone if call is bad else expected)


def test_a_call_whose_outcome_fails_is_its_own_error(base) -> None:
    """A sine road of 1e-200 m: the uncontrolled comfort is 0, and the gain has no baseline."""
    block = base.project.model.element("SemiActiveBenefit")
    good = _on_sine(base, "SemiActiveBenefit", "skyhook-lowpass")
    tiny = {**good, "road": {**good["road"], "amplitude": 1e-200}}
    alone = _outcome_or_error(block.function, tiny)
    assert isinstance(alone, ParameterError)
    together = block.batch_function([good, tiny, good])
    _same_or_same_error(together[1], alone)
    _same(together[0], block.function(**good))


@pytest.mark.parametrize(("block_id", "per_group"), [("ClosedLoopResponse", 1), ("SemiActiveBenefit", 2)])
def test_the_calls_that_share_a_road_controller_and_grid_run_in_one_kernel_call_each(
        base, block_id: str, per_group: int, monkeypatch: pytest.MonkeyPatch) -> None:
    block = base.project.model.element(block_id)
    calls = _calls(base, block_id)  # one controller, a road each
    varied = [{**c, "sprung_mass": m * c["sprung_mass"]} for c in calls for m in (0.9, 1.0, 1.1)]
    kernel_calls = []
    run_kernel = quarter_car.run_kernel
    monkeypatch.setattr(quarter_car, "run_kernel",
                        lambda *a, **k: kernel_calls.append(a[0].shape[0]) or run_kernel(*a, **k))
    block.batch_function(varied)
    assert kernel_calls == [3] * (per_group * len(calls))


def test_inputs_that_compare_equal_but_differ_are_not_one_kernel_call(base) -> None:
    """A seed of False is refused alone; grouped with the seed 0.0 it would have run as that."""
    block = base.project.model.element("ClosedLoopResponse")
    good = _short(next(c for c in _calls(base, "ClosedLoopResponse") if "seed" in c["road"]))
    calls = [{**good, "road": {**good["road"], "seed": 0.0}}, {**good, "road": {**good["road"], "seed": False}}]
    for call, outcome in zip(calls, block.batch_function(calls), strict=True):
        _same_or_same_error(outcome, _outcome_or_error(block.function, call))
