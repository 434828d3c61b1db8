"""PID design (5.12)-(5.15): Ziegler-Nichols start, tuned gains, stability and margins."""

from __future__ import annotations

import numpy as np

from mrdamper.solvers import pid
from mrdamper.solvers.linearize import linearize_bouc_wen, reduced


def test_the_designed_pid_closed_loop_has_all_poles_in_the_left_half_plane() -> None:
    design = pid.design_pid()
    assert design.stable
    assert all(p.real < 0.0 for p in design.closed_loop_poles)
    # the same gains on the full 5-state model: only the uncontrollable origin pole is added
    full = pid.closed_loop_poles(linearize_bouc_wen(), design.gains)
    assert sum(abs(p) < 1e-9 for p in full) == 1
    assert all(p.real < 0.0 for p in full if abs(p) > 1e-9)


def test_the_design_meets_its_settling_force_and_margin_constraints() -> None:
    design = pid.design_pid()
    assert design.controlled.settling_time_s <= pid.DESIGN_SETTLING_LIMIT_S
    assert design.controlled.peak_force_n <= pid.DESIGN_FORCE_LIMIT_N * 1.001
    assert design.controlled.overshoot_pct < 0.6 * design.uncontrolled.overshoot_pct
    assert design.phase_margin_deg > 45.0


def test_ziegler_nichols_ultimate_gain_puts_a_pole_pair_on_the_imaginary_axis() -> None:
    zn = pid.ziegler_nichols_thesis()
    loci = pid.thesis_root_locus(np.array([zn.ultimate_gain]))[0]
    crossing = loci[np.argmin(np.abs(loci.real))]
    assert abs(crossing.real) < 1e-6
    assert abs(abs(crossing.imag) - 2 * np.pi / zn.ultimate_period_s) < 1e-6


def test_thesis_characteristic_polynomial_5_15_has_the_printed_coefficients() -> None:
    gains = pid.PidGains(kp=2.0, ki=3.0, kd=5.0)
    den = pid.thesis_characteristic_polynomial(gains)
    assert np.isclose(den[0], 1.0)
    assert np.isclose(den[1], 49.93 - 1563 * 5.0)  # (5.15) s^5
    assert np.isclose(den[2], 1941 - 1563 * 2.0 - 2750 * 5.0)  # s^4
    assert np.isclose(den[3], 4887 - 2750 * 2.0 - 1563 * 3.0 - 10380 * 5.0)  # s^3


def test_the_discrete_pid_integrates_the_error_with_a_zero_order_hold() -> None:
    controller = pid.PidController(pid.PidGains(2.0, 10.0, 3.0), lambda t: 1.0, zs_index=0, vs_index=1)
    state = np.array([0.5, 0.2, 0.0, 0.0])
    first, _ = controller(0.0, state)
    second, command = controller(0.1, state)
    assert np.isclose(first, 2.0 * 0.5 - 3.0 * 0.2)
    assert np.isclose(second, 2.0 * 0.5 + 10.0 * 0.05 - 3.0 * 0.2)
    assert command == 0.0
    controller.reset()
    assert np.isclose(controller(0.0, state)[0], first)


def test_a_linear_plant_loop_with_the_design_gains_tracks_the_road_step() -> None:
    design = pid.design_pid()
    t, zs, force = pid.step_response(reduced(linearize_bouc_wen()), design.gains, duration_s=60.0)
    assert abs(zs[-1] - pid.DESIGN_STEP_M) < 1e-3 * pid.DESIGN_STEP_M
    assert abs(force[-1]) < 1.0


def _lagged_loop_poles_by_python_control(plant, gains: pid.PidGains, lag_s: float) -> np.ndarray:
    """The same loop built independently: -C(s) / (lag s + 1) around z_s / U_c, with D on z_s only."""
    import control  # noqa: PLC0415

    p = control.ss(plant.a, plant.b_force[:, None], np.eye(plant.a.shape[0])[:2], 0.0)  # z_s and zdot_s
    law = control.ss([[0.0]], [[-1.0, 0.0]], [[gains.ki]], [[-gains.kp, -gains.kd]])  # q' = -z_s
    lag = control.tf([1.0], [lag_s, 1.0])
    loop = control.feedback(p, control.series(law, control.ss(lag)), sign=+1)
    return np.sort_complex(loop.poles())


def test_the_lagged_loop_has_python_control_s_poles_and_tends_to_the_design_loop() -> None:
    plant = reduced(linearize_bouc_wen())
    gains = pid.PidGains(16110.0, 18380.0, 12080.0)
    ours = np.sort_complex(pid.lagged_loop_poles(plant, gains, 0.005))
    assert np.allclose(ours, _lagged_loop_poles_by_python_control(plant, gains, 0.005), rtol=1e-8, atol=1e-8)
    fast = pid.lagged_loop_poles(plant, gains, 1e-7)
    slow_part = np.sort_complex(fast[np.abs(fast) < 1e5])
    assert np.allclose(slow_part, np.sort_complex(pid.closed_loop_poles(plant, gains)), rtol=1e-4)


def test_the_lagged_loop_shows_an_integral_gain_that_destabilises() -> None:
    plant = reduced(linearize_bouc_wen())
    assert pid.lagged_loop_poles(plant, pid.PidGains(16110.0, 18380.0, 12080.0), 0.005).real.max() < 0.0
    assert pid.lagged_loop_poles(plant, pid.PidGains(16110.0, 1e6, 12080.0), 0.005).real.max() > 0.0
