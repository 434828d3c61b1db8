"""The closed-loop study: bounded on every road, Table 8.4 on the step."""

from __future__ import annotations

import numpy as np
import pytest
import scipy.linalg

from mrdamper.reproduce import table_8_4
from mrdamper.solvers import pid, roads


@pytest.mark.parametrize("road", sorted(roads.REGISTRY))
def test_the_closed_loop_nonlinear_simulation_is_bounded_on_every_road(road: str) -> None:
    rows = table_8_4.run_study(road_names=(road,), controllers=("none", "pid", "pid-mr"), duration_s=2.0)
    assert all(row.bounded for row in rows)
    assert all(np.isfinite(row.rms_accel_ms2) and np.isfinite(row.weighted_rms_accel_ms2) for row in rows)


def test_the_pid_halves_the_step_overshoot_within_five_seconds_like_table_8_4() -> None:
    rows = table_8_4.run_study(road_names=("step",), controllers=("none", "pid"), duration_s=6.0)
    (step,) = table_8_4.table_8_4(rows)
    assert step.uncontrolled == pytest.approx(68.97, abs=2.0)  # thesis: 68.97 %
    assert step.improvement > 45.0  # thesis: 55.27 %
    assert step.controlled_settling_s is not None and step.controlled_settling_s <= 5.0




@pytest.mark.parametrize("gains", [(10420.0, 10570.0, 8749.0), (3e4, 1e3, 2e3), (500.0, 50.0, 20000.0)])
def test_the_compiled_pid_step_response_gives_the_bits_of_the_numpy_recurrence(gains: tuple[float, ...]) -> None:
    plant = pid._design_plant()
    g = pid.PidGains(*gains)
    t, zs, force = pid.step_response(plant, g, step_m=0.075)
    a, b_r, e_r = pid.closed_loop_matrices(plant, g)
    n = a.shape[0]
    m = np.zeros((n + 1, n + 1))
    m[:n, :n], m[:n, n] = a, b_r
    e = scipy.linalg.expm(m * 0.005)
    x, xs = e_r * 0.075, [e_r * 0.075]
    for _ in range(t.size - 1):
        x = e[:n, :n] @ x + e[:n, n] * 0.075
        xs.append(x)
    states = np.array(xs)
    np.testing.assert_array_equal(zs, states[:, 0])  # bit for bit: the design's gains depend on it
    np.testing.assert_array_equal(force, g.kp * (0.075 - states[:, 0]) + g.ki * states[:, -1] - g.kd * states[:, 1])
