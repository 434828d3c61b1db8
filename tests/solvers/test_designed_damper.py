"""The designed damper's force law (dampers.DesignedDamper): its fit through the design's forces,
the compiled law against the numpy one, the inverse model and the closed loop against its
per-step Python reference, and energy: the field force only ever dissipates."""

from __future__ import annotations

import math

import numpy as np
import pytest

from mrdamper.errors import ParameterError
from mrdamper.solvers import dampers, quarter_car, roads, semi_active
from mrdamper.solvers import integrators as _k

CAR = quarter_car.QuarterCarParams()
DESIGN = {"viscous": 2014.0, "half": 1145.1, "full": 1671.8, "u_max": 5.0}  # the optimized design's forces (N)


def _damper(**values: float) -> dampers.DesignedDamper:
    return dampers.designed_damper(DESIGN["viscous"], DESIGN["half"], DESIGN["full"], DESIGN["u_max"], **values)


def test_the_field_force_passes_through_the_design_forces_at_zero_half_and_full_command() -> None:
    d = _damper()
    assert d.field_force_n(0.0) == 0.0
    assert d.field_force_n(2.5) == pytest.approx(DESIGN["half"], rel=1e-12)
    assert d.field_force_n(5.0) == pytest.approx(DESIGN["full"], rel=1e-12)
    assert d.field_force_per_volt2_n_per_v2 < 0.0  # the circuit saturates: less force per ampere at 2 A


def test_an_impossible_command_range_is_refused() -> None:
    with pytest.raises(ParameterError, match="max_command_v"):
        dampers.designed_damper(2000.0, 1000.0, 1500.0, 0.0)
    with pytest.raises(ParameterError, match="pre_yield_velocity_m_per_s"):
        _damper(pre_yield_velocity_m_per_s=0.0)


@pytest.mark.parametrize("velocity", [-1.2, -0.02, 0.0, 0.003, 0.5])
def test_the_compiled_force_equals_the_numpy_force_and_its_command_polynomial(velocity: float) -> None:
    d = _damper()
    u = 3.7
    compiled, *_ = _k.damper_rates(d.kind, d.vector(), 0.01, velocity, u, u, 0.0, 0.0)
    numpy = dampers.damper_force(d, np.array([0.01]), np.array([velocity]), np.array([[u]]))[0]
    expected = DESIGN["viscous"] * velocity + d.field_force_n(u) * math.tanh(velocity / d.pre_yield_velocity_m_per_s)
    assert compiled == pytest.approx(expected, rel=1e-13, abs=1e-9)
    assert numpy == pytest.approx(expected, rel=1e-13, abs=1e-9)
    n0, n1, n2, d0, d1 = _k.command_polynomial(d.kind, d.vector(), 0.01, velocity, u, 0.0)
    assert (n0 + n1 * u + n2 * u * u) / (d0 + d1 * u) == pytest.approx(expected, rel=1e-13, abs=1e-9)


def test_the_filter_follows_the_command_at_the_lag_rate() -> None:
    d = _damper(eta_per_s=200.0)
    _, rate, _, _ = _k.damper_rates(d.kind, d.vector(), 0.0, 0.1, 5.0, 1.0, 0.0, 0.0)
    assert rate == pytest.approx(-200.0 * (1.0 - 5.0))


def test_the_inverse_model_commands_the_smallest_voltage_for_a_dissipative_increment() -> None:
    d = _damper()
    state = np.zeros(_k.STATE_SIZE)
    state[1] = 0.4  # extension at 0.4 m/s
    volts, increment, status, off = _k.mr_command(900.0, state, d.kind, d.vector(), 5.0, 1e6)
    assert status == _k.DELIVERED and increment == pytest.approx(900.0, rel=1e-10)
    assert d.field_force_n(volts) * math.tanh(0.4 / d.pre_yield_velocity_m_per_s) == pytest.approx(900.0, rel=1e-10)
    assert off == pytest.approx(DESIGN["viscous"] * 0.4)
    refused = _k.mr_command(-900.0, state, d.kind, d.vector(), 5.0, 1e6)  # would push: not dissipative
    assert refused[0] == 0.0 and refused[2] == _k.REFUSED


def _run(name: str, method: str) -> tuple[quarter_car.Response, dict]:
    road = roads.make_road("step")
    controller = semi_active.build_controller(name, CAR, _damper(), road=road, max_force_n=2679.0)
    response = quarter_car.simulate(CAR, controller.damper, road, duration_s=2.0, dt_s=1e-3, controller=controller,
                                    method=method)
    return response, controller.record.arrays()


@pytest.mark.parametrize("name", ["skyhook", "skyhook-onoff", "skyhook-lowpass", "groundhook"])
def test_the_compiled_controller_equals_its_python_reference_on_the_designed_damper(name: str) -> None:
    compiled, record = _run(name, "rk4")
    reference, _ = _run(name, "rk4-python")
    assert np.max(np.abs(compiled.zs - reference.zs)) < 1e-12
    assert np.max(np.abs(compiled.damper_force - reference.damper_force)) < 1e-6
    assert record["current_a"].min() >= 0.0 and record["current_a"].max() <= semi_active.MAX_CURRENT_A + 1e-12
    assert record["current_a"].max() > 0.0  # the controller acts


def test_the_field_force_only_dissipates_and_the_filter_stays_in_the_command_range() -> None:
    response, record = _run("skyhook", "rk4")
    xd = response.relative_velocity
    field = response.damper_force - DESIGN["viscous"] * xd  # what the current adds to the 0 A force
    assert np.all(field * xd >= -1e-9)
    assert np.max(np.abs(field)) > 500.0  # and it adds something
    u = response.internal["filter_u"]
    assert u.min() >= -1e-12 and u.max() <= DESIGN["u_max"] + 1e-12
    assert np.all(record["increment_n"] * record["relative_velocity_m_per_s"] >= -1e-9)
