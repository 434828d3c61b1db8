"""The force-demand laws of the semi-active controllers: skyhook (also band-limited), groundhook and LQR, each a
callable ``law(t, state) -> U_c`` (N, on the body) with its compiled form for the kernel.

The state is the kernel's: [z_s, zdot_s, z_u, zdot_u, damper internal states...] (m, m/s).
:mod:`mrdamper.solvers.semi_active` makes a law realizable through the MR actuator.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Mapping
from dataclasses import dataclass

import numpy as np

from mrdamper.errors import ParameterError
from mrdamper.solvers import integrators as _k
from mrdamper.solvers.car import QuarterCarParams
from mrdamper.solvers.linearize import BoucWenNumbers, linearize_bouc_wen, reduced

ZS, VS, ZU, VU, Y, U = 0, 1, 2, 3, 4, 5  # indices in the kernel's state


def elevation_of(road: object) -> Callable[[float], float]:
    """r(t) in m of a road with ``elevation(t)``, as a float function of t (s)."""
    elevation = getattr(road, "elevation", None)
    if not callable(elevation):
        raise ParameterError("the controller needs a road with elevation(t)", element="road")
    return lambda t: float(np.asarray(elevation(t)).reshape(-1)[0])


def law_entries(entries: Mapping[int, float]) -> np.ndarray:
    """A kernel controller vector with only the law's ``entries`` (index -> value) set."""
    cp = np.zeros(_k.CONTROLLER_SIZE)
    for index, value in entries.items():
        cp[index] = value
    return cp


@dataclass(frozen=True)
class SkyhookLaw:
    """U_c = -c_sky zdot_s (a damper to the sky on the body), c_sky in N s/m."""

    c_sky_ns_per_m: float

    def __call__(self, t: float, state: np.ndarray) -> float:
        return -self.c_sky_ns_per_m * float(state[VS])

    def compiled(self, road: object) -> tuple[str, np.ndarray]:
        """The kernel form of the law: its name and its gain entry c_sky (N s/m)."""
        return "skyhook", law_entries({_k.P_SKY: self.c_sky_ns_per_m})


class LowPassSkyhookLaw:
    """U_c = -c_sky y, y the body velocity zdot_s through a first-order low-pass of corner
    ``corner_hz`` (Hz): the skyhook made frequency-selective, so that it asks for damping where
    damping lowers the body's transmissibility (below sqrt(2) f_body) and little above, where
    every damping force transmits more (:func:`mrdamper.solvers.car.transmissibility_crossover_hz`).

    Sampled at the controller's instants t_k: y_0 = zdot_s(t_0) and
    y_k = y_{k-1} + (1 - exp(-w_c (t_k - t_{k-1}))) (zdot_s(t_k) - y_{k-1}), w_c = 2 pi corner_hz;
    the compiled kernel runs the same recursion. c_sky in N s/m.
    """

    def __init__(self, c_sky_ns_per_m: float, corner_hz: float) -> None:
        if not np.isfinite(corner_hz) or corner_hz <= 0.0:
            raise ParameterError(f"must be a positive frequency in Hz, got {corner_hz!r}", element="corner_hz")
        self.c_sky_ns_per_m = c_sky_ns_per_m
        self.corner_rad_per_s = 2.0 * math.pi * corner_hz
        self.reset()

    def reset(self) -> None:
        """Forget the filter's state before a new run."""
        self._t: float | None = None
        self._y = 0.0

    def __call__(self, t: float, state: np.ndarray) -> float:
        velocity = float(state[VS])
        if self._t is None:
            self._y = velocity
        else:
            self._y += (1.0 - math.exp(-self.corner_rad_per_s * (t - self._t))) * (velocity - self._y)
        self._t = t
        return -self.c_sky_ns_per_m * self._y

    def compiled(self, road: object) -> tuple[str, np.ndarray]:
        """The kernel form: its name, the gain c_sky (N s/m) and the corner w_c (rad/s)."""
        return "skyhook-lowpass", law_entries({_k.P_SKY: self.c_sky_ns_per_m, _k.P_SKY_CORNER: self.corner_rad_per_s})


@dataclass(frozen=True)
class GroundhookLaw:
    """U_c = +c_g zdot_u (the reaction -U_c on the wheel is a damper to the ground), N s/m."""

    c_ground_ns_per_m: float

    def __call__(self, t: float, state: np.ndarray) -> float:
        return self.c_ground_ns_per_m * float(state[VU])

    def compiled(self, road: object) -> tuple[str, np.ndarray]:
        """The kernel form of the law: its name and its gain entry c_ground (N s/m)."""
        return "groundhook", law_entries({_k.P_GROUND: self.c_ground_ns_per_m})


def lqr_gain(
    car: QuarterCarParams,
    damper: BoucWenNumbers,
    *,
    accel_weight: float = 1.0,
    travel_weight: float = 1e4,
    tire_weight: float = 1e5,
    force_weight: float = 1e-7,
) -> np.ndarray:
    """State feedback K (U_c = -K x~) minimising the integral of
    w_a a_s^2 + w_t (z_s - z_u)^2 + w_k (z_u - r)^2 + w_f U_c^2 on the reduced linear model,
    x~ = [z_s - r, zdot_s, z_u - r, zdot_u] (deviation from the equilibrium on a level road).
    Weights in 1/(m/s^2)^2, 1/m^2, 1/m^2, 1/N^2.
    """
    import control  # noqa: PLC0415 - python-control (and scipy.signal) take about a second to import
    plant = reduced(linearize_bouc_wen(car, damper))
    a, b = plant.a, plant.b_force[:, None]
    c_acc, d_acc = a[1:2], b[1:2]
    c_travel = np.array([[1.0, 0, -1.0, 0]])
    c_tire = np.array([[0, 0, 1.0, 0]])
    q = accel_weight * c_acc.T @ c_acc + travel_weight * c_travel.T @ c_travel + tire_weight * c_tire.T @ c_tire
    r = accel_weight * d_acc.T @ d_acc + force_weight
    n = accel_weight * c_acc.T @ d_acc
    k, _s, _e = control.lqr(a, b, q, r, n)
    return np.asarray(k, dtype=float).ravel()


class LqrLaw:
    """U_c = -K [z_s - r, zdot_s, z_u - r, zdot_u] with r = ``road.elevation(t)`` (m)."""

    def __init__(self, gain: np.ndarray, road: object) -> None:
        self.gain = np.asarray(gain, dtype=float)
        self.reference = road
        self._r = elevation_of(road)

    def __call__(self, t: float, state: np.ndarray) -> float:
        r = self._r(t)
        x = np.array([state[ZS] - r, state[VS], state[ZU] - r, state[VU]])
        return -float(self.gain @ x)

    def compiled(self, road: object) -> tuple[str, np.ndarray] | None:
        """The kernel form on the road the law was built with (its reference), else None."""
        if road is not self.reference:
            return None
        return "lqr", law_entries({_k.P_LQR + i: g for i, g in enumerate(self.gain)})
