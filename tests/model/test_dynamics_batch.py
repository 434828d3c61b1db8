"""The open-loop cases' batch functions: one compiled kernel call for the samples of a batch,
the same outcomes as one call per sample (bit for bit: the same kernel on the same inputs)."""

from __future__ import annotations

import math

import numpy as np
import pytest

from mrdamper.errors import ParameterError
from mrdamper.verify.project import load_project

CAR = {"sprung_mass": 2500.0, "unsprung_mass": 320.0, "spring_stiffness": 80000.0, "tire_stiffness": 500000.0,
       "tire_damping": 15020.0, "suspension_damping": 350.0}
STEP = {"height": 0.075, "jump_treatment": "impulse", "kind": "step", "ramp_rise_time": 0.01, "step_time": 0.0}
BOUC_WEN = {"a": 1.5, "alpha_a_n_per_m": 10872.0, "alpha_b_n_per_m_v": 49616.0, "beta": 0.0, "c0a_ns_per_m": 4400.0,
            "c0b_ns_per_m_v": 442.0, "eta_per_s": 0.0, "f0_n": 0.0, "gamma": 1.0, "initial_filter_v": 0.0,
            "k0_n_per_m": 300.0, "kind": "bouc-wen", "n": 2.0, "voltage_v": 5.0}
PASSIVE = {"extra_damping_ns_per_m": 0.0, "kind": "passive"}


@pytest.fixture(scope="module")
def project():
    return load_project(None, None, generate=False)


def _call(damper: dict, road: dict = STEP, **car: float) -> dict:
    return {"road": road, "damper": damper, "duration": 4.0, "dt": 0.001, **CAR, **car}


def _same(together, alone) -> None:
    assert together.values.keys() == alone.values.keys()
    for name, value in alone.values.items():
        assert together.values[name] == value or (math.isnan(value) and math.isnan(together.values[name])), name
    for name, series in alone.series.items():
        np.testing.assert_array_equal(together.series[name], series, err_msg=name)


@pytest.mark.parametrize("block_id", ["QuarterCarResponse", "QuarterCarStepResponse"])
def test_a_batch_gives_every_call_its_own_response_bit_for_bit(project, block_id):
    block = project.model.element(block_id)
    calls = [_call(BOUC_WEN), _call(BOUC_WEN, sprung_mass=2750.0), _call({**BOUC_WEN, "c0a_ns_per_m": 4000.0}),
             _call(PASSIVE), _call(PASSIVE, sprung_mass=2250.0), _call(BOUC_WEN, road={**STEP, "height": 0.05})]
    if block_id == "QuarterCarStepResponse":  # settled within the model's band: a call's own, as every input
        calls = [{**call, "settling_band": band} for call, band in zip(calls, (0.02, 0.05, 0.02, 0.02, 0.1, 0.02),
                                                                         strict=True)]
    together = block.batch_function(calls)
    assert len(together) == len(calls)
    for call, outcome in zip(calls, together, strict=True):
        _same(outcome, block.function(**call))
    overshoot = [o.values["peak_displacement"] for o in together]
    assert overshoot[1] != overshoot[0] != overshoot[2] and overshoot[5] < overshoot[0]  # each its own inputs


def test_a_batch_with_an_impossible_call_raises_as_that_call_does(project):
    """The evaluator then evaluates the calls one by one, so only that sample is an ERROR."""
    block = project.model.element("QuarterCarResponse")
    bad = _call(BOUC_WEN, sprung_mass=-1.0)
    with pytest.raises(ParameterError) as alone:
        block.function(**bad)
    with pytest.raises(ParameterError) as together:
        block.batch_function([_call(BOUC_WEN), bad])
    assert together.value.element == alone.value.element
