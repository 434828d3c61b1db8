"""Compiled quarter car (2.1)-(2.8): damper laws, RK4, controllers and the MR actuator (numba).

State vector (padded to :data:`STATE_SIZE`): ``[zs, vs, zu, vu, d0, d1, d2]`` with zs, zu
in m, vs, vu in m/s and d0..d2 the damper's internal states (see
``Damper.internal_names``; unused slots stay 0). Car vector: ``[ms, mu, ks, kt, cs, ct]``
(kg, kg, N/m, N/m, N s/m, N s/m).

Each damper law is written once: :func:`damper_rates` (force and internal rates) and
:func:`command_polynomial` (the force as a function of the command, for the inverse model
of a semi-active controller) are both built from the same parts (:func:`bouc_wen_parts`,
:func:`spencer_parts`, :func:`hysteresis_rate`). The quarter car (:func:`car_rates`, which
:func:`derivative`, :func:`rk4_step` and the loop :func:`run` share) and the
prescribed-motion piston (:func:`piston_rk4`) call them.

One fixed-step RK4 loop (:func:`run`, batched by :func:`batch` with ``prange``) serves the
open loop (controller ``none``) and every registered controller: the controller and the MR
actuator's inverse model are sampled once per step at the step's start (zero-order hold),
exactly like the per-step Python path of :mod:`mrdamper.solvers.semi_active`, their
reference. Controller vector (:data:`CONTROLLER_SIZE` floats, unused entries 0), indices
``P_*``: PID gains K_p (N/m), K_i (N/(m s)), K_d (N s/m); skyhook and groundhook gains
(N s/m); the band-limited skyhook's low-pass corner (rad/s); the LQR gain K on
[z_s - r, zdot_s, z_u - r, zdot_u, d0]; the actuator's largest
command (V), volts per amp (V/A) and force cap (N); the damper's own command (V) for
``none`` and the ideal ``pid``. Recorded channels: :data:`CHANNELS` (states, sprung
acceleration m/s^2, damper force N, actuator force U_c N, damper command V, current A, the
commanded force increment over the 0 A force N, the total commanded damper force N (the
ideal PID: its U_c), the demanded U_c N (NaN for on-off) and the actuator status
:data:`DELIVERED`, :data:`LIMITED` or :data:`REFUSED`). A controller reads its reference r
from ``ref``, the road at the grid points k dt (right-continuous at a jump), as the Python
controllers read ``road.elevation(k dt)``.

Everything here is numba-compiled (``cache=True``: the first call in a fresh checkout
compiles and stores the result in ``__pycache__``), with ``error_model="numpy"``: a division by
zero gives inf or NaN, as in numpy, and raises nothing. An exception raised in a ``prange``
thread other than the caller's is lost (that variant's run stops there and the rest of its
record is never written), so a run that diverges must end in a non-finite state, which its
callers turn into a SolverError. What runs inside the loop is inlined at
numba's level (``inline="always"``: the damper laws and their parts, the quarter car
:func:`car_rates`, the RK4 stages :func:`rk4_stages`): LLVM cannot inline a function that
numba loaded from its cache, so a plain call stays a call (the damper laws called that way
made the piston's step 1.7 times slower). That inlining only works inside one module, which
is why the controllers live here and not in a module of their own; they are called once
per step, not inlined (inlining them too made the first compilation take 35 s of CPU for
no faster step). :func:`run` keeps the state in scalars: a Bouc-Wen step at 1 ms takes about
50 ns of one core, where the former loop (state arrays, a compiled call per RK4 stage with the
damper kind decided in each, a controller call every step even in the open loop) took about
180 ns, for the same bits. One compilation serves every damper kind: compiling :func:`run`
once per kind (the kind as a constant, its law alone in the loop) was measured no faster,
and each kind then cost its own five seconds of compilation on first use.
"""

from __future__ import annotations

import math

import numba
import numpy as np

STATE_SIZE = 7
CAR_SIZE = 6
CHANNELS = (
    "zs", "vs", "zu", "vu", "d0", "d1", "d2", "sprung_accel", "damper_force", "actuator_force",
    "damper_command", "current", "force_increment", "commanded_force", "demand", "actuator_status",
)
CONTROLLER_CODES = {
    "none": 0, "pid": 1, "pid-mr": 2, "skyhook": 3, "skyhook-onoff": 4, "groundhook": 5,
    "groundhook-onoff": 6, "lqr": 7, "skyhook-lowpass": 8,
}
P_KP, P_KI, P_KD, P_SKY, P_GROUND, P_LQR = 0, 1, 2, 3, 4, 5  # P_LQR .. P_LQR + 4: the LQR gain
P_VMAX, P_VOLTS_PER_AMP, P_FORCE_CAP, P_OWN_COMMAND = 10, 11, 12, 13
P_SKY_CORNER = 14
CONTROLLER_SIZE = 15
DELIVERED, LIMITED, REFUSED = 0, 1, 2  # demand met / cut by range or cap / would inject energy


@numba.njit(cache=True, inline="always", error_model="numpy")
def hysteresis_rate(z, rate, gamma, beta, a, n):  # noqa: ANN001, ANN201
    """Bouc-Wen evolution dz/dt = -gamma |w| z |z|^(n-1) - beta w |z|^n + A w for w = ``rate``
    ((2.13) with beta * zdot; Spencer 1997 with w = xdot - ydot). n = 1 and 2 avoid pow."""
    az = abs(z)
    if n == 2.0:
        azn1, azn = az, az * az
    elif n == 1.0:
        azn1, azn = 1.0, az
    else:
        azn1, azn = az ** (n - 1.0), az**n
    return -gamma * abs(rate) * z * azn1 - beta * rate * azn + a * rate


@numba.njit(cache=True, inline="always", error_model="numpy")
def bouc_wen_parts(dp, xr, xd, y):  # noqa: ANN001, ANN201
    """Bouc-Wen force (2.14)-(2.16) as F = off + slope u: (off N, slope N/V) at the state."""
    off = dp[6] * xd + dp[0] * xr + dp[8] * y + dp[1]  # (2.14) with (2.15)-(2.16) at u = 0
    slope = dp[7] * xd + dp[9] * y  # C0b xdot + alpha_b y
    return off, slope


@numba.njit(cache=True, inline="always", error_model="numpy")
def spencer_parts(dp, xr, xd, yy, z):  # noqa: ANN001, ANN201
    """Spencer (1997) ydot = (P0 + P1 u) / (D0 + D1 u): (P0, P1, D0, D1) at the state, with
    P = alpha z + c0 xdot + k0 (x - y) and D = c0 + c1 (alpha, c0, c1 affine in u)."""
    p0 = dp[7] * z + dp[0] * xd + dp[2] * (xr - yy)
    p1 = dp[8] * z + dp[1] * xd
    return p0, p1, dp[0] + dp[3], dp[1] + dp[4]


@numba.njit(cache=True, inline="always", error_model="numpy")
def damper_rates(kind, dp, xr, xd, v, s0, s1, s2):  # noqa: ANN001, ANN201, PLR0913
    """Damper force F (N) and the rates of its internal states (s0, s1, s2) at relative
    displacement ``xr`` (m), velocity ``xd`` (m/s) and command ``v`` (V): (F, ds0, ds1, ds2)."""
    if kind == 0:  # passive: extra linear damping only
        return dp[0] * xd, 0.0, 0.0, 0.0
    if kind == 1:  # Bingham (2.10) with tanh as the smooth sign
        return dp[0] * math.tanh(xd / dp[3]) + dp[1] * xd + dp[2], 0.0, 0.0, 0.0  # (2.10)
    if kind == 2:  # Dahl (2.11)-(2.12)
        f = dp[0] * xd + (dp[1] + dp[2] * v) * s0  # (2.11)
        return f, dp[3] * (xd - abs(xd) * s0), 0.0, 0.0  # (2.12)
    if kind == 3:  # Bouc-Wen (2.13)-(2.16) + voltage filter; s0 = y, s1 = u
        off, slope = bouc_wen_parts(dp, xr, xd, s0)
        dy = hysteresis_rate(s0, xd, dp[2], dp[3], dp[4], dp[5])  # (2.13), beta*xdot
        return off + slope * s1, dy, -dp[10] * (s1 - v), 0.0  # du/dt = -eta (u - v)
    if kind == 5:  # the designed damper: c xdot + (f1 u + f2 u^2) tanh(xdot / w); s0 = u
        return dp[0] * xd + (dp[1] * s0 + dp[2] * s0 * s0) * math.tanh(xd / dp[3]), -dp[4] * (s0 - v), 0.0, 0.0
    # Spencer et al. (1997) modified Bouc-Wen; s0 = y, s1 = z, s2 = u
    p0, p1, d0, d1 = spencer_parts(dp, xr, xd, s0, s1)
    ydot = (p0 + p1 * s2) / (d0 + d1 * s2)
    dz = hysteresis_rate(s1, xd - ydot, dp[9], dp[10], dp[11], dp[12])
    f = (dp[3] + dp[4] * s2) * ydot + dp[5] * (xr - dp[6])  # F = c1 ydot + k1 (x - x0)
    return f, ydot, dz, -dp[13] * (s2 - v)


@numba.njit(cache=True, inline="always", error_model="numpy")
def command_polynomial(kind, dp, xr, xd, s0, s1):  # noqa: ANN001, ANN201, PLR0913
    """The damper force as a function of its command at the present state:
    F(u) = (n0 + n1 u + n2 u^2) / (d0 + d1 u), returned as (n0, n1, n2, d0, d1).

    u is the filter state (Bouc-Wen, Spencer, designed) or the direct command (Dahl); the models
    without a command give n1 = n2 = d1 = 0. Spencer's F = c1 ydot + k1 (x - x0) is
    multiplied out over D = c0 + c1, so F is rational in u (not affine).
    """
    if kind == 2:  # Dahl (2.11): affine in v
        return dp[0] * xd + dp[1] * s0, dp[2] * s0, 0.0, 1.0, 0.0
    if kind == 3:  # Bouc-Wen (2.14)-(2.16): affine in u
        off, slope = bouc_wen_parts(dp, xr, xd, s0)
        return off, slope, 0.0, 1.0, 0.0
    if kind == 5:  # the designed damper: quadratic in u
        th = math.tanh(xd / dp[3])
        return dp[0] * xd, dp[1] * th, dp[2] * th, 1.0, 0.0
    if kind == 4:
        p0, p1, d0, d1 = spencer_parts(dp, xr, xd, s0, s1)
        kx = dp[5] * (xr - dp[6])
        return dp[3] * p0 + kx * d0, dp[3] * p1 + dp[4] * p0 + kx * d1, dp[4] * p1, d0, d1
    f, _a, _b, _c = damper_rates(kind, dp, xr, xd, 0.0, s0, s1, 0.0)
    return f, 0.0, 0.0, 1.0, 0.0


@numba.njit(cache=True, inline="always", error_model="numpy")
def car_rates(car, kind, dp, zs, vs, zu, vu, s0, s1, s2, r, rdot, uc, v):  # noqa: ANN001, ANN201, PLR0913
    """The quarter car (2.5)-(2.8) at a state given as scalars: zs, zu (m), vs, vu (m/s), the
    damper's internal states s0..s2, road r (m) and rdot (m/s), actuator force ``uc`` (N),
    damper command ``v`` (V). Returns (sprung acceleration m/s^2, unsprung acceleration
    m/s^2, damper force N, ds0/dt, ds1/dt, ds2/dt). The one place the equations are written:
    :func:`derivative`, :func:`rk4_step` and the compiled loop :func:`run` all inline it."""
    ms = car[0]
    mu = car[1]
    ks = car[2]
    kt = car[3]
    cs = car[4]
    ct = car[5]
    xr = zs - zu
    xd = vs - vu
    f, ds0, ds1, ds2 = damper_rates(kind, dp, xr, xd, v, s0, s1, s2)
    spring = ks * xr + cs * xd
    acc_s = (uc - spring - f) / ms  # (2.6) corrected: Uc inside the division by ms
    acc_u = (-uc + spring + f + kt * (r - zu) + ct * (rdot - vu)) / mu  # (2.8)
    return acc_s, acc_u, f, ds0, ds1, ds2


@numba.njit(cache=True, error_model="numpy")
def derivative(x, r, rdot, uc, v, car, kind, dp, out):  # noqa: ANN001, ANN201, PLR0913
    """Write dx/dt into ``out`` and return (sprung acceleration m/s^2, damper force N).

    ``uc`` is the actuator force (N, + pushes the sprung mass up and the unsprung mass
    down), ``v`` the damper command (V), ``kind``/``dp`` the damper model and its vector.
    """
    acc_s, acc_u, f, out[4], out[5], out[6] = car_rates(car, kind, dp, x[0], x[1], x[2], x[3], x[4], x[5], x[6], r,
                                                        rdot, uc, v)
    out[0] = x[1]
    out[1] = acc_s
    out[2] = x[3]
    out[3] = acc_u
    return acc_s, f


@numba.njit(cache=True, inline="always", error_model="numpy")
def rk4_stages(car, kind, dp, dt, rm, rdm, re, rde, uc, v, zs, vs, zu, vu, s0, s1, s2, a1, b1, c1, e1, g1):  # noqa: ANN001, ANN201, PLR0913
    """One classical RK4 step (dt in s) of the state (zs, vs, zu, vu, s0, s1, s2) (m, m/s,
    internal states) from its first stage k1 = (vs, a1, vu, b1, c1, e1, g1) (:func:`car_rates`
    at the step's start, which :func:`run` also records), with the road rm (m), rdm (m/s) at
    the step's middle and re, rde at its end (left limit): the state after the step.

    Stages 2-4 are one loop, so the equations are inlined (and compiled) once here, not three
    times, for the same speed. Each stage is x + c k (c = dt/2, dt/2, dt) and adds to the sum
    k1 + 2 k2 + 2 k3 + k4 in that order: the operations and order of the former array form
    ``x + dt / 6 (k1 + 2 k2 + 2 k3 + k4)``, so the results are the same bits."""
    h = 0.5 * dt
    q0, q1, q2, q3, q4, q5, q6 = vs, a1, vu, b1, c1, e1, g1  # the running weighted sum of k
    p0, p1, p2, p3, p4, p5, p6 = vs, a1, vu, b1, c1, e1, g1  # the last stage's k
    for stage in range(3):
        c = h if stage < 2 else dt
        r, rd = (rm, rdm) if stage < 2 else (re, rde)
        vs_t, vu_t = vs + c * p1, vu + c * p3
        a, b, _f, d0, d1, d2 = car_rates(car, kind, dp, zs + c * p0, vs_t, zu + c * p2, vu_t, s0 + c * p4, s1 + c * p5,
                                         s2 + c * p6, r, rd, uc, v)
        p0, p1, p2, p3, p4, p5, p6 = vs_t, a, vu_t, b, d0, d1, d2
        if stage < 2:
            q0, q1, q2, q3 = q0 + 2.0 * p0, q1 + 2.0 * p1, q2 + 2.0 * p2, q3 + 2.0 * p3
            q4, q5, q6 = q4 + 2.0 * p4, q5 + 2.0 * p5, q6 + 2.0 * p6
        else:
            q0, q1, q2, q3, q4, q5, q6 = q0 + p0, q1 + p1, q2 + p2, q3 + p3, q4 + p4, q5 + p5, q6 + p6
    w = dt / 6.0
    return zs + w * q0, vs + w * q1, zu + w * q2, vu + w * q3, s0 + w * q4, s1 + w * q5, s2 + w * q6


@numba.njit(cache=True, error_model="numpy")
def rk4_step(x, r3, rd3, uc, v, car, kind, dp, dt):  # noqa: ANN001, ANN201, PLR0913
    """One classical RK4 step (dt in s) of the state ``x`` in place; r3/rd3 = road (m, m/s) at
    (start, middle, end-of-step left limit), ``uc`` the actuator force (N), ``v`` the damper
    command (V), held over the step."""
    a1, b1, _f, c1, e1, g1 = car_rates(car, kind, dp, x[0], x[1], x[2], x[3], x[4], x[5], x[6], r3[0], rd3[0], uc, v)
    x[0], x[1], x[2], x[3], x[4], x[5], x[6] = rk4_stages(car, kind, dp, dt, r3[1], rd3[1], r3[2], rd3[2], uc, v, x[0],
                                                          x[1], x[2], x[3], x[4], x[5], x[6], a1, b1, c1, e1, g1)


@numba.njit(cache=True, inline="always", error_model="numpy")
def _smallest_root(a2, a1, a0, hi):  # noqa: ANN001, ANN201
    """Smallest root of a2 u^2 + a1 u + a0 in [0, hi], or -1 if none (numerically stable)."""
    scale = abs(a1) + abs(a0) + abs(a2) * hi
    if abs(a2) * hi <= 1e-14 * scale:  # linear
        if a1 == 0.0:
            return -1.0
        u = -a0 / a1
        return u if 0.0 <= u <= hi else -1.0
    disc = a1 * a1 - 4.0 * a2 * a0
    if disc < 0.0:
        return -1.0
    q = -0.5 * (a1 + math.copysign(math.sqrt(disc), a1))
    r1 = q / a2
    r2 = a0 / q if q != 0.0 else r1
    lo_root, hi_root = min(r1, r2), max(r1, r2)
    if 0.0 <= lo_root <= hi:
        return lo_root
    if 0.0 <= hi_root <= hi:
        return hi_root
    return -1.0


@numba.njit(cache=True, inline="always", error_model="numpy")
def _rational(n0, n1, n2, d0, d1, u):  # noqa: ANN001, ANN201, PLR0913
    return (n0 + n1 * u + n2 * u * u) / (d0 + d1 * u)


@numba.njit(cache=True, error_model="numpy")
def mr_command(wanted, x, kind, dp, v_max, force_cap):  # noqa: ANN001, ANN201
    """Inverse damper model: the command (V) giving the force increment ``wanted`` (N, damper
    sign) at the state ``x``; returns (command V, increment delivered N, status, the 0 V force N).

    F(u) = N(u) / D(u) at the present state (:func:`command_polynomial`). Only a dissipative
    increment (wanted * xdot > 0) is commanded, limited so that |F| stays within
    ``force_cap``; the command is the smallest u in [0, v_max] with F(u) - F(0) = that
    increment (a quadratic), or, if none reaches it, the u in [0, v_max] (an end or the one
    interior extremum of F) whose increment comes closest with the right sign.
    """
    xd = x[1] - x[3]
    n0, n1, n2, d0, d1 = command_polynomial(kind, dp, x[0] - x[2], xd, x[4], x[5])
    off = n0 / d0
    if wanted == 0.0:
        return 0.0, 0.0, DELIVERED, off
    if wanted * xd <= 0.0:
        return 0.0, 0.0, REFUSED, off
    s = 1.0 if xd > 0.0 else -1.0
    target = min(abs(wanted), max(0.0, force_cap - abs(off)))
    status = DELIVERED if target == abs(wanted) else LIMITED
    if target <= 0.0:
        return 0.0, 0.0, LIMITED, off
    goal = off + s * target
    u = _smallest_root(n2, n1 - goal * d1, n0 - goal * d0, v_max)
    if u < 0.0:
        status = LIMITED
        best_u, best_h = 0.0, 0.0
        h = s * (_rational(n0, n1, n2, d0, d1, v_max) - off)
        if h > best_h:
            best_u, best_h = v_max, h
        # interior extremum: N' D - N D' = n2 d1 u^2 + 2 n2 d0 u + n1 d0 - n0 d1 = 0
        e = _smallest_root(n2 * d1, 2.0 * n2 * d0, n1 * d0 - n0 * d1, v_max)
        if e > 0.0:
            h = s * (_rational(n0, n1, n2, d0, d1, e) - off)
            if h > best_h:
                best_u, best_h = e, h
        u = best_u
    return u, _rational(n0, n1, n2, d0, d1, u) - off, status, off


@numba.njit(cache=True, error_model="numpy")
def control(ck, cp, kind, dp, x, r, t, t_prev, pid):  # noqa: ANN001, ANN201, PLR0913
    """One controller sample at time t (s) with reference r (m): (U_c N, command V, demand N,
    current A, increment N, commanded damper force N, status). ``pid`` = [integral of the
    error (m s), last error (m)] of the PID, or [low-passed zdot_s (m/s), unused] of the
    band-limited skyhook, updated; ``t_prev`` < 0 on the first sample."""
    if ck == 0:
        return 0.0, cp[P_OWN_COMMAND], 0.0, 0.0, 0.0, 0.0, DELIVERED
    if ck == 4 or ck == 6:  # on-off: full current when the damper force helps, else 0 A
        xd = x[1] - x[3]
        on = x[1] * xd > 0.0 if ck == 4 else x[3] * xd < 0.0
        wanted = math.copysign(cp[P_FORCE_CAP], xd) if on else 0.0
        volts, inc, status, off = mr_command(wanted, x, kind, dp, cp[P_VMAX], cp[P_FORCE_CAP])
        return 0.0, volts, math.nan, volts / cp[P_VOLTS_PER_AMP], inc, off + inc, status
    if ck == 1 or ck == 2:  # PID (5.1) on e = r - z_s, D on the measured zdot_s
        error = r - x[0]
        if t_prev >= 0.0:
            pid[0] += pid[1] * (t - t_prev)
        pid[1] = error
        demand = cp[P_KP] * error + cp[P_KI] * pid[0] - cp[P_KD] * x[1]
        if ck == 1:
            return demand, cp[P_OWN_COMMAND], demand, 0.0, -demand, demand, DELIVERED
    elif ck == 3:
        demand = -cp[P_SKY] * x[1]  # a damper to the sky on the body
    elif ck == 8:  # the same on zdot_s through a first-order low-pass, held between samples
        if t_prev < 0.0:
            pid[0] = x[1]
        else:
            pid[0] += (1.0 - math.exp(-cp[P_SKY_CORNER] * (t - t_prev))) * (x[1] - pid[0])
        demand = -cp[P_SKY] * pid[0]
    elif ck == 5:
        demand = cp[P_GROUND] * x[3]  # -U_c on the wheel: a damper to the ground
    else:  # LQR: U_c = -K [z_s - r, zdot_s, z_u - r, zdot_u, d0]
        g = cp[P_LQR:P_LQR + 5]
        demand = -(g[0] * (x[0] - r) + g[1] * x[1] + g[2] * (x[2] - r) + g[3] * x[3] + g[4] * x[4])
    volts, inc, status, off = mr_command(-demand, x, kind, dp, cp[P_VMAX], cp[P_FORCE_CAP])
    return 0.0, volts, demand, volts / cp[P_VOLTS_PER_AMP], inc, off + inc, status


@numba.njit(cache=True, error_model="numpy")
def run(x, car, kind, dp, ck, cp, rr, rrd, dr, ref, impulsive, dt, rec_every, chans, out):  # noqa: ANN001, ANN201, PLR0913
    """Integrate one variant from state ``x`` over the sampled road; record into ``out``.

    rr/rrd: (3, n_steps) road elevation (m) and rate (m/s) at each step's start, middle and
    end (left limit); dr: (n_steps,) jump of r at each step's start; a jump carries the
    ct dr impulse when ``impulsive``; ref: (n_steps + 1,) the controller's reference r (m) at
    each grid point. Channels ``chans`` (indices of :data:`CHANNELS`) are written every
    ``rec_every`` steps into ``out`` (n_chans, n_rec); ``x`` ends at the final state.

    The state lives in scalars (registers) between steps; the first RK4 stage is also the recorded
    derivative at the step's start; the open loop (``ck`` 0) calls no controller.
    """
    n_steps = rr.shape[1]
    zs, vs, zu, vu, s0, s1, s2 = x[0], x[1], x[2], x[3], x[4], x[5], x[6]
    state = np.empty(STATE_SIZE)  # the state as an array, for the controller
    pid = np.zeros(2)
    # what ck 0 gives
    uc, v, demand, current, inc, total, status = 0.0, cp[P_OWN_COMMAND], 0.0, 0.0, 0.0, 0.0, DELIVERED
    rec = 0
    wait = 0  # steps to the next record
    for k in range(n_steps + 1):
        if k < n_steps and dr[k] != 0.0 and impulsive:
            vu += car[5] * dr[k] / car[1]  # mu dvu = ct dr: the step's ct dr/dt impulse
        col = k if k < n_steps else n_steps - 1
        row = 0 if k < n_steps else 2
        if ck != 0:
            state[0], state[1], state[2], state[3], state[4], state[5], state[6] = zs, vs, zu, vu, s0, s1, s2
            uc, v, demand, current, inc, total, status = control(ck, cp, kind, dp, state, ref[k], k * dt,
                                                                 (k - 1) * dt, pid)
        a1, b1, f, c1, e1, g1 = car_rates(car, kind, dp, zs, vs, zu, vu, s0, s1, s2, rr[row, col], rrd[row, col], uc, v)
        if wait == 0:
            values = (zs, vs, zu, vu, s0, s1, s2, a1, f, uc, v, current, inc, total, demand, float(status))  # CHANNELS
            for c in range(chans.size):
                out[c, rec] = values[chans[c]]
            rec += 1
            wait = rec_every
        wait -= 1
        if k == n_steps:
            break
        zs, vs, zu, vu, s0, s1, s2 = rk4_stages(car, kind, dp, dt, rr[1, k], rrd[1, k], rr[2, k], rrd[2, k], uc, v, zs,
                                                vs, zu, vu, s0, s1, s2, a1, b1, c1, e1, g1)
    x[0], x[1], x[2], x[3], x[4], x[5], x[6] = zs, vs, zu, vu, s0, s1, s2


@numba.njit(cache=True, parallel=True, error_model="numpy")
def batch(x0, cars, kind, dps, ck, cps, road_index, rr, rrd, dr, ref, impulsive, dt, rec_every, chans, out, final):  # noqa: ANN001, ANN201, PLR0913
    """Integrate every variant j (rows of x0, cars, dps, cps) over the road road_index[j].

    x0: (n_var, STATE_SIZE) initial states; cars: (n_var, CAR_SIZE) car vectors; ``kind``:
    every variant's damper kind, dps: (n_var, its vector size); ck: the controller code
    (:data:`CONTROLLER_CODES`), cps: (n_var, CONTROLLER_SIZE); rr/rrd: (n_roads, 3, n_steps)
    m and m/s; dr: (n_roads, n_steps) m; ref: (n_roads, n_steps + 1) m; impulsive: (n_roads,);
    dt: the step (s). Writes channels ``chans`` every ``rec_every`` steps into out (n_var,
    n_chans, n_rec) and each variant's state at the end of its run into final (n_var,
    STATE_SIZE): a row the caller filled with NaN stays NaN for a run that did not finish.
    """
    n_var = x0.shape[0]
    for j in numba.prange(n_var):
        x = x0[j].copy()
        ri = road_index[j]
        run(x, cars[j], kind, dps[j], ck, cps[j], rr[ri], rrd[ri], dr[ri], ref[ri], impulsive[ri], dt, rec_every, chans,
            out[j])
        final[j, :] = x


@numba.njit(cache=True, error_model="numpy")
def outputs(states, r, rdot, uc, v, car, kind, dp):  # noqa: ANN001, ANN201
    """Sprung acceleration and damper force for each row of ``states`` (n, STATE_SIZE)."""
    n = states.shape[0]
    acc = np.empty(n)
    force = np.empty(n)
    tmp = np.empty(STATE_SIZE)
    for i in range(n):
        a, f = derivative(states[i], r[i], rdot[i], uc[i], v[i], car, kind, dp, tmp)
        acc[i] = a
        force[i] = f
    return acc, force


@numba.njit(cache=True, error_model="numpy")
def piston_rk4(kind, dp, s, xs, vs, cmd, dt, every, force, states):  # noqa: ANN001, ANN201, PLR0913
    """Damper driven by a prescribed displacement: RK4 of its internal states ``s`` (3,).

    ``xs``/``vs``: x (m) and xdot (m/s) on the half-step grid (2 n + 1 points, step dt/2);
    ``cmd``: command (V) held over each step (n + 1 values). Every ``every`` steps the
    force (N) and the states are written to ``force[i]`` and ``states[i]``.
    """
    n = cmd.size - 1
    h = 0.5 * dt
    for step in range(n + 1):
        v = cmd[step]
        i0 = 2 * step
        if step % every == 0:
            f, _a, _b, _c = damper_rates(kind, dp, xs[i0], vs[i0], v, s[0], s[1], s[2])
            force[step // every] = f
            states[step // every, :] = s
        if step == n:
            break
        _f, a0, a1, a2 = damper_rates(kind, dp, xs[i0], vs[i0], v, s[0], s[1], s[2])
        _f, b0, b1, b2 = damper_rates(kind, dp, xs[i0 + 1], vs[i0 + 1], v, s[0] + h * a0, s[1] + h * a1, s[2] + h * a2)
        _f, c0, c1, c2 = damper_rates(kind, dp, xs[i0 + 1], vs[i0 + 1], v, s[0] + h * b0, s[1] + h * b1, s[2] + h * b2)
        _f, d0, d1, d2 = damper_rates(
            kind, dp, xs[i0 + 2], vs[i0 + 2], v, s[0] + dt * c0, s[1] + dt * c1, s[2] + dt * c2
        )
        s[0] += dt / 6.0 * (a0 + 2.0 * b0 + 2.0 * c0 + d0)
        s[1] += dt / 6.0 * (a1 + 2.0 * b1 + 2.0 * c1 + d1)
        s[2] += dt / 6.0 * (a2 + 2.0 * b2 + 2.0 * c2 + d2)
