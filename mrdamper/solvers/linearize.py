"""Linearization and identification of the Bouc-Wen quarter car, thesis section 5.2.

Two ways to a linear model of the MR suspension:

1. :func:`linearize_bouc_wen` -- the analytic Jacobian of (2.5)-(2.8) with the Bouc-Wen
   damper (2.13)-(2.16) at rest (all velocities zero, y = y0, command u0). A generic
   :func:`numerical_jacobian` (central differences) checks it against any right-hand side.
2. :func:`identify_arx` -- a least-squares ARX fit of simulated input/output data (road
   displacement in, a chosen output out), with the fit metric of MATLAB's ``compare``
   (:func:`fit_percent`, normalised root-mean-square error in %), the figure the thesis
   quotes in its figure 5.1 as "98.10 % agreement of the rise time".

State order of the linear model (:data:`LINEAR_STATES`): ``z_s, zdot_s, z_u, zdot_u, y``
(m, m/s, m, m/s, Bouc-Wen variable y in m). The Bouc-Wen input is the relative
displacement x = z_s - z_u (THESIS-NOTES, "relative-displacement Bouc-Wen").

Linearised Bouc-Wen, (2.13) with the published sign (beta multiplies xdot, not z):
    ydot = -gamma |xdot| y |y|^(n-1) - beta xdot |y|^n + A xdot
At xdot = 0 the partial derivative in y vanishes (|xdot| multiplies y); the gamma term has
a kink in xdot of size gamma |y0|^n, which is zero at the default operating point y0 = 0, so
d ydot / d xdot = A - beta |y0|^n there. The y-state then integrates
the relative velocity: a pole at the origin that is uncontrollable from the road and the
actuator (y - A x stays constant), exactly the origin pole of the thesis plant (5.2).
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np

from mrdamper.errors import ParameterError, SolverError
from mrdamper.solvers.checks import positive
from mrdamper.solvers.car import THESIS_CAR, QuarterCarParams

if TYPE_CHECKING:
    import control

LINEAR_STATES = ("z_s", "zdot_s", "z_u", "zdot_u", "y")


@dataclass(frozen=True)
class BoucWenNumbers:
    """Bouc-Wen damper coefficients (Table 2.4), SI: N s/m, N s/(m V), N/m, N/(m V), 1/m^n.

    ``command`` is the effective command u (V) at the operating point; with the thesis's
    eta = 0 it stays at u(0) = 0 (THESIS-NOTES).
    """

    c0a_ns_per_m: float = 4400.0
    c0b_ns_per_m_v: float = 442.0
    k0_n_per_m: float = 300.0
    alpha_a_n_per_m: float = 10872.0
    alpha_b_n_per_m_v: float = 49616.0
    a: float = 1.5
    gamma: float = 1.0
    beta: float = 0.0
    n: float = 2.0
    command: float = 0.0


THESIS_BOUC_WEN = BoucWenNumbers()


@dataclass(frozen=True)
class LinearPlant:
    """x' = A x + b_force F + b_road r + e_road r', the linear quarter car.

    ``a`` (5x5), ``b_force`` (5,) per newton of actuator force U_c (2.5)/(2.7),
    ``b_road`` (5,) per metre of road displacement (tire stiffness), ``e_road`` (5,) per
    m/s of road velocity (tire damping c_t r'). States :data:`LINEAR_STATES`.
    """

    a: np.ndarray
    b_force: np.ndarray
    b_road: np.ndarray
    e_road: np.ndarray

    def output_row(self, output: str) -> np.ndarray:
        """The row C for ``output``: sprung_displacement, sprung_velocity, suspension_travel,
        tire_deflection (road part excluded), sprung_accel."""
        n = self.a.shape[0]

        def unit(*pairs: tuple[int, float]) -> np.ndarray:
            row = np.zeros(n)
            for i, v in pairs:
                row[i] = v
            return row

        rows = {
            "sprung_displacement": unit((0, 1.0)),
            "sprung_velocity": unit((1, 1.0)),
            "suspension_travel": unit((0, 1.0), (2, -1.0)),
            "unsprung_displacement": unit((2, 1.0)),
            "sprung_accel": self.a[1].copy(),
        }
        if output not in rows:
            raise ParameterError(f"unknown output; choose one of {', '.join(rows)}", element=output)
        return rows[output]

    def state_space(self, *, inputs: str = "road", output: str = "sprung_displacement"):
        """A python-control state space from ``inputs`` ("road" in m or "force" in N).

        For the road, the tire damping term c_t r' is absorbed exactly by the coordinate
        change x~ = x - e_road r, so the model has the single input r (m):
        x~' = A x~ + (A e_road + b_road) r,  y = C x~ + C e_road r.
        """
        import control  # noqa: PLC0415 - python-control (and scipy.signal) take about a second to import
        c = self.output_row(output)
        if output == "sprung_accel":
            # zdot_s' = a[1] x + b_force[1] F + b_road[1] r (b_road[1] = 0 in this model)
            d_force = self.b_force[1]
        else:
            d_force = 0.0
        if inputs == "force":
            return control.ss(self.a, self.b_force[:, None], c[None, :], [[d_force]])
        if inputs == "road":
            b = self.a @ self.e_road + self.b_road
            return control.ss(self.a, b[:, None], c[None, :], [[float(c @ self.e_road)]])
        raise ParameterError("inputs must be 'road' or 'force'", element=inputs)


def linearize_bouc_wen(
    car: QuarterCarParams = THESIS_CAR,
    damper: BoucWenNumbers = THESIS_BOUC_WEN,
    *,
    y0: float = 0.0,
) -> LinearPlant:
    """Analytic Jacobian of the Bouc-Wen quarter car at rest, (2.5)-(2.8) with (2.13)-(2.16).

    The damper force F = C_s(u) xdot + K_0 x + alpha(u) y (2.14) acts between the masses
    together with the suspension spring and the viscous c_s; U_c adds to the sprung mass and
    reacts on the unsprung mass (2.5), (2.7). ``y0`` is the Bouc-Wen state y (m) of the operating
    point, where dy/dxdot = A - beta |y0|^n. Returns a :class:`LinearPlant` (SI).
    """
    for name in ("sprung_mass_kg", "unsprung_mass_kg", "spring_stiffness_n_per_m", "tire_stiffness_n_per_m"):
        positive(name, getattr(car, name))
    ms, mu = car.sprung_mass_kg, car.unsprung_mass_kg
    u = damper.command
    c_bw = damper.c0a_ns_per_m + damper.c0b_ns_per_m_v * u  # (2.15)
    alpha = damper.alpha_a_n_per_m + damper.alpha_b_n_per_m_v * u  # (2.16)
    k = car.spring_stiffness_n_per_m + damper.k0_n_per_m
    c = car.suspension_damping_ns_per_m + c_bw
    dy_dxdot = damper.a - damper.beta * abs(y0) ** damper.n  # linearised (2.13)
    kt, ctire = car.tire_stiffness_n_per_m, car.tire_damping_ns_per_m
    a = np.array(
        [
            [0.0, 1.0, 0.0, 0.0, 0.0],
            [-k / ms, -c / ms, k / ms, c / ms, -alpha / ms],  # (2.6)
            [0.0, 0.0, 0.0, 1.0, 0.0],
            [k / mu, c / mu, -(k + kt) / mu, -(c + ctire) / mu, alpha / mu],  # (2.8)
            [0.0, dy_dxdot, 0.0, -dy_dxdot, 0.0],  # (2.13)
        ]
    )
    b_force = np.array([0.0, 1.0 / ms, 0.0, -1.0 / mu, 0.0])  # U_c in (2.6), (2.8)
    b_road = np.array([0.0, 0.0, 0.0, kt / mu, 0.0])  # k_u r in (2.8)
    e_road = np.array([0.0, 0.0, 0.0, ctire / mu, 0.0])  # c_u r' in (2.8)
    return LinearPlant(a=a, b_force=b_force, b_road=b_road, e_road=e_road)


def reduced(plant: LinearPlant) -> LinearPlant:
    """Remove the uncontrollable origin mode: substitute y = (dy/dxdot) x (from rest).

    Gives a 4-state model (z_s, zdot_s, z_u, zdot_u; the y column and row are dropped,
    alpha * dy/dxdot joins the stiffness). Its poles are the four non-zero poles.
    """
    a = plant.a
    g = a[4, 1]  # dy/dxdot
    a4 = a[:4, :4].copy()
    a4[:, 0] += a[:4, 4] * g
    a4[:, 2] -= a[:4, 4] * g
    return LinearPlant(a=a4, b_force=plant.b_force[:4], b_road=plant.b_road[:4], e_road=plant.e_road[:4])


def numerical_jacobian(
    f: Callable[[np.ndarray], np.ndarray], x0: np.ndarray, *, step: float = 1e-6
) -> np.ndarray:
    """Central-difference Jacobian df/dx at ``x0``: step h = ``step`` max(1, |x_i|) (``step`` is
    dimensionless; h is in x's unit), so relative for |x_i| > 1 and absolute below."""
    x0 = np.asarray(x0, dtype=float)
    f0 = np.asarray(f(x0), dtype=float)
    jac = np.empty((f0.size, x0.size))
    for i in range(x0.size):
        h = step * max(1.0, abs(x0[i]))
        xp, xm = x0.copy(), x0.copy()
        xp[i] += h
        xm[i] -= h
        jac[:, i] = (np.asarray(f(xp)) - np.asarray(f(xm))) / (2.0 * h)
    if not np.all(np.isfinite(jac)):
        raise SolverError("the right-hand side is not finite near the operating point", element="jacobian")
    return jac


# --- identification from input/output data ---------------------------------------------


@dataclass(frozen=True)
class ArxModel:
    """A(q) y = B(q) u + e: y_k = -a_1 y_{k-1} - ... + b_1 u_{k-nk} + ... (sample time dt_s).

    ``a`` = (a_1..a_na), ``b`` = (b_1..b_nb), ``delay`` = nk samples.
    """

    a: tuple[float, ...]
    b: tuple[float, ...]
    delay: int
    dt_s: float

    def simulate(self, u: np.ndarray) -> np.ndarray:
        """Free-run (simulation, not one-step prediction) output for input ``u`` from rest."""
        u = np.asarray(u, dtype=float)
        na, nb, nk = len(self.a), len(self.b), self.delay
        y = np.zeros_like(u)
        a = np.asarray(self.a)
        b = np.asarray(self.b)
        for k in range(u.size):
            acc = 0.0
            for i in range(1, na + 1):
                if k - i >= 0:
                    acc -= a[i - 1] * y[k - i]
            for j in range(nb):
                idx = k - nk - j
                if idx >= 0:
                    acc += b[j] * u[idx]
            y[k] = acc
        return y

    def transfer_function(self) -> control.TransferFunction:
        """The discrete transfer function B(z)/A(z) (sample time ``dt_s``)."""
        import control  # noqa: PLC0415 - python-control (and scipy.signal) take about a second to import
        na, nb, nk = len(self.a), len(self.b), self.delay
        den = np.concatenate([[1.0], self.a])
        num = np.zeros(max(na + 1, nk + nb))
        num[nk : nk + nb] = self.b
        den = np.concatenate([den, np.zeros(num.size - den.size)])
        return control.tf(num, den, self.dt_s)


def identify_arx(u: np.ndarray, y: np.ndarray, dt_s: float, *, na: int = 4, nb: int = 4, delay: int = 1) -> ArxModel:
    """Least-squares ARX(na, nb, delay) fit of output ``y`` to input ``u`` (equal sampling)."""
    u = np.asarray(u, dtype=float)
    y = np.asarray(y, dtype=float)
    if u.shape != y.shape or u.ndim != 1:
        raise ParameterError("input and output must be 1-D arrays of equal length", element="identify_arx")
    start = max(na, delay + nb - 1)
    if u.size <= start + na + nb:
        raise ParameterError("too few samples for the model order", element="identify_arx")
    rows = []
    for k in range(start, u.size):
        rows.append(np.concatenate([-y[k - na : k][::-1], u[k - delay - nb + 1 : k - delay + 1][::-1]]))
    phi = np.asarray(rows)
    theta, *_ = np.linalg.lstsq(phi, y[start:], rcond=None)
    return ArxModel(a=tuple(float(x) for x in theta[:na]), b=tuple(float(x) for x in theta[na:]), delay=delay,
                    dt_s=dt_s)


def fit_percent(measured: np.ndarray, modelled: np.ndarray) -> float:
    """MATLAB ``compare`` fit: 100 (1 - ||y - yhat|| / ||y - mean(y)||), in %."""
    measured = np.asarray(measured, dtype=float)
    modelled = np.asarray(modelled, dtype=float)
    spread = np.linalg.norm(measured - measured.mean())
    if spread == 0.0:
        raise ParameterError("the measured output is constant", element="fit_percent")
    return float(100.0 * (1.0 - np.linalg.norm(measured - modelled) / spread))


def rise_time_s(t: np.ndarray, y: np.ndarray) -> float:
    """10-90 % rise time (s) of a step response towards its final value."""
    final = y[-1]
    if final == 0.0:
        raise ParameterError("the response has no final value", element="rise_time_s")
    frac = y / final
    t10 = t[np.argmax(frac >= 0.1)]
    t90 = t[np.argmax(frac >= 0.9)]
    return float(t90 - t10)


def max_slew_rate(t: np.ndarray, y: np.ndarray) -> float:
    """Largest |dy/dt| of a sampled response (units of y per s)."""
    return float(np.max(np.abs(np.diff(y) / np.diff(t))))


def agreement_percent(reference: float, model: float) -> float:
    """100 (1 - |model - reference| / |reference|): the thesis's "percent agreement"."""
    if reference == 0.0:
        raise ParameterError("reference is zero", element="agreement_percent")
    return float(100.0 * (1.0 - abs(model - reference) / abs(reference)))


def damper_force_row(damper: BoucWenNumbers = THESIS_BOUC_WEN) -> np.ndarray:
    """Output row of the linear Bouc-Wen damper force F = C_s(u) xdot + K_0 x + alpha(u) y (2.14), N."""
    c_bw = damper.c0a_ns_per_m + damper.c0b_ns_per_m_v * damper.command  # (2.15)
    alpha = damper.alpha_a_n_per_m + damper.alpha_b_n_per_m_v * damper.command  # (2.16)
    k0 = damper.k0_n_per_m
    return np.array([k0, c_bw, -k0, -c_bw, alpha])  # states z_s, zdot_s, z_u, zdot_u, y


def _phi(lam: np.ndarray, t: np.ndarray, order: int) -> np.ndarray:
    """phi_1 = (e^(lam t) - 1) / lam or phi_2 = (e^(lam t) - 1 - lam t) / lam^2 on the grid
    (n_t, n_lam), by their series where |lam t| is small (the origin pole: t, t^2 / 2)."""
    z = np.outer(t, lam)
    small = np.abs(z) < 1e-3
    e = _exp_grid(t, lam)
    with np.errstate(all="ignore"):
        out = (e - 1.0) / z if order == 1 else (e - 1.0 - z) / (z * z)
    zs = z[small]
    out[small] = ((1.0 + zs / 2.0 + zs * zs / 6.0 + zs**3 / 24.0) if order == 1
                  else (0.5 + zs / 6.0 + zs * zs / 24.0 + zs**3 / 120.0))
    out *= t[:, None] ** order
    return out


def _exp_grid(t: np.ndarray, lam: np.ndarray) -> np.ndarray:
    """e^(lam t) on the grid (n_t, n_lam). On a long uniform grid t_0 + k h, k = i m + j, it is
    e^(lam (t_0 + i m h)) e^(lam j h): 2 sqrt(n) exponentials and a product per point, equal to
    the direct exponential to the rounding of lam t (a few ulp of |lam t|) in a fifth of its time
    on a 60,000-point grid."""
    n = t.size
    if n >= 1024:
        step = (t[-1] - t[0]) / (n - 1)
        k = np.arange(n)
        if step > 0.0 and np.allclose(t, t[0] + k * step, rtol=0.0, atol=1e-9 * step):
            m = math.isqrt(n - 1) + 1
            fine = np.exp(np.outer(np.arange(m) * step, lam))
            coarse = np.exp(np.outer(t[0] + np.arange(0, n, m) * step, lam))
            return (coarse[:, None, :] * fine[None, :, :]).reshape(-1, lam.size)[:n]
    return np.exp(np.outer(t, lam))


def ramp_step_response(a: np.ndarray, b: np.ndarray, c: np.ndarray, d: float, t: np.ndarray, height: float,
                       rise_time_s: float) -> np.ndarray | None:
    """Exact output y(t) of x' = A x + b u, y = c x + d u from x(0) = 0 for the input that rises
    linearly to ``height`` over ``rise_time_s`` s (0: a step at t = 0) and then stays, on the
    grid t (s), through the eigendecomposition of A: e^(A t), phi_1 and phi_2 on each mode.
    None when A is too close to defective (eigenvector condition number above 1e8)."""
    lam, v = np.linalg.eig(a)
    if np.linalg.cond(v) > 1e8:
        return None
    w = np.linalg.solve(v, b.astype(complex))  # b in modal coordinates
    cv = c @ v
    if rise_time_s <= 0.0:
        modal = _phi(lam, t, 1) * (w * height)
        return np.real(modal @ cv) + d * height
    slope = height / rise_time_s
    during = t <= rise_time_s
    out = np.empty_like(t)
    ramp = _phi(lam, t[during], 2) * (w * slope)  # int_0^t e^(A (t - s)) b slope s ds
    out[during] = np.real(ramp @ cv) + d * slope * t[during]
    if np.any(~during):
        start = (_phi(lam, np.array([rise_time_s]), 2) * (w * slope))[0]  # the modal state at the rise's end
        after = t[~during] - rise_time_s
        modal = _exp_grid(after, lam) * start + _phi(lam, after, 1) * (w * height)
        out[~during] = np.real(modal @ cv) + d * height
    return out


def linear_step_force(
    car: QuarterCarParams = THESIS_CAR,
    damper: BoucWenNumbers = THESIS_BOUC_WEN,
    *,
    step_m: float = 0.075,
    rise_time_s: float = 0.0,
    duration_s: float = 10.0,
    dt_s: float = 1e-3,
) -> tuple[float, float]:
    """Maximum damper force (N, signed: Table 3.1's "Max") and its time (s) of the
    linearized quarter car on a road step.

    The "analytical" damping-force demand (thesis Table 8.3 reading): the exact response of
    the linear model to a step of ``step_m`` metres at t = 0, whose tire damping term c_t r'
    is the impulse that the coordinate change of :meth:`LinearPlant.state_space` absorbs
    exactly. ``rise_time_s`` > 0 makes the step a linear ramp of that rise time (the same
    change of coordinates holds for any r(t)). Solved in closed form on the modes of the
    linear plant (:func:`ramp_step_response`; python-control's ``forced_response`` of the same
    system, the test's reference, agrees to rounding), with ``forced_response`` as the fallback
    for a plant whose modes are too close to defective.
    """
    if rise_time_s < 0.0 or not np.isfinite(rise_time_s):
        raise ParameterError(f"must be a non-negative number, got {rise_time_s!r}", element="rise_time_s")
    positive("step_m", step_m)
    positive("duration_s", duration_s)
    positive("dt_s", dt_s)
    a, b, c, d = linear_step_system(car, damper)
    t = np.arange(0.0, duration_s + dt_s / 2, dt_s)
    force = ramp_step_response(a, b, c, d, t, step_m, rise_time_s)
    if force is None:
        import control  # noqa: PLC0415 - python-control (and scipy.signal) take about a second to import
        road = step_m * (np.minimum(t / rise_time_s, 1.0) if rise_time_s > 0.0 else np.ones_like(t))
        response = control.forced_response(control.ss(a, b[:, None], c[None, :], [[d]]), T=t, U=road)
        force = np.asarray(response.outputs, dtype=float).ravel()
    i = int(np.argmax(force))
    return float(force[i]), float(t[i])


def linear_step_system(car: QuarterCarParams = THESIS_CAR,
                       damper: BoucWenNumbers = THESIS_BOUC_WEN) -> tuple[np.ndarray, np.ndarray, np.ndarray, float]:
    """(A, b, c, d) from the road r (m) to the damper force (N) of the linearized quarter car,
    in the coordinates of :meth:`LinearPlant.state_space` that absorb the c_t r' impulse."""
    plant = linearize_bouc_wen(car, damper)
    row = damper_force_row(damper)
    b = plant.a @ plant.e_road + plant.b_road
    return plant.a, b, row, float(row @ plant.e_road)
