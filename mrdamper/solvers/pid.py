"""PID control of the quarter car, thesis sections 5.1 and 5.3, (5.1) and (5.12)-(5.15).

Two loops are computed, because the thesis's own loop is not the one a force actuator closes:

* **The thesis loop** (5.13)-(5.15): the PID (5.12) in series with G(s) of (5.11), whose
  input is the *road* displacement. We reproduce its Ziegler-Nichols ultimate gain, its
  characteristic polynomial (5.15) and its root locus (figure 5.2), as printed.
* **The force loop** (the physically meaningful reading, used in every simulation): the PID
  output is the actuator force U_c of (2.5)/(2.7), an ideal force actuator as in chapter 6.
  Error signal: e = r - z_s, "the error between the reference road input and the sprung-mass
  displacement" (section 5.3). Its steady state is zero on a step road (the body returns to
  ride height above the new road level), so the integral does not wind up against the
  spring. The derivative acts on the measured sprung velocity only (D on measurement,
  -K_d zdot_s), so the step road gives no derivative kick and no numerical differentiation
  is needed: the D part is a skyhook damper, the P part a spring to the road.

Tuning (stated method). Three gains cannot place the six poles of (5.15) (THESIS-NOTES).
1. Ziegler-Nichols ultimate-gain start on the thesis loop: K_u, T_u from the imaginary-axis
   crossing of 1 + K G(s); classic PID rule K_p = 0.6 K_u, T_i = T_u/2, T_d = T_u/8.
   On the force loop a proportional gain alone never destabilises (a spring to the road is
   stable for every K_p: infinite gain margin), so the ZN rule only gives its time ratios;
   the start is K_p0 = 0.6 K_u k_s (the thesis-loop gain as a fraction of the spring rate),
   K_i0 = K_p0 / T_i, K_d0 = K_p0 T_d.
2. Nelder-Mead on log gains minimising the 75 mm step overshoot of z_s on the linearised
   Bouc-Wen model, subject to: every closed-loop pole with real part <= -0.1 1/s, 2 %
   settling time <= 5 s (thesis 8.1), and peak actuator force <= the chapter-4 damper's
   on-state force 2184 N (so the "ideal" actuator is no bigger than the damper designed
   for it). Constraints are exact penalties.
"""

from __future__ import annotations

import functools
import math
from collections.abc import Callable
from dataclasses import dataclass
from typing import TYPE_CHECKING

import numba
import numpy as np
import scipy.linalg
import scipy.optimize

from mrdamper.errors import ParameterError, SolverError
from mrdamper.solvers import checks, thesis_plant
from mrdamper.solvers.linearize import (
    THESIS_BOUC_WEN,
    THESIS_CAR,
    LinearPlant,
    linearize_bouc_wen,
    reduced,
)

if TYPE_CHECKING:
    import control

DESIGN_STEP_M = 0.075  # the thesis's 75 mm bump (section 3.1)
DESIGN_FORCE_LIMIT_N = 2184.0  # chapter 4, optimised damper at 2 A (2183.6 N)
DESIGN_SETTLING_LIMIT_S = 5.0  # thesis 8.1
DESIGN_MIN_DECAY_PER_S = 0.1


@dataclass(frozen=True)
class PidGains:
    """Parallel PID (5.1)/(5.12): K_p (N/m), K_i (N/(m s)), K_d (N s/m) on the force loop;
    dimensionless (per m of road) on the thesis loop."""

    kp: float
    ki: float
    kd: float

    def scaled(self, k: float) -> PidGains:
        """All three gains multiplied by ``k`` (dimensionless)."""
        return PidGains(self.kp * k, self.ki * k, self.kd * k)


@dataclass(frozen=True)
class ZieglerNichols:
    """Ultimate gain K_u, period T_u (s) and the classic ZN PID gains on the thesis loop."""

    ultimate_gain: float
    ultimate_period_s: float
    gains: PidGains


@dataclass(frozen=True)
class StepFigures:
    """Linear 75 mm step response of z_s: overshoot %, 2 % settling time (s), peak |U_c| (N)."""

    overshoot_pct: float
    settling_time_s: float
    peak_force_n: float


@dataclass(frozen=True)
class PidDesign:
    """The designed force-loop PID and its checks.

    ``closed_loop_poles`` are those of the reduced (4-state plant + integrator) loop; the
    full model adds the uncontrollable origin pole of the Bouc-Wen state (see
    :mod:`mrdamper.solvers.linearize`). Margins from python-control's ``stability_margins``
    of the loop L(s) = C(s) P(s) broken at the actuator: gain margin (ratio, inf if none),
    phase margin (deg), and their frequencies (rad/s).
    """

    gains: PidGains
    start: PidGains
    ziegler_nichols: ZieglerNichols
    closed_loop_poles: tuple[complex, ...]
    stable: bool
    gain_margin: float
    phase_margin_deg: float
    gain_crossover_rad_s: float
    phase_crossover_rad_s: float
    controlled: StepFigures
    uncontrolled: StepFigures


# --- the thesis loop (5.13)-(5.15) ---------------------------------------------------


def thesis_characteristic_polynomial(gains: PidGains) -> np.ndarray:
    """Denominator of T(s) (5.15): s den(s) + num(s) (K_d s^2 + K_p s + K_i), (5.11) as printed."""
    num = np.asarray(thesis_plant.THESIS_TF_NUM)
    den = np.asarray(thesis_plant.THESIS_TF_DEN)
    return np.polyadd(np.polymul(den, [1.0, 0.0]), np.polymul(num, [gains.kd, gains.kp, gains.ki]))  # (5.15)


def thesis_closed_loop_poles(gains: PidGains) -> np.ndarray:
    """Roots of (5.15), sorted by real part."""
    roots = np.roots(thesis_characteristic_polynomial(gains))
    return roots[np.argsort(roots.real)]


def _thesis_minimal_tf() -> control.TransferFunction:
    import control  # noqa: PLC0415 - python-control (and scipy.signal) take about a second to import
    summary = thesis_plant.thesis_transfer_function()
    return control.tf(summary.minimal_num, summary.minimal_den)


def ziegler_nichols_thesis() -> ZieglerNichols:
    """ZN ultimate-gain rule on 1 + K G(s), G the minimal (5.11) (origin pole cancelled)."""
    import control  # noqa: PLC0415 - python-control (and scipy.signal) take about a second to import
    gm, _pm, _sm, w_phase = control.stability_margins(_thesis_minimal_tf())[:4]
    if not math.isfinite(gm) or not math.isfinite(w_phase) or w_phase <= 0.0:
        raise SolverError("the thesis loop has no ultimate gain", element="ziegler_nichols")
    ku, tu = float(gm), float(2.0 * math.pi / w_phase)
    kp = 0.6 * ku
    return ZieglerNichols(ku, tu, PidGains(kp, kp / (tu / 2.0), kp * tu / 8.0))


def thesis_root_locus(gains: np.ndarray) -> np.ndarray:
    """Figure 5.2: closed-loop poles of 1 + K G(s) for each K in ``gains`` (rows)."""
    s = thesis_plant.thesis_transfer_function()
    return np.array([np.sort_complex(np.roots(np.polyadd(s.minimal_den, k * np.asarray(s.minimal_num))))
                     for k in gains])


# --- the force loop --------------------------------------------------------------------


def closed_loop_matrices(plant: LinearPlant, gains: PidGains) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Closed loop x_c' = A_c x_c + b_r r + e_r r' with x_c = [x, integral of e] (5.13).

    U_c = K_p (r - z_s) + K_i q - K_d zdot_s, q' = r - z_s.
    """
    n = plant.a.shape[0]
    a = np.zeros((n + 1, n + 1))
    a[:n, :n] = plant.a
    a[:n, 0] -= gains.kp * plant.b_force
    a[:n, 1] -= gains.kd * plant.b_force
    a[:n, n] += gains.ki * plant.b_force
    a[n, 0] = -1.0
    b_r = np.zeros(n + 1)
    b_r[:n] = plant.b_road + gains.kp * plant.b_force
    b_r[n] = 1.0
    e_r = np.zeros(n + 1)
    e_r[:n] = plant.e_road
    return a, b_r, e_r


def step_response(
    plant: LinearPlant, gains: PidGains, *, step_m: float = DESIGN_STEP_M, duration_s: float = 10.0, dt_s: float = 0.005
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Exact-ZOH linear response to a road step of ``step_m``: (t, z_s, U_c).

    The tire damping c_t r' of an ideal step is an impulse: zdot_u jumps by c_t r0 / m_u.
    """
    a, b_r, e_r = closed_loop_matrices(plant, gains)
    n = a.shape[0]
    m = np.zeros((n + 1, n + 1))
    m[:n, :n] = a
    m[:n, n] = b_r
    e = scipy.linalg.expm(m * dt_s)
    ad, bd = e[:n, :n], e[:n, n] * step_m
    steps = int(round(duration_s / dt_s))
    xs = _march(np.ascontiguousarray(ad), np.ascontiguousarray(bd), e_r * step_m, steps)
    t = np.arange(steps + 1) * dt_s
    force = gains.kp * (step_m - xs[:, 0]) + gains.ki * xs[:, -1] - gains.kd * xs[:, 1]
    return t, xs[:, 0], force


@numba.njit(cache=True)
def _march(ad: np.ndarray, bd: np.ndarray, x0: np.ndarray, steps: int) -> np.ndarray:
    """x_0 = x0, x_k = ad x_(k-1) + bd for k = 1..steps: the rows of the returned array.

    ``np.dot`` of a matrix and a vector is BLAS dgemv in numba, the call numpy's ``ad @ x``
    makes, so this gives the bits of the plain numpy loop (the tests hold it to them) at
    compiled speed: the PID design evaluates hundreds of step responses.
    """
    xs = np.empty((steps + 1, x0.size))
    x = x0.copy()
    xs[0] = x
    for k in range(1, steps + 1):
        x = np.dot(ad, x) + bd
        xs[k] = x
    return xs


def step_figures(t: np.ndarray, zs: np.ndarray, force: np.ndarray, step_m: float) -> StepFigures:
    """Overshoot (% of the step), 2 % settling time (s) and peak |force| (N) of a step response."""
    overshoot = (float(np.max(zs)) - step_m) / step_m * 100.0
    outside = np.nonzero(np.abs(zs - step_m) > 0.02 * step_m)[0]
    settle = float(t[min(outside[-1] + 1, t.size - 1)]) if outside.size else 0.0
    return StepFigures(overshoot, settle, float(np.max(np.abs(force))))


def _design_plant() -> LinearPlant:
    return reduced(linearize_bouc_wen(THESIS_CAR, THESIS_BOUC_WEN))


def closed_loop_poles(plant: LinearPlant, gains: PidGains) -> np.ndarray:
    """Eigenvalues of the closed force loop, sorted by real part."""
    poles = np.linalg.eigvals(closed_loop_matrices(plant, gains)[0])
    return poles[np.argsort(poles.real)]


def lagged_loop_poles(plant: LinearPlant, gains: PidGains, lag_s: float) -> np.ndarray:
    """Eigenvalues (1/s) of the closed force loop with a first-order lag of ``lag_s`` (s) between
    the PID's U_c and the force the actuator gives, F' = (U_c - F) / lag (the damper's response
    time), sorted by real part: the state is [x, integral of e, F]. The design loop is its limit
    for lag -> 0, plus a pole near -1 / lag."""
    lag_s = checks.positive("lag", lag_s)
    n = plant.a.shape[0]
    a = np.zeros((n + 2, n + 2))
    a[:n, :n] = plant.a
    a[:n, n + 1] = plant.b_force
    a[n, 0] = -1.0  # q' = r - z_s at r = 0
    a[n + 1, 0], a[n + 1, 1], a[n + 1, n] = -gains.kp / lag_s, -gains.kd / lag_s, gains.ki / lag_s
    a[n + 1, n + 1] = -1.0 / lag_s
    poles = np.linalg.eigvals(a)
    return poles[np.argsort(poles.real)]


def force_loop_transfer(plant: LinearPlant, gains: PidGains) -> control.TransferFunction:
    """L(s) = C(s) P(s): PID (5.12) times P(s) = z_s / U_c, broken at the actuator."""
    import control  # noqa: PLC0415 - python-control (and scipy.signal) take about a second to import
    p = control.ss2tf(control.ss(plant.a, plant.b_force[:, None], plant.output_row("sprung_displacement")[None, :],
                                 0.0))
    c = control.tf([gains.kd, gains.kp, gains.ki], [1.0, 0.0])  # (5.12)
    return control.minreal(c * p, verbose=False)


def root_locus(plant: LinearPlant, gains: PidGains, scales: np.ndarray) -> np.ndarray:
    """Closed-loop poles (rows) as every gain is multiplied by each of ``scales``."""
    return np.array([np.sort_complex(closed_loop_poles(plant, gains.scaled(k))) for k in scales])


def _objective(
    log_gains: np.ndarray, plant: LinearPlant, step_m: float, force_limit_n: float, settling_limit_s: float
) -> float:
    gains = PidGains(*np.exp(log_gains))
    worst = float(np.max(closed_loop_poles(plant, gains).real))
    if worst > -DESIGN_MIN_DECAY_PER_S:
        return 1e6 + worst
    fig = step_figures(*step_response(plant, gains, step_m=step_m), step_m)
    return (
        fig.overshoot_pct
        + 5.0 * max(0.0, fig.settling_time_s - settling_limit_s)
        + 0.1 * max(0.0, fig.peak_force_n - force_limit_n)
    )


def design_pid(
    plant: LinearPlant | None = None,
    *,
    step_m: float = DESIGN_STEP_M,
    force_limit_n: float = DESIGN_FORCE_LIMIT_N,
    settling_limit_s: float = DESIGN_SETTLING_LIMIT_S,
    spring_stiffness_n_per_m: float = THESIS_CAR.spring_stiffness_n_per_m,
) -> PidDesign:
    """ZN start, then constrained overshoot minimisation (module docstring); see :class:`PidDesign`.
    ``step_m`` (m) is the road step tuned for, ``spring_stiffness_n_per_m`` (N/m) the plant car's
    spring rate, which scales the Ziegler-Nichols start (the thesis car's by default)."""
    if force_limit_n <= 0.0 or settling_limit_s <= 0.0 or step_m <= 0.0:
        raise ParameterError("step, force limit and settling limit must be positive", element="design_pid")
    spring_stiffness_n_per_m = checks.positive("spring_stiffness", spring_stiffness_n_per_m)
    if plant is None:
        return _cached_default_design(step_m, force_limit_n, settling_limit_s, spring_stiffness_n_per_m)
    return _design(plant, step_m, force_limit_n, settling_limit_s, spring_stiffness_n_per_m)


@functools.lru_cache(maxsize=8)
def _cached_default_design(step_m: float, force_limit_n: float, settling_limit_s: float,
                           spring_stiffness_n_per_m: float) -> PidDesign:
    return _design(_design_plant(), step_m, force_limit_n, settling_limit_s, spring_stiffness_n_per_m)


def _design(plant: LinearPlant, step_m: float, force_limit_n: float, settling_limit_s: float,
            spring_stiffness_n_per_m: float) -> PidDesign:
    import control  # noqa: PLC0415 - python-control (and scipy.signal) take about a second to import
    zn = ziegler_nichols_thesis()
    kp0 = zn.gains.kp * spring_stiffness_n_per_m
    start = PidGains(kp0, kp0 / (zn.ultimate_period_s / 2.0), kp0 * zn.ultimate_period_s / 8.0)
    result = scipy.optimize.minimize(
        _objective,
        np.log([start.kp, start.ki, start.kd]),
        args=(plant, step_m, force_limit_n, settling_limit_s),
        method="Nelder-Mead",
        options={"maxiter": 600, "xatol": 1e-4, "fatol": 1e-4},
    )
    if result.fun >= 1e6:
        raise SolverError("no stabilising PID found", element="design_pid")
    # Round to 4 significant digits: the reported gains are the ones simulated.
    gains = PidGains(*(float(f"{g:.4g}") for g in np.exp(result.x)))
    poles = closed_loop_poles(plant, gains)
    gm, pm, _sm, wcp, wcg = (float(v) for v in control.stability_margins(force_loop_transfer(plant, gains))[:5])
    zero = PidGains(0.0, 0.0, 0.0)
    return PidDesign(
        gains=gains,
        start=start,
        ziegler_nichols=zn,
        closed_loop_poles=tuple(complex(p) for p in poles),
        stable=bool(np.all(poles.real < 0.0)),
        gain_margin=gm,
        phase_margin_deg=pm,
        gain_crossover_rad_s=wcg,
        phase_crossover_rad_s=wcp,
        controlled=step_figures(*step_response(plant, gains, step_m=step_m), step_m),
        uncontrolled=step_figures(*step_response(plant, zero, step_m=step_m), step_m),
    )


# --- the discrete controller (controller contract of the quarter-car simulation) ---------


class PidController:
    """Discrete parallel PID as an ideal force actuator: ``(t, state) -> (U_c, command)``.

    ``road`` gives r(t) in m (the reference, section 5.3); ``zs_index``/``vs_index`` locate
    z_s and zdot_s in the simulation state. Called once per fixed step (zero-order hold);
    the integral is a forward-Euler sum over the elapsed time. ``command`` is the damper
    command passed through unchanged (the thesis's u = 0 at eta = 0) and may be None to
    leave the damper's own command alone.
    """

    def __init__(
        self,
        gains: PidGains,
        road: Callable[[float], float],
        *,
        zs_index: int,
        vs_index: int,
        command: float = 0.0,
    ) -> None:
        self.gains = gains
        self.road = road
        self.zs_index = zs_index
        self.vs_index = vs_index
        self.command = command
        self.reset()

    def reset(self) -> None:
        """Forget the integral and the last sample: the next call starts the controller afresh."""
        self._integral = 0.0
        self._last_t: float | None = None
        self._last_error = 0.0

    def demand(self, t: float, state: np.ndarray) -> float:
        """The PID force (N) at time ``t`` (s); advances the integral."""
        error = float(self.road(t)) - float(state[self.zs_index])
        if self._last_t is not None:
            self._integral += self._last_error * (t - self._last_t)
        self._last_t, self._last_error = t, error
        g = self.gains
        return g.kp * error + g.ki * self._integral - g.kd * float(state[self.vs_index])  # (5.1)

    def __call__(self, t: float, state: np.ndarray) -> tuple[float, float]:
        return self.demand(t, state), self.command
