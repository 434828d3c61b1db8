"""The magnetic materials of the piston's circuit: B-H curves as H(B) (and B(H) where closed).

The thesis's constant permeabilities (fluid 5.5, steel 1600, section 4.3) as :class:`LinearMaterial`,
and the Frohlich-Kennelly law for low-carbon steel; the MR fluid's curve is Carlson's MRF-132DG
(:class:`mrdamper.solvers.fluid.CarlsonFluid`), which follows the same :class:`MagneticMaterial`
protocol.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Protocol

from scipy.optimize import brentq

from mrdamper.errors import ParameterError

MU0 = 4e-7 * math.pi  # H/m, permeability of vacuum
FLUID_RELATIVE_PERMEABILITY = 5.5  # thesis 4.3 (quoted there for MRF-122EG; the fluid chosen is MRF-132)
STEEL_RELATIVE_PERMEABILITY = 1600.0  # thesis section 4.3
STEEL_SATURATION_LIMIT_T = 1.5  # knee of low-carbon (1010/1018) steel curves


class MagneticMaterial(Protocol):
    """A B-H curve: H from B (monotone), and its initial relative permeability."""

    def field_from_flux_density(self, flux_density_t: float) -> float:
        """H in A/m giving the flux density B in T (inverse of the B-H curve)."""
        ...

    @property
    def initial_relative_permeability(self) -> float:
        """dB/dH / mu0 at H = 0 (dimensionless)."""
        ...


@dataclass(frozen=True, kw_only=True)
class LinearMaterial:
    """B = mu0 mu_r H."""

    relative_permeability: float

    def __post_init__(self) -> None:
        if not math.isfinite(self.relative_permeability) or self.relative_permeability < 1.0:
            raise ParameterError(
                f"must be a finite number >= 1, got {self.relative_permeability!r}",
                element="relative_permeability",
            )

    def field_from_flux_density(self, flux_density_t: float) -> float:
        """H = B / (mu0 mu_r) in A/m at B in T."""
        return flux_density_t / (MU0 * self.relative_permeability)

    def flux_density_t(self, field_a_per_m: float) -> float:
        """B = mu0 mu_r H in T at H in A/m."""
        return MU0 * self.relative_permeability * field_a_per_m

    @property
    def initial_relative_permeability(self) -> float:
        """mu_r (dimensionless), the same at every field."""
        return self.relative_permeability


@dataclass(frozen=True, kw_only=True)
class FrohlichKennellySteel:
    """Low-carbon steel by the Frohlich-Kennelly law B = mu0 H + H / (a + b |H|).

    The form is the classical one (Frohlich 1881, Kennelly 1891; see D. Jiles,
    *Introduction to Magnetism and Magnetic Materials*, 2nd ed., ch. 3). a and b follow
    from the initial relative permeability (the thesis's 1600, a = 1 / (mu0 (mu_r - 1)))
    and the saturation polarization J_s = 1/b (2.0 T, AISI 1010/1018 low-carbon steel;
    pure iron 2.15 T, Bozorth, *Ferromagnetism*, 1951). These two numbers are the whole
    fit: it is a textbook curve for the class of steel, not a measured 1018 curve.
    """

    initial_relative_permeability: float = STEEL_RELATIVE_PERMEABILITY
    saturation_polarization_t: float = 2.0

    def __post_init__(self) -> None:
        if self.initial_relative_permeability <= 1.0:
            raise ParameterError("must exceed 1", element="initial_relative_permeability")
        if self.saturation_polarization_t <= 0.0:
            raise ParameterError("must be positive", element="saturation_polarization_t")

    def flux_density_t(self, field_a_per_m: float) -> float:
        """B = mu0 H + H / (a + b |H|) in T at H in A/m."""
        a = 1.0 / (MU0 * (self.initial_relative_permeability - 1.0))
        b = 1.0 / self.saturation_polarization_t
        return MU0 * field_a_per_m + field_a_per_m / (a + b * abs(field_a_per_m))

    def field_from_flux_density(self, flux_density_t: float) -> float:
        """H in A/m giving B in T: the closed-form inverse of the Frohlich-Kennelly law (odd in B)."""
        # closed-form inverse: mu0 b H^2 + (1 + mu0 a - B b) H - B a = 0 for H, B >= 0
        a = 1.0 / (MU0 * (self.initial_relative_permeability - 1.0))
        b = 1.0 / self.saturation_polarization_t
        bb = abs(flux_density_t)
        p = 1.0 + MU0 * a - bb * b
        root = math.sqrt(p * p + 4.0 * MU0 * b * bb * a)
        # the two forms of the same root, each free of cancellation on its side of p = 0
        h = 2.0 * bb * a / (p + root) if p >= 0.0 else (root - p) / (2.0 * MU0 * b)
        return math.copysign(h, flux_density_t)

def flux_density_at(material: MagneticMaterial, field_a_per_m: float) -> float:
    """B in T at H in A/m: the material's own B(H) when it has one, else the inverse of its H(B)."""
    forward = getattr(material, "flux_density_t", None)
    if forward is not None:
        return forward(field_a_per_m)
    h = abs(field_a_per_m)
    if h == 0.0:
        return 0.0
    hi = MU0 * material.initial_relative_permeability * h
    while material.field_from_flux_density(hi) < h:  # a curve with rising permeability
        hi *= 2.0
    b = brentq(lambda x: material.field_from_flux_density(x) - h, 0.0, hi, xtol=1e-15, rtol=1e-14)
    return math.copysign(b, field_a_per_m)
