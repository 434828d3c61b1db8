"""A field's value and gradient at arbitrary points of a region mesh.

What a probe needs besides the potential (the element holding each point, the degrees of
freedom of its local basis functions, their values and their r and z derivatives there) depends
on the mesh and the points only. A :class:`Probe` holds it, so that the fields of one geometry
(the currents of one design, probed at the same points by :mod:`mrdamper.solvers.fem.results`)
share it; :func:`probes_of` keeps the probes of each mesh, by point set (:class:`ProbeCache`),
as long as the mesh. A probe gives the same bits as the same sums made afresh.
"""

from __future__ import annotations

import threading
import weakref
from collections import OrderedDict
from dataclasses import dataclass

import numpy as np
import skfem

from mrdamper.solvers.fem.mesh import RegionMesh

#: Point sets whose probes one mesh keeps (a design's results probe some ten).
KEPT_PROBES = 32


@dataclass(frozen=True, eq=False)
class Probe:
    """The local basis functions of the element holding each of n points.

    dofs    (functions, n) global dof of each local basis function
    value   (functions, n) its value at the point
    d_r     (functions, n) its derivative along r (1/m)
    d_z     (functions, n) its derivative along z (1/m)
    """

    dofs: np.ndarray
    value: np.ndarray
    d_r: np.ndarray
    d_z: np.ndarray

    def at(self, potential: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """A_phi (Wb/m) and its gradient (2, n) (Wb/m^2: d/dr, d/dz) at the points, of the
        potential at the dofs."""
        value, grad = np.zeros(self.dofs.shape[1]), np.zeros((2, self.dofs.shape[1]))
        for k in range(self.dofs.shape[0]):
            coefficient = potential[self.dofs[k]]
            value += coefficient * self.value[k]
            grad[0] += coefficient * self.d_r[k]
            grad[1] += coefficient * self.d_z[k]
        return value, grad


def probe(region_mesh: RegionMesh, basis: skfem.CellBasis, r_m: np.ndarray, z_m: np.ndarray) -> Probe:
    """The probe of ``basis`` (on ``region_mesh``'s mesh) at points (m)."""
    # skfem's probes() searches candidate elements by brute force; the tensor grid finds them
    # directly, and its elements are rectangles, so the map from the reference square is
    # affine and is inverted exactly (skfem's invF iterates Newton on the bilinear map)
    points = np.vstack((np.ravel(r_m), np.ravel(z_m))).astype(float)
    cells = region_mesh.find_elements(points[0], points[1])
    mesh, elem = basis.mesh, basis.elem
    corners = mesh.p[:, mesh.t[:, cells]]  # (r/z, vertex, point)
    origin, along_x, along_y = corners[:, 0], corners[:, 1] - corners[:, 0], corners[:, 3] - corners[:, 0]
    det = along_x[0] * along_y[1] - along_x[1] * along_y[0]
    offset = points - origin
    local = np.vstack(((offset[0] * along_y[1] - offset[1] * along_y[0]) / det,
                       (along_x[0] * offset[1] - along_x[1] * offset[0]) / det))
    # d(local)/d(r, z): rows the local coordinates, columns r and z
    inverse = ((along_y[1] / det, -along_y[0] / det), (-along_x[1] / det, along_x[0] / det))
    value, d_r, d_z = (np.empty((basis.Nbfun, points.shape[1])) for _ in range(3))
    for k in range(basis.Nbfun):
        phi, dphi = elem.lbasis(local, k)
        value[k] = phi
        d_r[k] = inverse[0][0] * dphi[0] + inverse[1][0] * dphi[1]
        d_z[k] = inverse[0][1] * dphi[0] + inverse[1][1] * dphi[1]
    return Probe(dofs=np.ascontiguousarray(basis.element_dofs[:, cells]), value=value, d_r=d_r, d_z=d_z)


class ProbeCache:
    """The probes of one basis, by point set (the last :data:`KEPT_PROBES`). It holds no
    reference to its mesh, so that a cache kept by the mesh (:func:`probes_of`) lets it go."""

    def __init__(self, basis: skfem.CellBasis) -> None:
        self.basis = basis
        self._probes: OrderedDict[bytes, Probe] = OrderedDict()

    def get(self, region_mesh: RegionMesh, r_m: np.ndarray, z_m: np.ndarray) -> Probe:
        """The probe at points (m) on ``region_mesh`` (the mesh of :attr:`basis`), made on first use."""
        r, z = np.ravel(np.asarray(r_m, dtype=float)), np.ravel(np.asarray(z_m, dtype=float))
        if r.size != z.size:
            return probe(region_mesh, self.basis, r, z)  # raises, as stacking them does
        key = r.tobytes() + z.tobytes()
        with _LOCK:
            found = self._probes.get(key)
            if found is not None:
                self._probes.move_to_end(key)
                return found
        found = probe(region_mesh, self.basis, r, z)
        with _LOCK:
            self._probes[key] = found
            while len(self._probes) > KEPT_PROBES:
                self._probes.popitem(last=False)
        return found


_CACHES: weakref.WeakKeyDictionary[RegionMesh, ProbeCache] = weakref.WeakKeyDictionary()
_LOCK = threading.Lock()


def probes_of(region_mesh: RegionMesh, basis: skfem.CellBasis) -> ProbeCache:
    """The probe cache of ``basis`` on ``region_mesh``, kept as long as the mesh (a new one for
    another basis on the same mesh)."""
    with _LOCK:
        found = _CACHES.get(region_mesh)
        if found is None or found.basis is not basis:
            found = _CACHES[region_mesh] = ProbeCache(basis)
    return found


__all__ = ["KEPT_PROBES", "Probe", "ProbeCache", "probe", "probes_of"]
