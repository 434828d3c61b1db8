"""Metrics on signals with known answers."""

from __future__ import annotations

import math

import numpy as np
import pytest

from mrdamper.errors import ParameterError
from mrdamper.solvers import metrics

T = np.linspace(0.0, 20.0, 20001)
ZETA, WN = 0.1, 2 * math.pi
WD = WN * math.sqrt(1 - ZETA**2)
# unit step response of a second-order system scaled to a 75 mm step
STEP = 0.075 * (1 - np.exp(-ZETA * WN * T) * (np.cos(WD * T) + ZETA / math.sqrt(1 - ZETA**2) * np.sin(WD * T)))


def test_step_overshoot_matches_the_second_order_formula() -> None:
    expected = 100 * math.exp(-ZETA * math.pi / math.sqrt(1 - ZETA**2))
    assert metrics.overshoot_pct(STEP, np.full(T.size, 0.075), step_height_m=0.075) == pytest.approx(expected, rel=1e-4)


def test_peak_time_and_log_decrement_match_the_second_order_formulas() -> None:
    assert metrics.peak_time_s(T, STEP) == pytest.approx(math.pi / WD, abs=2e-3)
    dec = metrics.log_decrement(T, STEP, final=0.075)
    assert dec.log_decrement == pytest.approx(2 * math.pi * ZETA / math.sqrt(1 - ZETA**2), rel=1e-3)
    assert dec.damping_ratio == pytest.approx(ZETA, rel=1e-3)
    assert dec.decay_rate_per_s == pytest.approx(ZETA * WN, rel=1e-3)


def test_settling_time_is_when_the_response_enters_the_2_percent_band_for_good() -> None:
    ts = metrics.settling_time_s(T, STEP, 0.075)
    assert np.all(np.abs(STEP[T >= ts] - 0.075) <= 0.02 * 0.075)
    assert abs(STEP[T < ts][-1] - 0.075) > 0.02 * 0.075
    assert ts == pytest.approx(4 / (ZETA * WN), rel=0.15)  # the usual 4 / (zeta wn) estimate


def test_rise_time_of_a_ramp_is_eighty_percent_of_its_duration() -> None:
    ramp = np.clip(T / 2.0, 0.0, 1.0)
    assert metrics.rise_time_s(T, ramp, 1.0) == pytest.approx(1.6, abs=2e-3)


def test_non_step_overshoot_is_the_peak_body_excess_over_the_peak_road() -> None:
    road = 0.05 * np.sin(T)
    assert metrics.overshoot_pct(1.2 * road, road) == pytest.approx(20.0)
    assert metrics.peak_ratio_pct(0.8 * road, road) == pytest.approx(80.0)


def test_force_statistics_are_those_of_table_3_1() -> None:
    t = np.arange(5.0)
    stats = metrics.force_statistics(t, np.array([1.0, -2.0, 3.0, 0.0, 4.0]))
    assert stats == {
        "max_N": 4.0, "max_time_s": 4.0, "min_N": -2.0, "min_time_s": 1.0, "peak_to_peak_N": 6.0,
        "mean_N": 1.2, "median_N": 1.0, "rms_N": pytest.approx(math.sqrt(30 / 5)),
    }


def test_wk_weighting_has_its_iso_2631_shape() -> None:
    gains = metrics.wk_gain(np.array([0.1, 1.0, 6.3, 100.0]))
    # ISO 2631-1 Table 3 (Wk, x 1000): 0.1 Hz 31.2, 1 Hz 482, 6.3 Hz 1054, 100 Hz 8.0... (band limited)
    assert gains[0] == pytest.approx(0.0312, rel=0.1)
    assert gains[1] == pytest.approx(0.482, rel=0.03)
    assert gains[2] == pytest.approx(1.054, rel=0.03)
    assert gains[3] < 0.1


def test_weighted_rms_of_a_1_hz_sine_is_its_rms_times_the_wk_gain() -> None:
    t = np.arange(0.0, 60.0, 1e-3)
    a = np.sin(2 * math.pi * t)
    value = metrics.weighted_rms_accel(t, a)
    assert value == pytest.approx(0.482 / math.sqrt(2), rel=0.05)
    assert metrics.rms(a) == pytest.approx(1 / math.sqrt(2), rel=1e-4)


def test_harmonic_fit_recovers_amplitude_and_phase() -> None:
    amp, phase = metrics.harmonic_fit(T, 0.3 * np.sin(3.0 * T + 0.4) + 0.1, 3.0)
    assert (amp, phase) == (pytest.approx(0.3), pytest.approx(0.4))


def test_a_viscous_loop_dissipates_pi_c_omega_amplitude_squared() -> None:
    c, w, amp = 1000.0, 5.0, 0.02
    t = np.linspace(0, 10, 100001)
    x, v = amp * np.sin(w * t), amp * w * np.cos(w * t)
    loop = metrics.hysteresis_loop(t, x, v, c * v, 2 * math.pi / w)
    assert loop.work_j == pytest.approx(math.pi * c * w * amp**2, rel=1e-6)
    assert loop.loop_area_j == pytest.approx(loop.work_j, rel=1e-6)


def test_metrics_reject_malformed_series_naming_them() -> None:
    with pytest.raises(ParameterError) as caught:
        metrics.rms(np.array([1.0, float("nan")]))
    assert caught.value.element == "values"
    with pytest.raises(ParameterError) as caught:
        metrics.hysteresis_loop(T, T, T, T, period_s=100.0)
    assert caught.value.element == "period_s"


def test_the_weighted_band_share_splits_two_tones_by_their_weighted_power():
    t = np.arange(0.0, 20.0, 1e-3)
    low, high = 0.8, 6.0  # Hz, whole periods over 20 s
    accel = np.sin(2 * np.pi * low * t) + 0.5 * np.sin(2 * np.pi * high * t)
    gain = metrics.wk_gain(np.array([low, high]))
    power = np.array([1.0, 0.25]) * gain**2
    expected = power[0] / power.sum()
    # the filter's start-up transient spreads a little power: a 2 % tolerance on the share
    assert metrics.weighted_band_share(t, accel, 2.0) == pytest.approx(expected, abs=0.02)
    assert metrics.weighted_band_share(t, accel, 100.0) == pytest.approx(1.0, abs=1e-4)
    assert metrics.weighted_band_share(t, accel, 0.1) < 0.02
