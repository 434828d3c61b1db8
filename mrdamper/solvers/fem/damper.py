"""The damper's magnetic circuit by nonlinear axisymmetric FEM: :func:`solve_axisymmetric`.

Materials: the steel of the piston core, the poles and the cylinder wall follows a B-H
curve (Frohlich-Kennelly low-carbon steel by default, as the nonlinear reluctance network);
the MR fluid in the gap and around the piston follows the fluid's B-H curve (Carlson's
MRF-132DG); the coil window and the air outside the cylinder are non-magnetic. The coil's
ampere-turns N I are spread over its window (R - Rc) x z as a uniform azimuthal current
density.
"""

from __future__ import annotations

import numpy as np

from mrdamper.errors import ParameterError
from mrdamper.solvers import checks, valve
from mrdamper.solvers.calibration import default_calibration
from mrdamper.solvers.fem.layouts import solve_layout
from mrdamper.solvers.fem.magnetostatics import FieldSolution
from mrdamper.solvers.fem.mesh import (
    CELLS_ACROSS_GAP,
    DAMPER_OPEN_SIDES,
    FAR_FIELD_FACTOR,
    damper_layout,
)
from mrdamper.solvers.fem.results import FemResult, build_result, refinement_changes
from mrdamper.solvers.fluid import CarlsonFluid, FluidModel
from mrdamper.solvers.geometry import DamperGeometry
from mrdamper.solvers.magnetic import (
    FrohlichKennellySteel,
    LinearMaterial,
    MagneticMaterial,
)

#: Largest coil current the field solver accepts, A (the circuit-study limit of valve.py).
MAX_CURRENT_A = valve.CURRENT_CHECK_LIMIT_A
#: Current of the low-field solve that gives the leakage and convergence figures at 0 A.
LOW_FIELD_CURRENT_A = 1e-3

STEEL_REGIONS = ("core", "pole", "cylinder")
FLUID_REGIONS = ("gap", "gap_coil", "fluid")
NON_MAGNETIC_REGIONS = ("coil", "air")
VACUUM = LinearMaterial(relative_permeability=1.0)
#: Most uniform refinements of the base mesh (one more is solved by the convergence check).
MAX_REFINEMENT = 3


def damper_materials(steel: MagneticMaterial, fluid: MagneticMaterial,
                     non_magnetic: MagneticMaterial) -> dict[str, MagneticMaterial]:
    """The B-H curve of every region of :func:`~mrdamper.solvers.fem.mesh.damper_layout`."""
    out = dict.fromkeys(NON_MAGNETIC_REGIONS, non_magnetic)
    out.update(dict.fromkeys(STEEL_REGIONS, steel))
    out.update(dict.fromkeys(FLUID_REGIONS, fluid))
    return out


def _curve_of(fluid: FluidModel) -> MagneticMaterial:
    """The B-H curve of a fluid: its ``magnetic_curve``, else the fluid itself when it is a
    magnetic material, else Carlson's MRF-132DG curve."""
    curve = getattr(fluid, "magnetic_curve", None)
    if curve is not None:
        return curve
    if hasattr(fluid, "field_from_flux_density"):
        return fluid  # type: ignore[return-value]
    return CarlsonFluid().magnetic_curve


def solve_axisymmetric(
    geometry: DamperGeometry,
    current_a: float,
    *,
    steel: MagneticMaterial | None = None,
    fluid: FluidModel | None = None,
    fluid_curve: MagneticMaterial | None = None,
    refinement: int = 0,
    cells_across_gap: int = CELLS_ACROSS_GAP,
    far_field_factor: float = FAR_FIELD_FACTOR,
    velocity_m_per_s: float = valve.DESIGN_VELOCITY_M_PER_S,
    check_convergence: bool = True,
    start: FemResult | None = None,
) -> FemResult:
    """Nonlinear axisymmetric FEM of the piston's magnetic circuit at a coil current (A).

    geometry            R, Rc, L, g, t, the coil width z and turns N (m, count); the
                        calibrated ones are ``calibration.thesis_geometry()`` and
                        ``optimization.optimized_geometry()``
    current_a           0 .. :data:`MAX_CURRENT_A`; at 0 A the fields are zero and the
                        leakage and convergence figures are the low-field limits
    steel               B-H curve of the core, poles and wall (Frohlich-Kennelly by default)
    fluid               MR fluid: yield stress (4.28) and viscosity (4.29); the calibrated
                        fluid of :func:`~mrdamper.solvers.calibration.default_calibration`
                        by default
    fluid_curve         B-H curve of the fluid regions: by default the fluid's own (its
                        ``magnetic_curve`` if it has one: the same table for fluids that
                        differ only in viscosity or yield stress), else Carlson's MRF-132DG
    refinement          uniform refinements of the base mesh (0 .. 3)
    velocity_m_per_s    piston velocity of the force (4.29)-(4.31)
    check_convergence   also solve on one refinement more and report the relative change
                        of the gap flux density, the force and the steel densities
    start               a solution of a neighbouring design (another geometry, the same
                        mesh topology): the iteration starts from its field instead of A = 0
                        and steps with its factorised Jacobian while that contracts (see
                        :func:`~mrdamper.solvers.fem.magnetostatics.solve_magnetostatics`),
                        to the same tolerance; unused otherwise
    """
    current_a = checks.in_range("current_a", current_a, 0.0, MAX_CURRENT_A, "A")
    velocity_m_per_s = checks.finite("velocity_m_per_s", velocity_m_per_s)
    if checks.count("refinement", refinement) > MAX_REFINEMENT:
        raise ParameterError(f"must be at most {MAX_REFINEMENT}, got {refinement!r}", element="refinement")
    layout = damper_layout(geometry, cells_across_gap=cells_across_gap, far_field_factor=far_field_factor)
    steel = FrohlichKennellySteel() if steel is None else steel
    fluid = default_calibration().fluid if fluid is None else fluid
    if fluid_curve is None:
        fluid_curve = _curve_of(fluid)
    materials = damper_materials(steel, fluid_curve, VACUUM)
    solved_at = current_a if current_a > 0.0 else LOW_FIELD_CURRENT_A
    coil = {"coil": geometry.coil_turns * solved_at / 2.0}  # the half of the window above the mid-plane
    begin = start.solution if start is not None and start.refinement == refinement else None
    base = solve_layout(layout, materials, coil, refinement=refinement, open_sides=DAMPER_OPEN_SIDES, start=begin)
    options = {"fluid": fluid, "fluid_material": fluid_curve, "velocity_m_per_s": velocity_m_per_s}
    low_field = build_result(base, geometry, solved_at, **options)
    changes = None
    if check_convergence:
        fine = solve_layout(layout, materials, coil, refinement=refinement + 1, open_sides=DAMPER_OPEN_SIDES,
                            start=base)
        changes = refinement_changes(low_field, build_result(fine, geometry, solved_at, **options))
    if current_a > 0.0:
        return low_field.with_changes(changes)
    zero = FieldSolution(base.region_mesh, base.basis, np.zeros_like(base.potential), base.reluctivity, 0, 0.0)
    return build_result(zero, geometry, 0.0, leakage_fraction=low_field.leakage_fraction, **options
                        ).with_changes(changes)
