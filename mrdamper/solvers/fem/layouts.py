"""One solve for any rectangular layout, and the reference layouts the solver is validated on.

:func:`solve_layout` meshes a :class:`~mrdamper.solvers.fem.mesh.Layout`, gives each region
the reluctivity of its B-H curve (:mod:`mrdamper.solvers.magnetic`, :mod:`mrdamper.solvers.fluid`)
and spreads each coil's ampere-turns N I uniformly over its r-z cross-section. The layouts
below have closed-form answers (tests/solvers/fem): a solenoid in air, a C-section (pot) core
with an air gap in its centre post, and the cut through an infinitely long solenoid with a
coaxial return region (open top and bottom, so the field does not depend on z). Lengths in
metres, currents in ampere-turns.
"""

from __future__ import annotations

from collections.abc import Mapping

import numpy as np

from mrdamper.errors import ParameterError
from mrdamper.solvers import checks
from mrdamper.solvers.fem.magnetostatics import (
    FieldSolution,
    discretisation,
    solve_magnetostatics,
)
from mrdamper.solvers.fem.materials import reluctivity_of
from mrdamper.solvers.fem.mesh import Layout, RegionMesh, build_mesh, check_breaks
from mrdamper.solvers.magnetic import MagneticMaterial

#: Fewest cells across every segment of :func:`rectangular_layout` at refinement 0.
CELLS_PER_SEGMENT = 2


def region_area(layout: Layout, region: str) -> float:
    """r-z cross-section of a region in m^2 (the sum of its blocks)."""
    area = sum((r1 - r0) * (z1 - z0) for r0, r1, z0, z1, name in layout.blocks() if name == region)
    if area == 0.0:
        raise ParameterError("is not a region of the layout", element=region)
    return float(area)


def _segment_sizes(breaks: tuple[float, ...], cells: int) -> tuple[float, ...]:
    lengths = np.diff(breaks)
    neighbours = np.minimum(np.concatenate((lengths[:1], lengths)), np.concatenate((lengths, lengths[-1:])))
    return tuple(float(x) for x in neighbours / cells)


def rectangular_layout(
    r_breaks_m: tuple[float, ...], z_breaks_m: tuple[float, ...], regions: tuple[tuple[str, ...], ...], *,
    cells_per_segment: int = CELLS_PER_SEGMENT, r_names: tuple[str, ...] | None = None,
    z_names: tuple[str, ...] | None = None,
) -> Layout:
    """A layout whose wanted cell size at each break is the shorter neighbouring segment over
    ``cells_per_segment`` (cells grow away from it, capped at a third of the larger extent).
    ``r_names``/``z_names`` name each segment's length in error messages."""
    cells = checks.count("cells_per_segment", cells_per_segment)
    if cells < 1:
        raise ParameterError("must be at least 1", element="cells_per_segment")
    r, z = tuple(float(x) for x in r_breaks_m), tuple(float(x) for x in z_breaks_m)
    names_r = r_names or tuple(f"r segment {k}" for k in range(len(r) - 1))
    names_z = z_names or tuple(f"z segment {k}" for k in range(len(z) - 1))
    if len(names_r) != len(r) - 1 or len(names_z) != len(z) - 1:
        raise ParameterError("needs one name per segment", element="layout names")
    check_breaks(r, names_r)  # before the cell sizes, so that the error names the segment
    check_breaks(z, names_z)
    return Layout(
        r_breaks_m=r, z_breaks_m=z, regions=regions,
        r_cell_m=_segment_sizes(r, cells), z_cell_m=_segment_sizes(z, cells),
        r_min_cells=(cells,) * (len(r) - 1), z_min_cells=(cells,) * (len(z) - 1),
        r_names=names_r, z_names=names_z, max_cell_m=max(r[-1] - r[0], z[-1] - z[0]) / 3.0,
    )


def solve_layout(
    layout: Layout,
    materials: Mapping[str, MagneticMaterial],
    ampere_turns: Mapping[str, float],
    *,
    refinement: int = 0,
    open_sides: tuple[str, ...] = (),
    start: FieldSolution | None = None,
) -> FieldSolution:
    """A_phi (Wb/m) of a layout: a B-H curve per region, N I (A) per coil region spread
    uniformly over its cross-section, A = 0 on the axis and on the sides not in
    ``open_sides``. ``start`` is Newton's first iterate: a solution on a coarser refinement of
    the same layout is interpolated (the meshes are nested, so it is exact there); one on a
    mesh of the same topology (another geometry of the same layout, the same grid counts and
    regions) is taken dof for dof, at the same grid position, and its factorised Jacobian is
    stepped with while it contracts the residual (:func:`solve_magnetostatics`); any other
    start is not used."""
    mesh = build_mesh(layout, refinement)
    density = {name: checks.finite(name, turns) / region_area(layout, name) for name, turns in ampere_turns.items()}
    initial, factor = None, None
    if start is not None and same_topology(start.region_mesh, mesh):
        initial, factor = start.potential, start.factor
    elif start is not None and start.region_mesh.layout == layout and start.region_mesh.refinement < refinement:
        locations = discretisation(mesh).basis.doflocs
        initial = start.potential_at(locations[0], locations[1])
    return solve_magnetostatics(mesh, {name: reluctivity_of(m) for name, m in materials.items()}, density,
                                initial_potential=initial, initial_factor=factor, open_sides=open_sides)


def same_topology(a: RegionMesh, b: RegionMesh) -> bool:
    """Whether two region meshes have the same grid counts, elements and regions (their
    dofs then correspond one to one), whatever their coordinates."""
    return (a.refinement == b.refinement and a.region_names == b.region_names
            and a.mesh.t.shape == b.mesh.t.shape and np.array_equal(a.mesh.t, b.mesh.t)
            and np.array_equal(a.element_region, b.element_region))


def solenoid_layout(inner_radius_m: float, outer_radius_m: float, length_m: float, box_m: float) -> Layout:
    """A coil shell a < r < b, |z| < l/2 (region ``coil``) in ``air`` up to r = box, |z| = box."""
    a = checks.positive("inner_radius_m", inner_radius_m)
    b, half = checks.positive("outer_radius_m", outer_radius_m), checks.positive("length_m", length_m) / 2.0
    box = checks.positive("box_m", box_m)
    return rectangular_layout(
        (0.0, a, b, box), (-box, -half, half, box),
        (("air",) * 3, ("air", "coil", "air"), ("air",) * 3),
        r_names=("inner_radius_m", "outer_radius_m", "box_m"), z_names=("box_m", "length_m", "box_m"),
    )


def pot_core_layout(post_radius_m: float, window_width_m: float, leg_width_m: float, window_height_m: float,
                    yoke_thickness_m: float, gap_m: float, margin_m: float) -> Layout:
    """A C-section (pot) core: centre post r < a cut by an air ``gap`` |z| < g/2, a coil window
    (region ``coil``) of width w and height h, an outer leg and two yokes (regions ``post``,
    ``leg``, ``yoke``), in ``air`` up to ``margin`` beyond the core."""
    a, w = checks.positive("post_radius_m", post_radius_m), checks.positive("window_width_m", window_width_m)
    leg, h = checks.positive("leg_width_m", leg_width_m), checks.positive("window_height_m", window_height_m)
    y, g = checks.positive("yoke_thickness_m", yoke_thickness_m), checks.positive("gap_m", gap_m)
    margin = checks.positive("margin_m", margin_m)
    checks.exceeds("window_height_m", h, "gap_m", g)
    top = h / 2.0 + y
    z = (-top - margin, -top, -h / 2.0, -g / 2.0, g / 2.0, h / 2.0, top, top + margin)
    return rectangular_layout(
        (0.0, a, a + w, a + w + leg, a + w + leg + margin), z,
        (("air", "yoke", "post", "gap", "post", "yoke", "air"),
         ("air", "yoke", "coil", "coil", "coil", "yoke", "air"),
         ("air", "yoke", "leg", "leg", "leg", "yoke", "air"),
         ("air",) * 7),
        r_names=("post_radius_m", "window_width_m", "leg_width_m", "margin_m"),
        z_names=("margin_m", "yoke_thickness_m", "window_height_m", "gap_m", "window_height_m",
                 "yoke_thickness_m", "margin_m"),
    )


def coaxial_layout(core_radius_m: float, coil_outer_radius_m: float, return_radius_m: float,
                   height_m: float) -> Layout:
    """The cut through an infinitely long solenoid: ``core`` r < a, ``coil`` a < r < b, a
    ``return`` region b < r < c that carries the flux back (A = 0 at r = c); solve with
    ``open_sides=("bottom", "top")`` so that nothing depends on z."""
    a, b = (checks.positive("core_radius_m", core_radius_m),
            checks.positive("coil_outer_radius_m", coil_outer_radius_m))
    c, h = checks.positive("return_radius_m", return_radius_m), checks.positive("height_m", height_m)
    return rectangular_layout(
        (0.0, a, b, c), (0.0, h), (("core",), ("coil",), ("return",)),
        r_names=("core_radius_m", "coil_outer_radius_m", "return_radius_m"), z_names=("height_m",),
    )
