"""Reluctivity nu(|B|) of the field solver's materials, from the B-H curves of magnetic.py.

The Newton iteration needs nu = H / B and its derivative at every quadrature point in one
vectorised call. A linear material is exact; a nonlinear one (Frohlich-Kennelly steel,
Carlson's MRF-132DG) is tabulated once from its own ``field_from_flux_density`` and
interpolated by a monotone C1 cubic (PCHIP), so the curve is the material's, not a copy.
Above the table, H grows with slope 1/mu0 (full saturation, dB/dH -> mu0). The Newton
iteration evaluates H and dH/dB of the cubics itself (one interval search and one Horner
pass for both), the same polynomials scipy's ``PPoly`` evaluates, without its per-call checks.
"""

from __future__ import annotations

import functools
from dataclasses import dataclass
from typing import Protocol

import numpy as np
from scipy.interpolate import PchipInterpolator

from mrdamper.errors import ParameterError
from mrdamper.solvers.magnetic import MU0, LinearMaterial, MagneticMaterial

#: Top of the B-H table, T; beyond it H = H_top + (B - B_top) / mu0.
TABLE_TOP_T = 6.0
_SMALL_B_T = 1e-9  # below this |B| is treated as zero (nu at its initial value)


class Reluctivity(Protocol):
    """nu(|B|) of one material for the Newton iteration."""

    def evaluate(self, flux_density_t: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """nu = H/B in m/H and kappa = (dH/dB - nu) / B^2 in m/(H T^2), at |B| in T."""
        ...


@dataclass(frozen=True)
class ConstantReluctivity:
    """nu = 1 / (mu0 mu_r), kappa = 0."""

    relative_permeability: float

    def __post_init__(self) -> None:
        if not np.isfinite(self.relative_permeability) or self.relative_permeability < 1.0:
            raise ParameterError(f"must be finite and >= 1, got {self.relative_permeability!r}",
                                 element="relative_permeability")

    def evaluate(self, flux_density_t: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Constant nu in m/H and zero kappa, shaped like ``flux_density_t``."""
        nu = np.full_like(flux_density_t, 1.0 / (MU0 * self.relative_permeability), dtype=float)
        return nu, np.zeros_like(nu)


class TabulatedReluctivity:
    """nu(|B|) of a nonlinear B-H curve by PCHIP interpolation of H(B)."""

    def __init__(self, material: MagneticMaterial, *, points: int = 600) -> None:
        b = TABLE_TOP_T * np.linspace(0.0, 1.0, points) ** 2  # dense at low B, where mu is largest
        h = np.array([material.field_from_flux_density(float(x)) for x in b])
        if not np.all(np.isfinite(h)) or np.any(np.diff(h) <= 0.0):
            raise ParameterError("B-H curve must be finite and strictly increasing", element="material")
        self._h = PchipInterpolator(b, h, extrapolate=False)
        self._dh = self._h.derivative()
        self._h_top = float(h[-1])
        self._nu_initial = float(self._dh(0.0))
        self._breaks = np.ascontiguousarray(self._h.x)  # T
        self._cubic = np.ascontiguousarray(self._h.c.T)  # (intervals, 4): A/m per T^3 .. A/m, highest power first

    def _field_and_slope(self, flux_density_t: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """H (A/m) and dH/dB (A/(m T)) of the table's cubics at 0 <= |B| <= TABLE_TOP_T."""
        i = np.clip(np.searchsorted(self._breaks, flux_density_t, side="right") - 1, 0, len(self._breaks) - 2)
        s = flux_density_t - self._breaks[i]
        c = self._cubic[i]
        c3, c2, c1, c0 = c[..., 0], c[..., 1], c[..., 2], c[..., 3]
        return ((c3 * s + c2) * s + c1) * s + c0, (3.0 * c3 * s + 2.0 * c2) * s + c1

    def field_a_per_m(self, flux_density_t: np.ndarray) -> np.ndarray:
        """H in A/m at |B| in T."""
        b = np.abs(np.asarray(flux_density_t, dtype=float))
        above = b > TABLE_TOP_T
        h = self._h(np.where(above, TABLE_TOP_T, b))
        return np.where(above, self._h_top + (b - TABLE_TOP_T) / MU0, h)

    def evaluate(self, flux_density_t: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """nu = H/B in m/H and kappa = (dH/dB - nu) / B^2 at |B| in T."""
        b = np.abs(np.asarray(flux_density_t, dtype=float))
        small = b < _SMALL_B_T
        above = b > TABLE_TOP_T
        safe = np.where(small, 1.0, b)
        h, slope = self._field_and_slope(np.minimum(safe, TABLE_TOP_T))
        h = np.where(above, self._h_top + (b - TABLE_TOP_T) / MU0, h)
        nu = np.where(small, self._nu_initial, h / safe)
        slope = np.where(above, 1.0 / MU0, slope)
        kappa = np.where(small, 0.0, (slope - nu) / safe**2)
        return nu, kappa


@functools.lru_cache(maxsize=16)
def _tabulated(material: MagneticMaterial) -> TabulatedReluctivity:
    return TabulatedReluctivity(material)


def reluctivity_of(material: MagneticMaterial) -> Reluctivity:
    """The reluctivity of a magnetic material: exact if linear, tabulated (cached) if not."""
    if isinstance(material, LinearMaterial):
        return ConstantReluctivity(material.relative_permeability)
    if not hasattr(material, "field_from_flux_density"):
        raise ParameterError("has no B-H curve (field_from_flux_density)", element=type(material).__name__)
    try:
        hash(material)
    except TypeError:
        return TabulatedReluctivity(material)
    return _tabulated(material)

