"""The closed-loop cases' batch functions: the calls on one road with one controller run in one
compiled kernel call, with the same outcomes as one call at a time (bit for bit: the same kernel
on the same inputs, each variant on its own); a call whose inputs fail is returned as its error."""

from __future__ import annotations

import math

import numpy as np
import pytest

from mrdamper.errors import ParameterError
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
    calls += [{**first, "sprung_mass": 1.1 * first["sprung_mass"]}, {**first, "tire_stiffness": 0.9 * first["tire_stiffness"]}]
    together = block.batch_function(calls)
    assert len(together) == len(calls)
    for call, outcome in zip(calls, together, strict=True):
        _same(outcome, block.function(**call))
    accel = [outcome.values["weighted_rms_accel"] for outcome in together]
    assert accel[-2] != accel[0] != accel[-1]  # each call its own inputs


@pytest.mark.parametrize("block_id", BLOCKS)
def test_a_call_with_impossible_inputs_is_its_own_error_and_the_others_are_computed(base, block_id: str) -> None:
    block = base.project.model.element(block_id)
    good = _calls(base, block_id)[0]
    bad = {**good, "sprung_mass": -1.0}
    with pytest.raises(ParameterError) as alone:
        block.function(**bad)
    together = block.batch_function([good, bad, good])
    assert isinstance(together[1], ParameterError) and together[1].element == alone.value.element
    _same(together[0], block.function(**good))
    _same(together[2], together[0])
