"""Quarter car: exact linear reference, fast vs reference integrator, energy, controller."""

from __future__ import annotations

import math

import control
import numpy as np
import pytest

from mrdamper.errors import ParameterError
from mrdamper.solvers import dampers, metrics, roads
from mrdamper.solvers.quarter_car import (
    QuarterCarParams,
    simulate,
    simulate_batch,
    simulate_each,
)

CAR = QuarterCarParams()


def _passive_state_space(car: QuarterCarParams) -> control.StateSpace:
    """(2.1)-(2.4) as x' = A x + B [r, r'], x = [zs, vs, zu, vu], written out independently."""
    ms, mu = car.sprung_mass_kg, car.unsprung_mass_kg
    ks, kt = car.spring_stiffness_n_per_m, car.tire_stiffness_n_per_m
    cs, ct = car.suspension_damping_ns_per_m, car.tire_damping_ns_per_m
    a = [
        [0, 1, 0, 0],
        [-ks / ms, -cs / ms, ks / ms, cs / ms],
        [0, 0, 0, 1],
        [ks / mu, cs / mu, -(ks + kt) / mu, -(cs + ct) / mu],
    ]
    b = [[0, 0], [0, 0], [0, 0], [kt / mu, ct / mu]]
    return control.ss(a, b, np.eye(4), np.zeros((4, 2)))


def test_passive_step_response_matches_the_exact_linear_solution_to_1e_6_m() -> None:
    ours = simulate(CAR, dampers.PASSIVE, roads.StepRoad(), duration_s=5.0, dt_s=1e-3)
    t = ours.t
    u = np.vstack((np.full(t.size, 0.075), np.zeros(t.size)))
    # the ct dr/dt impulse of the step at t = 0 is the initial velocity jump ct H / mu
    x0 = [0, 0, 0, CAR.tire_damping_ns_per_m * 0.075 / CAR.unsprung_mass_kg]
    exact = control.forced_response(_passive_state_space(CAR), T=t, U=u, X0=x0)
    assert np.max(np.abs(ours.zs - exact.states[0])) < 1e-6
    assert np.max(np.abs(ours.zu - exact.states[2])) < 1e-6


def test_passive_sine_response_matches_the_exact_linear_solution_to_1e_6_m() -> None:
    road = roads.SineRoad()
    fine = np.arange(0.0, 5.0 + 1e-12, 1e-4)  # fine grid: forced_response interpolates u linearly
    u = np.vstack((road.elevation(fine), road.rate(fine)))
    exact = control.forced_response(_passive_state_space(CAR), T=fine, U=u)
    ours = simulate(CAR, dampers.PASSIVE, road, duration_s=5.0, dt_s=1e-3)
    assert np.max(np.abs(ours.zs - exact.states[0][::10])) < 1e-6
    assert np.max(np.abs(ours.zu - exact.states[2][::10])) < 1e-6


@pytest.mark.parametrize("road_name", sorted(roads.REGISTRY))
@pytest.mark.parametrize("damper_name", sorted(dampers.DAMPER_NAMES))
def test_fast_integrator_stays_within_1e_5_m_of_the_reference_solver(damper_name: str, road_name: str) -> None:
    damper = dampers.parameter_set(damper_name)
    road = roads.make_road(road_name, **roads.select_parameters(road_name, seed=1))
    duration = 0.3 if damper_name == "spencer" else 2.0
    fast = simulate(CAR, damper, road, duration_s=duration)
    ref = simulate(CAR, damper, road, duration_s=duration, dt_s=1e-3 if duration > 1 else 1e-4, method="reference")
    stride = int(round((ref.t[1] - ref.t[0]) / (fast.t[1] - fast.t[0])))
    assert np.max(np.abs(fast.zs[::stride] - ref.zs)) < 1e-5


def test_damper_work_over_a_steady_sine_cycle_equals_its_loop_area() -> None:
    road = roads.SineRoad()
    period = 2 * math.pi / road.frequency_rad_per_s
    for damper in (dampers.BOUC_WEN_THESIS, dampers.DAHL_THESIS, dampers.BINGHAM_THESIS):
        res = simulate(CAR, damper, road, duration_s=20.0, dt_s=1e-4)
        loop = metrics.hysteresis_loop(res.t, res.suspension_travel, res.relative_velocity, res.damper_force, period)
        assert loop.work_j > 0.0
        assert loop.loop_area_j == pytest.approx(loop.work_j, rel=2e-3)


def test_bouc_wen_loop_closes_in_steady_state() -> None:
    road = roads.SineRoad()
    period = 2 * math.pi / road.frequency_rad_per_s
    res = simulate(CAR, dampers.BOUC_WEN_THESIS, road, duration_s=40.0, dt_s=1e-4)
    end = res.t[-1]
    for series in (res.suspension_travel, res.damper_force, res.internal["bouc_wen_y"]):
        span = np.ptp(series[res.t > end - period])
        gap = abs(np.interp(end - period, res.t, series) - series[-1])
        assert gap < 5e-3 * span


class _ConstantForce:
    def __init__(self, force: float) -> None:
        self.force = force
        self.calls = 0

    def reset(self) -> None:
        self.calls = 0

    def __call__(self, t: float, state: np.ndarray) -> tuple[float, float]:
        self.calls += 1
        return self.force, 0.0


def test_a_constant_actuator_force_lifts_the_body_by_force_over_spring_rate() -> None:
    ctrl = _ConstantForce(800.0)
    res = simulate(
        QuarterCarParams(suspension_damping_ns_per_m=5000.0), dampers.PASSIVE, roads.SineRoad(amplitude_m=1e-9),
        duration_s=20.0, controller=ctrl,
    )
    assert ctrl.calls == res.t.size
    # the body rises by Uc / ks + Uc / kt ... minus the wheel's drop Uc / kt: zs = Uc (1/ks + 0)
    assert res.zs[-1] - res.zu[-1] == pytest.approx(800.0 / 80000.0, rel=1e-3)
    assert res.zu[-1] == pytest.approx(0.0, abs=1e-6)


def test_closed_loop_rk4_matches_the_step_by_step_reference() -> None:
    def make() -> _ConstantForce:
        return _ConstantForce(-300.0)

    fast = simulate(CAR, dampers.BOUC_WEN_THESIS, roads.StepRoad(), duration_s=1.0, controller=make())
    ref = simulate(CAR, dampers.BOUC_WEN_THESIS, roads.StepRoad(), duration_s=1.0, dt_s=1e-2, controller=make(),
                   method="reference")
    assert np.max(np.abs(fast.zs[::10] - ref.zs)) < 1e-5


def test_a_batch_gives_each_variant_its_single_run_result() -> None:
    cars = [QuarterCarParams(), QuarterCarParams(sprung_mass_kg=2000.0),
            QuarterCarParams(suspension_damping_ns_per_m=320.0)]
    road_list = [roads.StepRoad(), roads.UniformRoad(seed=2), roads.SineRoad()]
    batch = simulate_batch(cars, dampers.BOUC_WEN_THESIS, road_list, duration_s=2.0, record=("zs", "bouc_wen_y"))
    for i, (car, road) in enumerate(zip(cars, road_list, strict=True)):
        single = simulate(car, dampers.BOUC_WEN_THESIS, road, duration_s=2.0)
        np.testing.assert_allclose(batch["zs"][i], single.zs, atol=1e-12)
        np.testing.assert_allclose(batch["bouc_wen_y"][i], single.internal["bouc_wen_y"], atol=1e-12)


def test_smoothing_width_of_the_bingham_sign_does_not_change_the_step_metrics() -> None:
    found = []
    for width in (1e-4, 1e-3):  # 0.1 mm/s and the default 1 mm/s
        res = simulate(CAR, dampers.BinghamDamper(sign_width_m_per_s=width), roads.StepRoad(), duration_s=10.0,
                       dt_s=1e-4)
        found.append((metrics.overshoot_pct(res.zs, res.road, step_height_m=0.075),
                      metrics.settling_time_s(res.t, res.zs, 0.075)))
    (os_narrow, ts_narrow), (os_default, ts_default) = found
    assert os_default == pytest.approx(os_narrow, abs=1e-3)  # percentage points
    assert ts_default == pytest.approx(ts_narrow, rel=1e-3)


@pytest.mark.parametrize(
    ("call", "field"),
    [
        (lambda: QuarterCarParams(sprung_mass_kg=0.0), "sprung_mass_kg"),
        (lambda: QuarterCarParams(unsprung_mass_kg=-3.0), "unsprung_mass_kg"),
        (lambda: QuarterCarParams(tire_stiffness_n_per_m=float("nan")), "tire_stiffness_n_per_m"),
        (lambda: QuarterCarParams().with_values(mass=1.0), "mass"),
        (lambda: simulate(CAR, dampers.PASSIVE, roads.SineRoad(), duration_s=1.0, dt_s=0.0), "dt_s"),
        (lambda: simulate(CAR, dampers.PASSIVE, roads.SineRoad(), duration_s=float("nan")), "duration_s"),
        (lambda: simulate(CAR, dampers.PASSIVE, roads.UniformRoad(), duration_s=1.0, dt_s=0.003), "dt_s"),
        (lambda: simulate(CAR, dampers.PASSIVE, roads.SineRoad(), duration_s=1.0, method="euler"), "method"),
        (lambda: simulate(CAR, "bouc-wen", roads.SineRoad(), duration_s=1.0), "damper"),
    ],
)
def test_bad_simulation_input_raises_an_error_naming_the_parameter(call, field: str) -> None:  # noqa: ANN001
    with pytest.raises(ParameterError) as caught:
        call()
    assert caught.value.element == field


RESPONSE_ARRAYS = ("t", "zs", "vs", "zu", "vu", "sprung_accel", "damper_force", "actuator_force", "road", "road_rate",
                   "suspension_travel", "tire_deflection", "damper_command")


@pytest.mark.parametrize("kind", ["passive", "dahl", "bouc-wen", "spencer", "designed"])
def test_the_open_loop_kernel_records_what_the_per_step_python_loop_gives_bit_for_bit(kind: str) -> None:
    """The kernel records only the channels a Response needs; the open loop's actuator force and
    command are filled in, not recorded: the uncontrolled Python loop (its controller called each
    step) gives the same arrays, the damper's internal states included."""
    from mrdamper.solvers.semi_active import build_controller  # noqa: PLC0415

    damper = dampers.build_damper(kind, **({} if kind == "passive" else {"voltage_v": 1.5}))
    road = roads.StepRoad(height_m=0.05)
    duration = 0.02 if kind == "spencer" else 1.0
    fast = simulate(CAR, damper, road, duration_s=duration)
    slow = simulate(CAR, damper, road, duration_s=duration, method="rk4-python",
                    controller=build_controller("none", CAR, damper))
    for name in RESPONSE_ARRAYS:
        np.testing.assert_array_equal(getattr(fast, name), getattr(slow, name), err_msg=name)
    assert fast.internal.keys() == slow.internal.keys() == set(damper.internal_names)
    for name in damper.internal_names:
        np.testing.assert_array_equal(fast.internal[name], slow.internal[name], err_msg=name)
    assert np.all(fast.damper_command == damper.command_v) and not fast.actuator_force.any()


def test_simulate_each_gives_every_variant_the_response_simulate_gives_bit_for_bit():
    road = roads.StepRoad(height_m=0.05)
    cars = [QuarterCarParams(), QuarterCarParams(sprung_mass_kg=2700.0), QuarterCarParams()]
    models = [dampers.BoucWenDamper(), dampers.BoucWenDamper(), dampers.BoucWenDamper(c0a_ns_per_m=4000.0)]
    each = simulate_each(cars, models, road, duration_s=2.0)
    assert len(each) == 3
    for car, damper, response in zip(cars, models, each, strict=True):
        alone = simulate(car, damper, road, duration_s=2.0)
        for name in ("t", "zs", "zu", "vs", "vu", "sprung_accel", "damper_force", "road", "tire_deflection"):
            np.testing.assert_array_equal(getattr(response, name), getattr(alone, name), err_msg=name)
    assert each[1].zs.max() != each[0].zs.max() != each[2].zs.max()
    with pytest.raises(ParameterError) as err:
        simulate_each(cars[:2], [dampers.BoucWenDamper(), dampers.PassiveDamper()], road, duration_s=2.0)
    assert err.value.element == "dampers"
    for no_cars, no_dampers in (([], models), (cars, [])):
        with pytest.raises(ParameterError) as err:
            simulate_each(no_cars, no_dampers, road, duration_s=2.0)
        assert err.value.element == ("cars" if not no_cars else "dampers")
