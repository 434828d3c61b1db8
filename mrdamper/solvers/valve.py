"""Annular-valve damping force of the MR piston, thesis (4.26)-(4.31).

Readings of thesis slips (THESIS-NOTES):
- (4.26) Ap = pi (R^2 - r_rod^2): the printed plus is read as a minus (piston area less rod
  area) and the printed Rc^2/4 as a rod of radius Rc/2 unless the geometry gives one.
- (4.30) c = 2.07 + 12 Q eta / (12 Q eta + 0.4 w g^2 tau_y) (Yang, Spencer, Carlson, Sain
  2002); the printed 2 + ... with g^3 is not dimensionless.
- w in (4.29)-(4.30) is the mean circumference of the annular gap, 2 pi (R + g/2) (the
  parallel-plate width of the unrolled annulus).
- The flow length of the viscous term is the whole piston, 2L + z as printed in (4.29); the
  field term acts over the pole length L as printed in (4.30).
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass

from scipy import optimize

from mrdamper.errors import ParameterError
from mrdamper.solvers import magnetic
from mrdamper.solvers.checks import in_range, positive
from mrdamper.solvers.fluid import FluidModel
from mrdamper.solvers.geometry import DamperGeometry
from mrdamper.solvers.magnetic_materials import MagneticMaterial

MAX_CURRENT_A = 2.0  # thesis section 4.3: 0-2 A
CURRENT_CHECK_LIMIT_A = 10.0 * MAX_CURRENT_A  # beyond the 0-2 A design range, for studies of the circuit only
DESIGN_VELOCITY_M_PER_S = 0.5  # thesis (4.10) rounded; 7 cm at 1.2 Hz gives 0.528 m/s


# ---------------------------------------------------------------- equations, any numeric type
def piston_area(R, rod_radius):  # noqa: ANN001, ANN201, N803
    """Ap = pi (R^2 - r_rod^2) in m^2, (4.26) with the minus reading."""
    return math.pi * (R**2 - rod_radius**2)  # (4.26) read with a minus


def flow_rate(Ap, velocity):  # noqa: ANN001, ANN201, N803
    """Q = Ap x'_p in m^3/s, (4.27)."""
    return Ap * velocity  # (4.27)


def gap_width(R, g):  # noqa: ANN001, ANN201, N803
    """w = 2 pi (R + g/2), mean circumference of the annular gap in m."""
    return 2 * math.pi * (R + g / 2)


def viscous_force(viscosity, Q, flow_length, Ap, w, g):  # noqa: ANN001, ANN201, N803
    """F_eta = [1 + w g x'_p / (2 Q)] 12 eta Q (2L + z) Ap / (w g^3) in N, (4.29).

    With Q = Ap x'_p the bracket is 1 + w g / (2 Ap); it is written that way so that the
    force is defined (zero) at zero velocity.
    """
    return (1 + w * g / (2 * Ap)) * 12 * viscosity * Q * flow_length * Ap / (w * g**3)  # (4.29)


def field_coefficient(Q, viscosity, w, g, yield_stress):  # noqa: ANN001, ANN201, N803
    """c = 2.07 + 12 Q eta / (12 Q eta + 0.4 w g^2 tau_y), dimensionless, (4.30)."""
    if yield_stress <= 0:
        return 3.07  # no field: the limit of (4.30) as tau_y -> 0 (and defined at Q = 0)
    viscous = 12 * abs(Q) * viscosity
    return 2.07 + viscous / (viscous + 0.4 * w * g**2 * yield_stress)  # (4.30) 2.07 and g^2


def field_force(coefficient, yield_stress, L, Ap, g, velocity):  # noqa: ANN001, ANN201, N803
    """F_tau = c tau_y L Ap / g sgn(x'_p) in N, (4.30)."""
    sign = (velocity > 0) - (velocity < 0)
    return coefficient * yield_stress * L * Ap / g * sign  # (4.30)


# ---------------------------------------------------------------- top level
@dataclass(frozen=True)
class ForceBreakdown:
    """Damper force at one current and velocity (SI; forces signed like the velocity)."""

    current_a: float
    velocity_m_per_s: float
    viscous_n: float
    field_n: float
    total_n: float
    gap_flux_density_t: float
    gap_field_a_per_m: float
    yield_stress_pa: float
    flow_rate_m3_per_s: float
    piston_area_m2: float
    field_coefficient: float
    magnetic: magnetic.MagneticSolution


def damper_force(
    geometry: DamperGeometry,
    current_a: float,
    velocity_m_per_s: float,
    *,
    fluid: FluidModel,
    magnetic_model: str = "linear",
    steel: MagneticMaterial | None = None,
) -> ForceBreakdown:
    """Viscous, field and total damper force (N), (4.26)-(4.31), at a coil current (A)
    and a piston velocity (m/s).

    ``fluid`` is the MR fluid (the calibrated MRF-132DG is
    :func:`mrdamper.solvers.calibration.calibrated_fluid`). ``magnetic_model`` is
    ``"linear"`` (the thesis, mu_r 5.5 / 1600) or ``"nonlinear"`` (B-H curves: ``steel``'s, by
    default Frohlich-Kennelly low-carbon steel, and the fluid's).
    """
    if not 0.0 <= current_a <= CURRENT_CHECK_LIMIT_A or not math.isfinite(current_a):
        raise ParameterError(f"must be between 0 and {CURRENT_CHECK_LIMIT_A:g} A, got {current_a!r}",
                             element="current_a")
    if not math.isfinite(velocity_m_per_s):
        raise ParameterError(f"must be finite, got {velocity_m_per_s!r}", element="velocity_m_per_s")
    if magnetic_model == "linear":
        circuit = magnetic.solve_linear(geometry, current_a)
    elif magnetic_model == "nonlinear":
        circuit = magnetic.solve_nonlinear(
            geometry, current_a, steel=steel, fluid=fluid if hasattr(fluid, "field_from_flux_density") else None
        )
    else:
        raise ParameterError("must be 'linear' or 'nonlinear'", element="magnetic_model")
    R, g, L = geometry.piston_radius_m, geometry.gap_m, geometry.pole_length_m  # noqa: N806
    ap = piston_area(R, geometry.effective_rod_radius_m)  # (4.26)
    q = flow_rate(ap, velocity_m_per_s)  # (4.27)
    w = gap_width(R, g)
    f_visc = viscous_force(fluid.viscosity_pa_s, q, 2 * L + geometry.coil_width_m, ap, w, g)  # (4.29)
    tau = fluid.yield_stress_pa(circuit.gap_field_a_per_m)  # (4.28)
    c = field_coefficient(q, fluid.viscosity_pa_s, w, g, tau)
    f_field = field_force(c, tau, L, ap, g, velocity_m_per_s)  # (4.30)
    return ForceBreakdown(
        current_a=current_a,
        velocity_m_per_s=velocity_m_per_s,
        viscous_n=f_visc,
        field_n=f_field,
        total_n=f_visc + f_field,  # (4.31)
        gap_flux_density_t=circuit.gap_flux_density_t,
        gap_field_a_per_m=circuit.gap_field_a_per_m,
        yield_stress_pa=tau,
        flow_rate_m3_per_s=q,
        piston_area_m2=ap,
        field_coefficient=c,
        magnetic=circuit,
    )


def current_for_force(
    geometry: DamperGeometry,
    force_n: float,
    velocity_m_per_s: float,
    *,
    fluid: FluidModel,
    max_current_a: float = CURRENT_CHECK_LIMIT_A,
    magnetic_model: str = "nonlinear",
    tolerance_a: float = 1e-6,
    steel: MagneticMaterial | None = None,
) -> float:
    """The smallest coil current (A) at which the total force (4.31) at ``velocity_m_per_s``
    reaches ``force_n`` (N); 0 when the off-state force already does, +inf when not even
    ``max_current_a`` does. The force rises with the current; Brent's method finds where it
    crosses ``force_n`` to within a quarter of ``tolerance_a``, and the current returned is that
    root plus half the tolerance: at least the crossing and less than ``tolerance_a`` above it
    (what bisection to ``tolerance_a`` guarantees), in about half its force evaluations.
    ``steel`` is the B-H curve of the nonlinear circuit (see :func:`damper_force`).
    """
    def total(current_a: float) -> float:
        return damper_force(geometry, current_a, velocity_m_per_s, fluid=fluid, magnetic_model=magnetic_model,
                            steel=steel).total_n

    return current_reaching(total, force_n, max_current_a=max_current_a, tolerance_a=tolerance_a)


def current_reaching(total_force: Callable[[float], float], force_n: float, *,
                     max_current_a: float = CURRENT_CHECK_LIMIT_A, tolerance_a: float = 1e-6) -> float:
    """The smallest current (A) at which ``total_force(current)`` (N, rising with the current: the
    reluctance network's or a field solution's) reaches ``force_n`` (N), as :func:`current_for_force`
    says: 0 when the force at 0 A does, +inf when not even ``max_current_a`` does."""
    positive("force_n", force_n)
    in_range("max_current_a", max_current_a, 0.0, CURRENT_CHECK_LIMIT_A, "A")
    in_range("tolerance_a", tolerance_a, 1e-12, CURRENT_CHECK_LIMIT_A, "A")  # finer meets brentq's own rtol

    def shortfall(current_a: float) -> float:
        return total_force(current_a) - force_n

    ends = {0.0: shortfall(0.0)}
    if ends[0.0] >= 0.0:
        return 0.0
    ends[max_current_a] = shortfall(max_current_a)
    if ends[max_current_a] < 0.0:
        return math.inf

    def bracketed(current_a: float) -> float:  # brentq starts at both ends: they are known
        known = ends.get(current_a)
        return shortfall(current_a) if known is None else known

    root = optimize.brentq(bracketed, 0.0, max_current_a, xtol=0.25 * tolerance_a)
    return min(float(root) + 0.5 * tolerance_a, max_current_a)


def force_current_curve(
    geometry: DamperGeometry,
    velocity_m_per_s: float = DESIGN_VELOCITY_M_PER_S,
    *,
    max_current_a: float = MAX_CURRENT_A,
    points: int = 21,
    fluid: FluidModel,
    magnetic_model: str = "linear",
) -> list[ForceBreakdown]:
    """Total force against current 0..max (thesis figure 4.4)."""
    if points < 2:
        raise ParameterError("needs at least 2 points", element="points")
    return [
        damper_force(
            geometry, max_current_a * k / (points - 1), velocity_m_per_s,
            fluid=fluid, magnetic_model=magnetic_model,
        )
        for k in range(points)
    ]


def dynamic_range(
    geometry: DamperGeometry,
    velocity_m_per_s: float = DESIGN_VELOCITY_M_PER_S,
    *,
    max_current_a: float = MAX_CURRENT_A,
    fluid: FluidModel,
    magnetic_model: str = "linear",
) -> float:
    """D = F(I_max) / F(0), dimensionless (the D of (4.33))."""
    on = damper_force(geometry, max_current_a, velocity_m_per_s, fluid=fluid, magnetic_model=magnetic_model)
    off = damper_force(geometry, 0.0, velocity_m_per_s, fluid=fluid, magnetic_model=magnetic_model)
    if off.total_n == 0.0:
        raise ParameterError("is undefined at zero velocity", element="dynamic_range")
    return on.total_n / off.total_n
