"""The closed-loop cases' batch functions: the calls on one road with one controller run in one
compiled kernel call, with the same outcomes as one call at a time (bit for bit: the same kernel
on the same inputs, each variant on its own); a call whose inputs fail is returned as its error."""

from __future__ import annotations

import math

import numpy as np
import pytest

from mrdamper.robust.batch import nominal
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
