"""Quarter-car simulation, thesis (2.1)-(2.8), with any damper model, road and controller.

Equations (SI), with x = zs - zu the suspension travel and F the damper force of
:mod:`mrdamper.solvers.dampers` (positive resisting extension)::

    ms zs'' = Uc - cs (zs' - zu') - ks (zs - zu) - F                          (2.5)/(2.6)
    mu zu'' = -Uc + cs (zs' - zu') + ks (zs - zu) + F + kt (r - zu) + ct (r' - zu')   (2.7)/(2.8)

(2.6) prints Uc outside the division by ms; we use (Uc - cs(..) - ks(..))/ms. Uc is the
*actuator* force of a controller: positive pushes the sprung mass up and the unsprung mass
down. Coordinates are deviations from static equilibrium (gravity cancels).

State vector order: :data:`STATE_ORDER` = ``("zs", "vs", "zu", "vu")`` followed by the
damper's ``internal_names`` (Dahl: ``dahl_w``; Bouc-Wen: ``bouc_wen_y, filter_u``; Spencer:
``spencer_y, spencer_z, filter_u``). A controller receives exactly that vector.

Integrators:

- ``method="rk4"``: fixed-step classical RK4, compiled with numba (:func:`simulate_batch`
  runs many variants in parallel); a controller with a compiled form (the controllers of
  :mod:`mrdamper.solvers.semi_active`, see :mod:`mrdamper.solvers.closed_loop_kernel`) runs
  inside the kernel, any other is called from a Python loop of compiled steps.
- ``method="rk4-python"``: the same RK4 with the controller always called from Python once
  per step: the reference of the compiled controllers.
- ``method="reference"``: scipy ``solve_ivp`` (DOP853, Radau for Spencer; rtol 1e-10, atol 1e-12) integrated
  piecewise between the road's breakpoints (and, with a controller, step by step with the
  same zero-order hold). The tests bound the fast integrator's error with it.

Road jumps (step, uniform, mixed) land on the time grid (``dt_s`` must divide them); an
"impulse" jump adds dvu = ct dr / mu to the unsprung velocity at that instant
(see :mod:`mrdamper.solvers.roads`).
"""

from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np

from mrdamper.errors import ParameterError, SolverError
from mrdamper.solvers import integrators as _k
from mrdamper.solvers.car import (
    CS_IDENTIFIED_NS_PER_M,
    CS_TABLE_2_1_NS_PER_M,
    QuarterCarParams,
)
from mrdamper.solvers.closed_loop_kernel import (
    COMMAND_CHANNELS,
    SampledRoads,
    channel_indices,
    compiled_law,
    initial_state,
    needs_reference,
    open_loop_vector,
    require_finite,
    run_kernel,
)
from mrdamper.solvers.dampers import KIND_SPENCER, Damper, PassiveDamper, _Damper
from mrdamper.solvers.responses import BatchResponse, Controller, Response, build_response
from mrdamper.solvers.roads import Road, sample_steps

STATE_ORDER = ("zs", "vs", "zu", "vu")


def _check_damper(damper: object) -> _Damper:
    if not isinstance(damper, _Damper):
        raise ParameterError(f"not a damper model: {type(damper).__name__}", element="damper")
    return damper


def _time_grid(duration_s: float, dt_s: float) -> tuple[int, float]:
    for name, value in (("duration_s", duration_s), ("dt_s", dt_s)):
        if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value):
            raise ParameterError(f"must be a finite number, got {value!r}", element=name)
        if value <= 0.0:
            raise ParameterError(f"must be positive, got {value!r}", element=name)
    if dt_s > duration_s:
        raise ParameterError(f"must not exceed duration_s ({duration_s} s)", element="dt_s")
    n = int(math.ceil(duration_s / dt_s - 1e-9))
    return n, float(dt_s)


def sample_road(road: Road, n_steps: int, dt_s: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Road elevation and rate at each step's (start, middle, end-of-step left limit), shape
    (3, n_steps), and the jump of r at each step's start, shape (n_steps,): sampled once per
    road and grid, shared (see :func:`mrdamper.solvers.roads.sample_steps`)."""
    return sample_steps(road, n_steps, dt_s)


def simulate(
    car: QuarterCarParams,
    damper: Damper,
    road: Road,
    *,
    duration_s: float,
    dt_s: float | None = None,
    controller: Controller | None = None,
    method: str = "rk4",
) -> Response:
    """Simulate the quarter car from rest at equilibrium over ``duration_s`` seconds.

    ``dt_s`` (s) is the fixed step of "rk4" and the output grid of "reference"; default: the
    damper's ``recommended_dt_s`` (1 ms; Bingham 0.5 ms; Spencer 2 us). ``controller`` (see
    :class:`Controller`) is sampled once per step; without it Uc = 0 and v is the damper's
    own ``voltage_v``. ``method``: "rk4" (a controller with a compiled form on this road runs
    inside the compiled kernel, any other is called from Python once per step),
    "rk4-python" (always the per-step Python call: the compiled controllers' reference) or
    "reference".
    """
    if not isinstance(car, QuarterCarParams):
        raise ParameterError(f"not QuarterCarParams: {type(car).__name__}", element="car")
    damper = _check_damper(damper)
    n, dt = _time_grid(duration_s, damper.recommended_dt_s if dt_s is None else dt_s)
    if method in ("rk4", "rk4-python"):
        if controller is None:
            law: tuple[str, np.ndarray] | None = ("none", open_loop_vector(damper))
        else:
            law = compiled_law(controller, road) if method == "rk4" else None
        if law is None:
            return _closed_loop_rk4(car, damper, road, n, dt, controller)  # type: ignore[arg-type]
        return _compiled_run(car, damper, road, n, dt, law, controller)
    if method == "reference":
        return _reference(car, damper, road, n, dt, controller)
    raise ParameterError("must be 'rk4', 'rk4-python' or 'reference'", element="method")


def _compiled_run(
    car: QuarterCarParams, damper: _Damper, road: Road, n: int, dt: float, law: tuple[str, np.ndarray],
    controller: Controller | None,
) -> Response:
    """The whole run in the compiled kernel; a compiled controller receives its channels."""
    (response, ch), = _kernel_responses([car], [damper], road, n, dt, law[0], law[1][None, :],
                                        commands=controller is not None)
    if controller is not None:
        _deliver(controller, response, ch)
    return response


def _deliver(controller: Controller, response: Response, channels: dict[str, np.ndarray]) -> None:
    """Hand a compiled controller what the kernel recorded of its run (its record starts afresh)."""
    controller.reset()
    controller.receive(response.t, {c: channels[c].copy() for c in COMMAND_CHANNELS})  # type: ignore[attr-defined]


def simulate_controlled(
    cars: Sequence[QuarterCarParams], controllers: Sequence[Controller], road: Road, *, duration_s: float,
    dt_s: float | None = None,
) -> list[Response]:
    """:func:`simulate` ("rk4") of each car with its controller and the controller's ``.damper``
    on one road, in one call of the compiled kernel with the road sampled once: the same
    Responses and controller records, bit for bit. Every controller must have a compiled form on
    ``road`` and all the same law (one controller class, e.g. the same name of
    :func:`~mrdamper.solvers.semi_active.build_controller`); the dampers must be of one model;
    ``dt_s`` defaults to the first damper's ``recommended_dt_s``."""
    cars, controllers = list(cars), list(controllers)
    if not cars or len(cars) != len(controllers):
        raise ParameterError(f"needs one car per controller, got {len(cars)} cars and {len(controllers)} controllers",
                             element="cars")
    car_list = _broadcast("cars", cars, QuarterCarParams)
    damper_list = [_check_damper(getattr(c, "damper", None)) for c in controllers]
    first = same_model(damper_list)
    n, dt = _time_grid(duration_s, first.recommended_dt_s if dt_s is None else dt_s)
    name, cps = _batch_law(controllers, [road] * len(controllers), damper_list)
    responses = []
    for controller, (response, ch) in zip(controllers, _kernel_responses(car_list, damper_list, road, n, dt, name, cps,
                                                                        commands=True), strict=True):
        _deliver(controller, response, ch)
        responses.append(response)
    return responses


def _kernel_responses(
    cars: Sequence[QuarterCarParams], dampers: Sequence[_Damper], road: Road, n: int, dt: float, name: str,
    cps: np.ndarray, *, commands: bool = False,
) -> list[tuple[Response, dict[str, np.ndarray]]]:
    """Every variant (a car, a damper of one model, a row of ``cps``) on one road in one kernel
    call: each variant's Response and its recorded channels by name (with ``commands``, or for a
    law other than the open loop, the :data:`COMMAND_CHANNELS` a controller receives).

    Only what is returned is recorded (the states the damper has, the acceleration and force,
    and a controller's channels): a batch's record is n_var * channels * (n + 1) doubles, and a
    fresh record of every channel of a large batch cost the kernel three times its steps. The
    open loop's actuator force is 0 and its command the damper's own, as the kernel sets them."""
    sampled = sample_road(road, n, dt)
    roads = SampledRoads.of([road] * len(cars), n, dt, reference=needs_reference(name), sampled=sampled)
    wanted = [*_k.CHANNELS[: 4 + len(dampers[0].internal_names)], "sprung_accel", "damper_force"]
    if commands or name != "none":
        wanted += [c for c in ("actuator_force", *COMMAND_CHANNELS) if c not in wanted]
    out = run_kernel(np.stack([c.vector() for c in cars]), dampers, cps, name, roads, dt, 1,
                     [_k.CHANNELS.index(c) for c in wanted])
    t = np.arange(n + 1) * dt
    responses = []
    for car, damper, cp, rows in zip(cars, dampers, cps, out, strict=True):
        ch = dict(zip(wanted, rows, strict=True))
        if "actuator_force" in ch:
            uc, v = ch["actuator_force"].copy(), ch["damper_command"].copy()
        else:
            uc, v = np.zeros(n + 1), np.full(n + 1, cp[_k.P_OWN_COMMAND])
        states = rows[: 4 + len(damper.internal_names)].T
        responses.append((build_response(t, states, car, damper, road, uc, v, sampled, ch["sprung_accel"],
                                          ch["damper_force"]), ch))
    return responses


def simulate_each(
    cars: Sequence[QuarterCarParams], dampers: Sequence[Damper], road: Road, *, duration_s: float,
    dt_s: float | None = None,
) -> list[Response]:
    """:func:`simulate` (open loop, "rk4") of each car with its damper on one road, in one call of
    the compiled kernel and with the road sampled once: the same Responses, bit for bit.
    ``cars`` and ``dampers`` have one length (or one of them a single entry, used for every
    variant); the dampers must be of one model; ``dt_s`` defaults to its ``recommended_dt_s``."""
    cars, dampers = list(cars), list(dampers)
    if not cars or not dampers:
        raise ParameterError(f"needs a car and a damper for each run, got {len(cars)} and {len(dampers)}",
                             element="cars" if not cars else "dampers")
    car_list, damper_list = variants(cars=_broadcast("cars", cars, QuarterCarParams),
                                     dampers=_broadcast("dampers", dampers, _Damper))
    first = same_model(damper_list)
    n, dt = _time_grid(duration_s, first.recommended_dt_s if dt_s is None else dt_s)
    cps = np.stack([open_loop_vector(d) for d in damper_list])
    return [response for response, _ in _kernel_responses(car_list, damper_list, road, n, dt, "none", cps)]


def _closed_loop_rk4(
    car: QuarterCarParams, damper: _Damper, road: Road, n: int, dt: float, controller: Controller
) -> Response:
    sampled = sample_road(road, n, dt)
    rr, rrd, dr = sampled
    carv, dp, kind = car.vector(), damper.vector(), damper.kind
    ni = len(damper.internal_names)
    x = initial_state(damper)
    states = np.empty((n + 1, _k.STATE_SIZE))
    uc = np.zeros(n + 1)
    v = np.zeros(n + 1)
    controller.reset()
    for k in range(n + 1):
        if k < n and dr[k] != 0.0 and road.impulsive:
            x[3] += carv[5] * dr[k] / carv[1]  # mu dvu = ct dr
        states[k] = x
        u_k, v_k = controller(k * dt, x[: 4 + ni].copy())
        uc[k], v[k] = float(u_k), float(v_k)
        if k == n:
            break
        _k.rk4_step(x, rr[:, k], rrd[:, k], uc[k], v[k], carv, kind, dp, dt)
    t = np.arange(n + 1) * dt
    return build_response(t, states, car, damper, road, uc, v, sampled)


def _reference(
    car: QuarterCarParams,
    damper: _Damper,
    road: Road,
    n: int,
    dt: float,
    controller: Controller | None,
    *,
    solver: str | None = None,
    rtol: float = 1e-10,
    atol: float = 1e-12,
) -> Response:
    if solver is None:
        # Spencer's z is stiff (time constant ~ us at m/s): an implicit method is cheaper there
        solver = "Radau" if damper.kind == KIND_SPENCER else "DOP853"
    duration = n * dt
    t_grid = np.arange(n + 1) * dt
    carv, dp, kind = car.vector(), damper.vector(), damper.kind
    ni = len(damper.internal_names)
    size = 4 + ni
    jt, js = road.jumps(duration)
    jt, js = np.asarray(jt, dtype=float), np.asarray(js, dtype=float)
    cuts = set(np.round(np.asarray(road.breakpoints(duration), dtype=float), 12).tolist())
    if controller is not None:
        controller.reset()
        cuts.update(np.round(t_grid, 12).tolist())
    cuts = sorted(c for c in cuts if 0.0 < c < duration) + [duration]
    x = initial_state(damper)[:size]
    out = np.empty(_k.STATE_SIZE)
    full = np.zeros(_k.STATE_SIZE)
    states = np.zeros((n + 1, _k.STATE_SIZE))
    uc_hist = np.zeros(n + 1)
    v_hist = np.full(n + 1, damper.command_v)
    hold = [0.0, damper.command_v]
    start = 0.0
    for stop in cuts:
        if road.impulsive and jt.size:
            hit = np.abs(jt - start) <= 1e-9 * max(1.0, start)
            if np.any(hit):
                x[3] += carv[5] * float(np.sum(js[hit])) / carv[1]  # mu dvu = ct dr
        if controller is not None:
            k = int(round(start / dt))
            u_k, v_k = controller(start, x.copy())
            hold = [float(u_k), float(v_k)]
            uc_hist[k], v_hist[k] = hold
        lo, hi = start + 1e-10 * max(1.0, start), stop - 1e-10 * max(1.0, stop)

        def rhs(t: float, y: np.ndarray, lo: float = lo, hi: float = hi, hold: list[float] = hold) -> np.ndarray:
            tc = min(max(t, lo), hi)
            full[:size] = y
            _k.derivative(
                full,
                float(road.elevation(tc)),
                float(road.rate(tc)),
                hold[0],
                hold[1],
                carv,
                kind,
                dp,
                out,
            )
            return out[:size].copy()

        inside = (t_grid >= start - 1e-12) & (t_grid < stop - 1e-12)
        t_eval = np.append(np.clip(t_grid[inside], start, stop), stop)
        from scipy.integrate import solve_ivp  # noqa: PLC0415 - the reference only; about 0.3 s to import
        sol = solve_ivp(rhs, (start, stop), x, method=solver, rtol=rtol, atol=atol, t_eval=t_eval)
        if not sol.success:
            raise SolverError(f"solve_ivp failed: {sol.message}", element="reference")
        states[inside, :size] = sol.y[:, :-1].T
        x = sol.y[:, -1].copy()
        if stop >= duration:
            states[n, :size] = x
        start = stop
    if controller is not None:
        # the hold at the last grid point is what the controller says there
        uc_hist[n], v_hist[n] = (float(c) for c in controller(duration, states[n, :size].copy()))
    return build_response(t_grid, states, car, damper, road, uc_hist, v_hist, sample_road(road, n, dt))


def _broadcast(name: str, value: object, kind: type | tuple[type, ...]) -> list:
    items = list(value) if isinstance(value, (list, tuple)) else [value]
    for item in items:
        if not isinstance(item, kind):
            raise ParameterError(f"unexpected {type(item).__name__}", element=name)
    return items


def variants(**lists: list) -> list[list]:
    """Each named list expanded to one entry per variant: lists longer than one must share
    their length n, a single entry is repeated n times. Returned in the order given."""
    lengths = {len(x) for x in lists.values() if len(x) > 1}
    if len(lengths) > 1:
        raise ParameterError(f"list lengths differ: {sorted(lengths)}", element="batch")
    n_var = lengths.pop() if lengths else 1
    return [items if len(items) == n_var else items * n_var for items in lists.values()]


def same_model(damper_list: Sequence[_Damper]) -> _Damper:
    """The first damper, after checking that every damper of a batch is the same model."""
    if len({type(d) for d in damper_list}) > 1:
        raise ParameterError("every damper of a batch must be the same model", element="dampers")
    return damper_list[0]


def _record_every(value: int) -> int:
    if isinstance(value, bool) or not isinstance(value, int) or value < 1:
        raise ParameterError("must be a positive integer", element="record_every")
    return value


def simulate_batch(
    cars: QuarterCarParams | Sequence[QuarterCarParams],
    dampers: Damper | Sequence[Damper],
    roads: Road | Sequence[Road],
    *,
    duration_s: float,
    dt_s: float | None = None,
    record: Sequence[str] = ("zs", "zu", "sprung_accel", "damper_force"),
    record_every: int = 1,
    controllers: Controller | Sequence[Controller] | None = None,
) -> BatchResponse:
    """Run many variants at once with the compiled, parallel RK4.

    ``cars``, ``dampers``, ``roads`` and ``controllers`` are each one object or a list; lists
    must share one length n (single objects are broadcast), every damper must be the same
    model class and every controller the same compiled law (each with a compiled form on its
    road; pass each controller's ``.damper`` as its damper). Without controllers the loop is
    open. Each distinct road object is sampled once. ``record`` chooses the channels (names
    of :data:`mrdamper.solvers.integrators.CHANNELS` or damper internal names), kept every
    ``record_every`` steps: memory is n * len(record) * (steps / record_every) doubles. The
    controllers' own records are not filled. Returns a :class:`BatchResponse` with
    ``signals[name]`` of shape (n, n_rec).
    """
    car_list, damper_list, road_list, controller_list = variants(
        cars=_broadcast("cars", cars, QuarterCarParams), dampers=_broadcast("dampers", dampers, _Damper),
        roads=list(roads) if isinstance(roads, (list, tuple)) else [roads],
        controllers=list(controllers) if isinstance(controllers, (list, tuple)) else [controllers],
    )
    first = same_model(damper_list)
    n, dt = _time_grid(duration_s, first.recommended_dt_s if dt_s is None else dt_s)
    name, cps = _batch_law(controller_list, road_list, damper_list)
    chans = channel_indices(record, first)
    out = run_kernel(
        np.stack([c.vector() for c in car_list]), damper_list, cps, name,
        SampledRoads.of(road_list, n, dt, reference=needs_reference(name)), dt, _record_every(record_every), chans,
    )
    undefined = _k.CHANNELS.index("demand")  # NaN by definition for the on-off laws
    require_finite(*(out[:, i] for i, ch in enumerate(chans) if ch != undefined))
    t = np.arange(out.shape[2]) * dt * record_every
    return BatchResponse(t=t, signals={name: out[:, i, :] for i, name in enumerate(record)})


def _batch_law(
    controller_list: Sequence[Controller | None], road_list: Sequence[Road], damper_list: Sequence[_Damper]
) -> tuple[str, np.ndarray]:
    """The one kernel law of a batch and its controller vectors (n_var, CONTROLLER_SIZE)."""
    if all(c is None for c in controller_list):
        return "none", np.stack([open_loop_vector(d) for d in damper_list])
    laws = []
    for controller, road in zip(controller_list, road_list, strict=True):
        law = compiled_law(controller, road)
        if law is None:
            raise ParameterError("has no compiled form on its road; simulate it alone",
                                 element=type(controller).__name__)
        laws.append(law)
    names = {name for name, _ in laws}
    if len(names) > 1:
        raise ParameterError(f"every controller of a batch must be the same law, got {sorted(names)}",
                             element="controllers")
    return names.pop(), np.stack([cp for _, cp in laws])


__all__ = [
    "CS_IDENTIFIED_NS_PER_M",
    "CS_TABLE_2_1_NS_PER_M",
    "STATE_ORDER",
    "BatchResponse",
    "Controller",
    "PassiveDamper",
    "QuarterCarParams",
    "Response",
    "sample_road",
    "simulate",
    "simulate_batch",
    "simulate_controlled",
    "simulate_each",
]
