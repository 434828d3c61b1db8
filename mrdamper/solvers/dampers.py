"""MR damper force models of thesis section 2.4, plus Spencer's modified Bouc-Wen and the
designed damper of chapter 4 as a force law (:class:`DesignedDamper`).

Every model maps the damper's relative displacement x = zs - zu (m), relative velocity
xdot = vs - vu (m/s) and a command v (volts; ignored by passive and Bingham) to a force
F (N) and the time derivatives of its internal states. F is the force *in* the damper,
positive when it resists extension: it pulls the sprung mass down (-F) and the unsprung mass
up (+F). It is added to the quarter car's own spring ks and damper cs (the identified matrix
(5.2) keeps cs + C0a on the body, so the MR damper acts in parallel with cs).

Parameter objects are frozen dataclasses in SI units whose fields declare unit, domain and
doc (:mod:`mrdamper.solvers.parameters`), validated on construction: an impossible value
raises :class:`mrdamper.errors.ParameterError` naming the field. The registry
:data:`DAMPER_KINDS` (kind name -> class) with :func:`declared_parameters` and
:func:`build_damper` is what a model generates its damper values from. Named sets:
:data:`NAMED_SETS` (thesis Tables 2.2-2.4 and the published alternatives of THESIS-NOTES,
each with its source).

The force laws themselves are compiled (numba) in :mod:`mrdamper.solvers.integrators`,
where one kernel serves the fast integrator, the reference one and the closed loop; each
model here exposes ``kind`` (the kernel's model code) and ``vector()`` (its parameters in
kernel order). :func:`damper_force` evaluates the force from a state for any model.
"""

from __future__ import annotations

from dataclasses import dataclass, fields, replace

import numpy as np

from mrdamper.errors import ParameterError
from mrdamper.solvers.parameters import (
    Parameter,
    check_fields,
    declare,
    declared_fields,
)

KIND_PASSIVE, KIND_BINGHAM, KIND_DAHL, KIND_BOUC_WEN, KIND_SPENCER, KIND_DESIGNED = 0, 1, 2, 3, 4, 5


class _Damper:
    """Mixin: parameter vector, internal-state names, command input and replacement by name.

    ``command_input`` says how the command v (V) reaches the force: ``"none"`` (passive,
    Bingham), ``"direct"`` (Dahl: v multiplies the Dahl force) or ``"filter"`` (Bouc-Wen,
    Spencer: through the first-order filter state u at ``internal_names[filter_index]``).
    """

    kind: int
    internal_names: tuple[str, ...] = ()
    recommended_dt_s: float = 1e-3
    command_input: str = "none"
    filter_index: int = -1

    def vector(self) -> np.ndarray:
        """The parameters in the compiled kernel's order (SI floats)."""
        return np.array([float(getattr(self, f.name)) for f in fields(self)])  # type: ignore[arg-type]

    @property
    def command_v(self) -> float:
        """The command input v used when no controller overrides it (V)."""
        return float(getattr(self, "voltage_v", 0.0))

    def initial_internal(self) -> np.ndarray:
        """Internal states at t = 0 (units of ``internal_names``)."""
        return np.zeros(len(self.internal_names))

    def with_values(self, **values: float):  # noqa: ANN201 - returns the same type
        """A copy with some fields replaced (validated again); unknown names are rejected."""
        names = {f.name for f in fields(self)}  # type: ignore[arg-type]
        for name in values:
            if name not in names:
                raise ParameterError(
                    f"unknown parameter of {type(self).__name__}; known: {', '.join(sorted(names))}",
                    element=name,
                )
        return replace(self, **values)  # type: ignore[type-var]


@dataclass(frozen=True, kw_only=True)
class PassiveDamper(_Damper):
    """No MR damper: the suspension is the quarter car's own spring and damper cs (2.1)-(2.4).

    ``extra_damping_ns_per_m`` (N s/m, default 0) adds a linear damper in parallel.
    """

    extra_damping_ns_per_m: float = declare(
        0.0, unit="N*s/m", domain="non-negative", doc="linear damping added in parallel with cs"
    )
    kind = KIND_PASSIVE

    def __post_init__(self) -> None:
        check_fields(self)


@dataclass(frozen=True, kw_only=True)
class BinghamDamper(_Damper):
    """Bingham model (2.10), Table 2.2: F = Fc sgn(xdot) + c0 xdot + f0.

    sgn is smoothed as tanh(xdot / ``sign_width_m_per_s``) (default 1 mm/s) so that both
    integrators see a Lipschitz right-hand side; the reproduction shows the results do not
    change between 0.1 and 10 mm/s. Fields: friction force Fc (N), damping c0 (N s/m),
    offset force f0 (N).
    """

    friction_force_n: float = declare(100.0, unit="N", domain="non-negative", doc="friction force Fc (2.10)")
    damping_ns_per_m: float = declare(320.0, unit="N*s/m", domain="non-negative", doc="viscous damping c0 (2.10)")
    offset_force_n: float = declare(10.0, unit="N", domain="real", doc="offset force f0 (2.10)")
    sign_width_m_per_s: float = declare(
        1e-3, unit="m/s", domain="positive", doc="velocity scale of the smooth sign tanh(xdot / width)"
    )
    kind = KIND_BINGHAM
    recommended_dt_s = 5e-4

    def __post_init__(self) -> None:
        check_fields(self)


@dataclass(frozen=True, kw_only=True)
class DahlDamper(_Damper):
    """Dahl model (2.11)-(2.12), Table 2.3: F = K xdot + (Kwa + Kwb v) w,
    dw/dt = rho (xdot - |xdot| w).

    Units (the table prints none; SI assumed): K N s/m, Kwa N, Kwb N/V, rho 1/m, v V.
    The command v acts directly (no filter): a controller's command is felt at once.
    """

    viscous_ns_per_m: float = declare(350.0, unit="N*s/m", domain="non-negative", doc="viscous coefficient K (2.11)")
    dahl_force_n: float = declare(800.0, unit="N", domain="non-negative", doc="Dahl force Kwa at 0 V (2.11)")
    dahl_force_per_volt_n_per_v: float = declare(
        250.0, unit="N/V", domain="non-negative", doc="Dahl force per volt Kwb (2.11)"
    )
    rho_per_m: float = declare(25.0, unit="1/m", domain="positive", doc="Dahl rate rho (2.12)")
    voltage_v: float = declare(5.0, unit="V", domain="non-negative", doc="applied command v")
    kind = KIND_DAHL
    internal_names = ("dahl_w",)
    command_input = "direct"

    def __post_init__(self) -> None:
        check_fields(self)


@dataclass(frozen=True, kw_only=True)
class BoucWenDamper(_Damper):
    """Bouc-Wen model (2.13)-(2.16), Table 2.4, on the relative displacement x:

    dy/dt = -gamma |xdot| y |y|^(n-1) - beta xdot |y|^n + A xdot      (2.13, corrected)
    F = (C0a + C0b u) xdot + K0 x + (alpha_a + alpha_b u) y + F0        (2.14)-(2.16)
    du/dt = -eta (u - v)                                               (voltage filter)

    (2.13) prints "- beta z |y|^n"; every published form has beta * xdot. The applied voltage
    v reaches the model only through the filter state u, which starts at
    ``initial_filter_v``. With the thesis's eta = 0 the effective u stays at u(0) = 0 V
    (the identified matrix (5.2) agrees: -4.349 = -alpha_a / ms); the set
    ``bouc-wen-thesis-u5`` starts the filter at 5 V instead. gamma and beta are in m^-n
    (declared dimensionless: their unit depends on n), A dimensionless, C0a N s/m,
    C0b N s/(m V), K0 N/m, alpha_a N/m, alpha_b N/(m V), F0 N, eta 1/s, v V.
    """

    k0_n_per_m: float = declare(300.0, unit="N/m", domain="non-negative", doc="stiffness K0 (2.14)")
    f0_n: float = declare(0.0, unit="N", domain="real", doc="offset force F0 (2.14)")
    gamma: float = declare(1.0, unit="", domain="non-negative", doc="hysteresis shape gamma in m^-n (2.13)")
    beta: float = declare(0.0, unit="", domain="real", doc="hysteresis shape beta in m^-n; gamma + beta >= 0 (2.13)")
    a: float = declare(1.5, unit="", domain="positive", doc="hysteresis scale A (2.13)")
    n: float = declare(2.0, unit="", domain="real", doc="hysteresis exponent n (2.13)", bounds=(1.0, float("inf")))
    c0a_ns_per_m: float = declare(4400.0, unit="N*s/m", domain="non-negative", doc="viscous damping C0a at 0 V (2.15)")
    c0b_ns_per_m_v: float = declare(
        442.0, unit="N*s/(m*V)", domain="non-negative", doc="viscous damping per volt C0b (2.15)"
    )
    alpha_a_n_per_m: float = declare(
        10872.0, unit="N/m", domain="non-negative", doc="hysteretic stiffness alpha_a at 0 V (2.16)"
    )
    alpha_b_n_per_m_v: float = declare(
        49616.0, unit="N/(m*V)", domain="non-negative", doc="hysteretic stiffness per volt alpha_b (2.16)"
    )
    eta_per_s: float = declare(
        0.0, unit="1/s", domain="non-negative", doc="voltage filter rate eta: du/dt = -eta (u - v)"
    )
    voltage_v: float = declare(5.0, unit="V", domain="non-negative", doc="applied command v")
    initial_filter_v: float = declare(0.0, unit="V", domain="non-negative", doc="filter state u at t = 0")
    kind = KIND_BOUC_WEN
    internal_names = ("bouc_wen_y", "filter_u")
    command_input = "filter"
    filter_index = 1

    def __post_init__(self) -> None:
        check_fields(self)
        if self.gamma + self.beta < 0.0:
            raise ParameterError("gamma + beta must not be negative (unbounded y)", element="beta")

    def initial_internal(self) -> np.ndarray:
        """[y, u] at t = 0: y = 0 m, u = ``initial_filter_v``."""
        return np.array([0.0, self.initial_filter_v])


@dataclass(frozen=True, kw_only=True)
class SpencerDamper(_Damper):
    """Spencer, Dyke, Sain & Carlson (1997) modified Bouc-Wen, their identified set (SI):

    F = c1 ydot + k1 (x - x0)
    ydot = [alpha z + c0 xdot + k0 (x - y)] / (c0 + c1)
    zdot = -gamma |xdot - ydot| z |z|^(n-1) - beta (xdot - ydot) |z|^n + A (xdot - ydot)
    alpha = alpha_a + alpha_b u, c1 = c1a + c1b u, c0 = c0a + c0b u, du/dt = -eta (u - v)

    The filter state u starts at ``initial_filter_v`` (default: equal to ``voltage_v``, so a
    constant command is applied from t = 0). x0 (m) is the accumulator offset: k1 x0 is a
    constant 71.5 N preload that shifts the static equilibrium by k1 x0 / ks, about 0.9 mm.
    gamma and beta are declared in 1/m^2, their unit for the published n = 2.
    Stiff: z reaches its bound sqrt(A / (gamma + beta)) within microns, so the default step
    is 2 us (the step's ct dr/dt impulse drives |xdot| to several m/s, where z's time
    constant is ~3 us).
    """

    c0a_ns_per_m: float = declare(2100.0, unit="N*s/m", domain="non-negative", doc="viscous damping c0 at 0 V")
    c0b_ns_per_m_v: float = declare(350.0, unit="N*s/(m*V)", domain="non-negative", doc="viscous damping c0 per volt")
    k0_n_per_m: float = declare(4690.0, unit="N/m", domain="non-negative", doc="stiffness k0 in series with c0")
    c1a_ns_per_m: float = declare(28300.0, unit="N*s/m", domain="positive", doc="low-velocity damping c1 at 0 V")
    c1b_ns_per_m_v: float = declare(
        295.0, unit="N*s/(m*V)", domain="non-negative", doc="low-velocity damping c1 per volt"
    )
    k1_n_per_m: float = declare(500.0, unit="N/m", domain="non-negative", doc="accumulator stiffness k1")
    x0_m: float = declare(0.143, unit="m", domain="real", doc="initial displacement x0 of the accumulator spring k1")
    alpha_a_n_per_m: float = declare(1.40e4, unit="N/m", domain="non-negative", doc="hysteretic stiffness alpha at 0 V")
    alpha_b_n_per_m_v: float = declare(
        6.95e4, unit="N/(m*V)", domain="non-negative", doc="hysteretic stiffness per volt"
    )
    gamma_per_m2: float = declare(3.63e6, unit="1/m**2", domain="non-negative", doc="hysteresis shape gamma (m^-n)")
    beta_per_m2: float = declare(
        3.63e6, unit="1/m**2", domain="real", doc="hysteresis shape beta (m^-n); gamma + beta > 0"
    )
    a: float = declare(301.0, unit="", domain="positive", doc="hysteresis scale A")
    n: float = declare(2.0, unit="", domain="real", doc="hysteresis exponent n", bounds=(1.0, float("inf")))
    eta_per_s: float = declare(
        190.0, unit="1/s", domain="positive", doc="voltage filter rate eta: du/dt = -eta (u - v)"
    )
    voltage_v: float = declare(0.0, unit="V", domain="non-negative", doc="applied command v")
    initial_filter_v: float | None = declare(
        None, unit="V", domain="non-negative", doc="filter state u at t = 0 (None: equal to voltage_v)"
    )
    kind = KIND_SPENCER
    internal_names = ("spencer_y", "spencer_z", "filter_u")
    recommended_dt_s = 2e-6
    command_input = "filter"
    filter_index = 2

    def __post_init__(self) -> None:
        if self.initial_filter_v is None:
            object.__setattr__(self, "initial_filter_v", self.voltage_v)
        check_fields(self)
        if self.gamma_per_m2 + self.beta_per_m2 <= 0.0:
            raise ParameterError("gamma + beta must be positive", element="beta_per_m2")

    def initial_internal(self) -> np.ndarray:
        """[y, z, u] at t = 0: y = 0 m, z = 0 m, u = ``initial_filter_v``."""
        return np.array([0.0, 0.0, self.initial_filter_v])


@dataclass(frozen=True, kw_only=True)
class DesignedDamper(_Damper):
    """The designed MR damper of chapter 4 as a force law in the loop (beyond the thesis, whose
    chapters 5-6 simulate the identified Bouc-Wen damper of Table 2.4 instead):

    F = c xdot + F_tau(u) tanh(xdot / w),   F_tau(u) = f1 u + f2 u^2,   du/dt = -eta (u - v)

    the Bingham-plastic reading of (4.29)-(4.31): c is the viscous force (4.29) per unit
    velocity (exact: (4.29) is linear in the flow rate) and F_tau(u) the field force (4.30) as
    a quadratic in the driver's command u (V) through the design's forces at 0, half and full
    current, taken at the design velocity (the coefficient of (4.30) moves between 2.07 and
    3.07 with the flow, which this form leaves out). tanh(xdot / w) is the pre-yield region
    of the bi-viscous model (Stanway, Sproston & El-Wahed 1996; Wereley, Pang & Kamath 1998):
    below |xdot| ~ w the fluid has not yielded and the force rises with slope F_tau / w.
    u is the coil's command filtered by the damper's response lag 1 / eta (the field builds
    up through the coil's inductance and the fluid's response, section 2.3: below 5 ms).
    Fields: c N s/m, f1 N/V, f2 N/V^2, w m/s, eta 1/s, v V, u(0) V.
    """

    viscous_damping_ns_per_m: float = declare(
        2000.0, unit="N*s/m", domain="non-negative", doc="viscous damping c: the viscous force (4.29) per velocity"
    )
    field_force_per_volt_n_per_v: float = declare(
        400.0, unit="N/V", domain="real", doc="field force (4.30) per command volt f1 (linear term)"
    )
    field_force_per_volt2_n_per_v2: float = declare(
        0.0, unit="N/V**2", domain="real", doc="field force (4.30) per command volt squared f2 (saturation)"
    )
    pre_yield_velocity_m_per_s: float = declare(
        0.02, unit="m/s", domain="positive", doc="velocity w of the pre-yield region, F_tau tanh(xdot / w)"
    )
    eta_per_s: float = declare(200.0, unit="1/s", domain="positive", doc="response rate eta: du/dt = -eta (u - v)")
    voltage_v: float = declare(0.0, unit="V", domain="non-negative", doc="applied command v")
    initial_filter_v: float = declare(0.0, unit="V", domain="non-negative", doc="filter state u at t = 0")
    kind = KIND_DESIGNED
    internal_names = ("filter_u",)
    recommended_dt_s = 5e-4
    command_input = "filter"
    filter_index = 0

    def __post_init__(self) -> None:
        check_fields(self)

    def field_force_n(self, command_v: float | np.ndarray) -> float | np.ndarray:
        """F_tau(u) in N at the command u (V)."""
        return self.field_force_per_volt_n_per_v * command_v + self.field_force_per_volt2_n_per_v2 * command_v**2

    def initial_internal(self) -> np.ndarray:
        """[u] at t = 0 (V)."""
        return np.array([self.initial_filter_v])


def designed_damper(
    viscous_damping_ns_per_m: float, field_half_n: float, field_full_n: float, max_command_v: float, **values: float
) -> DesignedDamper:
    """The :class:`DesignedDamper` whose field force passes through ``field_half_n`` at half
    and ``field_full_n`` at the full command ``max_command_v`` (V), and 0 at 0 V (N):
    f1 = (4 F_half - F_full) / u_max, f2 = 2 (F_full - 2 F_half) / u_max^2. ``values``: the
    other fields (pre-yield velocity, eta, commands)."""
    if not np.isfinite(max_command_v) or max_command_v <= 0.0:
        raise ParameterError(f"must be a positive command, got {max_command_v!r}", element="max_command_v")
    u = max_command_v
    return DesignedDamper(viscous_damping_ns_per_m=viscous_damping_ns_per_m,
                          field_force_per_volt_n_per_v=(4.0 * field_half_n - field_full_n) / u,
                          field_force_per_volt2_n_per_v2=2.0 * (field_full_n - 2.0 * field_half_n) / u**2, **values)


Damper = PassiveDamper | BinghamDamper | DahlDamper | BoucWenDamper | SpencerDamper | DesignedDamper

# The registry of damper models: kind name -> parameter class.
DAMPER_KINDS: dict[str, type[_Damper]] = {
    "passive": PassiveDamper,
    "bingham": BinghamDamper,
    "dahl": DahlDamper,
    "bouc-wen": BoucWenDamper,
    "spencer": SpencerDamper,
    "designed": DesignedDamper,
}


def _kind_class(kind: str) -> type[_Damper]:
    if kind not in DAMPER_KINDS:
        raise ParameterError(f"unknown damper model; choose one of {', '.join(DAMPER_KINDS)}", element=kind)
    return DAMPER_KINDS[kind]


def declared_parameters(kind: str) -> dict[str, Parameter]:
    """name -> (unit, default, domain, doc) of every parameter of the damper model ``kind``."""
    return declared_fields(_kind_class(kind))


def build_damper(kind: str, **params: float) -> Damper:
    """The damper model ``kind`` with ``params`` (SI, by declared name) over its defaults.

    An unknown kind or name, or a value outside its domain, raises :class:`ParameterError`
    naming it.
    """
    cls = _kind_class(kind)
    known = declared_fields(cls)
    for name in params:
        if name not in known:
            raise ParameterError(f"unknown parameter of the {kind} damper; known: {', '.join(known)}", element=name)
    return cls(**params)  # type: ignore[return-value]


def kind_of(damper: object) -> str:
    """The registry name of ``damper``'s model (``"bouc-wen"`` for a :class:`BoucWenDamper`)."""
    for kind, cls in DAMPER_KINDS.items():
        if type(damper) is cls:
            return kind
    raise ParameterError(f"not a damper model: {type(damper).__name__}", element="damper")


@dataclass(frozen=True)
class NamedSet:
    """A named parameter set: the model ``kind``, the damper and the ``source`` of its values."""

    kind: str
    damper: Damper
    source: str


NAMED_SETS: dict[str, NamedSet] = {
    "passive": NamedSet("passive", PassiveDamper(), "no MR damper: the quarter car's own cs, thesis (2.1)-(2.4)"),
    "bingham-thesis": NamedSet("bingham", BinghamDamper(), "thesis Table 2.2"),
    "dahl-thesis": NamedSet("dahl", DahlDamper(), "thesis Table 2.3 (printed without units; SI assumed)"),
    "bouc-wen-thesis": NamedSet(
        "bouc-wen", BoucWenDamper(), "thesis Table 2.4; eta = 0 keeps the filter at u(0) = 0 V (THESIS-NOTES)"
    ),
    "bouc-wen-thesis-u5": NamedSet(
        "bouc-wen", BoucWenDamper(initial_filter_v=5.0),
        "thesis Table 2.4 with the filter started at the applied 5 V (the other reading of eta = 0)",
    ),
    "bouc-wen-jansen-dyke-2000": NamedSet(
        "bouc-wen",
        BoucWenDamper(
            k0_n_per_m=0.0, f0_n=0.0, gamma=300.0, beta=300.0, a=1.2, n=1.0, c0a_ns_per_m=440.0,
            c0b_ns_per_m_v=4400.0, alpha_a_n_per_m=1.0872e5, alpha_b_n_per_m_v=4.9616e5, eta_per_s=50.0,
            voltage_v=0.0, initial_filter_v=0.0,
        ),
        "Jansen & Dyke (2000), Semiactive control strategies for MR dampers: comparative study, "
        "J. Eng. Mech. 126(8) 795-803: the digits of Table 2.4 with their scales (THESIS-NOTES)",
    ),
    "spencer-1997": NamedSet(
        "spencer", SpencerDamper(),
        "Spencer, Dyke, Sain & Carlson (1997), Phenomenological model for magnetorheological dampers, "
        "J. Eng. Mech. 123(3) 230-238: identified modified Bouc-Wen set, in SI",
    ),
}
PARAMETER_SETS: dict[str, Damper] = {name: named.damper for name, named in NAMED_SETS.items()}
PASSIVE = PARAMETER_SETS["passive"]
BINGHAM_THESIS = PARAMETER_SETS["bingham-thesis"]
DAHL_THESIS = PARAMETER_SETS["dahl-thesis"]
BOUC_WEN_THESIS = PARAMETER_SETS["bouc-wen-thesis"]
BOUC_WEN_THESIS_U5 = PARAMETER_SETS["bouc-wen-thesis-u5"]
BOUC_WEN_JANSEN_DYKE_2000 = PARAMETER_SETS["bouc-wen-jansen-dyke-2000"]
SPENCER_1997 = PARAMETER_SETS["spencer-1997"]

# The CLI's --damper choices (the registered kinds) and the named set each one starts from.
DAMPER_NAMES = {
    "passive": "passive",
    "bingham": "bingham-thesis",
    "dahl": "dahl-thesis",
    "bouc-wen": "bouc-wen-thesis",
    "spencer": "spencer-1997",
}


def parameter_set(name: str) -> Damper:
    """A named parameter set of :data:`NAMED_SETS` (or a :data:`DAMPER_NAMES` kind alias)."""
    key = DAMPER_NAMES.get(name, name)
    if key not in PARAMETER_SETS:
        raise ParameterError(
            f"unknown damper; choose one of {', '.join(sorted(set(PARAMETER_SETS) | set(DAMPER_NAMES)))}",
            element=name,
        )
    return PARAMETER_SETS[key]


def damper_force(
    damper: Damper,
    relative_displacement_m: np.ndarray,
    relative_velocity_m_per_s: np.ndarray,
    internal: np.ndarray,
    command_v: float | np.ndarray | None = None,
) -> np.ndarray:
    """Damper force F (N) for arrays of x, xdot and internal states (shape (n_internal, n)).

    Vectorised numpy version of the compiled kernel, used for post-processing and tests.
    ``command_v`` only matters for Dahl (the other models see v through their filter state).
    """
    x = np.asarray(relative_displacement_m, dtype=float)
    xd = np.asarray(relative_velocity_m_per_s, dtype=float)
    s = np.asarray(internal, dtype=float)
    v = damper.command_v if command_v is None else command_v
    if isinstance(damper, PassiveDamper):
        return damper.extra_damping_ns_per_m * xd
    if isinstance(damper, BinghamDamper):
        d = damper
        return (
            d.friction_force_n * np.tanh(xd / d.sign_width_m_per_s)  # (2.10), smooth sgn
            + d.damping_ns_per_m * xd
            + d.offset_force_n
        )
    if isinstance(damper, DahlDamper):
        d = damper
        return d.viscous_ns_per_m * xd + (d.dahl_force_n + d.dahl_force_per_volt_n_per_v * v) * s[0]  # (2.11)
    if isinstance(damper, BoucWenDamper):
        d = damper
        y, u = s[0], s[1]
        c = d.c0a_ns_per_m + d.c0b_ns_per_m_v * u  # (2.15)
        alpha = d.alpha_a_n_per_m + d.alpha_b_n_per_m_v * u  # (2.16)
        return c * xd + d.k0_n_per_m * x + alpha * y + d.f0_n  # (2.14)
    if isinstance(damper, SpencerDamper):
        d = damper
        yy, z, u = s[0], s[1], s[2]
        alpha = d.alpha_a_n_per_m + d.alpha_b_n_per_m_v * u
        c0 = d.c0a_ns_per_m + d.c0b_ns_per_m_v * u
        c1 = d.c1a_ns_per_m + d.c1b_ns_per_m_v * u
        ydot = (alpha * z + c0 * xd + d.k0_n_per_m * (x - yy)) / (c0 + c1)
        return c1 * ydot + d.k1_n_per_m * (x - d.x0_m)
    if isinstance(damper, DesignedDamper):
        return damper.viscous_damping_ns_per_m * xd + damper.field_force_n(s[0]) * np.tanh(
            xd / damper.pre_yield_velocity_m_per_s)
    raise ParameterError(f"not a damper model: {type(damper).__name__}", element="damper")
