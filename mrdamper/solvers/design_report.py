"""What a design achieves, and the proof that the thesis box admits no saturation-aware design.

:func:`design_report` states the forces, flux densities, coil loading and every margin of a
geometry under a :class:`~mrdamper.solvers.optimization.DesignProblem`; :func:`thesis_box_bound`
bounds the field force reachable anywhere in the thesis box (Tables 4.1/4.2) when the steel
may not exceed its knee. Both read the optimizer's problem; neither searches.
"""

from __future__ import annotations

import itertools
from dataclasses import dataclass
from types import MappingProxyType

import numpy as np

from mrdamper.solvers import magnetic, valve
from mrdamper.solvers.calibration import calibrated_fluid, default_calibration
from mrdamper.solvers.fluid import FluidModel
from mrdamper.solvers.geometry import (
    DEFAULT_BOUNDS_M,
    DESIGN_VARIABLES,
    MM,
    DamperGeometry,
)
from mrdamper.solvers.design_limits import MAX_STEEL_FLUX_DENSITY_T
from mrdamper.solvers.optimization import (
    MIN_OFF_STATE_FORCE_N,
    MIN_ON_STATE_FORCE_N,
    DesignProblem,
    evaluate,
    outer_diameter,
    saturation_aware_problem,
)


def design_report(
    geometry: DamperGeometry, problem: DesignProblem | None = None, *, fluid: FluidModel | None = None
) -> dict:
    """Forces at 0 A and I_max with both circuits, B_gap, steel max B, coil current
    density and every margin of ``problem`` (default :func:`saturation_aware_problem`).
    SI values, keys carry the unit."""
    fluid = calibrated_fluid() if fluid is None else fluid
    problem = saturation_aware_problem() if problem is None else problem
    v, i_max = problem.velocity_m_per_s, problem.max_current_a
    ev = evaluate(geometry, problem, fluid=fluid)
    out: dict = {
        "geometry_mm": geometry.as_mm(),
        "outer_diameter_mm": outer_diameter(geometry) / MM,
        "off_state_force_N": ev.off_state_force_n,
    }
    for model in ("linear", "nonlinear"):
        on = valve.damper_force(geometry, i_max, v, fluid=fluid, magnetic_model=model)
        out[model] = {
            "on_state_force_N": on.total_n,
            "dynamic_range": on.total_n / ev.off_state_force_n,
            "gap_flux_density_T": on.gap_flux_density_t,
            "steel_max_flux_density_T": on.magnetic.steel_max_flux_density_t,
            "link_flux_density_T": dict(zip(magnetic.LINK_NAMES, on.magnetic.link_flux_density_t, strict=True)),
            "saturated_links": list(on.magnetic.saturated_links),
        }
    out["coil_current_density_A_per_mm2"] = ev.coil_current_density_a_per_m2 / 1e6
    out["magnetic_model_of_constraints"] = problem.magnetic_model
    out["margins"] = dict(ev.margins)
    out["feasible"] = ev.feasible
    return out


@dataclass(frozen=True)
class BoxBound:
    """Upper bounds over a box on what an unsaturated design can give (N)."""

    max_field_force_n: float
    max_field_force_at: tuple[float, ...]
    max_on_state_force_n: float
    needed_field_force_n: float
    min_on_state_force_n: float
    grid_points: int

    @property
    def infeasible(self) -> bool:
        """True if the field force of no unsaturated design can lift an off-state force
        under the cap (826 N + 5 %) to the on-state minimum."""
        return bool(self.max_field_force_n < self.needed_field_force_n)

    @property
    def infeasible_without_cap(self) -> bool:
        """True if even the largest viscous plus field force stays below the on-state
        minimum (the off-state cap dropped)."""
        return bool(self.max_on_state_force_n < self.min_on_state_force_n)


def thesis_box_bound(
    bounds: dict[str, tuple[float, float]] | MappingProxyType = DEFAULT_BOUNDS_M,
    problem: DesignProblem | None = None,
    *,
    points: int = 7,
    fluid: FluidModel | None = None,
) -> BoxBound:
    """Bound the field force of unsaturated designs over a box (default the thesis box).

    The series circuit has one flux, so B_i = B_gap A2 / A_i in every link; no steel link
    above B_s (1.5 T) means B_gap <= B_s min_steel(A_i) / A2. The fluid's B-H curve and
    yield stress are monotone and c <= 3.07 in (4.30), so F_tau <= 3.07 tau_y(B_gap,max) L
    Ap / g whatever the coil, turns or steel curve. The viscous force (4.29) does not
    depend on the current, so F_on = F_off + F_tau: with F_off under the cap (826 N + 5 %)
    F_tau must reach 2150 N - cap. The bound is maximized on a ``points``^5 grid (it is
    smooth and varies by a few percent between grid nodes; the result is reported with the
    margin to what is needed). The default problem is the saturation-aware one with the thesis's
    own force targets (826/2150 N), so the bound answers for the thesis's reading; the c / c_crit
    targets of the ``optimized`` design (959/2494 N) ask for more still.
    """
    fluid = calibrated_fluid() if fluid is None else fluid
    if problem is None:
        problem = saturation_aware_problem(bounds, force_range_n=(MIN_OFF_STATE_FORCE_N, MIN_ON_STATE_FORCE_N))
    limit = problem.max_steel_flux_density_t or MAX_STEEL_FLUX_DENSITY_T
    cap = problem.max_off_state_force_n
    axes = [[float(v) for v in np.linspace(*bounds[n], points)] for n in DESIGN_VARIABLES]
    best_field, best_at, best_total, count = 0.0, (), 0.0, 0
    z = default_calibration().coil_width_m  # (4.29) flow length 2L + z, z from the calibration
    for R, Rc, L, g, t in itertools.product(*axes):  # noqa: N806
        if Rc >= R:
            continue
        count += 1
        areas = magnetic.link_areas(R, Rc, L, g, t)  # (4.15)-(4.22)
        b_gap = limit * min(areas[i] for i in magnetic.STEEL_LINKS) / areas[1]
        h_gap = fluid.field_from_flux_density(b_gap) if hasattr(fluid, "field_from_flux_density") else (
            b_gap / (magnetic.MU0 * magnetic.FLUID_RELATIVE_PERMEABILITY)
        )
        tau = fluid.yield_stress_pa(h_gap)  # (4.28)
        ap = valve.piston_area(R, Rc / 2)  # (4.26)
        f_tau = 3.07 * tau * L * ap / g  # (4.30) with c at its largest
        q = valve.flow_rate(ap, problem.velocity_m_per_s)
        w = valve.gap_width(R, g)
        f_visc = valve.viscous_force(fluid.viscosity_pa_s, q, 2 * L + z, ap, w, g)
        if f_tau > best_field:
            best_field, best_at = f_tau, (R, Rc, L, g, t)
        best_total = max(best_total, f_visc + f_tau)
    needed = problem.min_on_state_force_n - (cap if cap is not None else 0.0)
    return BoxBound(best_field, best_at, best_total, needed, problem.min_on_state_force_n, count)
