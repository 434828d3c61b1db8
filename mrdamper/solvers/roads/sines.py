"""Smooth roads made of sinusoids: the sine (3.1.2), band-limited white noise (3.1.3) and the
ISO 8608 random road (3.1.6). Each gives ``components()`` (angular frequencies rad/s,
amplitudes m, phases rad) of r = sum a sin(w t + phi); dr/dt is exact."""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from mrdamper.solvers.checks import exceeds, positive

from .base import times
from .parameters import (
    AMPLITUDE,
    ANGULAR_FREQUENCY,
    CHOICE,
    POSITIVE,
    SEED,
    SPEED,
    Parameter,
    check_fields,
    declared,
)
from .registry import RoadKind, register
from .synthesis import sum_of_sines

# ISO 8608 Table 1: geometric mean of Gd(n0) per class, m^3 (n0 = 0.1 cycles/m).
ISO8608_CLASS_GD_M3 = {
    "A": 16e-6,
    "B": 64e-6,
    "C": 256e-6,
    "D": 1024e-6,
    "E": 4096e-6,
    "F": 16384e-6,
    "G": 65536e-6,
    "H": 262144e-6,
}
ISO8608_REFERENCE_CYCLES_PER_M = 0.1  # n0 of ISO 8608 (and 3.1.6), where the classes are defined

PSD = Parameter(name="psd", unit="m^2/Hz", default=5.0e-6, domain=POSITIVE,
                doc="one-sided elevation PSD of the white noise (10 mm RMS over 0.1-20 Hz)")
LOW_FREQUENCY = Parameter(name="low_frequency", unit="Hz", default=0.1, domain=POSITIVE,
                          doc="lowest frequency of the white-noise band")
HIGH_FREQUENCY = Parameter(name="high_frequency", unit="Hz", default=20.0, domain=POSITIVE,
                           doc="highest frequency of the white-noise band")
FREQUENCY_RESOLUTION = Parameter(name="frequency_resolution", unit="Hz", default=0.02, domain=POSITIVE,
                                 doc="spacing of the white-noise sinusoids (the profile repeats after 1/spacing)")
ISO_CLASS = Parameter(name="iso_class", unit="", default="C", domain=CHOICE, choices=tuple(ISO8608_CLASS_GD_M3),
                      doc="ISO 8608 roughness class (3.1.6: C)")
WAVINESS = Parameter(name="waviness", unit="", default=2.0, domain=POSITIVE,
                     doc="ISO 8608 waviness w of Gd(n) = Gd(n0) (n / n0)^-w (3.1.6: 2)")
MIN_SPATIAL_FREQUENCY = Parameter(name="min_spatial_frequency", unit="1/m", default=0.01, domain=POSITIVE,
                                  doc="lowest spatial frequency synthesised, cycles/m")
MAX_SPATIAL_FREQUENCY = Parameter(name="max_spatial_frequency", unit="1/m", default=3.0, domain=POSITIVE,
                                  doc="highest spatial frequency synthesised, cycles/m")
SPATIAL_RESOLUTION = Parameter(name="spatial_resolution", unit="1/m", default=0.002, domain=POSITIVE,
                               doc="spacing of the spatial frequencies, cycles/m "
                                   "(the profile repeats after 1/spacing m)")


@dataclass(frozen=True, kw_only=True)
class SineRoad:
    """r = A sin(w t), 75 mm at 20.8 rad/s (3.1.2); starts at r = 0 with dr/dt = A w."""

    amplitude_m: float = declared(AMPLITUDE)
    frequency_rad_per_s: float = declared(ANGULAR_FREQUENCY)

    def __post_init__(self) -> None:
        check_fields(self)

    impulsive = False

    def elevation(self, t: float | np.ndarray) -> np.ndarray:
        """r in m at t (s)."""
        return self.amplitude_m * np.sin(self.frequency_rad_per_s * times(t))

    def rate(self, t: float | np.ndarray) -> np.ndarray:
        """dr/dt in m/s at t (s)."""
        w = self.frequency_rad_per_s
        return self.amplitude_m * w * np.cos(w * times(t))

    def jumps(self, duration_s: float) -> tuple[np.ndarray, np.ndarray]:
        """None: r is smooth."""
        return np.empty(0), np.empty(0)

    def breakpoints(self, duration_s: float) -> np.ndarray:
        """None: r is smooth."""
        return np.empty(0)

    def components(self) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """(angular frequencies rad/s, amplitudes m, phases rad) of r = sum a sin(w t + phi)."""
        return np.array([self.frequency_rad_per_s]), np.array([self.amplitude_m]), np.zeros(1)


@dataclass(frozen=True, kw_only=True)
class _SinesRoad:
    """A road made of a fixed sum of sinusoids in time, r = sum a_i sin(w_i t + phi_i), with
    seeded uniform random phases; a subclass gives its spectrum (frequencies, amplitudes m)."""

    seed: int = declared(SEED)
    _cache: tuple = field(default=(), init=False, repr=False, compare=False)

    impulsive = False

    def __post_init__(self) -> None:
        check_fields(self)
        self._check()
        frequencies, amplitudes = self._spectrum()
        phases = np.random.default_rng(self.seed).uniform(0.0, 2.0 * math.pi, frequencies.size)
        object.__setattr__(self, "_cache", (frequencies, amplitudes, phases))

    def _check(self) -> None:
        """Rules between fields (each field's own domain is checked already)."""

    def _spectrum(self) -> tuple[np.ndarray, np.ndarray]:
        """(frequencies, amplitudes in m) of the sinusoids."""
        raise NotImplementedError

    def components(self) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """(angular frequencies rad/s, amplitudes m, phases rad) of r = sum a sin(w t + phi)."""
        return self._cache

    def elevation(self, t: float | np.ndarray) -> np.ndarray:
        """r in m at t (s); a uniform grid is summed by chirp-z (see :mod:`.synthesis`)."""
        w, a, p = self.components()
        return sum_of_sines(times(t), w, a, p, derivative=False)

    def rate(self, t: float | np.ndarray) -> np.ndarray:
        """dr/dt in m/s at t (s)."""
        w, a, p = self.components()
        return sum_of_sines(times(t), w, a, p, derivative=True)

    def jumps(self, duration_s: float) -> tuple[np.ndarray, np.ndarray]:
        """None: r is smooth."""
        return np.empty(0), np.empty(0)

    def breakpoints(self, duration_s: float) -> np.ndarray:
        """None: r is smooth."""
        return np.empty(0)


@dataclass(frozen=True, kw_only=True)
class WhiteNoiseRoad(_SinesRoad):
    """Band-limited white noise (3.1.3): flat one-sided PSD ``psd_m2_per_hz`` between
    ``low_hz`` and ``high_hz``, synthesised as equally spaced sinusoids (spacing
    ``resolution_hz``, 0.02 Hz: the profile repeats after 50 s) with seeded random phases.

    The default intensity, 5e-6 m^2/Hz over 0.1-20 Hz, gives an RMS elevation of 10 mm.
    A sum of sines keeps r smooth, so dr/dt is exact (no sample-and-hold impulses).
    """

    psd_m2_per_hz: float = declared(PSD)
    low_hz: float = declared(LOW_FREQUENCY)
    high_hz: float = declared(HIGH_FREQUENCY)
    resolution_hz: float = declared(FREQUENCY_RESOLUTION)

    def _check(self) -> None:
        exceeds("high_hz", self.high_hz, "low_hz", self.low_hz)

    def _spectrum(self) -> tuple[np.ndarray, np.ndarray]:
        """(angular frequencies rad/s, amplitudes m): flat PSD, a = sqrt(2 G df)."""
        f = np.arange(self.low_hz, self.high_hz + 0.5 * self.resolution_hz, self.resolution_hz)
        return 2.0 * math.pi * f, np.full(f.size, math.sqrt(2.0 * self.psd_m2_per_hz * self.resolution_hz))


@dataclass(frozen=True, kw_only=True)
class IsoRoad(_SinesRoad):
    """ISO 8608 random road (3.1.6): Gd(n) = Gd(n0) (n / n0)^-w, driven at ``speed_m_per_s``.

    Class C by default: Gd(n0) = 256e-6 m^3 (geometric mean of the class), n0 = 0.1 cycles/m,
    w = 2, 45 mph = 20.1168 m/s. Synthesised as a sum of sinusoids at spatial frequencies
    ``min_cycles_per_m`` ... ``max_cycles_per_m`` spaced ``resolution_cycles_per_m`` apart, each
    of amplitude sqrt(2 Gd(n_i) dn) and a seeded random phase (the profile repeats after
    1/resolution m). ``gd_n0_m3`` overrides the class value.
    """

    road_class: str = declared(ISO_CLASS)
    gd_n0_m3: float | None = None
    reference_cycles_per_m: float = ISO8608_REFERENCE_CYCLES_PER_M
    waviness: float = declared(WAVINESS)
    speed_m_per_s: float = declared(SPEED)
    min_cycles_per_m: float = declared(MIN_SPATIAL_FREQUENCY)
    max_cycles_per_m: float = declared(MAX_SPATIAL_FREQUENCY)
    resolution_cycles_per_m: float = declared(SPATIAL_RESOLUTION)

    def _check(self) -> None:
        if self.gd_n0_m3 is not None:
            positive("gd_n0_m3", self.gd_n0_m3)
        positive("reference_cycles_per_m", self.reference_cycles_per_m)
        exceeds("max_cycles_per_m", self.max_cycles_per_m, "min_cycles_per_m", self.min_cycles_per_m)

    def _spectrum(self) -> tuple[np.ndarray, np.ndarray]:
        """(spatial frequencies cycles/m, amplitudes m): a = sqrt(2 Gd(n) dn)."""
        dn = self.resolution_cycles_per_m
        n = np.arange(self.min_cycles_per_m, self.max_cycles_per_m + 0.5 * dn, dn)
        return n, np.sqrt(2.0 * self.psd(n) * dn)

    @property
    def gd_reference_m3(self) -> float:
        """Gd(n0) in m^3: the override or the class's geometric mean."""
        return float(self.gd_n0_m3 if self.gd_n0_m3 is not None else ISO8608_CLASS_GD_M3[self.road_class])

    def psd(self, n_cycles_per_m: np.ndarray) -> np.ndarray:
        """Target displacement PSD Gd(n) in m^3 at spatial frequencies n (cycles/m), ISO 8608 (5)."""
        n = np.asarray(n_cycles_per_m, dtype=float)
        return self.gd_reference_m3 * (n / self.reference_cycles_per_m) ** (-self.waviness)

    def components(self) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """(angular frequencies rad/s, amplitudes m, phases rad) of r = sum a sin(w t + phi)."""
        n, a, p = self._cache
        return 2.0 * math.pi * n * self.speed_m_per_s, a, p

    def elevation_at_distance(self, x_m: float | np.ndarray) -> np.ndarray:
        """Profile height (m) at travelled distance x (m)."""
        n, a, p = self._cache
        return sum_of_sines(times(x_m), 2.0 * math.pi * n, a, p, derivative=False)


def _sine(*, amplitude: float, angular_frequency: float) -> SineRoad:
    return SineRoad(amplitude_m=amplitude, frequency_rad_per_s=angular_frequency)


def _white_noise(*, psd: float, low_frequency: float, high_frequency: float, frequency_resolution: float,
                 seed: int) -> WhiteNoiseRoad:
    exceeds("high_frequency", high_frequency, "low_frequency", low_frequency)
    return WhiteNoiseRoad(psd_m2_per_hz=psd, low_hz=low_frequency, high_hz=high_frequency,
                          resolution_hz=frequency_resolution, seed=seed)


def _iso_8608(*, iso_class: str, speed: float, waviness: float, min_spatial_frequency: float,
              max_spatial_frequency: float, spatial_resolution: float, seed: int) -> IsoRoad:
    exceeds("max_spatial_frequency", max_spatial_frequency, "min_spatial_frequency", min_spatial_frequency)
    return IsoRoad(road_class=iso_class, speed_m_per_s=speed, waviness=waviness, min_cycles_per_m=min_spatial_frequency,
                   max_cycles_per_m=max_spatial_frequency, resolution_cycles_per_m=spatial_resolution, seed=seed)


register(RoadKind(name="sine", doc="r = A sin(w t) (3.1.2)", build=_sine, parameters=(AMPLITUDE, ANGULAR_FREQUENCY)))
register(RoadKind(
    name="white-noise", doc="band-limited white noise as seeded random-phase sinusoids (3.1.3)", build=_white_noise,
    parameters=(PSD, LOW_FREQUENCY, HIGH_FREQUENCY, FREQUENCY_RESOLUTION, SEED),
))
register(RoadKind(
    name="iso-8608", doc="ISO 8608 random road of a roughness class driven at a speed (3.1.6)", build=_iso_8608,
    parameters=(ISO_CLASS, SPEED, WAVINESS, MIN_SPATIAL_FREQUENCY, MAX_SPATIAL_FREQUENCY, SPATIAL_RESOLUTION, SEED),
))
