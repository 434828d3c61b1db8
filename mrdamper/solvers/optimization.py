"""Geometric optimization of the MR damper, thesis section 4.4, (4.32)-(4.34).

- the search: :func:`mrdamper.solvers.pattern_search.hooke_jeeves` (bound-constrained);
- the weighted objective (4.33), J = a1 F_on / F_t + a2 tau_gap / tau_sat + a3 D / D_t,
  maximized under (4.34) 0 < B < B_max, 0 < I <= 2 A, bounds on G, and (4.6)-(4.7): F_off >=
  826 N at 0 A, F_on >= 2150 N at 2 A, at 0.5 m/s (penalty on the relative violation). Beyond
  (4.34): F_off <= 826 N x 1.05 (the 5 % tolerance of 4.2), or the search drives the off-state
  force (ride comfort) to twice its minimum. The thesis prints no weights or targets: a1 = a2
  = a3 = 1/3, F_t = 2150 N, D_t = 2150 / 826, tau_sat the fluid's saturation yield stress,
  tau_gap the gap's yield stress (the reading of (4.33)'s tau_d / tau_y).
- :func:`pareto_front`: epsilon-constraint sweep (max F_on s.t. F_off <= eps), non-dominated points.

Saturation-aware design (beyond the thesis). With the thesis's own reluctance network the
core (link 8, A8 = pi Rc^2) carries the whole flux, so B_core = B_gap A2 / A8 =
B_gap 2 L (R + g/2) / Rc^2: 1.3039 T in the gap of the thesis geometry is 10.1 T in the
core, which no steel carries. :func:`saturation_aware_problem` adds to (4.34)

- steel: the largest flux density of the steel links at I_max <= 1.5 T (low-carbon steel
  knee, :data:`mrdamper.solvers.magnetic.STEEL_SATURATION_LIMIT_T`);
- the on-state force, B_gap and the steel flux densities from the *nonlinear* circuit
  (Frohlich-Kennelly steel, Carlson fluid B-H), so a design that would saturate loses its
  force instead of passing on paper;
- coil: the N calibrated turns at I_max must fit the coil window (R - Rc) x z at a copper
  fill factor of 0.6 with a current density <= 12 A/mm^2 (see
  :data:`~mrdamper.solvers.design_limits.MAX_COIL_CURRENT_DENSITY_A_PER_M2`); without it the search shrinks the coil
  window to nothing to widen the core; the coil width z is a variable of the search
  (:data:`COIL_WIDTH_ENVELOPE_M`): with the calibrated 10 mm no envelope geometry keeps the
  steel at 1.5 T once the network has leakage (docs/fem.md);
- package: outer diameter 2 (R + g + t) <= 80 mm (:data:`~mrdamper.solvers.design_limits.MAX_OUTER_DIAMETER_M`);
- force range: (4.6)-(4.7) read as damping ratios c / c_crit of the corner (F = zeta 2
  sqrt(K_s M_s) v: 959 N off, 2494 N on at 0.5 m/s) instead of the thesis's zeta x F_max
  (826/2150 N), which would give the corner only zeta 0.215/0.56 (REQ-SYS-003/004);

and searches the wider :data:`DESIGN_ENVELOPE_M`; :func:`optimized_design` is the ``optimized``
variant's design. The thesis problem (:class:`DesignProblem` defaults: linear circuit, thesis
box, no steel or coil constraint) is kept for the reproduction.
"""

from __future__ import annotations

import dataclasses
import functools
import math
import time
from collections.abc import Sequence
from dataclasses import dataclass, field
from types import MappingProxyType

import numpy as np

from mrdamper.errors import ParameterError
from mrdamper.solvers import spring, valve
from mrdamper.solvers.checks import positive
from mrdamper.solvers.calibration import calibrated_fluid, thesis_geometry
from mrdamper.solvers.design_limits import (COIL_FILL_FACTOR, DEFAULT_LIMITS, MAX_GAP_FLUX_DENSITY_T, DesignLimits,
                                            coil_current_density, outer_diameter)
from mrdamper.solvers.fluid import FluidModel
from mrdamper.solvers.magnetic_materials import FrohlichKennellySteel
from mrdamper.solvers.geometry import (
    DEFAULT_BOUNDS_M,
    DESIGN_VARIABLES,
    MM,
    DamperGeometry,
)
from mrdamper.solvers.pattern_search import hooke_jeeves

# the thesis's own problem (Tables 4.1/4.2); the saturation-aware one reads (4.6)-(4.7) as c / c_crit
MIN_OFF_STATE_FORCE_N = 826.0  # (4.6): 0.25 x 3306 N (826 N reading, not 726 N)
MIN_ON_STATE_FORCE_N = 2150.0  # (4.7)
OFF_STATE_TOLERANCE = 0.05  # section 4.2: "a tolerance of 5 percent" on the off-state force
#: Design envelope (lower, upper) in m of the saturation-aware search, wider than the
#: thesis box of Tables 4.1/4.2 (:data:`mrdamper.solvers.geometry.DEFAULT_BOUNDS_M`):
#:
#: - R 15-32 mm: monotube pistons run from 36 mm (small cars) to 46 mm (the common
#:   passenger-car size) and 60-65 mm (large-bore SUV / light-truck units); 2R = 64 mm is
#:   the large-bore end. An MR piston also carries the coil, so it sits at the large end.
#: - Rc 6-28 mm: the box only bounds it by R - 4 mm at the largest R; the coupled limit is
#:   the coil window, checked by the current-density constraint, and Rc < R by the geometry.
#: - L 10-25 mm: pole length; with z 10 mm the piston 2L + z is 30-60 mm long, a piston and valve stack.
#: - g 0.8-2.0 mm: MR valve gaps are commonly 0.5-2 mm (LORD/Carlson design guidance); below
#:   about 0.8 mm the off-state force and the sensitivity to tolerances (4.1) grow fast.
#: - t 5-15 mm: the cylinder is the flux return (link 4), thicker than the 1.5-2.5 mm tube of a
#:   conventional damper; 15 mm keeps the outer diameter 2 (R + g + t) below about 100 mm.
DESIGN_ENVELOPE_M = MappingProxyType(
    {
        "piston_radius_m": (15.0 * MM, 32.0 * MM),
        "core_radius_m": (6.0 * MM, 28.0 * MM),
        "pole_length_m": (10.0 * MM, 25.0 * MM),
        "gap_m": (0.8 * MM, 2.0 * MM),
        "cylinder_thickness_m": (5.0 * MM, 15.0 * MM),
    }
)


#: Coil width z when the design chooses it (saturation-aware problem), m: 5-30 mm keeps the piston
#: 2L + z at 25-80 mm, a monotube piston that carries its coil (a judgement, as the envelope above;
#: the calibration's 10 mm is the thesis piston's coil). A wider window lets the core grow without
#: crowding the copper; its cost is the viscous length 2L + z of (4.29), limited by the off-state cap.
COIL_WIDTH_ENVELOPE_M = (5.0 * MM, 30.0 * MM)


# ---------------------------------------------------------------- design problem
@dataclass(frozen=True, kw_only=True)
class DesignProblem:
    """Settings of the optimization (4.33)-(4.34); SI units."""

    velocity_m_per_s: float = valve.DESIGN_VELOCITY_M_PER_S
    max_current_a: float = valve.MAX_CURRENT_A
    min_off_state_force_n: float = MIN_OFF_STATE_FORCE_N
    min_on_state_force_n: float = MIN_ON_STATE_FORCE_N
    max_off_state_force_n: float | None = MIN_OFF_STATE_FORCE_N * (1 + OFF_STATE_TOLERANCE)
    max_gap_flux_density_t: float = MAX_GAP_FLUX_DENSITY_T
    weights: tuple[float, float, float] = (1 / 3, 1 / 3, 1 / 3)
    target_force_n: float = MIN_ON_STATE_FORCE_N
    target_dynamic_range: float = MIN_ON_STATE_FORCE_N / MIN_OFF_STATE_FORCE_N
    penalty: float = 100.0  # weight of the exact L1 penalty on relative violations
    bounds: dict[str, tuple[float, float]] = field(default_factory=lambda: dict(DEFAULT_BOUNDS_M))
    #: circuit of the on-state force, B_gap and steel densities: "linear" (the thesis) or
    #: "nonlinear" (B-H curves; a saturating design loses force)
    magnetic_model: str = "linear"
    #: steel saturation constraint, T (None: reported only, as in the thesis)
    max_steel_flux_density_t: float | None = None
    #: coil-fit constraint, A/m^2 at I_max (None: not imposed, as in the thesis)
    max_coil_current_density_a_per_m2: float | None = None
    coil_fill_factor: float = COIL_FILL_FACTOR
    #: package constraint on 2 (R + g + t), m (None: not imposed, as in the thesis)
    max_outer_diameter_m: float | None = None
    #: bounds on the coil width z when the search chooses it too, m (None: z is the base's, as in the thesis)
    coil_width_bounds_m: tuple[float, float] | None = None
    #: the B-H circuit's steel (None: Frohlich-Kennelly low-carbon steel) and the fluid's iron volume
    #: fraction (None: the fluid's own), for the nonlinear circuit
    steel: FrohlichKennellySteel | None = None
    fluid_volume_fraction: float | None = None

    def __post_init__(self) -> None:
        if not 0.0 < self.max_current_a <= valve.MAX_CURRENT_A:
            raise ParameterError("must satisfy 0 < I <= 2 A (4.34)", element="max_current_a")
        if self.velocity_m_per_s <= 0.0:
            raise ParameterError("must be positive", element="velocity_m_per_s")
        if set(self.bounds) != set(DESIGN_VARIABLES):
            raise ParameterError(f"must bound exactly {DESIGN_VARIABLES}", element="bounds")
        if self.magnetic_model not in ("linear", "nonlinear"):
            raise ParameterError("must be 'linear' or 'nonlinear'", element="magnetic_model")
        if self.max_steel_flux_density_t is not None and not self.max_steel_flux_density_t > 0.0:
            raise ParameterError("must be positive", element="max_steel_flux_density_t")
        limit = self.max_coil_current_density_a_per_m2
        if limit is not None and not limit > 0.0:
            raise ParameterError("must be positive", element="max_coil_current_density_a_per_m2")
        if not 0.0 < self.coil_fill_factor <= 1.0:
            raise ParameterError("must be in (0, 1]", element="coil_fill_factor")
        if self.max_outer_diameter_m is not None and not self.max_outer_diameter_m > 0.0:
            raise ParameterError("must be positive", element="max_outer_diameter_m")
        z = self.coil_width_bounds_m
        if z is not None and not 0.0 < z[0] < z[1]:
            raise ParameterError(f"must be 0 < low < high, got {z!r}", element="coil_width_bounds_m")

    @property
    def variables(self) -> tuple[str, ...]:
        """The search's variables: the design variables, and ``coil_width_m`` when it is free."""
        return (*DESIGN_VARIABLES, "coil_width_m") if self.coil_width_bounds_m is not None else DESIGN_VARIABLES

    def limits(self, name: str) -> tuple[float, float]:
        """(low, high) bound of a search variable, m."""
        return self.coil_width_bounds_m if name == "coil_width_m" else self.bounds[name]  # type: ignore[return-value]

    def geometry(self, base: DamperGeometry, x: Sequence[float]) -> DamperGeometry:
        """``base`` with the search vector ``x`` (m, in :attr:`variables` order) set."""
        if self.coil_width_bounds_m is not None:
            base = base.replace(coil_width_m=float(x[-1]))
        return base.with_design_vector(list(x[: len(DESIGN_VARIABLES)]))


def saturation_aware_problem(
    bounds: dict[str, tuple[float, float]] | MappingProxyType | None = None,
    *,
    force_range_n: tuple[float, float] | None = None,
    velocity_m_per_s: float = valve.DESIGN_VELOCITY_M_PER_S,
    limits: DesignLimits = DEFAULT_LIMITS,
) -> DesignProblem:
    """(4.33)-(4.34) plus steel <= 1.5 T and the coil fit, nonlinear circuit; over ``bounds`` if
    given (e.g. the thesis box), else ``limits.envelope_m``, else :data:`DESIGN_ENVELOPE_M`.

    ``force_range_n`` (N) is the off-state minimum (the 5 % tolerance above it is the cap) and
    the on-state minimum at ``velocity_m_per_s`` (m/s); by default the damping ratios 0.25 and
    0.65 of the section 4.3 corner read as c / c_crit (959/2494 N at 0.5 m/s,
    :func:`mrdamper.solvers.spring.realised_force_range`), not the thesis's zeta x F_max
    (826/2150 N, which give that corner 0.215/0.56). The model passes its own values. The coil
    width z is a variable of the search too, within :data:`COIL_WIDTH_ENVELOPE_M` (the turns
    stay the calibrated N; the current density constraint holds them to the window). ``limits``
    are the coil current, flux densities, current density, package and envelope the design must
    keep.
    """
    low, high = spring.realised_force_range(velocity_m_per_s) if force_range_n is None else force_range_n
    positive("off-state force", low)
    positive("on-state force", high)
    given = limits.envelope_m
    envelope = DESIGN_ENVELOPE_M if given is None else dict(zip(DESIGN_VARIABLES, given, strict=True))
    return DesignProblem(
        bounds=dict(envelope if bounds is None else bounds),
        velocity_m_per_s=velocity_m_per_s,
        max_current_a=limits.max_current_a,
        min_off_state_force_n=low,
        max_off_state_force_n=low * (1 + OFF_STATE_TOLERANCE),
        min_on_state_force_n=high,
        target_force_n=high,
        target_dynamic_range=high / low,
        magnetic_model="nonlinear",
        max_gap_flux_density_t=limits.max_gap_flux_density_t,
        max_steel_flux_density_t=limits.max_steel_flux_density_t,
        max_coil_current_density_a_per_m2=limits.max_coil_current_density_a_per_m2,
        max_outer_diameter_m=limits.max_outer_diameter_m,
        coil_fill_factor=limits.coil_fill_factor,
        coil_width_bounds_m=COIL_WIDTH_ENVELOPE_M,
        steel=limits.steel,
        fluid_volume_fraction=limits.fluid_volume_fraction,
    )


@dataclass(frozen=True)
class Evaluation:
    """One design evaluated: forces, flux density, objective and constraint margins."""

    geometry: DamperGeometry
    off_state_force_n: float
    on_state_force_n: float
    dynamic_range: float
    gap_flux_density_t: float
    steel_max_flux_density_t: float
    saturated_links: tuple[str, ...]
    objective: float
    margins: dict[str, float]
    magnetic_model: str = "linear"
    coil_current_density_a_per_m2: float = math.nan

    @property
    def feasible(self) -> bool:
        """True when every constraint margin is met (>= 0)."""
        return all(v >= 0.0 for v in self.margins.values())


def evaluate(
    geometry: DamperGeometry, problem: DesignProblem | None = None, *, fluid: FluidModel | None = None
) -> Evaluation:
    """Forces, objective (4.33) and constraint margins (4.34) of one geometry.

    Margins are positive when met: off-state force - 826 N, on-state force - 2150 N,
    B_max - B, and for every design variable the distance (m) to its nearer bound; when the
    problem imposes them, steel limit - steel max B (T) and current-density limit - coil
    current density (A/mm^2). Forces and densities at I_max come from
    ``problem.magnetic_model``.
    """
    fluid = calibrated_fluid() if fluid is None else fluid
    problem = DesignProblem() if problem is None else problem
    phi = problem.fluid_volume_fraction
    if phi is not None and getattr(fluid, "volume_fraction", phi) != phi:
        fluid = dataclasses.replace(fluid, volume_fraction=phi)  # type: ignore[type-var]
    off = valve.damper_force(geometry, 0.0, problem.velocity_m_per_s, fluid=fluid)
    on = valve.damper_force(
        geometry, problem.max_current_a, problem.velocity_m_per_s, fluid=fluid,
        magnetic_model=problem.magnetic_model, steel=problem.steel,
    )
    j_coil = coil_current_density(geometry, problem.max_current_a, fill_factor=problem.coil_fill_factor)
    fluid_model = fluid
    d = on.total_n / off.total_n
    a1, a2, a3 = problem.weights
    objective_value = (
        a1 * on.total_n / problem.target_force_n
        + a2 * on.yield_stress_pa / fluid_model.saturation_yield_stress_pa
        + a3 * d / problem.target_dynamic_range
    )  # (4.33)
    margins = {
        "off_state_force_N": off.total_n - problem.min_off_state_force_n,  # (4.6)
        "on_state_force_N": on.total_n - problem.min_on_state_force_n,  # (4.7)
        "off_state_force_cap_N": (
            math.inf if problem.max_off_state_force_n is None
            else problem.max_off_state_force_n - off.total_n
        ),  # 5 % tolerance of section 4.2
        "gap_flux_density_T": problem.max_gap_flux_density_t - on.gap_flux_density_t,  # (4.34)
    }
    if problem.max_steel_flux_density_t is not None:  # beyond (4.34): no saturated steel
        margins["steel_flux_density_T"] = (
            problem.max_steel_flux_density_t - on.magnetic.steel_max_flux_density_t
        )
    if problem.max_coil_current_density_a_per_m2 is not None:  # beyond (4.34): coil fits
        margins["coil_current_density_A_per_mm2"] = (
            problem.max_coil_current_density_a_per_m2 - j_coil
        ) / 1e6
    if problem.max_outer_diameter_m is not None:  # beyond (4.34): package
        margins["outer_diameter_m"] = problem.max_outer_diameter_m - outer_diameter(geometry)
    for name in problem.variables:
        low, high = problem.limits(name)
        value = getattr(geometry, name)
        margins[f"{name}_bound"] = min(value - low, high - value)  # (4.34) G_min <= G <= G_max
    return Evaluation(
        geometry=geometry,
        off_state_force_n=off.total_n,
        on_state_force_n=on.total_n,
        dynamic_range=d,
        gap_flux_density_t=on.gap_flux_density_t,
        steel_max_flux_density_t=on.magnetic.steel_max_flux_density_t,
        saturated_links=on.magnetic.saturated_links,
        objective=objective_value,
        margins=margins,
        magnetic_model=problem.magnetic_model,
        coil_current_density_a_per_m2=j_coil,
    )


def _penalized(ev: Evaluation, problem: DesignProblem, *, smooth: bool = False) -> float:
    m = ev.margins
    violation = (
        max(0.0, -m["off_state_force_N"]) / problem.min_off_state_force_n
        + max(0.0, -m["on_state_force_N"]) / problem.min_on_state_force_n
        + max(0.0, -m["gap_flux_density_T"]) / problem.max_gap_flux_density_t
        + max(0.0, -m["off_state_force_cap_N"]) / problem.min_off_state_force_n
    )
    if "steel_flux_density_T" in m:
        violation += max(0.0, -m["steel_flux_density_T"]) / problem.max_steel_flux_density_t
    if "coil_current_density_A_per_mm2" in m:
        violation += max(0.0, -m["coil_current_density_A_per_mm2"]) * 1e6 / (
            problem.max_coil_current_density_a_per_m2
        )
    if "outer_diameter_m" in m:
        violation += max(0.0, -m["outer_diameter_m"]) / problem.max_outer_diameter_m
    if smooth:  # quadratic penalty: easy to follow along a ridge, slightly infeasible
        return -ev.objective + 10.0 * problem.penalty * violation**2
    return -ev.objective + problem.penalty * violation  # exact (L1) penalty


@dataclass(frozen=True)
class OptimizationResult:
    """What :func:`optimize` found: the best evaluation, the accepted base points in order, the
    number of evaluations, the wall time in s, and the problem solved."""
    best: Evaluation
    history: tuple[Evaluation, ...]
    evaluations: int
    seconds: float
    problem: DesignProblem

    @property
    def geometry(self) -> DamperGeometry:
        """The optimum's geometry."""
        return self.best.geometry


def optimize(
    base: DamperGeometry | None = None,
    problem: DesignProblem | None = None,
    *,
    start: str = "both",
    fluid: FluidModel | None = None,
    min_step: float = 1e-5,
) -> OptimizationResult:
    """Hooke-Jeeves search of (4.33) subject to (4.34) over ``problem.variables``; ``base``
    supplies N and, unless the problem frees it, z (default: the calibrated thesis geometry).
    ``start`` is ``"lower"`` (the lower bounds, as the thesis's iterations start),
    ``"center"``, or ``"both"`` (default: both starts, the better feasible result kept; a
    pattern search can stall on a curved active constraint). The history holds the
    accepted base points of the kept run (Tables 4.1/4.2 style). ``min_step`` is the
    final step of the rough phase as a fraction of each range (the polish stops at a
    tenth of it). A trial point that is not a valid geometry (Rc >= R, possible in a box
    wider than the thesis's) is rejected by an infinite merit.
    """
    fluid = calibrated_fluid() if fluid is None else fluid
    problem = DesignProblem() if problem is None else problem
    base = thesis_geometry() if base is None else base
    lower = [problem.limits(n)[0] for n in problem.variables]
    upper = [problem.limits(n)[1] for n in problem.variables]
    center = [(a + b) / 2 for a, b in zip(lower, upper, strict=True)]
    starts = {"lower": [lower], "center": [center], "both": [lower, center]}
    if start not in starts:
        raise ParameterError("must be 'lower', 'center' or 'both'", element="start")
    t0 = time.perf_counter()

    def merit(x: Sequence[float], smooth: bool) -> float:
        try:
            geometry = problem.geometry(base, x)
        except ParameterError:
            return math.inf  # not a geometry (Rc >= R): the pattern search steps back
        return _penalized(evaluate(geometry, problem, fluid=fluid), problem, smooth=smooth)

    pairs = []
    for x0 in starts[start]:
        # phase 1 quadratic penalty (follows the active-constraint ridge), phase 2 exact
        # penalty from there (lands on the feasible side)
        rough = hooke_jeeves(lambda x: merit(x, True), x0, lower, upper, min_step=min_step)
        polish = hooke_jeeves(
            lambda x: merit(x, False), rough.x, lower, upper, initial_step=0.01,
            min_step=min_step / 10.0,
        )
        pairs.append((rough, polish))
    rough, result = min(pairs, key=lambda pair: pair[1].value)
    evaluations = sum(r.evaluations + p.evaluations for r, p in pairs)
    history = tuple(
        evaluate(problem.geometry(base, step.x), problem, fluid=fluid)
        for step in (*rough.history, *result.history[1:])
    )
    best = evaluate(problem.geometry(base, result.x), problem, fluid=fluid)
    return OptimizationResult(best, history, evaluations, time.perf_counter() - t0, problem)


@dataclass(frozen=True)
class ParetoPoint:
    """One non-dominated design of :func:`pareto_front`: off-state and on-state forces (N) at the
    problem's velocity and maximum current, their ratio (dimensionless) and the geometry."""
    off_state_force_n: float
    on_state_force_n: float
    dynamic_range: float
    geometry: DamperGeometry


def pareto_front(
    base: DamperGeometry | None = None,
    problem: DesignProblem | None = None,
    *,
    points: int = 8,
    fluid: FluidModel | None = None,
) -> list[ParetoPoint]:
    """Non-dominated (F_off low, F_on high) designs by an epsilon-constraint sweep.

    For eps between the smallest and largest off-state force found in the box, maximize
    F_on subject to F_off <= eps and B <= B_max (the 826/2150 N limits are not imposed, so
    the front shows what the box can give). Deterministic.
    """
    fluid = calibrated_fluid() if fluid is None else fluid
    problem = DesignProblem() if problem is None else problem
    base = thesis_geometry() if base is None else base
    lower = [problem.limits(n)[0] for n in problem.variables]
    upper = [problem.limits(n)[1] for n in problem.variables]
    center = [(a + b) / 2 for a, b in zip(lower, upper, strict=True)]
    v, i_max = problem.velocity_m_per_s, problem.max_current_a

    def forces(x: Sequence[float]) -> tuple[float, float, float]:
        geo = problem.geometry(base, x)
        off = valve.damper_force(geo, 0.0, v, fluid=fluid)
        on = valve.damper_force(geo, i_max, v, fluid=fluid)
        return off.total_n, on.total_n, on.gap_flux_density_t

    f_min = hooke_jeeves(lambda x: forces(x)[0], center, lower, upper, min_step=1e-3).value
    f_max = -hooke_jeeves(lambda x: -forces(x)[0], center, lower, upper, min_step=1e-3).value
    found: list[ParetoPoint] = []
    for eps in np.linspace(f_min, f_max, points):

        def penalized(x: Sequence[float], eps: float = float(eps)) -> float:
            off, on, b = forces(x)
            violation = max(0.0, off - eps) / eps + max(0.0, b - problem.max_gap_flux_density_t)
            return -on / problem.target_force_n + problem.penalty * violation**2 + violation

        res = hooke_jeeves(penalized, center, lower, upper, min_step=1e-4)
        off, on, _ = forces(res.x)
        if off <= eps * (1 + 1e-3):
            found.append(ParetoPoint(off, on, on / off, problem.geometry(base, res.x)))
    front = [
        p for p in found
        if not any(
            (q.off_state_force_n <= p.off_state_force_n and q.on_state_force_n >= p.on_state_force_n)
            and (q.off_state_force_n < p.off_state_force_n or q.on_state_force_n > p.on_state_force_n)
            for q in found
        )
    ]
    return sorted(front, key=lambda p: p.off_state_force_n)


# ---------------------------------------------------------------- saturation-aware design
@functools.lru_cache(maxsize=8)
def optimized_design(
    force_range_n: tuple[float, float] | None = None,
    velocity_m_per_s: float = valve.DESIGN_VELOCITY_M_PER_S,
    limits: DesignLimits = DEFAULT_LIMITS,
) -> OptimizationResult:
    """The design of the project's ``optimized`` variant (cached, deterministic).

    Hooke-Jeeves search of (4.33) under :func:`saturation_aware_problem` (with these force
    targets in N at ``velocity_m_per_s`` in m/s; default the section 4.3 corner's; and ``limits``) over
    :data:`DESIGN_ENVELOPE_M` and :data:`COIL_WIDTH_ENVELOPE_M`, N from the default calibration. The geometry is
    ``optimized_design().geometry`` (a :class:`DamperGeometry`); see :func:`optimized_geometry`.
    """
    problem = saturation_aware_problem(force_range_n=force_range_n, velocity_m_per_s=velocity_m_per_s, limits=limits)
    return optimize(problem=problem, min_step=1e-4)


def optimized_geometry(
    force_range_n: tuple[float, float] | None = None,
    velocity_m_per_s: float = valve.DESIGN_VELOCITY_M_PER_S,
    limits: DesignLimits = DEFAULT_LIMITS,
) -> DamperGeometry:
    """``optimized_design(...).geometry``: the geometry of the ``optimized`` variant."""
    return optimized_design(force_range_n, velocity_m_per_s, limits).geometry
