"""The solver's own assembly, point evaluation and B-H evaluation against scikit-fem's and
scipy's, and the per-mesh caches: a solve gives the same bits whatever was solved before it."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest
import skfem
from skfem import BilinearForm, LinearForm, asm

from mrdamper.solvers.calibration import default_calibration, thesis_geometry
from mrdamper.solvers.fem import mesh as fem_mesh
from mrdamper.solvers.fem import solve_axisymmetric
from mrdamper.solvers.fem.damper import VACUUM, damper_materials
from mrdamper.solvers.fem.layouts import region_area, solve_layout
from mrdamper.solvers.fem.magnetostatics import (
    INTEGRATION_ORDER,
    _check_regions,
    _Newton,
    discretisation,
)
from mrdamper.solvers.fem.materials import (
    TABLE_TOP_T,
    TabulatedReluctivity,
    reluctivity_of,
)
from mrdamper.solvers.fem.mesh import DAMPER_OPEN_SIDES, build_mesh, damper_layout
from mrdamper.solvers.fluid import CarlsonFluid
from mrdamper.solvers.magnetic import MU0, FrohlichKennellySteel


def _curl(u, inv_r):  # noqa: ANN001, ANN202 - skfem fields
    return -u.grad[1], u.grad[0] + np.asarray(u) * inv_r


# The weak form of tests' reference, written as scikit-fem forms (coefficients carry r, not dx)
@BilinearForm
def _skfem_jacobian(u, v, w):  # noqa: ANN001, ANN202
    ur, uz = _curl(u, w.inv_r)
    vr, vz = _curl(v, w.inv_r)
    return ur * (w.mrr * vr + w.mrz * vz) + uz * (w.mrz * vr + w.mzz * vz)


@LinearForm
def _skfem_residual(v, w):  # noqa: ANN001, ANN202
    vr, vz = _curl(v, w.inv_r)
    return w.hr * vr + w.hz * vz - w.jr * np.asarray(v)


@pytest.fixture(scope="module")
def damper_at_2a():
    """A Newton state on the thesis damper's mesh and its converged potential at 2 A."""
    geometry = thesis_geometry()
    layout = damper_layout(geometry)
    materials = {n: reluctivity_of(m) for n, m in
                 damper_materials(FrohlichKennellySteel(), CarlsonFluid(), VACUUM).items()}
    coil = {"coil": geometry.coil_turns * 2.0 / 2.0}
    solution = solve_layout(layout, damper_materials(FrohlichKennellySteel(), CarlsonFluid(), VACUUM), coil,
                            open_sides=DAMPER_OPEN_SIDES)
    region_mesh = build_mesh(layout)
    density = {"coil": coil["coil"] / region_area(layout, "coil")}
    ordered, element_current = _check_regions(region_mesh, materials, density)
    newton = _Newton(discretisation(region_mesh), ordered, region_mesh.element_region, element_current,
                     DAMPER_OPEN_SIDES)
    return newton, solution, element_current


def test_the_jacobian_and_residual_are_the_weak_form_scikit_fem_assembles(damper_at_2a):
    newton, solution, element_current = damper_at_2a
    potential = 0.7 * solution.potential  # off the solution: a residual that is not zero
    fields = newton.fields(potential)
    basis = skfem.CellBasis(solution.region_mesh.mesh, skfem.ElementQuad2(), intorder=INTEGRATION_ORDER)
    r = np.asarray(basis.global_coordinates())[0]
    dx = basis.dx
    per_r = {k: v / dx for k, v in fields.items()}  # the fast path's coefficients carry r dx
    reference_jacobian = asm(_skfem_jacobian, basis, mrr=per_r["mrr"], mrz=per_r["mrz"], mzz=per_r["mzz"],
                             inv_r=1.0 / r).tocsc()[newton.free][:, newton.free]
    reference_residual = asm(_skfem_residual, basis, hr=per_r["hr"], hz=per_r["hz"],
                             jr=element_current[:, None] * r, inv_r=1.0 / r)
    jacobian = newton.jacobian(fields)
    residual, norm = newton.residual(fields)
    scale = abs(reference_jacobian).max()
    assert abs(jacobian - reference_jacobian).max() <= 1e-12 * scale
    assert np.max(np.abs(residual - reference_residual)) <= 1e-12 * np.max(np.abs(reference_residual))
    assert norm == pytest.approx(np.linalg.norm(reference_residual[newton.free]), rel=1e-12)
    assert jacobian.has_sorted_indices and (abs(jacobian - jacobian.T).max() <= 1e-12 * scale)


def test_fields_at_points_are_those_of_scikit_fems_mapping(damper_at_2a):
    _, solution, _ = damper_at_2a
    rm = solution.region_mesh
    rng = np.random.default_rng(3)
    r = rng.uniform(1e-4, rm.r_nodes_m[-1], 400)
    z = rng.uniform(0.0, rm.z_nodes_m[-1], 400)
    value, grad = solution._at_points(r, z)
    # the reference: skfem's inverse map (Newton on the bilinear map) and its basis gradients
    points = np.vstack((r, z))
    cells = rm.find_elements(r, z)
    basis = solution.basis
    local = basis.mapping.invF(points[:, :, None], tind=cells)
    expected_value, expected_grad = np.zeros(r.size), np.zeros((2, r.size))
    for k in range(basis.Nbfun):
        phi = basis.elem.gbasis(basis.mapping, local, k, tind=cells)[0]
        coefficient = solution.potential[basis.element_dofs[k, cells]]
        expected_value += coefficient * np.asarray(phi)[:, 0]
        expected_grad += coefficient * phi.grad[:, :, 0]
    assert np.max(np.abs(value - expected_value)) <= 1e-12 * np.max(np.abs(expected_value))
    assert np.max(np.abs(grad - expected_grad)) <= 1e-10 * np.max(np.abs(expected_grad))
    probes = basis.probes(points) @ solution.potential  # skfem's own point search
    assert np.max(np.abs(value - probes)) <= 1e-12 * np.max(np.abs(probes))


@pytest.mark.parametrize("material", [FrohlichKennellySteel(), CarlsonFluid()], ids=["steel", "fluid"])
def test_the_reluctivity_is_scipys_pchip_of_the_table(material):
    table = TabulatedReluctivity(material)
    b = np.concatenate((np.linspace(0.0, 7.0, 4000), table._breaks, [1e-12, 1e-9, 1e-8, TABLE_TOP_T]))[:, None]
    nu, kappa = table.evaluate(b)
    small = b < 1e-9
    safe = np.where(small, 1.0, b)
    expected_nu = np.where(small, table._nu_initial, table.field_a_per_m(safe) / safe)
    slope = np.where(b > TABLE_TOP_T, 1.0 / MU0, table._dh(np.minimum(b, TABLE_TOP_T)))
    expected_kappa = np.where(small, 0.0, (slope - expected_nu) / safe**2)
    assert np.max(np.abs(nu / expected_nu - 1.0)) <= 1e-12
    # kappa B^2 = dH/dB - nu is what enters the Jacobian (kappa itself cancels at tiny B)
    assert np.max(np.abs((kappa - expected_kappa) * b**2) / expected_nu) <= 1e-12


def test_equal_layouts_share_one_mesh_and_its_discretisation():
    geometry = thesis_geometry()
    first = build_mesh(damper_layout(geometry))
    again = build_mesh(damper_layout(dataclasses.replace(geometry)))
    assert again is first and discretisation(again) is discretisation(first)
    other = build_mesh(damper_layout(dataclasses.replace(geometry, gap_m=geometry.gap_m * 1.01)))
    assert other is not first


def test_meshes_above_the_cache_limit_are_built_afresh(monkeypatch: pytest.MonkeyPatch):
    layout = damper_layout(thesis_geometry())
    monkeypatch.setattr(fem_mesh, "_MESHES", type(fem_mesh._MESHES)())  # none kept from an earlier test
    monkeypatch.setattr(fem_mesh, "CACHED_MESH_ELEMENTS", build_mesh(layout, 0).mesh.nelements)
    assert build_mesh(layout, 1) is not build_mesh(layout, 1)  # 4 x the elements: not kept
    assert build_mesh(layout, 0) is build_mesh(layout, 0)


def test_a_solve_gives_the_same_bits_whatever_was_solved_before():
    geometry = dataclasses.replace(thesis_geometry(), pole_length_m=thesis_geometry().pole_length_m * 1.003)
    fluid = default_calibration().fluid

    def at_2a() -> tuple[dict, np.ndarray]:
        result = solve_axisymmetric(geometry, 2.0, fluid=fluid, check_convergence=False)
        return result.summary(), result.field_map.flux_wb

    fem_mesh._MESHES.clear()
    cold_summary, cold_flux = at_2a()  # mesh, discretisation and Jacobian pattern built here
    for current in (0.5, 1.0):  # the other currents of the geometry, on the kept mesh
        solve_axisymmetric(geometry, current, fluid=fluid, check_convergence=False)
    warm_summary, warm_flux = at_2a()
    assert warm_summary == cold_summary
    assert np.array_equal(warm_flux, cold_flux)


def test_the_currents_of_one_geometry_factorise_the_zero_field_jacobian_once(monkeypatch: pytest.MonkeyPatch):
    geometry = dataclasses.replace(thesis_geometry(), gap_m=thesis_geometry().gap_m * 0.997)
    factorisations: list[int] = []
    original = _Newton.factorise

    def counted(self, fields):  # noqa: ANN001, ANN202
        factorisations.append(1)
        return original(self, fields)

    monkeypatch.setattr(_Newton, "factorise", counted)
    steps = [solve_axisymmetric(geometry, current, check_convergence=False).newton_iterations
             for current in (0.5, 1.0, 2.0)]
    assert len(factorisations) == sum(steps) - 2  # the first step of 1 A and 2 A reuses 0.5 A's
