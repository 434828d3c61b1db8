"""Linearization of the Bouc-Wen quarter car and identification from simulated data."""

from __future__ import annotations

import numpy as np
import pytest

from mrdamper.solvers import dampers, integrators, linearize, quarter_car, roads
from mrdamper.solvers.linearize import (
    THESIS_BOUC_WEN,
    THESIS_CAR,
    agreement_percent,
    fit_percent,
    identify_arx,
    linearize_bouc_wen,
    numerical_jacobian,
    reduced,
    rise_time_s,
)
from mrdamper.solvers.pid import PidGains, step_response


def _rhs(inputs: str):
    car = quarter_car.QuarterCarParams().vector()
    damper = dampers.BOUC_WEN_THESIS
    dp = damper.vector()

    def f(z: np.ndarray) -> np.ndarray:
        x = np.zeros(integrators.STATE_SIZE)
        x[:5] = z[:5]
        out = np.zeros(integrators.STATE_SIZE)
        r, rdot, uc = (z[5], z[6], z[7]) if inputs == "all" else (0.0, 0.0, 0.0)
        integrators.derivative(x, r, rdot, uc, 0.0, car, damper.kind, dp, out)
        return out[:5].copy()

    return f


def test_analytic_linearization_matches_a_finite_difference_jacobian_of_the_simulated_model() -> None:
    plant = linearize_bouc_wen(THESIS_CAR, THESIS_BOUC_WEN)
    jac = numerical_jacobian(_rhs("all"), np.zeros(8), step=1e-7)
    assert np.allclose(jac[:, :5], plant.a, rtol=1e-6, atol=1e-6)
    assert np.allclose(jac[:, 5], plant.b_road, rtol=1e-6, atol=1e-6)
    assert np.allclose(jac[:, 6], plant.e_road, rtol=1e-6, atol=1e-6)
    assert np.allclose(jac[:, 7], plant.b_force, rtol=1e-6, atol=1e-9)


def test_linear_step_response_matches_the_nonlinear_one_at_small_amplitude() -> None:
    step = 0.001
    road = roads.StepRoad(height_m=step)
    nonlinear = quarter_car.simulate(
        quarter_car.QuarterCarParams(), dampers.BOUC_WEN_THESIS, road, duration_s=5.0, dt_s=1e-3
    )
    t, zs, _ = step_response(reduced(linearize_bouc_wen()), PidGains(0.0, 0.0, 0.0), step_m=step, duration_s=5.0,
                             dt_s=1e-3)
    assert np.max(np.abs(nonlinear.zs - zs)) < 0.01 * step


def test_arx_identified_from_simulated_data_reproduces_a_validation_run() -> None:
    car, damper = quarter_car.QuarterCarParams(), dampers.BOUC_WEN_THESIS
    dt = 0.01

    def run(seed: int) -> tuple[np.ndarray, np.ndarray]:
        road = roads.UniformRoad(bound_m=0.005, seed=seed)
        r = quarter_car.simulate(car, damper, road, duration_s=20.0, dt_s=1e-3)
        return r.road[::10], r.zs[::10]

    u, y = run(1)
    model = identify_arx(u, y, dt, na=4, nb=4, delay=1)
    u2, y2 = run(2)
    assert fit_percent(y2, model.simulate(u2)) > 90.0
    step_u = np.full(500, 0.005)
    t = np.arange(500) * dt
    _t, zs, _ = step_response(reduced(linearize_bouc_wen()), PidGains(0, 0, 0), step_m=0.005, duration_s=4.99, dt_s=dt)
    assert agreement_percent(rise_time_s(t, zs), rise_time_s(t, model.simulate(step_u))) > 80.0


@pytest.mark.parametrize("rise_time_s", [0.0, 0.05])
def test_the_closed_form_step_response_equals_python_control_forced_response(rise_time_s):
    import control

    a, b, c, d = linearize.linear_step_system()
    t = np.arange(0.0, 20.0 + 5e-4, 1e-3)
    road = 0.075 * (np.minimum(t / rise_time_s, 1.0) if rise_time_s > 0.0 else np.ones_like(t))
    reference = np.asarray(control.forced_response(control.ss(a, b[:, None], c[None, :], [[d]]), T=t, U=road).outputs)
    closed = linearize.ramp_step_response(a, b, c, d, t, 0.075, rise_time_s)
    assert np.max(np.abs(closed - reference.ravel())) <= 1e-9 * np.max(np.abs(reference))


def test_the_linear_step_force_falls_back_to_python_control_for_a_defective_plant(monkeypatch):
    monkeypatch.setattr(linearize, "ramp_step_response", lambda *args: None)
    fallback = linearize.linear_step_force(duration_s=5.0)
    monkeypatch.undo()
    assert fallback == pytest.approx(linearize.linear_step_force(duration_s=5.0), rel=1e-9)


def test_the_exponential_on_a_long_uniform_grid_is_the_direct_one_to_the_rounding_of_its_argument():
    lam = np.array([-1.0 + 10.0j, -1.0 - 10.0j, -3.0, 0.0, -2.0 + 300.0j])
    uniform = 0.5 + np.arange(60_001) * 1e-3
    direct = np.exp(np.outer(uniform, lam))
    rounding = 8.0 * np.finfo(float).eps * (1.0 + np.abs(np.outer(uniform, lam)))  # of lam t, as a phase
    assert np.all(np.abs(linearize._exp_grid(uniform, lam) - direct) <= rounding * np.abs(direct))
    uneven = np.sort(np.random.default_rng(1).uniform(0.0, 60.0, 5_000))  # not a grid: the direct exponential
    assert np.array_equal(linearize._exp_grid(uneven, lam), np.exp(np.outer(uneven, lam)))
