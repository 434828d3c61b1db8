"""Response metrics of thesis chapters 3 and 8, on uniformly or non-uniformly sampled series.

Times in s, displacements in m, accelerations in m/s^2, forces in N, energies in J.

**Overshoot** (:func:`overshoot_pct`), read per road:

- step (height H, the final value of zs): ``100 (max zs - H) / H`` (MATLAB ``stepinfo``);
- every other road: the thesis reports an "overshoot" for random and periodic roads too
  (Table 8.4) without defining it. We read it as the peak body displacement relative to
  the peak road input, ``100 (max |zs| - max |r|) / max |r|`` ("peak" reading: how much
  the body exceeds the largest road excursion; negative when it stays below). The
  reproduction also reports the ratio reading ``100 max |zs| / max |r|``.

**Settling time**: the first time after which |y - final| stays within 2 % of |final|
(step only: other roads have no final level, and the metric is None there).
**Rise time**: 10 % to 90 % of the final value; **peak time**: time of max y.
**Logarithmic decrement**: delta = ln(p_0 / p_m) / m over the successive positive peaks
p_i of y - final (peaks above 1 % of the first); **damping ratio** zeta =
delta / sqrt(4 pi^2 + delta^2); **decay rate** (the thesis's "damping factor" reading,
1/s) sigma = delta / T_d with T_d the mean peak spacing.
"""

from __future__ import annotations

import functools
import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from mrdamper.errors import ParameterError


def _arr(name: str, values: np.ndarray) -> np.ndarray:
    a = np.asarray(values, dtype=float)
    if a.ndim != 1 or a.size < 2:
        raise ParameterError("must be a 1-D series of at least 2 samples", element=name)
    if not np.all(np.isfinite(a)):
        raise ParameterError("must be finite", element=name)
    return a


def overshoot_pct(zs: np.ndarray, road: np.ndarray, *, step_height_m: float | None = None) -> float:
    """Overshoot in % (see the module docstring for the reading per road)."""
    zs = _arr("zs", zs)
    if step_height_m is not None:
        if step_height_m == 0.0 or not math.isfinite(step_height_m):
            raise ParameterError("must be finite and non-zero", element="step_height_m")
        return float(100.0 * (np.max(zs * np.sign(step_height_m)) - abs(step_height_m)) / abs(step_height_m))
    peak_r = float(np.max(np.abs(_arr("road", road))))
    if peak_r == 0.0:
        raise ParameterError("the road never leaves 0; overshoot is undefined", element="road")
    return float(100.0 * (np.max(np.abs(zs)) - peak_r) / peak_r)


def peak_ratio_pct(zs: np.ndarray, road: np.ndarray) -> float:
    """100 max |zs| / max |r| (%), the ratio reading of overshoot for non-step roads."""
    return float(100.0 * np.max(np.abs(_arr("zs", zs))) / np.max(np.abs(_arr("road", road))))


def settling_time_s(t: np.ndarray, y: np.ndarray, final: float, band: float = 0.02) -> float:
    """First time after which |y - final| <= band |final| for good (s).

    ``math.inf`` when the series is still outside the band at its last sample: it has not
    settled within the simulated time (simulate longer rather than read the end time).
    """
    t, y = _arr("t", t), _arr("y", y)
    outside = np.nonzero(np.abs(y - final) > band * abs(final))[0]
    if outside.size == 0:
        return float(t[0])
    last = outside[-1]
    if last == t.size - 1:
        return math.inf
    return float(t[last + 1])


def rise_time_s(t: np.ndarray, y: np.ndarray, final: float, low: float = 0.1, high: float = 0.9) -> float:
    """Time from the first crossing of low * final to the first of high * final (s)."""
    t, y = _arr("t", t), _arr("y", y)
    s = np.sign(final) if final != 0 else 1.0
    lo_idx = np.nonzero(s * y >= low * abs(final))[0]
    hi_idx = np.nonzero(s * y >= high * abs(final))[0]
    if lo_idx.size == 0 or hi_idx.size == 0:
        return float("nan")
    return float(t[hi_idx[0]] - t[lo_idx[0]])


def peak_time_s(t: np.ndarray, y: np.ndarray) -> float:
    """Time of the maximum of y (s)."""
    return float(_arr("t", t)[np.argmax(_arr("y", y))])


@dataclass(frozen=True)
class Decrement:
    """Logarithmic decrement delta (-), damping ratio zeta (-), decay rate sigma (1/s),
    damped period (s) and the number of peak intervals used."""

    log_decrement: float
    damping_ratio: float
    decay_rate_per_s: float
    period_s: float
    intervals: int


def log_decrement(t: np.ndarray, y: np.ndarray, final: float = 0.0, max_intervals: int | None = None) -> Decrement:
    """Logarithmic decrement of the oscillation of y about ``final`` (in y's unit, e.g. m; t in s;
    see module docstring)."""
    t, y = _arr("t", t), _arr("y", y)
    e = y - final
    from scipy import signal  # noqa: PLC0415 - about 1 s to import, only a few metrics use it
    peaks, _ = signal.find_peaks(e)
    peaks = peaks[e[peaks] > 0.0]
    if peaks.size >= 1:
        peaks = peaks[e[peaks] >= 0.01 * e[peaks[0]]]
    if max_intervals is not None:
        peaks = peaks[: max_intervals + 1]
    if peaks.size < 2:
        raise ParameterError("fewer than two positive peaks: no decrement", element="y")
    m = peaks.size - 1
    delta = math.log(e[peaks[0]] / e[peaks[-1]]) / m
    period = float(t[peaks[-1]] - t[peaks[0]]) / m
    return Decrement(
        log_decrement=delta,
        damping_ratio=delta / math.sqrt(4.0 * math.pi**2 + delta**2),
        decay_rate_per_s=delta / period,
        period_s=period,
        intervals=m,
    )


def force_statistics(t: np.ndarray, force: np.ndarray) -> dict[str, float]:
    """Table 3.1 statistics of a force series (N, s): max and min with their times,
    peak to peak, mean, median, RMS (sample statistics, as MATLAB's signal statistics)."""
    t, f = _arr("t", t), _arr("force", force)
    i_max, i_min = int(np.argmax(f)), int(np.argmin(f))
    return {
        "max_N": float(f[i_max]),
        "max_time_s": float(t[i_max]),
        "min_N": float(f[i_min]),
        "min_time_s": float(t[i_min]),
        "peak_to_peak_N": float(f[i_max] - f[i_min]),
        "mean_N": float(np.mean(f)),
        "median_N": float(np.median(f)),
        "rms_N": float(np.sqrt(np.mean(f * f))),
    }


def rms(values: np.ndarray) -> float:
    """Root mean square of the samples."""
    a = _arr("values", values)
    return float(np.sqrt(np.mean(a * a)))


def wk_filter(fs_hz: float) -> np.ndarray:
    """ISO 2631-1:1997 Wk weighting (vertical, seated: band limits 0.4 / 100 Hz,
    a-v transition f3 = f4 = 12.5 Hz Q4 0.63, upward step f5 2.37 Hz Q5 0.91,
    f6 3.35 Hz Q6 0.91), each section discretised by the bilinear transform.
    Returns second-order sections for sampling rate ``fs_hz`` (must exceed 222 Hz), a new
    array each call (the design is kept per rate: every simulation of a study shares one)."""
    return _wk_sections(float(fs_hz)).copy()


@functools.lru_cache(maxsize=16)
def _wk_sections(fs_hz: float) -> np.ndarray:
    if not math.isfinite(fs_hz) or fs_hz <= 222.0:
        raise ParameterError("sampling rate must exceed 222 Hz for the Wk weighting", element="fs_hz")
    w = lambda f: 2.0 * math.pi * f  # noqa: E731
    q1 = 1.0 / math.sqrt(2.0)
    w1, w2, w3, w4, w5, w6 = w(0.4), w(100.0), w(12.5), w(12.5), w(2.37), w(3.35)
    q4, q5, q6 = 0.63, 0.91, 0.91
    sections = [
        ([1.0, 0.0, 0.0], [1.0, w1 / q1, w1**2]),  # high pass (band limit)
        ([0.0, 0.0, w2**2], [1.0, w2 / q1, w2**2]),  # low pass (band limit)
        ([0.0, w4**2 / w3, w4**2], [1.0, w4 / q4, w4**2]),  # a-v transition
        ([1.0, w5 / q5, w5**2], [1.0, w6 / q6, w6**2]),  # upward step, gain (f5/f6)^2 at 0 Hz
    ]
    sos = []
    for num, den in sections:
        from scipy import signal  # noqa: PLC0415 - about 1 s to import, only a few metrics use it
        bz, az = signal.bilinear(num, den, fs=fs_hz)
        bz = np.concatenate((np.zeros(3 - bz.size), bz))
        sos.append(np.concatenate((bz / az[0], az / az[0])))
    return np.array(sos)


def improvement_pct(baseline: float, candidate: float) -> float:
    """How much smaller ``candidate`` is than ``baseline``, in percent of |baseline|
    (negative when it is larger)."""
    if not math.isfinite(baseline) or baseline == 0.0:
        raise ParameterError(f"needs a finite, non-zero baseline, got {baseline!r}", element="baseline")
    return 100.0 * (baseline - candidate) / abs(baseline)


def wk_weighted(t: np.ndarray, accel: np.ndarray) -> np.ndarray:
    """The ISO 2631-1 Wk-weighted series (m/s^2) of a uniformly sampled acceleration on the grid t (s)."""
    t, a = _arr("t", t), _arr("accel", accel)
    dt = float(np.mean(np.diff(t)))
    from scipy import signal  # noqa: PLC0415 - about 1 s to import, only a few metrics use it
    return signal.sosfilt(wk_filter(1.0 / dt), a)


def weighted_rms_accel(t: np.ndarray, accel: np.ndarray) -> float:
    """ISO 2631-1 Wk-weighted RMS acceleration (m/s^2) of a uniformly sampled series."""
    return rms(wk_weighted(t, accel))


def weighted_band_share(t: np.ndarray, accel: np.ndarray, below_hz: float) -> float:
    """The share (0-1) of the ISO 2631-1 Wk-weighted acceleration's power at frequencies below
    ``below_hz`` (Hz), from the one-sided spectrum of the uniformly sampled series (Parseval)."""
    weighted = wk_weighted(t, accel)
    spectrum = np.abs(np.fft.rfft(weighted)) ** 2
    spectrum[1:] *= 2.0  # one-sided: every bin but DC stands for two
    total = float(np.sum(spectrum))
    if total == 0.0:
        raise ParameterError("the weighted acceleration is zero", element="accel")
    frequencies = np.fft.rfftfreq(weighted.size, float(np.mean(np.diff(t))))
    return float(np.sum(spectrum[frequencies < below_hz]) / total)


def wk_gain(f_hz: np.ndarray) -> np.ndarray:
    """|Wk| of the weighting at frequencies f (Hz), for checks."""
    f = np.asarray(f_hz, dtype=float)
    from scipy import signal  # noqa: PLC0415 - about 1 s to import, only a few metrics use it
    _, h = signal.sosfreqz(wk_filter(10000.0), worN=f, fs=10000.0)
    return np.abs(h)


def max_abs(values: np.ndarray) -> float:
    """max |x|: maximum suspension travel or tire deflection (m)."""
    return float(np.max(np.abs(_arr("values", values))))


def harmonic_fit(t: np.ndarray, y: np.ndarray, omega: float) -> tuple[float, float]:
    """Amplitude and phase (rad) of the fundamental a sin(omega t + phase) in y (least squares,
    with a constant offset)."""
    t, y = _arr("t", t), _arr("y", y)
    basis = np.column_stack((np.sin(omega * t), np.cos(omega * t), np.ones_like(t)))
    (s, c, _), *_ = np.linalg.lstsq(basis, y, rcond=None)
    return float(math.hypot(s, c)), float(math.atan2(c, s))


@dataclass(frozen=True)
class FrequencyResponse:
    """Road-to-sprung-mass response: frequencies (Hz), |Zs/R| (-), phase (deg)."""

    frequency_hz: np.ndarray
    magnitude: np.ndarray
    phase_deg: np.ndarray


def frequency_response(
    car: object,
    damper: object,
    frequencies_hz: Sequence[float],
    *,
    amplitude_m: float = 0.075,
    settle_s: float = 30.0,
    fit_s: float = 6.0,
    dt_s: float | None = None,
) -> FrequencyResponse:
    """Magnitude and phase from road to sprung mass from simulated sine roads of the stated
    amplitude (the describing function of a nonlinear damper): each frequency is run for
    ``settle_s + fit_s`` s in one batch and the fundamental fitted over the last ``fit_s``."""
    from mrdamper.solvers.quarter_car import simulate_batch
    from mrdamper.solvers.roads import SineRoad

    freqs = np.asarray(frequencies_hz, dtype=float)
    if freqs.ndim != 1 or freqs.size == 0 or np.any(~np.isfinite(freqs)) or np.any(freqs <= 0):
        raise ParameterError("must be positive frequencies", element="frequencies_hz")
    roads = [SineRoad(amplitude_m=amplitude_m, frequency_rad_per_s=2 * math.pi * f) for f in freqs]
    batch = simulate_batch(car, damper, roads if len(roads) > 1 else roads[0],  # type: ignore[arg-type]
                           duration_s=settle_s + fit_s, dt_s=dt_s, record=("zs",))
    keep = batch.t >= settle_s
    mags, phases = [], []
    for i, f in enumerate(freqs):
        amp, ph = harmonic_fit(batch.t[keep], batch["zs"][i][keep], 2 * math.pi * f)
        mags.append(amp / amplitude_m)
        phases.append(math.degrees(ph))
    return FrequencyResponse(freqs, np.array(mags), np.unwrap(np.radians(phases)) * 180 / math.pi)


@dataclass(frozen=True)
class HysteresisLoop:
    """One cycle of the damper: displacement x (m), velocity xdot (m/s), force (N) and
    the energy dissipated, both as the loop area oint F dx (J) and as the work
    int F xdot dt (J)."""

    t: np.ndarray
    displacement: np.ndarray
    velocity: np.ndarray
    force: np.ndarray
    loop_area_j: float
    work_j: float


def hysteresis_loop(
    t: np.ndarray, displacement: np.ndarray, velocity: np.ndarray, force: np.ndarray, period_s: float
) -> HysteresisLoop:
    """The last full cycle [t_end - period, t_end] of a periodic response.

    The loop area is the shoelace area of the closed polygon (x, F) (positive for a
    dissipating, clockwise-in-(x, F) loop); the work is the trapezoidal integral of F xdot.
    """
    t = _arr("t", t)
    x, v, f = _arr("displacement", displacement), _arr("velocity", velocity), _arr("force", force)
    if not math.isfinite(period_s) or period_s <= 0 or period_s > t[-1] - t[0]:
        raise ParameterError("must be positive and shorter than the series", element="period_s")
    start = t[-1] - period_s
    inside = t > start
    ts = np.concatenate(([start], t[inside]))
    xs = np.concatenate(([np.interp(start, t, x)], x[inside]))
    vs = np.concatenate(([np.interp(start, t, v)], v[inside]))
    fs = np.concatenate(([np.interp(start, t, f)], f[inside]))
    # shoelace over the polygon closed back to its first point: oint F dx
    xc, fc = np.append(xs, xs[0]), np.append(fs, fs[0])
    area = float(np.sum(0.5 * (fc[1:] + fc[:-1]) * np.diff(xc)))
    work = float(np.trapezoid(fs * vs, ts))
    return HysteresisLoop(ts, xs, vs, fs, area, work)
