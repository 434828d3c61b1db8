"""Realizable (semi-active) MR damper control, and the controller factory.

What the thesis leaves out: an MR damper cannot push, it can only resist relative motion,
and only as hard as its coil current (0-2 A, chapter 4) allows. Every controller here
follows the quarter-car controller contract ``reset()`` / ``(t, state) -> (U_c, command)``
(state ``[zs, vs, zu, vu, y, u, -]``, :mod:`mrdamper.solvers.integrators`).

The realizable actuator (:class:`MrActuator`):

1. **Current -> command mapping** (stated choice): a linear current driver, 0-2 A <-> 0-5 V
   of the thesis Bouc-Wen command (Table 2.4 is per volt, v = 5 V; chapter 4 uses 0-2 A):
   v = 2.5 V/A * i.
2. **Damper lag**: the Bouc-Wen voltage filter du/dt = -eta (u - v) *is* the damper's
   first-order response; the thesis's eta = 0 would freeze u, so the MR controllers need
   the plant damper ``realizable_damper(damper, lag_s)`` with eta = 1 / lag (default
   5 ms, thesis section 2.3: "response time below 5 milliseconds"). Each MR controller
   carries it as ``.damper``: simulate with that damper.
3. **Inverse model**: the Bouc-Wen force (2.14) is affine in u at the present state:
   F = F_off + u (C0b xdot + alpha_b y), F_off = F at u = 0 (the passive part). The
   demanded actuator force U_c (on the sprung mass) asks the damper for dF = -U_c; the
   command is u = dF / (C0b xdot + alpha_b y), clipped to [0, 5] V, and set to 0 when dF
   would not dissipate (dF xdot <= 0) -- the clip to dissipative forces. The model state
   (x, xdot, y) is taken as measured (perfect observer; a real damper needs an estimator).
4. **Force range**: the total damper force is kept within the chapter-4 damper's on-state
   force, 2184 N at 2 A and 0.5 m/s.

Controllers: ideal PID (force actuator, thesis chapter 6), PID through the MR actuator
(``pid-mr``), skyhook and groundhook (continuous through the inverse model, and on-off), the
band-limited skyhook (``skyhook-lowpass``: the continuous skyhook on the low-passed body velocity), LQR
on the linearised model (thesis 8.2, future scope) through the MR actuator.

Every controller here also has a compiled form (``compiled(road)``, ``receive``; see
:mod:`mrdamper.solvers.closed_loop_kernel`): the same law written once more inside the
numba kernel of :mod:`mrdamper.solvers.integrators`, which ``quarter_car.simulate`` runs
instead of calling the controller from Python every step. The Python classes below are that
kernel's reference (``method="rk4-python"``), and the tests hold the two together. A law
with a reference r (PID, LQR) runs compiled only on the road it was built with.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Mapping
from dataclasses import dataclass, field

import numpy as np

from mrdamper.errors import ParameterError
from mrdamper.solvers import checks, dampers
from mrdamper.solvers import integrators as _k
from mrdamper.solvers.car import transmissibility_crossover_hz
from mrdamper.solvers.closed_loop_kernel import actuator_vector, open_loop_vector
from mrdamper.solvers.control_laws import (
    VS,
    VU,
    ZS,
    ZU,
    Y,
    GroundhookLaw,
    LowPassSkyhookLaw,
    LqrLaw,
    SkyhookLaw,
    elevation_of,
    law_entries,
    lqr_gain,
)
from mrdamper.solvers.linearize import (
    BoucWenNumbers,
)
from mrdamper.solvers.pid import PidController, PidGains, design_pid

MAX_CURRENT_A = 2.0  # chapter 4
VOLTS_PER_AMP = 2.5  # stated mapping: 0-2 A <-> 0-5 V
MAX_FORCE_N = 2184.0  # chapter 4, 2183.6 N at 2 A, 0.5 m/s
DEFAULT_LAG_S = 0.005  # section 2.3, response time below 5 ms
DEFAULT_SKYHOOK_NS_PER_M = 8749.0  # K_d of pid.design_pid()'s default design (thesis car, 2184 N damper)
DEFAULT_GROUNDHOOK_NS_PER_M = 4400.0  # C0a of Table 2.4
CONTROLLER_NAMES = ("none", "pid", "pid-mr", "skyhook", "skyhook-onoff", "skyhook-lowpass", "groundhook",
                    "groundhook-onoff", "lqr")



MR_DAMPERS = (dampers.BoucWenDamper, dampers.SpencerDamper, dampers.DesignedDamper)  # the models with a filter u


MrDamper = dampers.BoucWenDamper | dampers.SpencerDamper | dampers.DesignedDamper


def realizable_damper(damper: MrDamper, lag_s: float = DEFAULT_LAG_S) -> MrDamper:
    """The plant damper with the response lag: eta = 1 / lag (1/s), filter starting at 0 V."""
    if not isinstance(damper, MR_DAMPERS):
        raise ParameterError("semi-active control needs an MR damper model with a command "
                             "(bouc-wen, spencer or designed)",
                             element=type(damper).__name__)
    if not np.isfinite(lag_s) or lag_s <= 0.0:
        raise ParameterError(f"must be positive, got {lag_s!r}", element="lag_s")
    return damper.with_values(eta_per_s=1.0 / lag_s, initial_filter_v=0.0)


@dataclass
class CommandRecord:
    """What an MR controller commanded at each call (for metrics and the energy test): lists
    the Python controller appends to, or the compiled kernel's arrays (:meth:`fill`).

    Arrays after :meth:`arrays`: t (s), demand U_c (N), current (A), commanded force increment
    dF (N, damper sign: + resists extension), relative velocity (m/s), total commanded
    damper force (N).
    """

    t: list[float] | np.ndarray = field(default_factory=list)
    demand_n: list[float] | np.ndarray = field(default_factory=list)
    current_a: list[float] | np.ndarray = field(default_factory=list)
    increment_n: list[float] | np.ndarray = field(default_factory=list)
    relative_velocity_m_per_s: list[float] | np.ndarray = field(default_factory=list)
    total_force_n: list[float] | np.ndarray = field(default_factory=list)

    def clear(self) -> None:
        """Forget every recorded step."""
        for name in self.__dataclass_fields__:
            setattr(self, name, [])

    def arrays(self) -> dict[str, np.ndarray]:
        """Each channel as a float array: t (s), demand (N), current (A), increment (N), relative velocity (m/s),
        total force (N)."""
        return {name: np.asarray(getattr(self, name), dtype=float) for name in self.__dataclass_fields__}

    def fill(self, t: np.ndarray, channels: Mapping[str, np.ndarray]) -> None:
        """Replace the record with the compiled kernel's channels of one run on the grid t (s)
        (held as arrays until the next :meth:`clear`)."""
        self.t = np.array(t, dtype=float)
        self.demand_n = np.array(channels["demand"])
        self.current_a = np.array(channels["current"])
        self.increment_n = np.array(channels["force_increment"])
        self.relative_velocity_m_per_s = channels["vs"] - channels["vu"]
        self.total_force_n = np.array(channels["commanded_force"])


@dataclass(frozen=True)
class MrActuator:
    """Demanded force -> coil current through the inverse Bouc-Wen model (module docstring)."""

    damper: dampers.BoucWenDamper
    max_current_a: float = MAX_CURRENT_A
    volts_per_amp: float = VOLTS_PER_AMP
    max_force_n: float = MAX_FORCE_N

    def __post_init__(self) -> None:
        for name in ("max_current_a", "volts_per_amp"):  # the kernel divides by volts_per_amp
            checks.positive(name, getattr(self, name))

    def off_force(self, state: np.ndarray) -> float:
        """Damper force (N) at u = 0 in ``state``: the passive part, (2.14) with u = 0."""
        d = self.damper
        x, xd, y = state[ZS] - state[ZU], state[VS] - state[VU], state[Y]
        return d.c0a_ns_per_m * xd + d.k0_n_per_m * x + d.alpha_a_n_per_m * y + d.f0_n

    def slope(self, state: np.ndarray) -> float:
        """dF/du (N/V) in ``state``: C0b xdot + alpha_b y, from (2.15)-(2.16)."""
        d = self.damper
        return d.c0b_ns_per_m_v * (state[VS] - state[VU]) + d.alpha_b_n_per_m_v * state[Y]

    def inverse(self, wanted_n: float, state: np.ndarray) -> tuple[float, float, float]:
        """(command V, increment delivered N, force at 0 V N) for a wanted force increment (N,
        damper sign) in ``state``: the compiled inverse model, which holds for every MR model
        (Spencer's F(u) is rational in u, Bouc-Wen's affine)."""
        volts, increment, _status, off = _k.mr_command(float(wanted_n), np.asarray(state, dtype=float),
                                                    self.damper.kind, self.damper.vector(),
                                                    self.max_current_a * self.volts_per_amp, self.max_force_n)
        return volts, increment, off

    def current_for(self, demand_n: float, state: np.ndarray) -> tuple[float, float, float]:
        """(current A, commanded increment dF N, total commanded force N) for actuator demand U_c."""
        xd = float(state[VS] - state[VU])
        wanted = -float(demand_n)  # U_c on the body is -dF of the damper
        if not isinstance(self.damper, dampers.BoucWenDamper):
            volts, increment, off = self.inverse(wanted, state)
            return volts / self.volts_per_amp, increment, off + increment
        slope = self.slope(state)
        off = self.off_force(state)
        volts = 0.0
        if wanted * xd > 0.0 and wanted * slope > 0.0:  # dissipative and reachable with u >= 0
            # the smallest of: the demand, full current, the force cap (no division overflow)
            wanted_abs = min(abs(wanted), max(0.0, self.max_force_n - abs(off)))
            v_max = self.max_current_a * self.volts_per_amp
            volts = v_max if wanted_abs >= v_max * abs(slope) else wanted_abs / abs(slope)
        current = volts / self.volts_per_amp
        return current, volts * slope, off + volts * slope

    def volts(self, current_a: float) -> float:
        """The command v (V) for a coil current (A): the driver's linear mapping ``volts_per_amp``."""
        return current_a * self.volts_per_amp

    def vector(self) -> np.ndarray:
        """The compiled kernel's controller vector with this actuator's entries set."""
        return actuator_vector(self.max_current_a * self.volts_per_amp, self.volts_per_amp, self.max_force_n)


class SemiActiveController:
    """A force-demand law made realizable: ``law(t, state) -> U_c`` through :class:`MrActuator`.

    Returns ``(0.0, command_V)``: no actuator force, only the damper command.
    """

    def __init__(self, law: Callable[[float, np.ndarray], float], actuator: MrActuator, *, name: str) -> None:
        self.law = law
        self.actuator = actuator
        self.damper = actuator.damper
        self.name = name
        self.record = CommandRecord()
        self.reset()

    def reset(self) -> None:
        """Clear the record and the law's own state before a new run."""
        self.record.clear()
        reset = getattr(self.law, "reset", None)
        if callable(reset):
            reset()

    def __call__(self, t: float, state: np.ndarray) -> tuple[float, float]:
        demand = float(self.law(t, state))
        current, increment, total = self.actuator.current_for(demand, state)
        r = self.record
        r.t.append(t)
        r.demand_n.append(demand)
        r.current_a.append(current)
        r.increment_n.append(increment)
        r.relative_velocity_m_per_s.append(float(state[VS] - state[VU]))
        r.total_force_n.append(total)
        return 0.0, self.actuator.volts(current)

    def compiled(self, road: object) -> tuple[str, np.ndarray] | None:
        """The kernel form: the law's entries over the actuator's (None if the law has none)."""
        law = getattr(self.law, "compiled", None)
        form = law(road) if callable(law) else None
        if form is None:
            return None
        name, entries = form
        return name, self.actuator.vector() + entries  # the law's and the actuator's slots are disjoint

    def receive(self, t: np.ndarray, channels: Mapping[str, np.ndarray]) -> None:
        """Fill the record from the compiled kernel's channels on the time grid ``t`` (s)."""
        self.record.fill(t, channels)


class OnOffController:
    """On-off skyhook / groundhook: full current when the damper force helps, else 0 A.

    Skyhook on when vs (vs - vu) > 0 (the damper force -F on the body opposes vs);
    groundhook on when vu (vs - vu) < 0 (+F on the wheel opposes vu).
    """

    def __init__(self, actuator: MrActuator, *, hook: str) -> None:
        if hook not in ("sky", "ground"):
            raise ParameterError("must be 'sky' or 'ground'", element="hook")
        self.actuator = actuator
        self.damper = actuator.damper
        self.hook = hook
        self.name = f"{hook}hook-onoff"
        self.record = CommandRecord()

    def reset(self) -> None:
        """Clear the record before a new run."""
        self.record.clear()

    def __call__(self, t: float, state: np.ndarray) -> tuple[float, float]:
        xd = float(state[VS] - state[VU])
        on = state[VS] * xd > 0.0 if self.hook == "sky" else state[VU] * xd < 0.0
        a = self.actuator
        if isinstance(a.damper, dampers.BoucWenDamper):
            slope, off = a.slope(state), a.off_force(state)
            volts = 0.0
            if on and slope * xd > 0.0:  # only where more current means more dissipation
                headroom = max(0.0, a.max_force_n - abs(off))
                v_max = a.max_current_a * a.volts_per_amp
                volts = v_max if headroom >= v_max * abs(slope) else headroom / abs(slope)
            increment = volts * slope
        else:  # as much dissipation as the force cap allows
            volts, increment, off = a.inverse(math.copysign(a.max_force_n, xd) if on else 0.0, state)
        r = self.record
        r.t.append(t)
        r.demand_n.append(float("nan"))
        r.current_a.append(volts / a.volts_per_amp)
        r.increment_n.append(increment)
        r.relative_velocity_m_per_s.append(xd)
        r.total_force_n.append(off + increment)
        return 0.0, volts

    def compiled(self, road: object) -> tuple[str, np.ndarray]:
        """The kernel form: the on-off law needs only the actuator's entries."""
        return self.name, self.actuator.vector()

    def receive(self, t: np.ndarray, channels: Mapping[str, np.ndarray]) -> None:
        """Fill the record from the compiled kernel's channels on the time grid ``t`` (s)."""
        self.record.fill(t, channels)


def bouc_wen_numbers(damper: dampers.BoucWenDamper) -> BoucWenNumbers:
    """The linearisation's :class:`BoucWenNumbers` at the damper's initial command."""
    return BoucWenNumbers(
        c0a_ns_per_m=damper.c0a_ns_per_m,
        c0b_ns_per_m_v=damper.c0b_ns_per_m_v,
        k0_n_per_m=damper.k0_n_per_m,
        alpha_a_n_per_m=damper.alpha_a_n_per_m,
        alpha_b_n_per_m_v=damper.alpha_b_n_per_m_v,
        a=damper.a,
        gamma=damper.gamma,
        beta=damper.beta,
        n=damper.n,
        command=damper.initial_filter_v,
    )


class _NoController:
    """The uncontrolled baseline: no force, the damper's own command."""

    name = "none"

    def __init__(self, damper: object) -> None:
        self.damper = damper
        self.record = CommandRecord()

    def reset(self) -> None:
        self.record.clear()

    def __call__(self, t: float, state: np.ndarray) -> tuple[float, float]:
        return 0.0, float(getattr(self.damper, "command_v", 0.0))

    def compiled(self, road: object) -> tuple[str, np.ndarray] | None:
        """The open loop of the kernel (for a damper of the kernel's models)."""
        return ("none", open_loop_vector(self.damper)) if isinstance(self.damper, dampers._Damper) else None

    def receive(self, t: np.ndarray, channels: Mapping[str, np.ndarray]) -> None:
        """Nothing commanded, nothing recorded."""


class IdealPid(PidController):
    """The thesis's PID as an ideal force actuator; records its demand (``record``)."""

    name = "pid"

    def __init__(self, gains: PidGains, road: object, damper: object) -> None:
        super().__init__(gains, elevation_of(road), zs_index=ZS, vs_index=VS,
                         command=float(getattr(damper, "command_v", 0.0)))
        self.reference = road
        self.damper = damper
        self.record = CommandRecord()

    def reset(self) -> None:
        """Clear the record and the PID's integral and derivative memory before a new run."""
        super().reset()
        if hasattr(self, "record"):
            self.record.clear()

    def __call__(self, t: float, state: np.ndarray) -> tuple[float, float]:
        force = self.demand(t, state)
        r = self.record
        r.t.append(t)
        r.demand_n.append(force)
        r.current_a.append(0.0)
        r.increment_n.append(-force)
        r.relative_velocity_m_per_s.append(float(state[VS] - state[VU]))
        r.total_force_n.append(force)
        return force, self.command

    def compiled(self, road: object) -> tuple[str, np.ndarray] | None:
        """The kernel form on the road the PID was built with (its reference), else None."""
        if road is not self.reference:
            return None
        return "pid", _pid_entries(self.gains) + law_entries({_k.P_OWN_COMMAND: self.command})

    def receive(self, t: np.ndarray, channels: Mapping[str, np.ndarray]) -> None:
        """Fill the record from the compiled kernel's channels on the time grid ``t`` (s)."""
        self.record.fill(t, channels)


def build_controller(
    name: str,
    car: object,
    damper: object,
    *,
    road: object | None = None,
    lag_s: float = DEFAULT_LAG_S,
    gains: PidGains | None = None,
    skyhook_ns_per_m: float = DEFAULT_SKYHOOK_NS_PER_M,
    groundhook_ns_per_m: float = DEFAULT_GROUNDHOOK_NS_PER_M,
    skyhook_corner_hz: float | None = None,
    max_force_n: float = MAX_FORCE_N,
    max_current_a: float = MAX_CURRENT_A,
    volts_per_amp: float = VOLTS_PER_AMP,
):  # noqa: ANN201 - one of the controller classes above
    """A controller by name (:data:`CONTROLLER_NAMES`; ``skyhook``/``groundhook`` are the
    continuous versions). ``road`` (with ``elevation(t)``) is needed by pid, pid-mr and lqr
    (reference r). Every controller has ``.damper``: the damper to simulate with (for the MR
    controllers the given Bouc-Wen damper with eta = 1 / ``lag_s``, s). ``max_force_n`` (N) caps
    the MR damper's total force (default: the thesis design's 2184 N at 2 A); ``max_current_a``
    (A) is the coil's current range and ``volts_per_amp`` (V/A) the driver's command mapping;
    ``skyhook_ns_per_m`` and ``groundhook_ns_per_m`` (N s/m) the continuous laws' gains;
    ``skyhook_corner_hz`` (Hz) the band-limited skyhook's low-pass corner (default: the car's
    transmissibility crossover sqrt(2) f_body, :func:`~mrdamper.solvers.car.transmissibility_crossover_hz`).
    """
    if not np.isfinite(max_force_n) or max_force_n <= 0.0:
        raise ParameterError(f"must be a positive force, got {max_force_n!r}", element="max_force_n")
    if name not in CONTROLLER_NAMES:
        raise ParameterError(f"unknown controller; choose one of {', '.join(CONTROLLER_NAMES)}", element=name)
    if name == "none":
        return _NoController(damper)
    if name in ("pid", "pid-mr", "lqr") and road is None:
        raise ParameterError("needs the road (the reference r)", element=name)
    if name == "pid":
        return IdealPid(gains or design_pid().gains, road, damper)
    actuator = MrActuator(realizable_damper(damper, lag_s), max_current_a=max_current_a,  # type: ignore[arg-type]
                          volts_per_amp=volts_per_amp, max_force_n=max_force_n)
    if name == "pid-mr":
        law = PidController(gains or design_pid().gains, elevation_of(road), zs_index=ZS, vs_index=VS)
        return SemiActiveController(_PidLaw(law, road), actuator, name=name)
    if name == "skyhook":
        return SemiActiveController(SkyhookLaw(skyhook_ns_per_m), actuator, name=name)
    if name == "skyhook-lowpass":
        corner = transmissibility_crossover_hz(car) if skyhook_corner_hz is None else skyhook_corner_hz  # type: ignore[arg-type]
        return SemiActiveController(LowPassSkyhookLaw(skyhook_ns_per_m, corner), actuator, name=name)
    if name == "groundhook":
        return SemiActiveController(GroundhookLaw(groundhook_ns_per_m), actuator, name=name)
    if name == "skyhook-onoff":
        return OnOffController(actuator, hook="sky")
    if name == "groundhook-onoff":
        return OnOffController(actuator, hook="ground")
    gain = lqr_gain(car, bouc_wen_numbers(damper))  # type: ignore[arg-type]
    return SemiActiveController(LqrLaw(gain, road), actuator, name=name)


def _pid_entries(gains: PidGains) -> np.ndarray:
    return law_entries({_k.P_KP: gains.kp, _k.P_KI: gains.ki, _k.P_KD: gains.kd})


class _PidLaw:
    """A PID demand with reset, for :class:`SemiActiveController`; ``reference`` is its road."""

    def __init__(self, pid: PidController, reference: object) -> None:
        self.pid = pid
        self.reference = reference

    def reset(self) -> None:
        self.pid.reset()

    def __call__(self, t: float, state: np.ndarray) -> float:
        return self.pid.demand(t, state)

    def compiled(self, road: object) -> tuple[str, np.ndarray] | None:
        """The kernel form on the PID's reference road, else None."""
        return ("pid-mr", _pid_entries(self.pid.gains)) if road is self.reference else None
