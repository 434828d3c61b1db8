"""Probes of a field at points: kept per mesh and point set, the same bits as made afresh."""

from __future__ import annotations

import gc

import numpy as np
import pytest

from mrdamper.solvers.calibration import thesis_geometry
from mrdamper.solvers.fem import probes, solve_axisymmetric
from mrdamper.solvers.fluid import CarlsonFluid


@pytest.fixture(scope="module")
def two_currents():
    """The thesis damper's fields at 1 A and 2 A (one mesh)."""
    geometry = thesis_geometry()
    return [solve_axisymmetric(geometry, current, fluid=CarlsonFluid(), check_convergence=False).solution
            for current in (1.0, 2.0)]


def _points(seed: int, solution) -> tuple[np.ndarray, np.ndarray]:
    rng = np.random.default_rng(seed)
    rm = solution.region_mesh
    return rng.uniform(1e-4, rm.r_nodes_m[-1], 50), rng.uniform(0.0, rm.z_nodes_m[-1], 50)


def test_the_currents_of_one_mesh_share_a_probe_and_get_the_bits_of_a_fresh_one(two_currents) -> None:
    low, high = two_currents
    assert low.region_mesh is high.region_mesh
    r, z = _points(1, low)
    cache = probes.probes_of(low.region_mesh, low.basis)
    for solution in (low, high):
        value, grad = solution._at_points(r, z)
        fresh_value, fresh_grad = probes.probe(solution.region_mesh, solution.basis, r, z).at(solution.potential)
        assert value.tobytes() == fresh_value.tobytes() and grad.tobytes() == fresh_grad.tobytes()
    assert cache.get(low.region_mesh, r, z) is cache.get(high.region_mesh, r.copy(), z.copy())
    assert cache.get(low.region_mesh, *_points(2, low)) is not cache.get(low.region_mesh, r, z)
    assert not np.array_equal(low._at_points(r, z)[0], high._at_points(r, z)[0])  # each its own potential


def test_the_oldest_probes_go_and_come_back_the_same(two_currents) -> None:
    solution = two_currents[0]
    cache = probes.probes_of(solution.region_mesh, solution.basis)
    first = _points(100, solution)
    expected = solution._at_points(*first)
    for seed in range(101, 102 + probes.KEPT_PROBES):
        solution._at_points(*_points(seed, solution))
    assert len(cache._probes) == probes.KEPT_PROBES
    again = solution._at_points(*first)  # made afresh: it had been dropped
    assert all(a.tobytes() == b.tobytes() for a, b in zip(expected, again, strict=True))


def test_points_of_unequal_counts_are_refused_as_before(two_currents) -> None:
    with pytest.raises(ValueError):
        two_currents[0]._at_points(np.array([0.01, 0.02]), np.array([0.0]))


def test_a_mesh_s_probes_go_with_it(two_currents) -> None:
    class Mesh:  # a stand-in key: the cache must not keep its mesh alive
        pass

    mesh = Mesh()
    probes.probes_of(mesh, two_currents[0].basis)  # type: ignore[arg-type]
    assert mesh in probes._CACHES
    del mesh
    gc.collect()
    assert not any(isinstance(key, Mesh) for key in probes._CACHES.keys())
