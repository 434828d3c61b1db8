"""What the damper's field solution yields: gap profile, fluxes, steel peaks, the field force.

The mesh holds the upper half of the piston (z >= 0); the lower pole mirrors the upper one.
Definitions (SI):
- the mid-gap line is r = R + g/2 over the pole z/2 <= z <= z/2 + L; on it B_r, |B|, |H|
  (from the fluid's own B-H curve) and the yield stress tau_y(H) (4.28) are sampled at 3
  Gauss points per mesh cell;
- the gap flux is the flux crossing the mid-gap cylinder over the pole,
  2 pi r (A(r, z_lo) - A(r, z_hi)); the gap flux density is that flux over 2 pi r L, i.e. the
  network's phi / A2 (4.25);
- the gap entry and exit fluxes cross the pole face r = R and the wall face r = R + g over
  the pole; they are integrated from B_r (Gauss points per cell), independently of the
  potential differences; they differ by the fringing flux leaving through the gap's ends;
- the coil flux is the whole flux rising through the mid-plane z = 0, the largest 2 pi r A(r, 0);
  the leakage fraction is 1 - gap flux / coil flux (flux that closes without crossing the gap
  over a pole: through the coil window, beside the coil, around the pole ends);
- the steel maxima are the largest |B| over the quadrature points of the core, the pole and
  the cylinder wall (local peaks at re-entrant pole corners, where a sharp corner's field is
  singular: they grow under refinement); the section means are the flux through the section
  that carries each part's flux over its area (the network's link densities, mesh-converged);
- the field force is (4.30) with the yield stress averaged along the pole, the viscous force
  (4.29) and the total (4.31) as in :mod:`mrdamper.solvers.valve`.
"""

from __future__ import annotations

import dataclasses
import functools
from dataclasses import dataclass
from types import MappingProxyType

import numpy as np

from mrdamper.solvers import valve
from mrdamper.solvers.fem.magnetostatics import FieldSolution
from mrdamper.solvers.fem.mesh import STEEL_PARTS
from mrdamper.solvers.fluid import FluidModel
from mrdamper.solvers.geometry import DamperGeometry
from mrdamper.solvers.magnetic import MagneticMaterial

_GAUSS_X, _GAUSS_W = np.polynomial.legendre.leggauss(3)
_COIL_FLUX_SAMPLES_PER_CELL = 16


@dataclass(frozen=True, eq=False)
class GapProfile:
    """Fields on the mid-gap line over the pole.

    z_m, weight_m             sample heights and their quadrature weights (m; sum = L)
    radial_flux_density_t     B_r (T, outward positive), flux_density_t |B| (T)
    field_a_per_m             |H| in the fluid (A/m), yield_stress_pa tau_y (Pa)
    """

    radius_m: float
    z_m: np.ndarray
    weight_m: np.ndarray
    radial_flux_density_t: np.ndarray
    flux_density_t: np.ndarray
    field_a_per_m: np.ndarray
    yield_stress_pa: np.ndarray

    @property
    def mean_yield_stress_pa(self) -> float:
        """tau_y averaged along the pole, Pa."""
        return float(self.weight_m @ self.yield_stress_pa / self.weight_m.sum())

    @property
    def mean_field_a_per_m(self) -> float:
        """|H| averaged along the pole, A/m."""
        return float(self.weight_m @ self.field_a_per_m / self.weight_m.sum())


@dataclass(frozen=True, eq=False)
class FieldMap:
    """The field on the tensor grid of the whole piston (the mesh's half mirrored), for plots
    (metres, Wb, T).

    flux_wb[iz, ir]           flux through the circle of radius r_nodes[ir] at z_nodes[iz]
                              (its contours are the flux lines)
    flux_density_t[iz, ir]    mean |B| of the grid cell
    blocks                    (r0, r1, z0, z1, region) of every material block
    """

    r_nodes_m: np.ndarray
    z_nodes_m: np.ndarray
    flux_wb: np.ndarray
    flux_density_t: np.ndarray
    blocks: tuple[tuple[float, float, float, float, str], ...]


@dataclass(frozen=True, eq=False)
class FemResult:
    """Axisymmetric FEM solution of the damper's magnetic circuit at one coil current (SI).

    gap_flux_density_t        mean radial B over the pole on the mid-gap line (phi / A2)
    gap_peak_flux_density_t   largest |B| on the mid-gap line
    steel_max_flux_density_t  largest |B| in each steel part: core, poles, cylinder (local
                              peaks at the pole corners: they grow under refinement)
    steel_mean_flux_density_t section-mean |B| of each part (what the network's link
                              densities estimate; mesh-converged)
    gap_flux_wb, gap_entry_flux_wb, gap_exit_flux_wb, coil_flux_wb, leakage_fraction
                              see the module docstring
    gap_end_flux_wb           upward flux through the gap's lower and upper end over the pole
                              (z = z/2 and z/2 + L, R < r < R + g), integrated from B_z
    field_force_n, viscous_force_n, force_on_n    (4.30), (4.29), (4.31) at velocity_m_per_s
    elements, dofs, newton_iterations, relative_residual   of the solve (the half model)
    relative_change_on_refinement   |B_gap(refined) / B_gap - 1| on one uniform refinement
                              (None when not checked)
    refinement_changes        the same relative change of the gap flux density, the on-state
                              force, the largest steel section mean and the steel peak
                              (None when not checked)
    solution                  the solved field of the base mesh
    field_map                 the field on the grid of the whole piston (for plots)

    The entry, exit and end fluxes and the field map are computed from ``solution`` when first
    read.
    """

    geometry: DamperGeometry
    current_a: float
    velocity_m_per_s: float
    refinement: int
    gap_profile: GapProfile
    gap_flux_density_t: float
    gap_peak_flux_density_t: float
    gap_field_a_per_m: float
    steel_max_flux_density_t: MappingProxyType
    steel_mean_flux_density_t: MappingProxyType
    gap_flux_wb: float
    coil_flux_wb: float
    leakage_fraction: float
    yield_stress_pa: float
    field_coefficient: float
    field_force_n: float
    viscous_force_n: float
    force_on_n: float
    elements: int
    dofs: int
    newton_iterations: int
    relative_residual: float
    relative_change_on_refinement: float | None
    refinement_changes: MappingProxyType | None
    solution: FieldSolution  # the field itself (a start for a neighbouring geometry)

    # What only reports and plots read is computed when first read (a robustness study's
    # samples read none of it: 2.5 ms of an 8 ms warm-started solve).
    @functools.cached_property
    def gap_entry_flux_wb(self) -> float:
        """Flux through the pole face r = R over the pole, Wb (from B_r)."""
        return radial_flux_by_quadrature(self.solution, self.geometry.piston_radius_m, *pole_span(self.geometry))

    @functools.cached_property
    def gap_exit_flux_wb(self) -> float:
        """Flux through the wall face r = R + g over the pole, Wb (from B_r)."""
        wall = self.geometry.piston_radius_m + self.geometry.gap_m
        return radial_flux_by_quadrature(self.solution, wall, *pole_span(self.geometry))

    @functools.cached_property
    def gap_end_flux_wb(self) -> tuple[float, float]:
        """Upward flux through the gap's lower and upper end over the pole, Wb (from B_z)."""
        inner = self.geometry.piston_radius_m
        lower, upper = (axial_flux_by_quadrature(self.solution, z, inner, inner + self.geometry.gap_m)
                        for z in pole_span(self.geometry))
        return lower, upper

    @functools.cached_property
    def field_map(self) -> FieldMap:
        """The field on the tensor grid of the whole piston, for plots."""
        return field_map(self.solution)

    @property
    def steel_max_t(self) -> float:
        """Largest |B| in any steel part, T (a local peak at a pole corner)."""
        return max(self.steel_max_flux_density_t.values())

    @property
    def steel_section_max_t(self) -> float:
        """Largest section-mean |B| of the steel parts, T (the network's link densities)."""
        return max(self.steel_mean_flux_density_t.values())

    def with_changes(self, changes: MappingProxyType | None) -> FemResult:
        """This result with the refinement check of :func:`refinement_changes` attached."""
        gap = None if changes is None else changes["gap_flux_density"]
        return dataclasses.replace(self, relative_change_on_refinement=gap, refinement_changes=changes)

    def summary(self) -> dict:
        """Plain numbers for JSON (keys carry the unit)."""
        return {
            "current_A": self.current_a,
            "gap_flux_density_T": self.gap_flux_density_t,
            "gap_peak_flux_density_T": self.gap_peak_flux_density_t,
            "steel_max_T": self.steel_max_t,
            "steel_section_max_T": self.steel_section_max_t,
            "steel_max_by_part_T": dict(self.steel_max_flux_density_t),
            "steel_section_mean_T": dict(self.steel_mean_flux_density_t),
            "gap_flux_Wb": self.gap_flux_wb,
            "leakage_fraction": self.leakage_fraction,
            "yield_stress_Pa": self.yield_stress_pa,
            "field_force_N": self.field_force_n,
            "force_on_N": self.force_on_n,
            "mesh": {"elements": self.elements, "dofs": self.dofs, "refinement": self.refinement},
            "newton": {"iterations": self.newton_iterations, "relative_residual": self.relative_residual},
            "convergence": {
                "relative_change_on_refinement": self.relative_change_on_refinement,
                "by_quantity": None if self.refinement_changes is None else dict(self.refinement_changes),
            },
        }


def _line_samples(nodes: np.ndarray, lo: float, hi: float) -> tuple[np.ndarray, np.ndarray]:
    """3 Gauss points per mesh cell between the mesh lines lo and hi, and their weights (m)."""
    lines = nodes[(nodes >= lo - 1e-12) & (nodes <= hi + 1e-12)]
    mid, half = 0.5 * (lines[1:] + lines[:-1]), 0.5 * np.diff(lines)
    return (mid[:, None] + half[:, None] * _GAUSS_X).ravel(), (half[:, None] * _GAUSS_W).ravel()


def pole_span(geometry: DamperGeometry) -> tuple[float, float]:
    """(z_lo, z_hi) of the upper pole, m."""
    half = geometry.coil_width_m / 2.0
    return half, half + geometry.pole_length_m


def _mid_gap_radius(geometry: DamperGeometry) -> float:
    return geometry.piston_radius_m + geometry.gap_m / 2.0


def _radial_flux(solution: FieldSolution, radius_m: float, z_lo: float, z_hi: float) -> float:
    """Flux (Wb, outward +) through the cylinder r = radius between z_lo and z_hi, from A."""
    a_lo, a_hi = solution.potential_at(np.array([radius_m, radius_m]), np.array([z_lo, z_hi]))
    return float(2.0 * np.pi * radius_m * (a_lo - a_hi))


def radial_flux_by_quadrature(solution: FieldSolution, radius_m: float, z_lo: float, z_hi: float) -> float:
    """The same flux (Wb) integrated from B_r, int B_r 2 pi r dz, Gauss points per mesh cell
    (radius and z_lo, z_hi in m, the heights on mesh lines)."""
    z, w = _line_samples(solution.region_mesh.z_nodes_m, z_lo, z_hi)
    br, _ = solution.flux_density_at(np.full_like(z, radius_m), z)
    return float(2.0 * np.pi * radius_m * (w @ br))


def axial_flux_by_quadrature(solution: FieldSolution, z_m: float, r_lo: float, r_hi: float) -> float:
    """Flux (Wb, upward +) through the annulus r_lo < r < r_hi at height z, int B_z 2 pi r dr
    (z and r_lo, r_hi in m, the radii on mesh lines)."""
    r, w = _line_samples(solution.region_mesh.r_nodes_m, r_lo, r_hi)
    _, bz = solution.flux_density_at(r, np.full_like(r, z_m))
    return float(2.0 * np.pi * (w @ (bz * r)))


def gap_flux_density(solution: FieldSolution, geometry: DamperGeometry) -> float:
    """Gap flux density in T: the flux crossing the mid-gap cylinder over the pole divided by
    2 pi (R + g/2) L, the network's phi / A2 (4.25)."""
    radius = _mid_gap_radius(geometry)
    flux = abs(_radial_flux(solution, radius, *pole_span(geometry)))
    return float(flux / (2.0 * np.pi * radius * geometry.pole_length_m))


def gap_profile(solution: FieldSolution, geometry: DamperGeometry, fluid: FluidModel,
                fluid_material: MagneticMaterial) -> GapProfile:
    """Fields on the mid-gap line over the pole."""
    radius = _mid_gap_radius(geometry)
    z, weight = _line_samples(solution.region_mesh.z_nodes_m, *pole_span(geometry))
    br, bz = solution.flux_density_at(np.full_like(z, radius), z)
    b = np.hypot(br, bz)
    h = np.array([abs(fluid_material.field_from_flux_density(float(x))) for x in b])
    tau = np.array([fluid.yield_stress_pa(float(x)) for x in h])  # (4.28)
    return GapProfile(radius_m=radius, z_m=z, weight_m=weight, radial_flux_density_t=br, flux_density_t=b,
                      field_a_per_m=h, yield_stress_pa=tau)


def steel_maxima(solution: FieldSolution) -> MappingProxyType:
    """Largest |B| (T) over the quadrature points of each steel part."""
    br, bz = solution.flux_density_at_quadrature()
    b = np.hypot(br, bz)
    return MappingProxyType({
        part: float(b[solution.region_mesh.elements_in(*regions)].max())
        for part, regions in STEEL_PARTS.items()
    })


def steel_section_means(solution: FieldSolution, geometry: DamperGeometry) -> MappingProxyType:
    """Mean |B| (T) over the cross-section of each steel part that carries its flux: the core
    disc r < Rc at z = 0, the pole cylinder r = Rc, the wall annulus at z = 0; the
    counterparts of the network's links 8, 1/7 and 4 (4.25)."""
    rc, inner = geometry.core_radius_m, geometry.piston_radius_m + geometry.gap_m
    outer = inner + geometry.cylinder_thickness_m
    core, wall_in, wall_out = solution.flux_through_circle(np.array([rc, inner, outer]), np.zeros(3))
    pole = abs(_radial_flux(solution, rc, *pole_span(geometry)))
    return MappingProxyType({
        "core": float(abs(core) / (np.pi * rc**2)),
        "poles": float(pole / (2.0 * np.pi * rc * geometry.pole_length_m)),
        "cylinder": float(abs(wall_out - wall_in) / (np.pi * (outer**2 - inner**2))),
    })


def coil_flux(solution: FieldSolution, geometry: DamperGeometry) -> float:
    """The flux rising through the mid-plane z = 0 (Wb): the largest 2 pi r A(r, 0)."""
    outer = geometry.piston_radius_m + geometry.gap_m + geometry.cylinder_thickness_m
    lines = solution.region_mesh.r_nodes_m
    lines = lines[lines <= outer + 1e-12]
    r = np.concatenate([
        np.linspace(a, b, _COIL_FLUX_SAMPLES_PER_CELL, endpoint=False)[1:]
        for a, b in zip(lines[:-1], lines[1:], strict=True)
    ] + [lines[1:]])
    return float(np.max(solution.flux_through_circle(r, np.zeros_like(r))))


def field_map(solution: FieldSolution) -> FieldMap:
    """Flux function at the grid vertices and mean |B| per grid cell, mirrored about z = 0."""
    rm = solution.region_mesh
    nr, nz = len(rm.r_nodes_m), len(rm.z_nodes_m)
    p = rm.mesh.p
    ir, iz = np.searchsorted(rm.r_nodes_m, p[0]), np.searchsorted(rm.z_nodes_m, p[1])  # exact: same arrays
    flux = np.zeros((nz, nr))
    flux[iz, ir] = 2.0 * np.pi * p[0] * solution.potential[solution.basis.nodal_dofs[0]]
    br, bz = solution.flux_density_at_quadrature()
    dx = solution.basis.dx
    mean_b = (np.hypot(br, bz) * dx).sum(axis=1) / dx.sum(axis=1)
    cells = np.zeros((nz - 1, nr - 1))
    cells[rm.cell_index[1], rm.cell_index[0]] = mean_b
    blocks = tuple(rm.layout.blocks())
    mirrored = tuple((r0, r1, -z1, -z0, name) for r0, r1, z0, z1, name in blocks)
    return FieldMap(rm.r_nodes_m, np.concatenate((-rm.z_nodes_m[:0:-1], rm.z_nodes_m)),
                    np.vstack((flux[:0:-1], flux)), np.vstack((cells[::-1], cells)), mirrored + blocks)


def build_result(
    solution: FieldSolution,
    geometry: DamperGeometry,
    current_a: float,
    *,
    fluid: FluidModel,
    fluid_material: MagneticMaterial,
    velocity_m_per_s: float,
    leakage_fraction: float | None = None,
) -> FemResult:
    """Every output of one damper solve; ``leakage_fraction`` overrides the computed one
    (used at 0 A, where there is no flux and the low-field limit is reported). The
    refinement check is attached by :meth:`FemResult.with_changes`."""
    profile = gap_profile(solution, geometry, fluid, fluid_material)
    z_lo, z_hi = pole_span(geometry)
    gap_flux = abs(_radial_flux(solution, profile.radius_m, z_lo, z_hi))
    total = coil_flux(solution, geometry)
    if leakage_fraction is None:
        leakage_fraction = 1.0 - gap_flux / total
    tau = profile.mean_yield_stress_pa
    off = valve.damper_force(geometry, 0.0, velocity_m_per_s, fluid=fluid)  # viscous part, Ap, Q
    w = valve.gap_width(geometry.piston_radius_m, geometry.gap_m)
    c = valve.field_coefficient(off.flow_rate_m3_per_s, fluid.viscosity_pa_s, w, geometry.gap_m, tau)
    # (4.30) over the pole length L with tau_y averaged along the pole, the valve's reading of L
    field = valve.field_force(c, tau, geometry.pole_length_m, off.piston_area_m2, geometry.gap_m, velocity_m_per_s)
    return FemResult(
        geometry=geometry,
        current_a=current_a,
        velocity_m_per_s=velocity_m_per_s,
        refinement=solution.region_mesh.refinement,
        gap_profile=profile,
        gap_flux_density_t=gap_flux_density(solution, geometry),  # (4.25) phi / A2
        gap_peak_flux_density_t=float(profile.flux_density_t.max()),
        gap_field_a_per_m=profile.mean_field_a_per_m,
        steel_max_flux_density_t=steel_maxima(solution),
        steel_mean_flux_density_t=steel_section_means(solution, geometry),
        gap_flux_wb=gap_flux,
        coil_flux_wb=total,
        leakage_fraction=float(leakage_fraction),
        yield_stress_pa=tau,
        field_coefficient=float(c),
        field_force_n=float(field),
        viscous_force_n=float(off.viscous_n),
        force_on_n=float(off.viscous_n + field),  # (4.31)
        elements=int(solution.region_mesh.mesh.nelements),
        dofs=solution.dofs,
        newton_iterations=solution.iterations,
        relative_residual=solution.relative_residual,
        relative_change_on_refinement=None,
        refinement_changes=None,
        solution=solution,
    )


def refinement_changes(coarse: FemResult, fine: FemResult) -> MappingProxyType:
    """|fine / coarse - 1| of the gap flux density, the on-state force, the largest steel
    section mean and the steel peak (the peak sits at a re-entrant pole corner, where the
    field of a sharp corner is singular: it keeps growing under refinement)."""
    pairs = {
        "gap_flux_density": (coarse.gap_flux_density_t, fine.gap_flux_density_t),
        "force_on": (coarse.force_on_n, fine.force_on_n),
        "steel_section_max": (coarse.steel_section_max_t, fine.steel_section_max_t),
        "steel_peak": (coarse.steel_max_t, fine.steel_max_t),
    }
    return MappingProxyType({k: abs(b / a - 1.0) if a != 0.0 else abs(b) for k, (a, b) in pairs.items()})
