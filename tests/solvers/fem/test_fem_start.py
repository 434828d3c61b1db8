"""Newton started from a neighbouring design's field: the same solution in fewer steps."""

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
    """A design 30 % off in the gap: the nominal's Jacobian is too far for every step."""
    g = optimization.optimized_geometry()
    far = dataclasses.replace(g, gap_m=1.3 * g.gap_m)
    cold, warm = _solve(far), _solve(far, start=nominal)
    print(f"30 % gap: cold {cold.newton_iterations} steps, from the nominal {warm.newton_iterations} steps, "
          f"{warm.solution.factorisations} factorisations")
    assert 0 < warm.solution.factorisations and warm.relative_residual <= 1e-8
    assert warm.gap_flux_density_t == pytest.approx(cold.gap_flux_density_t, rel=1e-8)
