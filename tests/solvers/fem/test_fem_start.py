"""A solve started from a neighbouring design's field and factorised Jacobian: the same solution
with chord steps while they contract, Newton after."""

from __future__ import annotations

import dataclasses

import pytest

from mrdamper.solvers import optimization
from mrdamper.solvers.calibration import thesis_geometry
from mrdamper.solvers.fem import FemResult, solve_axisymmetric
from mrdamper.solvers.fem.layouts import same_topology

CURRENT_A = 2.0  # the steel saturates: Newton from A = 0 needs several steps


def _solve(geometry, start: FemResult | None = None) -> FemResult:
    return solve_axisymmetric(geometry, CURRENT_A, check_convergence=False, start=start)


@pytest.fixture(scope="module")
def nominal() -> FemResult:
    return _solve(optimization.optimized_geometry())


@pytest.fixture(scope="module")
def toleranced():
    """The optimized damper 0.03 mm wider in the gap and 0.02 mm smaller in the piston radius."""
    g = optimization.optimized_geometry()
    return dataclasses.replace(g, gap_m=g.gap_m + 3e-5, piston_radius_m=g.piston_radius_m - 2e-5)


def test_a_start_on_the_same_mesh_topology_gives_the_cold_solution_without_factorising(nominal, toleranced):
    cold, warm = _solve(toleranced), _solve(toleranced, start=nominal)
    assert same_topology(cold.solution.region_mesh, nominal.solution.region_mesh)
    print(f"steps (factorisations): cold {cold.newton_iterations} ({cold.solution.factorisations}), "
          f"from the nominal field {warm.newton_iterations} ({warm.solution.factorisations})")
    assert cold.solution.factorisations == cold.newton_iterations  # Newton: one a step
    assert warm.solution.factorisations == 0  # every step with the nominal's factorised Jacobian
    assert warm.solution.factor is nominal.solution.factor
    assert warm.relative_residual <= 1e-8
    for name in ("gap_flux_density_t", "force_on_n", "steel_max_t", "steel_section_max_t", "leakage_fraction"):
        assert getattr(warm, name) == pytest.approx(getattr(cold, name), rel=1e-9), name


def test_a_start_on_another_mesh_topology_is_not_used(nominal):
    thesis = thesis_geometry()
    cold = _solve(thesis)
    assert not same_topology(cold.solution.region_mesh, nominal.solution.region_mesh)
    other = _solve(thesis, start=nominal)
    assert other.newton_iterations == cold.newton_iterations == other.solution.factorisations
    assert other.gap_flux_density_t == cold.gap_flux_density_t


def test_a_start_whose_jacobian_stops_contracting_hands_over_to_newton(nominal):
    """The nominal's 2 A field and Jacobian as the start at 1.8 A (the same mesh): its chord steps
    contract at first, then cut the residual by less than CHORD_CONTRACTION, and Newton goes on."""
    g = optimization.optimized_geometry()
    cold = solve_axisymmetric(g, 1.8, check_convergence=False)
    warm = solve_axisymmetric(g, 1.8, check_convergence=False, start=nominal)
    assert same_topology(warm.solution.region_mesh, nominal.solution.region_mesh)
    chord_steps = warm.newton_iterations - warm.solution.factorisations
    print(f"1.8 A from 2 A: {chord_steps} chord steps, then {warm.solution.factorisations} Newton steps; "
          f"cold {cold.newton_iterations}")
    assert chord_steps > 0 and warm.solution.factorisations > 0
    assert warm.solution.factor is not nominal.solution.factor  # the last step's own factorisation
    assert warm.relative_residual <= 1e-8
    for name in ("gap_flux_density_t", "force_on_n", "steel_max_t"):
        assert getattr(warm, name) == pytest.approx(getattr(cold, name), rel=1e-8), name
