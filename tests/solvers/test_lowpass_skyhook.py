"""The band-limited skyhook (control_laws.LowPassSkyhookLaw) and the transmissibility crossover
it is cut at, against closed forms and python-control."""

from __future__ import annotations

import math

import control
import numpy as np
import pytest

from mrdamper.errors import ParameterError
from mrdamper.solvers import dampers, quarter_car, roads, semi_active
from mrdamper.solvers.car import QuarterCarParams, transmissibility_crossover_hz
from mrdamper.solvers.control_laws import LowPassSkyhookLaw, SkyhookLaw

CAR = QuarterCarParams()


def _demands(law: LowPassSkyhookLaw, velocity: np.ndarray, dt: float) -> np.ndarray:
    law.reset()
    state = np.zeros(7)
    out = np.empty(velocity.size)
    for k, v in enumerate(velocity):
        state[1] = v
        out[k] = law(k * dt, state)
    return out


@pytest.mark.parametrize("zeta", [0.05, 0.3, 0.7, 1.5])
def test_the_body_transmissibility_crosses_one_at_the_crossover_for_every_damping(zeta: float) -> None:
    m, k = CAR.sprung_mass_kg, CAR.spring_stiffness_n_per_m
    c = 2.0 * zeta * math.sqrt(k * m)
    base = control.tf([c, k], [m, c, k])  # body on its suspension, driven by the ground
    w = 2.0 * math.pi * transmissibility_crossover_hz(CAR)
    assert abs(complex(base(1j * w))) == pytest.approx(1.0, abs=1e-12)
    assert abs(complex(base(1j * 0.9 * w))) > 1.0 > abs(complex(base(1j * 1.1 * w)))


def test_the_filter_has_the_frequency_response_of_its_recursion_and_of_a_first_order_low_pass() -> None:
    corner, dt, f = 1.3, 1e-3, 3.3
    law = LowPassSkyhookLaw(1000.0, corner)
    t = np.arange(40_000) * dt
    y = -_demands(law, np.sin(2.0 * math.pi * f * t), dt) / 1000.0
    tail = slice(20_000, None)  # 26 time constants in: the start has died out
    a = 1.0 - math.exp(-2.0 * math.pi * corner * dt)
    z = np.exp(1j * 2.0 * math.pi * f * dt)
    h = a / (1.0 - (1.0 - a) / z)  # y_k = (1 - a) y_{k-1} + a u_k
    expected = np.abs(h) * np.sin(2.0 * math.pi * f * t[tail] + np.angle(h))
    np.testing.assert_allclose(y[tail], expected, rtol=0, atol=1e-9)
    continuous = 1.0 / complex(1.0 + 1j * f / corner)
    assert abs(h) == pytest.approx(abs(continuous), rel=2e-3)
    # the recursion reads the present sample: half a step (w dt / 2 = 0.010 rad) ahead of the continuous filter
    assert np.angle(h) - np.angle(continuous) == pytest.approx(math.pi * f * dt, rel=0.05)


def test_far_below_its_corner_the_band_limited_skyhook_is_the_skyhook() -> None:
    dt = 1e-3
    velocity = np.sin(2.0 * math.pi * 0.01 * np.arange(5000) * dt)
    band = _demands(LowPassSkyhookLaw(8000.0, 100.0), velocity, dt)
    plain = np.array([SkyhookLaw(8000.0)(0.0, np.array([0.0, v, 0.0, 0.0])) for v in velocity])
    np.testing.assert_allclose(band, plain, rtol=0, atol=8000.0 * 2e-3)


def test_the_default_corner_is_the_cars_crossover_and_a_bad_corner_is_refused() -> None:
    controller = semi_active.build_controller("skyhook-lowpass", CAR, dampers.BOUC_WEN_THESIS,
                                              road=roads.make_road("step"))
    assert controller.law.corner_rad_per_s == pytest.approx(2.0 * math.pi * math.sqrt(2.0 * 80000.0 / 2500.0)
                                                            / (2.0 * math.pi))
    for bad in (0.0, -1.0, math.nan):
        with pytest.raises(ParameterError) as caught:
            LowPassSkyhookLaw(1000.0, bad)
        assert caught.value.element == "corner_hz"


def test_a_lower_corner_asks_for_less_force_on_a_road_above_it() -> None:
    road = roads.make_road("sine")
    peaks = []
    for corner in (0.3, 1.3, 30.0):
        controller = semi_active.build_controller("skyhook-lowpass", CAR, dampers.BOUC_WEN_THESIS, road=road,
                                                  skyhook_corner_hz=corner)
        quarter_car.simulate(CAR, controller.damper, road, duration_s=4.0, dt_s=1e-3, controller=controller)
        demand = controller.record.arrays()["demand_n"]
        peaks.append(float(np.max(np.abs(demand[2000:]))))
    assert peaks[0] < peaks[1] < peaks[2]
