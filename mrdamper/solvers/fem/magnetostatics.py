"""Nonlinear axisymmetric magnetostatics in the azimuthal vector potential A_phi(r, z).

B = curl(A e_phi): B_r = -dA/dz, B_z = (1/r) d(rA)/dr = dA/dr + A/r. The weak form of
curl(nu(|B|) curl A) = J keeps the 1/r of the axisymmetric curl and the r of the volume
element 2 pi r dr dz (the 2 pi cancels):

    int nu(|B|) (B . curl v) r dr dz = int J v r dr dz,   curl v = (-dv/dz, dv/dr + v/r),

with A = 0 on the axis (symmetry) and on the far boundary (the field runs along it); a side
named in ``open_sides`` keeps the natural condition H x n = 0 instead (the field crosses it
normally: the mid-plane of a symmetric device, or the cut through an infinitely long one).
Quadratic Lagrange quadrilaterals (skfem ``ElementQuad2``, 3 x 3 Gauss points): the test
functions that survive the axis condition vanish like r there, so v/r stays bounded and no
quadrature point lies on r = 0.
The flux through the circle of radius r at height z is 2 pi r A(r, z).

Newton's method with the exact Jacobian

    int [nu curl du . curl v + kappa (B . curl du)(B . curl v)] r dr dz,
    kappa = (dnu/d|B|) / |B| = (dH/dB - nu) / B^2,

and a backtracking line search on the residual norm; converged when the residual of the free
degrees of freedom is at most :data:`NEWTON_TOLERANCE` times the source vector's norm, a
:class:`~mrdamper.errors.SolverError` after :data:`MAX_NEWTON_ITERATIONS` steps.

What depends on the mesh only (the basis, the curl of every basis function at every quadrature
point, the Dirichlet degrees of freedom and the sparsity of the Jacobian) is a
:class:`Discretisation`, built once per mesh (:func:`discretisation`) and shared by every
solve on it: the currents of one geometry, the Newton steps and line-search trials of one
solve. Each Newton step assembles its element matrices as one batched product and adds them
into the fixed pattern, in place of a form evaluated per pair of basis functions; the answers
are those of the same weak form (tests/solvers/fem/test_fem_assembly.py checks the assembly
against scikit-fem's). The first step from A = 0 solves with the Jacobian at zero field, which
depends on each region's initial reluctivity and not on the current: its factorisation is kept
with the discretisation, so the currents of one geometry factorise it once (the same matrix,
hence the same factors and the same bits, whichever current comes first). A solve started from a
neighbouring design's field on the same mesh topology steps with that design's factorised
Jacobian (a chord method: one triangular solve a step) while each step leaves at most a quarter
of the residual, and falls back to Newton otherwise; it stops at the same tolerance.
"""

from __future__ import annotations

import threading
import weakref
from collections.abc import Callable, Mapping
from dataclasses import dataclass, field

import numpy as np
import skfem
from scipy.sparse import csc_matrix
from scipy.sparse.linalg import SuperLU, splu

from mrdamper.errors import ParameterError, SolverError
from mrdamper.solvers import checks
from mrdamper.solvers.fem.materials import Reluctivity
from mrdamper.solvers.fem.mesh import RegionMesh
from mrdamper.solvers.fem.probes import probes_of

NEWTON_TOLERANCE = 1e-8  # relative residual ||R|| / ||F||
MAX_NEWTON_ITERATIONS = 40
MAX_STEP_HALVINGS = 12
#: A chord step (a neighbour's factorised Jacobian) is kept when it leaves at most this share of
#: the residual; measured from the optimized damper's field on geometries 1-2 % away: 1/40-1/100.
CHORD_CONTRACTION = 0.25
INTEGRATION_ORDER = 5  # 3 x 3 Gauss points: exact for the linear problem on rectangles
#: Factorised zero-field Jacobians a discretisation keeps (one per set of materials and open sides).
KEPT_ZERO_FIELD_FACTORS = 2
#: Sides of the rectangular domain that may carry the natural condition (the axis may not).
SIDES = ("bottom", "top", "outer")


@dataclass(frozen=True, eq=False)
class FreePattern:
    """The Dirichlet condition of one choice of open sides on one mesh, and the sparsity of the
    Jacobian restricted to the free degrees of freedom (CSC, rows sorted in each column).

    fixed, free     global dofs with A = 0, and the others (sorted)
    indptr, indices the CSC structure of the free-free Jacobian (free-dof numbering)
    entries         positions in the flattened (elements, 9, 9) element matrices that couple
                    two free dofs, in element order
    slots           the CSC data index each of those entries adds into
    """

    fixed: np.ndarray
    free: np.ndarray
    indptr: np.ndarray
    indices: np.ndarray
    entries: np.ndarray
    slots: np.ndarray

    @property
    def nnz(self) -> int:
        """Stored entries of the free-free Jacobian."""
        return int(self.indices.size)


@dataclass(frozen=True, eq=False)
class Discretisation:
    """Everything a solve on one mesh needs that no current, material or potential changes.

    basis           quadratic Lagrange quadrilaterals, 3 x 3 Gauss points (skfem ``CellBasis``)
    element_dofs    (elements, 9) global dof of each local basis function
    r_m             (elements, points) radius of each quadrature point, m
    dx_m2           (elements, points) Gauss weight times |det J| of each point, m^2
    curl_per_m      (elements, 2 x points, 9) curl of each basis function at the points, 1/m:
                    the first ``points`` rows are -dphi/dz (its B_r), the others dphi/dr + phi/r
                    (its B_z)
    curl_t_per_m    the same, transposed to (elements, 9, 2 x points) for the assembly
    source_m3       (elements, 9) int phi r dr dz of each basis function over its element, m^3
                    (the source vector of a unit current density, element by element)
    """

    basis: skfem.CellBasis
    element_dofs: np.ndarray
    r_m: np.ndarray
    dx_m2: np.ndarray
    curl_per_m: np.ndarray
    curl_t_per_m: np.ndarray
    source_m3: np.ndarray
    _patterns: dict[tuple[str, ...], FreePattern] = field(default_factory=dict, repr=False)
    _zero_field_factors: dict[tuple, SuperLU] = field(default_factory=dict, repr=False)

    @property
    def points(self) -> int:
        """Quadrature points per element."""
        return int(self.r_m.shape[1])

    def flux_density(self, potential: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """(B_r, B_z) in T at every quadrature point, shape (elements, points), of A_phi (Wb/m)
        at the dofs."""
        b = np.matmul(self.curl_per_m, potential[self.element_dofs][:, :, None])[:, :, 0]
        return b[:, :self.points], b[:, self.points:]

    def add_to_dofs(self, local: np.ndarray) -> np.ndarray:
        """A global vector (dofs) from one value per element and local basis function."""
        return np.bincount(self.element_dofs.ravel(), weights=local.ravel(), minlength=self.basis.N)

    def pattern(self, open_sides: tuple[str, ...]) -> FreePattern:
        """The Dirichlet dofs of ``open_sides`` and the free-free sparsity (cached)."""
        key = tuple(sorted(open_sides))
        found = self._patterns.get(key)
        if found is None:
            found = self._patterns.setdefault(key, _free_pattern(self, _dirichlet_dofs(self.basis, key)))
        return found

    def zero_field_factor(self, key: tuple, factorise: Callable[[], SuperLU]) -> SuperLU:
        """The factorised Jacobian at A = 0 for ``key`` (open sides and every region's nu and kappa
        at B = 0), from ``factorise`` the first time; the last :data:`KEPT_ZERO_FIELD_FACTORS` are kept."""
        with _LOCK:
            found = self._zero_field_factors.get(key)
        if found is None:
            found = factorise()
            with _LOCK:
                found = self._zero_field_factors.setdefault(key, found)
                while len(self._zero_field_factors) > KEPT_ZERO_FIELD_FACTORS:
                    del self._zero_field_factors[next(iter(self._zero_field_factors))]
        return found


def _free_pattern(disc: Discretisation, fixed: np.ndarray) -> FreePattern:
    n = disc.basis.N
    free = np.setdiff1d(np.arange(n), fixed)
    number = np.full(n, -1, dtype=np.int64)
    number[free] = np.arange(free.size)
    local = number[disc.element_dofs]  # (elements, 9), -1 on the boundary
    k = local.shape[1]
    rows = np.broadcast_to(local[:, :, None], (local.shape[0], k, k)).ravel()  # test function i
    cols = np.broadcast_to(local[:, None, :], (local.shape[0], k, k)).ravel()  # trial function j
    entries = np.flatnonzero((rows >= 0) & (cols >= 0))
    keys = cols[entries] * free.size + rows[entries]  # column-major: CSC order
    unique, slots = np.unique(keys, return_inverse=True)
    indptr = np.searchsorted(unique // free.size, np.arange(free.size + 1))
    return FreePattern(fixed=fixed, free=free, indptr=indptr.astype(np.int32),
                       indices=(unique % free.size).astype(np.int32), entries=entries, slots=slots.ravel())


def _discretise(mesh: skfem.MeshQuad) -> Discretisation:
    basis = skfem.CellBasis(mesh, skfem.ElementQuad2(), intorder=INTEGRATION_ORDER)
    r = np.asarray(basis.global_coordinates())[0]
    inv_r = 1.0 / r
    k = basis.Nbfun
    phi = np.stack([np.asarray(basis.basis[i][0]) for i in range(k)], axis=-1)  # (elements, points, 9)
    grad = np.stack([basis.basis[i][0].grad for i in range(k)], axis=-1)  # (2, elements, points, 9)
    curl = np.concatenate((-grad[1], grad[0] + phi * inv_r[:, :, None]), axis=1)  # B_r = -dA/dz, B_z = dA/dr + A/r
    dx = np.asarray(basis.dx)
    return Discretisation(
        basis=basis, element_dofs=np.ascontiguousarray(basis.element_dofs.T), r_m=r, dx_m2=dx,
        curl_per_m=np.ascontiguousarray(curl), curl_t_per_m=np.ascontiguousarray(curl.transpose(0, 2, 1)),
        source_m3=np.einsum("eq,eqk->ek", r * dx, phi),
    )


_DISCRETISATIONS: weakref.WeakKeyDictionary[RegionMesh, Discretisation] = weakref.WeakKeyDictionary()
_LOCK = threading.Lock()


def discretisation(region_mesh: RegionMesh) -> Discretisation:
    """The discretisation of a region mesh, built on first use and kept as long as the mesh
    (:func:`~mrdamper.solvers.fem.mesh.build_mesh` keeps the meshes of recent layouts)."""
    with _LOCK:
        found = _DISCRETISATIONS.get(region_mesh)
    if found is None:
        found = _discretise(region_mesh.mesh)
        with _LOCK:
            found = _DISCRETISATIONS.setdefault(region_mesh, found)
    return found


@dataclass(frozen=True, eq=False)
class FieldSolution:
    """A converged field: the potential A_phi (Wb/m) at the degrees of freedom of ``basis``.

    iterations          steps taken (Newton's and chord steps)
    relative_residual   final ||R|| / ||F|| (0 when there is no source)
    factor              the factorised Jacobian of the last step (the one given to the solve
                        when every step used it; None without either): a neighbouring
                        design's solve on the same mesh topology can step with it
    factorisations      Jacobians factorised by this solve
    """

    region_mesh: RegionMesh
    basis: skfem.CellBasis
    potential: np.ndarray
    reluctivity: tuple[Reluctivity, ...]
    iterations: int
    relative_residual: float
    factor: SuperLU | None = None
    factorisations: int = 0

    @property
    def dofs(self) -> int:
        """Number of degrees of freedom."""
        return int(self.basis.N)

    def flux_density_at_quadrature(self) -> tuple[np.ndarray, np.ndarray]:
        """(B_r, B_z) in T at every quadrature point, shape (elements, points)."""
        return discretisation(self.region_mesh).flux_density(self.potential)

    def field_at_quadrature(self) -> np.ndarray:
        """|H| in A/m at every quadrature point, each element by its material."""
        br, bz = self.flux_density_at_quadrature()
        b = np.hypot(br, bz)
        h = np.empty_like(b)
        for material, elements in _material_groups(self.reluctivity, self.region_mesh.element_region):
            h[elements] = material.evaluate(b[elements])[0] * b[elements]
        return h

    def potential_at(self, r_m: np.ndarray, z_m: np.ndarray) -> np.ndarray:
        """A_phi in Wb/m at points (m)."""
        return self._at_points(r_m, z_m)[0]

    def flux_through_circle(self, r_m: np.ndarray, z_m: np.ndarray) -> np.ndarray:
        """Flux in Wb through the disc of radius r at height z: 2 pi r A(r, z)."""
        return 2.0 * np.pi * np.ravel(r_m) * self.potential_at(r_m, z_m)

    def flux_density_at(self, r_m: np.ndarray, z_m: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """(B_r, B_z) in T at points (m, r > 0), from the gradient inside the holding element."""
        value, grad = self._at_points(r_m, z_m)
        return -grad[1], grad[0] + value / np.ravel(r_m)

    def _at_points(self, r_m: np.ndarray, z_m: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        return probes_of(self.region_mesh, self.basis).get(self.region_mesh, r_m, z_m).at(self.potential)


def _material_groups(materials: tuple[Reluctivity, ...], element_region: np.ndarray
                     ) -> list[tuple[Reluctivity, np.ndarray]]:
    """The elements of each distinct material (regions that share one are evaluated in one call)."""
    groups: list[tuple[Reluctivity, list[int]]] = []
    for code, material in enumerate(materials):
        for known, codes in groups:
            if known is material or bool(known == material):
                codes.append(code)
                break
        else:
            groups.append((material, [code]))
    return [(material, np.flatnonzero(np.isin(element_region, codes))) for material, codes in groups]


def _check_regions(
    region_mesh: RegionMesh, reluctivity: Mapping[str, Reluctivity], current: Mapping[str, float]
) -> tuple[tuple[Reluctivity, ...], np.ndarray]:
    missing = [n for n in region_mesh.region_names if n not in reluctivity]
    if missing:
        raise ParameterError("has no material", element=missing[0])
    unknown = [n for n in current if n not in region_mesh.region_names]
    if unknown:
        raise ParameterError("carries a current but is not a region of the mesh", element=unknown[0])
    for name, value in current.items():
        if not np.isfinite(value):
            raise ParameterError(f"current density must be finite, got {value!r}", element=name)
    materials = tuple(reluctivity[n] for n in region_mesh.region_names)
    density = np.array([float(current.get(n, 0.0)) for n in region_mesh.region_names])
    return materials, density[region_mesh.element_region]


def _dirichlet_dofs(basis: skfem.CellBasis, open_sides: tuple[str, ...]) -> np.ndarray:
    """Degrees of freedom with A = 0: the axis and every side not in ``open_sides``."""
    for side in open_sides:
        checks.choice("open_sides", side, SIDES)
    p = basis.mesh.p
    (r0, r1), (z0, z1) = (p[0].min(), p[0].max()), (p[1].min(), p[1].max())
    tol = 1e-9 * max(r1 - r0, z1 - z0)
    on = {"bottom": lambda x: np.abs(x[1] - z0) < tol, "top": lambda x: np.abs(x[1] - z1) < tol,
          "outer": lambda x: np.abs(x[0] - r1) < tol}
    fixed = [basis.get_dofs(lambda x: np.abs(x[0] - r0) < tol).all()]
    fixed += [basis.get_dofs(on[side]).all() for side in SIDES if side not in open_sides]
    return np.unique(np.concatenate(fixed))


class _Newton:
    """State of one Newton solve: the assembled residual at a potential.

    The coefficients at the quadrature points carry r dx (the r of the volume element and the
    point's weight dx): m = r dx (nu I + kappa B B^T), h = r dx nu B (= r dx H)."""

    def __init__(self, disc: Discretisation, materials: tuple[Reluctivity, ...],
                 element_region: np.ndarray, element_current: np.ndarray, open_sides: tuple[str, ...]) -> None:
        self.disc = disc
        self.groups = _material_groups(materials, element_region)
        self.pattern = disc.pattern(open_sides)
        at_zero = [material.evaluate(np.zeros(1)) for material in materials]  # nu, kappa at B = 0
        self.zero_field_key = (tuple(sorted(open_sides)),
                               tuple((float(nu[0]), float(kappa[0])) for nu, kappa in at_zero))
        self.fixed, self.free = self.pattern.fixed, self.pattern.free
        self.source = disc.add_to_dofs(element_current[:, None] * disc.source_m3)  # int J v r dr dz
        self.r_dx = disc.r_m * disc.dx_m2

    def fields(self, potential: np.ndarray) -> dict[str, np.ndarray]:
        """r dx H (A) and r dx (nu I + kappa B B^T) (m^3/H) at the quadrature points."""
        br, bz = self.disc.flux_density(potential)
        b = np.hypot(br, bz)
        nu, kappa = np.empty_like(b), np.empty_like(b)
        for material, elements in self.groups:
            nu[elements], kappa[elements] = material.evaluate(b[elements])
        nu_r, kappa_r = nu * self.r_dx, kappa * self.r_dx
        return {
            "hr": nu_r * br, "hz": nu_r * bz,
            "mrr": nu_r + kappa_r * br * br, "mrz": kappa_r * br * bz, "mzz": nu_r + kappa_r * bz * bz,
        }

    def residual(self, fields: dict[str, np.ndarray]) -> tuple[np.ndarray, float]:
        """Residual vector int (nu B . curl v - J v) r dr dz and the norm of its free part."""
        h = np.concatenate((fields["hr"], fields["hz"]), axis=1)[:, :, None]
        res = self.disc.add_to_dofs(np.matmul(self.disc.curl_t_per_m, h)[:, :, 0]) - self.source
        return res, float(np.linalg.norm(res[self.free]))

    def jacobian(self, fields: dict[str, np.ndarray]) -> csc_matrix:
        """The Jacobian on the free dofs, int curl du . m curl v dr dz (CSC, symmetric)."""
        curl = self.disc.curl_per_m
        q = self.disc.points
        cr, cz = curl[:, :q], curl[:, q:]
        mrr, mrz, mzz = fields["mrr"][:, :, None], fields["mrz"][:, :, None], fields["mzz"][:, :, None]
        flux = np.concatenate((mrr * cr + mrz * cz, mrz * cr + mzz * cz), axis=1)  # m curl du per point
        local = np.matmul(self.disc.curl_t_per_m, flux)  # (elements, test i, trial j)
        p = self.pattern
        data = np.bincount(p.slots, weights=local.ravel()[p.entries], minlength=p.nnz)
        return csc_matrix((data, p.indices, p.indptr), shape=(p.free.size, p.free.size))

    def factorise(self, fields: dict[str, np.ndarray]) -> SuperLU:
        """The sparse LU of the Jacobian at ``fields``."""
        # symmetric positive definite: minimum degree on A^T + A, symmetric pivoting
        return splu(self.jacobian(fields), permc_spec="MMD_AT_PLUS_A", options={"SymmetricMode": True})

    def step(self, fields: dict[str, np.ndarray], residual: np.ndarray, *,
             at_zero: bool = False) -> tuple[np.ndarray, SuperLU]:
        """Newton increment (zero on the Dirichlet boundary) and the factorised Jacobian it used;
        ``at_zero`` when ``fields`` are those of A = 0, whose factorisation the discretisation keeps."""
        if at_zero:
            lu = self.disc.zero_field_factor(self.zero_field_key, lambda: self.factorise(fields))
        else:
            lu = self.factorise(fields)
        return self.solve_with(lu, residual), lu

    def solve_with(self, lu: SuperLU, residual: np.ndarray) -> np.ndarray:
        """The increment -J^-1 R on the free dofs (zero on the Dirichlet boundary) with the
        factorised ``lu`` of a Jacobian J."""
        increment = np.zeros_like(residual)
        increment[self.free] = lu.solve(-residual[self.free])
        return increment


def solve_magnetostatics(
    region_mesh: RegionMesh,
    reluctivity: Mapping[str, Reluctivity],
    current_density_a_per_m2: Mapping[str, float],
    *,
    initial_potential: np.ndarray | None = None,
    initial_factor: SuperLU | None = None,
    open_sides: tuple[str, ...] = (),
    tolerance: float = NEWTON_TOLERANCE,
    max_iterations: int = MAX_NEWTON_ITERATIONS,
) -> FieldSolution:
    """Solve for A_phi (Wb/m) on a region mesh: a material per region, an azimuthal current
    density (A/m^2) per region (others zero), A = 0 on the axis and on every side of the
    domain (``"bottom"``, ``"top"``, ``"outer"``) not named in ``open_sides``.

    ``initial_potential`` (dofs of the same basis) starts Newton elsewhere than A = 0;
    ``initial_factor`` (a neighbouring solution's :attr:`FieldSolution.factor`, on the same free
    dofs) is stepped with, in place of a factorisation per step, while each step cuts the
    residual to :data:`CHORD_CONTRACTION` of itself (a chord method), and Newton takes over at
    the first that does not; ``tolerance`` is the relative residual ||R|| / ||F|| at which the
    iteration stops, whichever steps it took.
    """
    materials, element_current = _check_regions(region_mesh, reluctivity, current_density_a_per_m2)
    checks.in_range("tolerance", tolerance, 1e-14, 1e-2)
    checks.count("max_iterations", max_iterations)
    disc = discretisation(region_mesh)
    basis = disc.basis
    newton = _Newton(disc, materials, region_mesh.element_region, element_current, tuple(open_sides))
    source = float(np.linalg.norm(newton.source[newton.free]))
    potential = basis.zeros() if initial_potential is None else np.array(initial_potential, dtype=float)
    if potential.shape != (basis.N,):
        raise ParameterError(f"must have {basis.N} values, got {potential.shape}", element="initial_potential")
    potential[newton.fixed] = 0.0
    fields = newton.fields(potential)
    residual, norm = newton.residual(fields)
    chord = initial_factor if initial_factor is not None and initial_factor.shape == (newton.free.size,) * 2 else None
    factor, factorisations = chord, 0
    for iteration in range(max_iterations + 1):
        if norm <= tolerance * source:
            return FieldSolution(region_mesh, basis, potential, materials, iteration,
                                 norm / source if source > 0.0 else 0.0, factor, factorisations)
        if iteration == max_iterations:
            break
        if chord is not None:
            trial = potential + newton.solve_with(chord, residual)
            trial_fields = newton.fields(trial)
            trial_residual, trial_norm = newton.residual(trial_fields)
            if trial_norm <= CHORD_CONTRACTION * norm:
                potential, fields, residual, norm = trial, trial_fields, trial_residual, trial_norm
                continue
            chord = None  # the neighbour's Jacobian no longer contracts: Newton from this iterate
        increment, factor = newton.step(fields, residual, at_zero=iteration == 0 and not potential.any())
        factorisations += 1
        for halving in range(MAX_STEP_HALVINGS + 1):
            alpha = 0.5**halving
            trial = potential + alpha * increment
            trial_fields = newton.fields(trial)
            trial_residual, trial_norm = newton.residual(trial_fields)
            if trial_norm < (1.0 - 1e-4 * alpha) * norm:
                break
        else:
            raise SolverError(
                f"Newton line search stalled at relative residual {norm / source:.3g} "
                f"(step {iteration + 1})", element="magnetostatics")
        potential, fields, residual, norm = trial, trial_fields, trial_residual, trial_norm
    raise SolverError(
        f"Newton did not converge in {max_iterations} steps: relative residual {norm / source:.3g} "
        f"> {tolerance:g}", element="magnetostatics")
