"""The damper alone, driven by a prescribed piston displacement x(t): force-velocity and
force-displacement loops of any damper model (thesis figures 2.4-2.9; Spencer et al. 1997).

:func:`drive` integrates the damper's internal states (the Dahl state, the Bouc-Wen
hysteresis and command filter, Spencer's y, z and filter) by RK4 in the compiled kernel
(:func:`mrdamper.solvers.integrators.piston_rk4`) on a fixed step, with x and xdot given
exactly on the half-step grid; :func:`sine_drive` is the usual x = A sin(2 pi f t).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from mrdamper.solvers import integrators
from mrdamper.solvers.checks import count, non_negative, positive
from mrdamper.solvers.dampers import Damper


@dataclass(frozen=True)
class PistonResponse:
    """t (s), x (m), xdot (m/s), force F (N) and the internal states (named by the damper's
    ``internal_names``, their units) on the output grid."""

    t: np.ndarray
    x: np.ndarray
    velocity: np.ndarray
    force: np.ndarray
    internal: dict[str, np.ndarray]


def drive(damper: Damper, displacement, velocity, *, duration_s: float, dt_s: float | None = None,  # noqa: ANN001
          command_v: float | None = None, record_every: int = 1) -> PistonResponse:
    """Drive ``damper`` with x(t) = ``displacement(t)`` (m) and xdot(t) = ``velocity(t)`` (m/s),
    two vectorised callables, for ``duration_s`` (s) at the step ``dt_s`` (s; default the
    damper's recommended step) under the constant command ``command_v`` (V; default the
    damper's own). Every ``record_every``-th step is returned."""
    positive("duration_s", duration_s)
    dt = positive("dt_s", damper.recommended_dt_s if dt_s is None else dt_s)
    every = count("record_every", record_every) or 1
    steps = int(round(duration_s / dt))
    half = np.arange(2 * steps + 1) * (0.5 * dt)
    xs = np.asarray(displacement(half), dtype=float) * np.ones_like(half)
    vs = np.asarray(velocity(half), dtype=float) * np.ones_like(half)
    v = damper.command_v if command_v is None else non_negative("command_v", command_v)
    states = np.zeros(3)
    states[: len(damper.internal_names)] = damper.initial_internal()
    kept = steps // every + 1
    force, recorded = np.zeros(kept), np.zeros((kept, 3))
    integrators.piston_rk4(damper.kind, damper.vector(), states, xs, vs, np.full(steps + 1, float(v)), dt, every,
                           force, recorded)
    grid = slice(0, 2 * steps + 1, 2 * every)
    names = damper.internal_names
    return PistonResponse(t=half[grid], x=xs[grid], velocity=vs[grid], force=force,
                          internal={name: recorded[:, i] for i, name in enumerate(names)})


def sine_drive(damper: Damper, amplitude_m: float, frequency_hz: float, *, cycles: float = 3.0,
               dt_s: float | None = None, command_v: float | None = None, record_every: int = 1) -> PistonResponse:
    """x = A sin(2 pi f t) (A in m, f in Hz) for ``cycles`` periods; see :func:`drive`."""
    positive("amplitude_m", amplitude_m)
    omega = 2.0 * math.pi * positive("frequency_hz", frequency_hz)
    return drive(damper, lambda t: amplitude_m * np.sin(omega * t), lambda t: amplitude_m * omega * np.cos(omega * t),
                 duration_s=positive("cycles", cycles) / frequency_hz, dt_s=dt_s, command_v=command_v,
                 record_every=record_every)


def last_cycle(response: PistonResponse, frequency_hz: float) -> PistonResponse:
    """The samples of the last full period 1/f (s) of a periodic drive: one closed loop."""
    start = response.t[-1] - 1.0 / positive("frequency_hz", frequency_hz)
    keep = response.t >= start - 1e-12
    return PistonResponse(response.t[keep], response.x[keep], response.velocity[keep], response.force[keep],
                          {name: values[keep] for name, values in response.internal.items()})
