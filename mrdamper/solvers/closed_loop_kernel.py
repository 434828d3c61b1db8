"""Driving the compiled loop of :mod:`mrdamper.solvers.integrators`: the open loop and every
compiled controller run in one fixed-step RK4 kernel, batched with ``prange``.

A controller runs inside the kernel when it has a compiled form (:class:`CompiledController`):
``compiled(road)`` gives its kernel name (a key of ``integrators.CONTROLLER_CODES``) and its
controller vector (``integrators.CONTROLLER_SIZE`` floats, indices ``P_*``), or None when it
cannot run compiled on that road (a PID whose reference is another road); ``receive`` hands
it the kernel's recorded channels (what it commanded at each step). The controller is then
sampled once per step at the step's start (zero-order hold), as the per-step Python path of
:func:`mrdamper.solvers.quarter_car.simulate` calls it, its reference.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from typing import Protocol, runtime_checkable

import numpy as np

from mrdamper.errors import ParameterError, SolverError
from mrdamper.solvers import integrators as _k
from mrdamper.solvers.dampers import _Damper
from mrdamper.solvers.roads import Road, sample_steps
from mrdamper.solvers.roads.sampling import elevation_on_grid

# the channels a controller's ``receive`` gets (see integrators.CHANNELS for their units)
COMMAND_CHANNELS = ("vs", "vu", "damper_command", "current", "force_increment", "commanded_force", "demand",
                    "actuator_status")


@runtime_checkable
class CompiledController(Protocol):
    """A controller whose law the compiled kernel runs (module docstring)."""

    def compiled(self, road: Road) -> tuple[str, np.ndarray] | None:
        """(kernel controller name, controller vector) on ``road``, or None."""
        ...

    def receive(self, t: np.ndarray, channels: Mapping[str, np.ndarray]) -> None:
        """The kernel's :data:`COMMAND_CHANNELS` on the grid ``t`` (s) of one run."""
        ...


def compiled_law(controller: object, road: Road) -> tuple[str, np.ndarray] | None:
    """``controller.compiled(road)`` for a :class:`CompiledController`, else None."""
    if not isinstance(controller, CompiledController):
        return None
    law = controller.compiled(road)
    if law is None:
        return None
    name, vector = law
    if name not in _k.CONTROLLER_CODES or np.shape(vector) != (_k.CONTROLLER_SIZE,):
        raise ParameterError(f"not a compiled controller form: {name!r}", element=type(controller).__name__)
    return name, np.asarray(vector, dtype=float)


def initial_state(damper: _Damper) -> np.ndarray:
    """The kernel state at rest: zeros and the damper's initial internal states."""
    x = np.zeros(_k.STATE_SIZE)
    init = damper.initial_internal()
    x[4 : 4 + init.size] = init
    return x


def open_loop_vector(damper: _Damper) -> np.ndarray:
    """The kernel's controller vector of the open loop: no force, the damper's own command."""
    cp = np.zeros(_k.CONTROLLER_SIZE)
    cp[_k.P_OWN_COMMAND] = damper.command_v
    return cp


def channel_indices(record: Sequence[str], damper: _Damper) -> list[int]:
    """Kernel channel indices of the names in ``record`` (:data:`integrators.CHANNELS`,
    with the damper's internal names for d0..d2)."""
    names = list(_k.CHANNELS)
    for i, internal in enumerate(damper.internal_names):
        names[4 + i] = internal
    chans = []
    for name in record:
        if name in names:
            chans.append(names.index(name))
        elif name in _k.CHANNELS:
            chans.append(_k.CHANNELS.index(name))
        else:
            raise ParameterError(f"unknown channel; choose from {', '.join(names)}", element=name)
    return chans


@dataclass(frozen=True)
class SampledRoads:
    """The distinct roads of a batch sampled once each: ``road_index[j]`` is variant j's road;
    rr/rrd (n_roads, 3, n_steps) m and m/s, dr (n_roads, n_steps) m, ref (n_roads,
    n_steps + 1) the controllers' reference r in m at the grid points (zeros when no
    controller reads it), impulsive (n_roads,)."""

    road_index: np.ndarray
    rr: np.ndarray
    rrd: np.ndarray
    dr: np.ndarray
    ref: np.ndarray
    impulsive: np.ndarray

    @staticmethod
    def of(
        road_list: Sequence[Road], n_steps: int, dt_s: float, *, reference: bool = False,
        sampled: tuple[np.ndarray, np.ndarray, np.ndarray] | None = None,
    ) -> SampledRoads:
        """Sample each distinct road object of ``road_list`` (one per variant) once, with the
        grid reference when ``reference``; ``sampled`` gives the samples already taken of a
        single road."""
        unique: dict[int, int] = {}
        taken = []
        road_index = np.empty(len(road_list), dtype=np.int64)
        for j, road in enumerate(road_list):
            if id(road) not in unique:
                unique[id(road)] = len(taken)
                samples = sampled if sampled is not None else sample_steps(road, n_steps, dt_s)
                ref = elevation_on_grid(road, n_steps + 1, dt_s) if reference else np.zeros(n_steps + 1)
                taken.append((*samples, ref, road.impulsive))
            road_index[j] = unique[id(road)]
        return SampledRoads(road_index, *(np.stack([t[i] for t in taken]) for i in range(4)),
                            np.array([t[4] for t in taken], dtype=np.bool_))


def run_kernel(
    cars: np.ndarray, damper_list: Sequence[_Damper], cps: np.ndarray, controller: str,
    roads: SampledRoads, dt_s: float, record_every: int, chans: Sequence[int],
) -> np.ndarray:
    """Run the compiled loop for every variant (rows of ``cars`` and ``cps``, one damper
    each, all of one model; ``controller`` a key of ``integrators.CONTROLLER_CODES``) and
    return the recorded channels (n_var, n_chans, n_rec). SolverError when a variant's state
    at the end of its run is not finite (it diverged, or its run did not finish), whatever
    channels are recorded."""
    n_steps = roads.rr.shape[2]
    if not len(damper_list) == cars.shape[0] == cps.shape[0] == roads.road_index.size:  # the kernel indexes them all
        raise ParameterError(f"variant counts differ: {len(damper_list)} dampers, {cars.shape[0]} cars, "
                             f"{cps.shape[0]} controllers, {roads.road_index.size} roads", element="batch")
    x0 = np.stack([initial_state(d) for d in damper_list])
    dps = np.stack([d.vector() for d in damper_list])
    out = np.empty((len(damper_list), len(chans), n_steps // record_every + 1))
    final = np.full(x0.shape, np.nan)  # each run writes its last state: NaN left means it did not finish
    _k.batch(
        x0, cars, damper_list[0].kind, dps, _k.CONTROLLER_CODES[controller], cps, roads.road_index, roads.rr,
        roads.rrd, roads.dr, roads.ref, roads.impulsive, dt_s, record_every, np.array(chans, dtype=np.int64), out,
        final,
    )
    require_finite(final)
    return out


def require_finite(*arrays: np.ndarray) -> None:
    """SolverError naming ``dt_s`` unless every value of ``arrays`` (a run's states or recorded
    channels) is finite: the run diverged, most often because its step is too long for the car."""
    if not all(np.all(np.isfinite(a)) for a in arrays):
        raise SolverError("the simulation produced a non-finite state; reduce dt_s", element="dt_s")


def needs_reference(controller: str) -> bool:
    """Whether the kernel controller reads the road reference r (PID and LQR)."""
    return controller in ("pid", "pid-mr", "lqr")


def actuator_vector(v_max: float, volts_per_amp: float, force_cap_n: float) -> np.ndarray:
    """A controller vector with the MR actuator's entries: largest command (V), volts per amp
    (V/A) and the cap on the total damper force (N); the law's entries are set by the caller."""
    cp = np.zeros(_k.CONTROLLER_SIZE)
    cp[_k.P_VMAX] = v_max
    cp[_k.P_VOLTS_PER_AMP] = volts_per_amp
    cp[_k.P_FORCE_CAP] = force_cap_n
    return cp
