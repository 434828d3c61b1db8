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


def test_a_start_on_the_same_mesh_topology_gives_the_cold_solution_in_fewer_newton_steps(nominal, toleranced):
    cold, warm = _solve(toleranced), _solve(toleranced, start=nominal)
    assert same_topology(cold.solution.region_mesh, nominal.solution.region_mesh)
    print(f"Newton steps: cold {cold.newton_iterations}, from the nominal field {warm.newton_iterations}")
    assert warm.newton_iterations < cold.newton_iterations
    assert warm.relative_residual <= 1e-8
    for name in ("gap_flux_density_t", "force_on_n", "steel_max_t", "steel_section_max_t", "leakage_fraction"):
        assert getattr(warm, name) == pytest.approx(getattr(cold, name), rel=1e-9), name


def test_a_start_on_another_mesh_topology_is_not_used(nominal):
    thesis = thesis_geometry()
    cold = _solve(thesis)
    assert not same_topology(cold.solution.region_mesh, nominal.solution.region_mesh)
    other = _solve(thesis, start=nominal)
    assert other.newton_iterations == cold.newton_iterations
    assert other.gap_flux_density_t == cold.gap_flux_density_t
