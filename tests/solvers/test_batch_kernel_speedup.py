"""The compiled batch loop (issue 12: the state in scalars, the open loop without a controller call, the first
RK4 stage reused as the recorded derivative) against the array RK4 it replaced, written out
here with numpy on :func:`integrators.derivative`: the same bits for every damper model."""

from __future__ import annotations

import numpy as np
import pytest

from mrdamper.solvers import dampers, integrators, roads
from mrdamper.solvers.closed_loop_kernel import initial_state
from mrdamper.solvers.dampers import KIND_SPENCER
from mrdamper.solvers.quarter_car import QuarterCarParams, sample_road, simulate_batch

RECORD_EVERY = 3  # the runs below have a multiple of 3 steps: the last point is recorded too


def _array_rk4(car: QuarterCarParams, damper: dampers.Damper, road: roads.Road, n: int, dt: float) -> np.ndarray:
    """The open loop as the former kernel computed it: (4 + internal states + 2, n_rec) of zs,
    vs, zu, vu (m, m/s), the internal states, sprung acceleration (m/s^2) and damper force
    (N) every RECORD_EVERY steps of ``dt`` s."""
    rr, rrd, dr = sample_road(road, n, dt)
    carv, kind, dp, v = car.vector(), damper.kind, damper.vector(), damper.command_v
    size = 4 + len(damper.internal_names)
    x = initial_state(damper)
    k1, k2, k3, k4 = (np.empty(integrators.STATE_SIZE) for _ in range(4))
    rows = []
    for k in range(n + 1):
        if k < n and dr[k] != 0.0 and road.impulsive:
            x[3] += carv[5] * dr[k] / carv[1]  # the ct dr impulse
        col, row = (k, 0) if k < n else (n - 1, 2)
        acc, force = integrators.derivative(x, rr[row, col], rrd[row, col], 0.0, v, carv, kind, dp, k1)
        if k % RECORD_EVERY == 0:
            rows.append([*x[:size], acc, force])
        if k == n:
            break
        integrators.derivative(x + 0.5 * dt * k1, rr[1, k], rrd[1, k], 0.0, v, carv, kind, dp, k2)
        integrators.derivative(x + 0.5 * dt * k2, rr[1, k], rrd[1, k], 0.0, v, carv, kind, dp, k3)
        integrators.derivative(x + dt * k3, rr[2, k], rrd[2, k], 0.0, v, carv, kind, dp, k4)
        x = x + dt / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4)
    return np.array(rows).T


def _case(damper: dampers.Damper) -> tuple[float, list[roads.Road]]:
    """(duration s, roads): a multiple of 3 steps, an impulsive step a third of the way in and
    a ramped step whose rate the RK4 stages read at the step's middle and end."""
    duration = 0.0018 if damper.kind == KIND_SPENCER else 0.999
    jump_s = 0.0006 if damper.kind == KIND_SPENCER else 0.333
    return duration, [
        roads.StepRoad(step_time_s=jump_s),
        roads.StepRoad(step_time_s=jump_s, jump_treatment="ramp", ramp_rise_time_s=duration / 3.0),
    ]


@pytest.mark.parametrize("name", sorted(dampers.PARAMETER_SETS))
def test_every_damper_kind_gives_the_bits_of_the_array_rk4(name: str) -> None:
    damper = dampers.PARAMETER_SETS[name]
    duration, road_pair = _case(damper)
    n = int(round(duration / damper.recommended_dt_s))
    assert n % RECORD_EVERY == 0
    cars = [QuarterCarParams(sprung_mass_kg=m) for m in (2000.0, 2400.0, 2800.0, 3000.0)]
    road_list = [road_pair[i % 2] for i in range(len(cars))]
    record = ("zs", "vs", "zu", "vu", *damper.internal_names, "sprung_accel", "damper_force")
    batch = simulate_batch(cars, damper, road_list, duration_s=duration, record=record, record_every=RECORD_EVERY)
    for i, (car, road) in enumerate(zip(cars, road_list, strict=True)):
        expected = _array_rk4(car, damper, road, n, damper.recommended_dt_s)
        got = np.array([batch[channel][i] for channel in record])
        assert got.shape == expected.shape
        assert np.array_equal(got, expected), f"{name}, variant {i}: max |diff| {np.max(np.abs(got - expected)):.3e}"


def test_a_variant_gives_the_same_bits_alone_and_among_many() -> None:
    """The parallel batch shares nothing between variants: variant 17 of 37, spread over the
    threads with its neighbours, equals the same car simulated alone."""
    damper = dampers.BOUC_WEN_THESIS
    road = roads.StepRoad()
    cars = [QuarterCarParams(sprung_mass_kg=2000.0 + 25.0 * i) for i in range(37)]
    kwargs = {"duration_s": 2.0, "record": ("zs", "bouc_wen_y", "sprung_accel"), "record_every": 7}
    many = simulate_batch(cars, damper, road, **kwargs)
    alone = simulate_batch(cars[17], damper, road, **kwargs)
    for channel in kwargs["record"]:
        assert np.array_equal(many[channel][17], alone[channel][0])
        assert not np.array_equal(many[channel][16], alone[channel][0])  # the neighbours differ
