"""The fast magnetic model against the field solution (issue 14), as constraint blocks.

The verdicts on the gap flux density and the on-state force (REQ-CMP-001..003, REQ-DMP-002)
come from the B-H reluctance network of :mod:`mrdamper.solvers.magnetic` (PAR-FORCE-SAT-ON), with
its gap fringe, coil-window leakage and distributed steel paths (:mod:`mrdamper.solvers.magnetic_network`).
``MagneticsCrossCheck`` solves the same damper, at one coil current, with that network and
with the axisymmetric nonlinear FEM of :mod:`mrdamper.solvers.fem` (same steel and fluid
curves, same calibrated fluid), and returns both and their deviation; analyses/magnetics.yaml
runs it at 0.5, 1 and 2 A for the variant's geometry and ``WorstDeviation`` keeps the largest
gap deviation for REQ-CMP-020. The cases solve the base mesh only (no refinement check: the
change on refinement is below 0.03 % for both designs, benchmarks/design.py). Over a batch of
designs (the robustness study) the field solutions start from the reference design's (the
study's nominal: solved from A = 0 once more per process) on the same mesh topology, its field
and its factorised Jacobian, so that each design's result depends on that design and the
nominal alone, not on the rest of its batch (every design is solved cold when the nominal's
fails); without a reference they start from the batch's first converged one. The tolerance
(1e-8 relative residual) is the same, so the results agree with cold solves to that tolerance.
"""

from __future__ import annotations

import functools
from collections.abc import Mapping, Sequence
from typing import TYPE_CHECKING, Any

from mrdamper.solvers import valve
from mrdamper.sysml.elements import ConstraintBlock

from .blocks import constraint
from .damper_design import GEOMETRY, GEOMETRY_UNITS, MATERIAL_BINDINGS, MATERIAL_UNITS, geometry_of, materials_of

if TYPE_CHECKING:
    from mrdamper.solvers.fem import FemResult

BINDINGS = {**GEOMETRY, "turns": "MRDamper.Electromagnet.Coil.turns",
            "rod_radius": "MRDamper.Geometry.Piston.rod_radius",
            "viscosity": "MRDamper.Fluid.viscosity", "yield_scale": "MRDamper.Fluid.yield_scale",
            "velocity": "MRDamper.design_velocity", **MATERIAL_BINDINGS}
OUTPUTS = {
    "network_gap_flux_density": "T", "fem_gap_flux_density": "T", "gap_deviation": "percent",
    "network_steel_max": "T", "fem_steel_section_max": "T", "fem_steel_peak": "T",
    "network_force": "N", "fem_force": "N", "force_deviation": "percent", "leakage_fraction": "",
}


def _deviation_pct(fast: float, field: float) -> float:
    return 100.0 * abs(fast / field - 1.0)


def _cross_check(rod_radius: float, viscosity: float, yield_scale: float, current: float, velocity: float,
                 steel_permeability: float, steel_polarization: float, volume_fraction: float,
                 **geometry_values: float) -> dict[str, float]:
    return _solve(rod_radius, viscosity, yield_scale, current, velocity, steel_permeability, steel_polarization,
                  volume_fraction, **geometry_values)[0]


def _cross_check_batch(calls: Sequence[Mapping[str, Any]], reference: Mapping[str, Any] | None = None
                       ) -> list[dict[str, float] | Exception]:
    """:func:`_cross_check` of each call. Given a ``reference`` call (a study's nominal design)
    whose field converges, every field starts from that one (on the same mesh topology: its field
    and factorised Jacobian, so that no call needs a factorisation of its own); given one that is
    empty or fails, every call is solved from A = 0, so a call's result never depends on the
    others; without a reference, the fields start from the first call's that converges. A call
    that fails is returned as its exception."""
    results: list[dict[str, float] | Exception] = []
    start = None if not reference else _reference_field(tuple(sorted(reference.items())))
    chain = reference is None
    for call in calls:
        try:
            outputs, field = _solve(**call, start=start)
        except Exception as err:  # noqa: BLE001 - the evaluator makes it this sample's ERROR
            results.append(err)
            continue
        if start is None and chain:
            start = field
        results.append(outputs)
    return results


@functools.lru_cache(maxsize=8)
def _reference_field(call: tuple[tuple[str, Any], ...]) -> FemResult | None:
    """The field solution of a reference call (its items, sorted) from A = 0, solved once per
    process (apart from the nominal evaluation's own solve, which is not kept: a process-wide
    memo of the plain function would serve later evaluations results the evaluator's cache
    rules know nothing of); None when it fails."""
    try:
        return _solve(**dict(call))[1]
    except Exception:  # noqa: BLE001 - each call of the batch meets its own error
        return None


def _solve(rod_radius: float, viscosity: float, yield_scale: float, current: float, velocity: float,
           steel_permeability: float, steel_polarization: float, volume_fraction: float,
           start: FemResult | None = None, **geometry_values: float) -> tuple[dict[str, float], FemResult]:
    """The cross-check's outputs and the field solution they come from."""
    from mrdamper.solvers.fem import solve_axisymmetric  # noqa: PLC0415 - scikit-fem only when run
    geometry = geometry_of(**geometry_values, rod_radius=rod_radius)
    steel, fluid = materials_of(viscosity, yield_scale, steel_permeability, steel_polarization, volume_fraction)
    network = valve.damper_force(geometry, current, velocity, fluid=fluid, magnetic_model="nonlinear", steel=steel)
    field = solve_axisymmetric(geometry, current, steel=steel, fluid=fluid, velocity_m_per_s=velocity,
                               check_convergence=False, start=start)
    return {
        "network_gap_flux_density": network.gap_flux_density_t, "fem_gap_flux_density": field.gap_flux_density_t,
        "gap_deviation": _deviation_pct(network.gap_flux_density_t, field.gap_flux_density_t),
        "network_steel_max": network.magnetic.steel_max_flux_density_t,
        "fem_steel_section_max": field.steel_section_max_t, "fem_steel_peak": field.steel_max_t,
        "network_force": network.total_n, "fem_force": field.force_on_n,
        "force_deviation": _deviation_pct(network.total_n, field.force_on_n),
        "leakage_fraction": field.leakage_fraction,
    }, field


def _worst(low: float, mid: float, high: float) -> dict[str, float]:
    return {"worst": max(low, mid, high)}


def constraints() -> list[ConstraintBlock]:
    """The cross-check of the reluctance network against the axisymmetric FEM at one current, and
    the largest of three gap deviations (percent)."""
    return [
        constraint("MagneticsCrossCheck", _cross_check, batch=_cross_check_batch,
                   name="Reluctance network against the field solution",
                   inputs={**GEOMETRY_UNITS, "turns": "", "rod_radius": "m", "viscosity": "Pa*s", "yield_scale": "",
                           "current": "A", "velocity": "m/s", **MATERIAL_UNITS},
                   outputs=OUTPUTS, defaults=BINDINGS,
                   equation="B-H network (4.11)-(4.25) vs axisymmetric nonlinear FEM; "
                            "deviation = 100 |B_net / B_fem - 1|"),
        constraint("WorstDeviation", _worst, name="Largest of three deviations",
                   inputs={"low": "percent", "mid": "percent", "high": "percent"}, outputs={"worst": "percent"},
                   equation="worst = max(low, mid, high)"),
    ]
