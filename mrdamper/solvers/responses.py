"""What a quarter-car simulation returns: the time series of one run (:class:`Response`), the
recorded channels of a batch (:class:`BatchResponse`), and the controller protocol the runs call.

Units are SI throughout; see :mod:`mrdamper.solvers.quarter_car` for the equations and the state.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Protocol

import numpy as np

from mrdamper.errors import ParameterError
from mrdamper.solvers import integrators as _k
from mrdamper.solvers.car import QuarterCarParams
from mrdamper.solvers.closed_loop_kernel import require_finite
from mrdamper.solvers.dampers import _Damper
from mrdamper.solvers.roads import Road


class Controller(Protocol):
    """A closed-loop controller: called once per fixed step (zero-order hold)."""

    def reset(self) -> None:
        """Return to the initial state (the simulation calls it before every run)."""
        ...

    def __call__(self, t: float, state: np.ndarray) -> tuple[float, float]:
        """(actuator force Uc in N, damper command v in V) at time t (s) for the state."""
        ...


@dataclass(frozen=True)
class Response:
    """Time series of one simulation (all numpy arrays on the grid ``t``, s).

    zs, zu (m), vs, vu (m/s), sprung_accel (m/s^2), damper_force (N, + resists extension),
    actuator_force Uc (N), road r (m), road_rate (regular part of dr/dt, m/s; a jump's
    impulse is not in it), suspension_travel zs - zu (m), tire_deflection zu - r (m),
    internal: the damper's internal states by name, damper_command v (V).
    """

    t: np.ndarray
    zs: np.ndarray
    vs: np.ndarray
    zu: np.ndarray
    vu: np.ndarray
    sprung_accel: np.ndarray
    damper_force: np.ndarray
    actuator_force: np.ndarray
    road: np.ndarray
    road_rate: np.ndarray
    suspension_travel: np.ndarray
    tire_deflection: np.ndarray
    internal: dict[str, np.ndarray]
    damper_command: np.ndarray

    @property
    def relative_velocity(self) -> np.ndarray:
        """vs - vu (m/s), the damper's velocity."""
        return self.vs - self.vu


@dataclass(frozen=True)
class BatchResponse:
    """Recorded channels of a batch: ``signals[name]`` has shape (n_variants, t.size)."""

    t: np.ndarray
    signals: dict[str, np.ndarray]

    def __getitem__(self, name: str) -> np.ndarray:
        if name == "suspension_travel":
            return self.signals["zs"] - self.signals["zu"]
        if name not in self.signals:
            raise ParameterError(f"not recorded; recorded: {', '.join(self.signals)}", element=name)
        return self.signals[name]


def build_response(
    t: np.ndarray,
    states: np.ndarray,
    car: QuarterCarParams,
    damper: _Damper,
    road: Road,
    uc: np.ndarray,
    v: np.ndarray,
    sampled: tuple[np.ndarray, np.ndarray, np.ndarray],
    accel: np.ndarray | None = None,
    force: np.ndarray | None = None,
) -> Response:
    """The Response of a run on the grid ``t`` (s) from its states (n + 1, 4 + the damper's internal
    states or more), actuator force ``uc`` (N) and command ``v`` (V) at each grid point, and the
    road's samples (:func:`~mrdamper.solvers.roads.sample_steps`); the acceleration (m/s^2) and
    damper force (N) are computed from the states unless given. SolverError on a non-finite state."""
    rr, rrd, _ = sampled
    r = np.append(rr[0], rr[2, -1])
    rd = np.append(rrd[0], rrd[2, -1])
    if accel is None or force is None:
        accel, force = _k.outputs(states, r, rd, uc, v, car.vector(), damper.kind, damper.vector())
    require_finite(states)
    internal = {name: states[:, 4 + i].copy() for i, name in enumerate(damper.internal_names)}
    zs, vs, zu, vu = (states[:, i].copy() for i in range(4))
    return Response(
        t=t,
        zs=zs,
        vs=vs,
        zu=zu,
        vu=vu,
        sprung_accel=np.asarray(accel),
        damper_force=np.asarray(force),
        actuator_force=uc,
        road=r,
        road_rate=rd,
        suspension_travel=zs - zu,
        tire_deflection=zu - r,
        internal=internal,
        damper_command=v,
    )


__all__ = ["BatchResponse", "Controller", "Response", "build_response"]
