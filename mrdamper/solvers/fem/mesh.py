"""Structured r-z meshes whose lines follow every material boundary.

A :class:`Layout` cuts the half plane r >= 0 into rectangular blocks by r and z breakpoints
and names the region of each block. :func:`build_mesh` grades a tensor-product quadrilateral
mesh (skfem ``MeshQuad.init_tensor``) so that every breakpoint is a mesh line: cells are
small next to breakpoints that ask for it (the MR-fluid gap, the pole edges) and grow by a
fixed rate away from them. One uniform refinement halves every cell, so the meshes of
successive refinements are nested. :func:`damper_layout` is the layout of the single-coil
piston of thesis figure 4.1, its upper half (lengths in metres throughout).

A mesh is a function of its layout and refinement only, so :func:`build_mesh` keeps the last
:data:`CACHED_MESHES` meshes of up to :data:`CACHED_MESH_ELEMENTS` elements and hands the same
:class:`RegionMesh` to every solve of an equal layout (the currents of one geometry), which then
shares its discretisation (:func:`mrdamper.solvers.fem.magnetostatics.discretisation`).
"""

from __future__ import annotations

import functools
import math
import threading
from collections import OrderedDict
from dataclasses import dataclass

import numpy as np
import skfem

from mrdamper.errors import ParameterError
from mrdamper.solvers import checks
from mrdamper.solvers.geometry import DamperGeometry

#: Cells across the MR-fluid gap at refinement 0 (quadratic elements).
CELLS_ACROSS_GAP = 4
#: Growth of the cell size per metre of distance from a fine breakpoint (dimensionless).
GROWTH_RATE = 0.5
#: Shortest segment the mesher accepts, as a fraction of the outer radius R + g + t.
MIN_FEATURE_FRACTION = 1.0 / 400.0
#: Distance from the piston to the far boundary (A = 0), in outer radii R + g + t. At 2 A the
#: gap flux density of the optimized design moves by 0.06 % from 1 to 2 outer radii and by
#: 0.13 % from 2 to 4 (the saturated wall leaks into the air), the thesis design's by < 0.02 %.
FAR_FIELD_FACTOR = 2.0
#: Largest mesh the solver builds (elements) and most uniform refinements.
MAX_ELEMENTS = 400_000
MAX_REFINEMENT = 4
#: Meshes :func:`build_mesh` keeps (the most recently used), and the largest it keeps (elements):
#: a kept mesh holds its discretisation, about 6.5 kB per element (basis, curl tables, Jacobian
#: sparsity, a factorised zero-field Jacobian); the damper's base mesh has about 1,000 elements.
#: A batch of the robustness study solves its designs (8 by default) one current after another,
#: so each design's mesh is met again after the batch's others: 16 keep two batches' designs.
CACHED_MESHES = 16
CACHED_MESH_ELEMENTS = 5_000
#: Sides of :func:`damper_layout` with the natural condition: the mid-plane z = 0.
DAMPER_OPEN_SIDES = ("bottom",)
#: Regions of :func:`damper_layout` that are steel, by part of the magnetic circuit.
STEEL_PARTS: dict[str, tuple[str, ...]] = {
    "core": ("core",),
    "poles": ("pole",),
    "cylinder": ("cylinder",),
}


def check_breaks(breaks_m: tuple[float, ...], names: tuple[str, ...]) -> None:
    """ParameterError naming the segment unless the breaks (m) are finite and increasing."""
    for k, name in enumerate(names):
        if not (np.isfinite(breaks_m[k + 1]) and breaks_m[k + 1] > breaks_m[k]):
            raise ParameterError(f"gives a segment from {breaks_m[k]!r} m to {breaks_m[k + 1]!r} m: mesh breaks "
                                 "must be finite and increasing", element=name)


@dataclass(frozen=True, kw_only=True)
class Layout:
    """Rectangular material blocks of the r-z half plane (metres).

    r_breaks_m, z_breaks_m   increasing breakpoints; r starts at the axis (0)
    regions                  regions[i][j]: name of the block between r breaks i, i+1 and
                             z breaks j, j+1
    r_cell_m, z_cell_m       wanted cell size at each breakpoint (m)
    r_min_cells, z_min_cells fewest cells in each segment
    r_names, z_names         the parameter each segment's length comes from (for errors)
    max_cell_m               largest cell anywhere (m)
    """

    r_breaks_m: tuple[float, ...]
    z_breaks_m: tuple[float, ...]
    regions: tuple[tuple[str, ...], ...]
    r_cell_m: tuple[float, ...]
    z_cell_m: tuple[float, ...]
    r_min_cells: tuple[int, ...]
    z_min_cells: tuple[int, ...]
    r_names: tuple[str, ...]
    z_names: tuple[str, ...]
    max_cell_m: float

    def __post_init__(self) -> None:
        nr, nz = len(self.r_breaks_m) - 1, len(self.z_breaks_m) - 1
        if nr < 1 or nz < 1 or self.r_breaks_m[0] != 0.0:
            raise ParameterError("needs r breaks from 0 and at least one segment per axis",
                                 element="layout")
        if len(self.regions) != nr or any(len(col) != nz for col in self.regions):
            raise ParameterError(f"regions must be {nr} x {nz} blocks", element="layout.regions")
        for axis, breaks, sizes, counts, names, n in (
            ("r", self.r_breaks_m, self.r_cell_m, self.r_min_cells, self.r_names, nr),
            ("z", self.z_breaks_m, self.z_cell_m, self.z_min_cells, self.z_names, nz),
        ):
            if len(sizes) != n + 1 or len(counts) != n or len(names) != n:
                raise ParameterError("sizes, counts or names do not match the breaks",
                                     element=f"layout.{axis}")
            check_breaks(breaks, names)
            if min(sizes) <= 0.0 or min(counts) < 1:
                raise ParameterError("cell sizes must be positive, counts >= 1",
                                     element=f"layout.{axis}")
        if not self.max_cell_m > 0.0:
            raise ParameterError("must be positive", element="layout.max_cell_m")

    def region_names(self) -> tuple[str, ...]:
        """Every region name once, in order of first appearance."""
        return tuple(dict.fromkeys(name for col in self.regions for name in col))

    def blocks(self) -> list[tuple[float, float, float, float, str]]:
        """(r0, r1, z0, z1, region) of every block, metres."""
        r, z = self.r_breaks_m, self.z_breaks_m
        return [
            (r[i], r[i + 1], z[j], z[j + 1], self.regions[i][j])
            for i in range(len(r) - 1)
            for j in range(len(z) - 1)
        ]


@dataclass(frozen=True, eq=False)
class RegionMesh:
    """A skfem quadrilateral mesh with a region per element.

    mesh            ``skfem.MeshQuad`` in (r, z), metres
    r_nodes_m       mesh lines in r (the tensor grid), z_nodes_m likewise
    cell_index      (i_r, i_z) grid cell of every element, shape (2, elements)
    element_region  index into ``region_names`` of every element
    """

    layout: Layout
    refinement: int
    mesh: skfem.MeshQuad
    r_nodes_m: np.ndarray
    z_nodes_m: np.ndarray
    cell_index: np.ndarray
    region_names: tuple[str, ...]
    element_region: np.ndarray

    def find_elements(self, r_m: np.ndarray, z_m: np.ndarray) -> np.ndarray:
        """Index of the element holding each point (m); a point on a mesh line gets either
        neighbour. A point outside the mesh raises :class:`ParameterError`."""
        r, z = np.asarray(r_m, dtype=float), np.asarray(z_m, dtype=float)
        outside = ((r < self.r_nodes_m[0]) | (r > self.r_nodes_m[-1])
                   | (z < self.z_nodes_m[0]) | (z > self.z_nodes_m[-1]))
        if np.any(outside | ~np.isfinite(r) | ~np.isfinite(z)):
            raise ParameterError("a point lies outside the mesh", element="points")
        ir = np.clip(np.searchsorted(self.r_nodes_m, r, side="right") - 1, 0, len(self.r_nodes_m) - 2)
        iz = np.clip(np.searchsorted(self.z_nodes_m, z, side="right") - 1, 0, len(self.z_nodes_m) - 2)
        return self._element_of_cell[ir, iz]

    @functools.cached_property
    def _element_of_cell(self) -> np.ndarray:
        table = np.empty((len(self.r_nodes_m) - 1, len(self.z_nodes_m) - 1), dtype=np.int64)
        table[self.cell_index[0], self.cell_index[1]] = np.arange(self.cell_index.shape[1])
        return table

    def elements_in(self, *names: str) -> np.ndarray:
        """Indices of the elements of the named regions (unknown names raise)."""
        unknown = [n for n in names if n not in self.region_names]
        if unknown:
            raise ParameterError("is not a region of this mesh", element=unknown[0])
        codes = [self.region_names.index(n) for n in names]
        return np.flatnonzero(np.isin(self.element_region, codes))


def _size_function(breaks: np.ndarray, sizes: np.ndarray, max_cell: float, x: np.ndarray) -> np.ndarray:
    """Wanted cell size (m) at x: grows linearly away from each breakpoint, capped."""
    grown = sizes[:, None] + GROWTH_RATE * np.abs(x[None, :] - breaks[:, None])
    return np.minimum(grown.min(axis=0), max_cell)


def graded_points(
    breaks: tuple[float, ...], sizes: tuple[float, ...], min_cells: tuple[int, ...],
    max_cell_m: float, refinement: int,
) -> np.ndarray:
    """Mesh lines (m) through every breakpoint, graded by the size function.

    Each segment gets n = max(min_cells, ceil(integral of dx / h)) cells times 2**refinement,
    placed so that every cell holds the same share of that integral; the lines of one
    refinement are therefore a subset of the next one's.
    """
    b, h = np.asarray(breaks, dtype=float), np.asarray(sizes, dtype=float)
    points = [b[:1]]
    for k in range(len(b) - 1):
        x = np.linspace(b[k], b[k + 1], 2001)
        density = 1.0 / _size_function(b, h, max_cell_m, x)
        cumulative = np.concatenate(([0.0], np.cumsum(0.5 * (density[1:] + density[:-1]) * np.diff(x))))
        cells = max(min_cells[k], math.ceil(cumulative[-1] - 1e-9)) * 2**refinement
        targets = np.linspace(0.0, cumulative[-1], cells + 1)
        inner = np.interp(targets, cumulative, x)[1:-1]
        points.extend([inner, b[k + 1 : k + 2]])
    return np.concatenate(points)


def _check_features(layout: Layout, outer_m: float) -> None:
    for breaks, names in ((layout.r_breaks_m, layout.r_names), (layout.z_breaks_m, layout.z_names)):
        for k, name in enumerate(names):
            length = breaks[k + 1] - breaks[k]
            if not length >= MIN_FEATURE_FRACTION * outer_m:
                raise ParameterError(
                    f"segment of {length * 1e3:.4g} mm is too thin for the mesh to resolve "
                    f"(at least {MIN_FEATURE_FRACTION * outer_m * 1e3:.3g} mm, 1/"
                    f"{round(1 / MIN_FEATURE_FRACTION)} of the outer radius)",
                    element=name,
                )


_MESHES: OrderedDict[tuple[Layout, int], RegionMesh] = OrderedDict()
_MESHES_LOCK = threading.Lock()


def build_mesh(layout: Layout, refinement: int = 0) -> RegionMesh:
    """The graded tensor mesh of a layout after ``refinement`` uniform refinements (the same
    object for an equal layout while it is among the :data:`CACHED_MESHES` kept)."""
    if checks.count("refinement", refinement) > MAX_REFINEMENT:
        raise ParameterError(f"must be at most {MAX_REFINEMENT}, got {refinement!r}", element="refinement")
    key = (layout, refinement)
    with _MESHES_LOCK:
        found = _MESHES.get(key)
        if found is not None:
            _MESHES.move_to_end(key)
            return found
    mesh = _build_mesh(layout, refinement)
    if mesh.mesh.nelements <= CACHED_MESH_ELEMENTS:
        with _MESHES_LOCK:
            mesh = _MESHES.setdefault(key, mesh)
            while len(_MESHES) > CACHED_MESHES:
                _MESHES.popitem(last=False)
    return mesh


def _build_mesh(layout: Layout, refinement: int) -> RegionMesh:
    r = graded_points(layout.r_breaks_m, layout.r_cell_m, layout.r_min_cells, layout.max_cell_m, refinement)
    z = graded_points(layout.z_breaks_m, layout.z_cell_m, layout.z_min_cells, layout.max_cell_m, refinement)
    elements = (len(r) - 1) * (len(z) - 1)
    if elements > MAX_ELEMENTS:
        raise ParameterError(f"gives {elements} elements, more than {MAX_ELEMENTS}", element="refinement")
    mesh = skfem.MeshQuad.init_tensor(r, z)
    centre = mesh.p[:, mesh.t].mean(axis=1)
    cell = np.vstack((np.searchsorted(r, centre[0]) - 1, np.searchsorted(z, centre[1]) - 1))
    block_r = np.searchsorted(layout.r_breaks_m, centre[0]) - 1
    block_z = np.searchsorted(layout.z_breaks_m, centre[1]) - 1
    names = layout.region_names()
    code = np.array([[names.index(n) for n in col] for col in layout.regions])
    return RegionMesh(
        layout=layout, refinement=refinement, mesh=mesh, r_nodes_m=r, z_nodes_m=z,
        cell_index=cell, region_names=names, element_region=code[block_r, block_z],
    )


def damper_layout(
    geometry: DamperGeometry, *, cells_across_gap: int = CELLS_ACROSS_GAP,
    far_field_factor: float = FAR_FIELD_FACTOR,
) -> Layout:
    """Layout of the upper half (z >= 0) of the piston of thesis figure 4.1.

    The piston is symmetric about its mid-plane z = 0 (B_z even, B_r odd in z), so only
    z >= 0 is meshed and the mid-plane is solved as an open side (the field crosses it
    normally). r: core 0..Rc, coil window Rc..R (above the coil: the pole), gap R..R+g,
    cylinder wall R+g..R+g+t, air outside. z: half the coil 0..z/2, the pole z/2..z/2+L, MR
    fluid above the piston (inside the cylinder). The piston rod is not modelled (fluid in
    its place, which keeps the symmetry); the wall runs to the far boundary, which lies
    ``far_field_factor`` outer radii beyond the piston (a dimensionless multiple; lengths in m).
    """
    if not isinstance(geometry, DamperGeometry):
        raise ParameterError(f"must be a DamperGeometry, got {type(geometry).__name__}", element="geometry")
    if checks.count("cells_across_gap", cells_across_gap) < 2:
        raise ParameterError(f"must be at least 2, got {cells_across_gap!r}", element="cells_across_gap")
    checks.in_range("far_field_factor", far_field_factor, 0.5, 20.0)
    rc, rp, g, t = geometry.core_radius_m, geometry.piston_radius_m, geometry.gap_m, geometry.cylinder_thickness_m
    half_coil, pole = geometry.coil_width_m / 2.0, geometry.pole_length_m
    outer = rp + g + t
    far = far_field_factor * outer
    fine = g / cells_across_gap
    coarse = outer / 3.0
    top = half_coil + pole
    layout = Layout(
        r_breaks_m=(0.0, rc, rp, rp + g, outer, outer + far),
        z_breaks_m=(0.0, half_coil, top, top + far),
        regions=(
            ("core", "pole", "fluid"),
            ("coil", "pole", "fluid"),
            ("gap_coil", "gap", "fluid"),
            ("cylinder",) * 3,
            ("air",) * 3,
        ),
        r_cell_m=(coarse, 2 * fine, fine, fine, 2 * fine, coarse),
        z_cell_m=(coarse, fine, fine, coarse),  # the mid-plane is no edge: the coil's ends grade it
        r_min_cells=(1, 1, cells_across_gap, 1, 1),
        z_min_cells=(1, 1, 1),
        r_names=("core_radius_m", "piston_radius_m", "gap_m", "cylinder_thickness_m", "far_field_factor"),
        z_names=("coil_width_m", "pole_length_m", "far_field_factor"),
        max_cell_m=coarse,
    )
    _check_features(layout, outer)
    return layout
