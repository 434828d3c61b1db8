"""Replaceable MR fluid models: off-state viscosity and field-dependent yield stress.

The thesis (4.28) writes tau_y = C1 + C2 B + C3 B^2 + C4 B^3 (kPa) for a LORD fluid but
prints no coefficients. Both fits offered here are in the magnetic field strength H (A/m)
inside the fluid, which the magnetic circuit supplies (linear: H = B / (mu0 mu_r);
nonlinear: from the fluid B-H curve), so the thesis's B-polynomial is replaced by a
published fit in H (THESIS-NOTES).

Any object with ``name``, ``viscosity_pa_s``, ``yield_stress_pa(field_a_per_m)`` and
``saturation_yield_stress_pa`` is a fluid model (:class:`FluidModel`).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace
from functools import cached_property
from typing import Protocol, runtime_checkable

from scipy.optimize import brentq

from mrdamper.errors import ParameterError
from mrdamper.solvers.checks import positive

MU0 = 4e-7 * math.pi  # H/m, permeability of vacuum

#: MRF-132DG plastic viscosity at 40 C, LORD MRF-132DG product bulletin (0.112 +/- 0.02 Pa s).
MRF132DG_VISCOSITY_PA_S = 0.112


@runtime_checkable
class FluidModel(Protocol):
    """What the valve model needs from an MR fluid."""

    name: str
    viscosity_pa_s: float

    def yield_stress_pa(self, field_a_per_m: float) -> float:
        """Field-dependent yield stress tau_y in Pa at field strength H in A/m."""
        ...

    @property
    def saturation_yield_stress_pa(self) -> float:
        """The largest yield stress the model can give, in Pa (tau_y of (4.33))."""
        ...


def carlson_yield_stress(field_a_per_m, volume_fraction):  # noqa: ANN001, ANN201 - floats or numpy arrays
    """Carlson's yield stress of LORD hydrocarbon MR fluids, tau_y = 271700 phi^1.5239
    tanh(6.33e-6 H) in Pa with H in A/m (the coefficient 6.33e-6 carries the unit m/A).

    Source: J. D. Carlson, LORD Corporation engineering note "Designing with MR fluids"
    (1999), as quoted in THESIS-NOTES; replaces the unprinted C1..C4 of (4.28).
    """
    return 271700.0 * volume_fraction**1.5239 * math.tanh(6.33e-6 * field_a_per_m)  # (4.28)


def carlson_flux_density(field_a_per_m: float, volume_fraction: float) -> float:
    """Carlson's B-H curve of LORD MR fluids in T: B = 1.91 phi^1.133 (1 - exp(-10.97 mu0 H))
    + mu0 H, H in A/m (same source as :func:`carlson_yield_stress`)."""
    sign = 1.0 if field_a_per_m >= 0 else -1.0
    h = abs(field_a_per_m)
    return sign * (1.91 * volume_fraction**1.133 * (1.0 - math.exp(-10.97 * MU0 * h)) + MU0 * h)


@dataclass(frozen=True)
class CarlsonCurve:
    """Carlson's B-H curve of an MR fluid of volume fraction ``volume_fraction``: the magnetic
    material the fluid is, which depends on nothing else of the fluid (not its viscosity nor its
    yield-stress factor), so that fluids that differ only there share one curve."""

    volume_fraction: float
    name: str = "MR fluid B-H curve (Carlson fit)"

    def flux_density_t(self, field_a_per_m: float) -> float:
        """B in T at H in A/m, Carlson's curve."""
        return carlson_flux_density(field_a_per_m, self.volume_fraction)

    def field_from_flux_density(self, flux_density_t: float) -> float:
        """H in A/m giving B in T (inverse of the monotone B-H curve, by Brent's method)."""
        b = abs(flux_density_t)
        if b == 0.0:
            return 0.0
        sign = 1.0 if flux_density_t > 0 else -1.0
        h = brentq(lambda h: self.flux_density_t(h) - b, 0.0, b / MU0, xtol=1e-9, rtol=1e-13)
        return sign * h

    @property
    def initial_relative_permeability(self) -> float:
        """dB/dH / mu0 at H = 0: 1 + 1.91 phi^1.133 * 10.97."""
        return 1.0 + 1.91 * self.volume_fraction**1.133 * 10.97


@dataclass(frozen=True, kw_only=True)
class CarlsonFluid:
    """LORD MRF-132DG by Carlson's formulas (volume fraction about 0.32).

    ``yield_scale`` multiplies the yield stress; it is a calibration factor
    (:mod:`mrdamper.solvers.calibration`), 1.0 being Carlson's published fit.
    The B-H curve makes this fluid a nonlinear magnetic material as well.
    """

    volume_fraction: float = 0.32
    viscosity_pa_s: float = MRF132DG_VISCOSITY_PA_S
    yield_scale: float = 1.0
    name: str = "MRF-132DG (Carlson fit)"

    def __post_init__(self) -> None:
        positive("viscosity_pa_s", self.viscosity_pa_s)
        positive("yield_scale", self.yield_scale)
        if not 0.0 < self.volume_fraction < 0.6:
            raise ParameterError(
                f"must be between 0 and 0.6, got {self.volume_fraction!r}",
                element="volume_fraction",
            )

    def with_yield_scale(self, scale: float) -> CarlsonFluid:
        """A copy with the yield-stress factor ``scale`` (dimensionless) in place of ``yield_scale``."""
        return replace(self, yield_scale=scale)

    def yield_stress_pa(self, field_a_per_m: float) -> float:
        """tau_y in Pa at H in A/m: ``yield_scale`` x Carlson's fit of |H| (4.28)."""
        return self.yield_scale * carlson_yield_stress(abs(field_a_per_m), self.volume_fraction)

    @property
    def saturation_yield_stress_pa(self) -> float:
        """tau_y for H -> infinity in Pa: ``yield_scale`` x 271700 phi^1.5239 (the tanh at 1)."""
        return self.yield_scale * 271700.0 * self.volume_fraction**1.5239

    # --- magnetic material protocol (see mrdamper.solvers.magnetic) ---
    @cached_property
    def magnetic_curve(self) -> CarlsonCurve:
        """The fluid's B-H curve alone (equal for every viscosity and yield-stress factor)."""
        return CarlsonCurve(self.volume_fraction)

    def flux_density_t(self, field_a_per_m: float) -> float:
        """B in T at H in A/m, Carlson's curve."""
        return self.magnetic_curve.flux_density_t(field_a_per_m)

    def field_from_flux_density(self, flux_density_t: float) -> float:
        """H in A/m giving B in T (inverse of the monotone B-H curve, by Brent's method)."""
        return self.magnetic_curve.field_from_flux_density(flux_density_t)

    @property
    def initial_relative_permeability(self) -> float:
        """dB/dH / mu0 at H = 0: 1 + 1.91 phi^1.133 * 10.97."""
        return self.magnetic_curve.initial_relative_permeability


@dataclass(frozen=True, kw_only=True)
class PolynomialFluid:
    """MRF-132DG by the cubic datasheet fit tau_y = 0.3 + 0.42 H - 0.00116 H^2
    + 1.0513e-6 H^3 (kPa, H in kA/m), as listed in THESIS-NOTES (a fit to the LORD
    MRF-132DG yield-stress curve; the original paper is not identified here).

    The cubic turns down above about 321 kA/m; the field is clamped to ``max_field_a_per_m``
    (300 kA/m by default) so that the stress stays monotone.
    """

    coefficients_kpa: tuple[float, float, float, float] = (0.3, 0.42, -0.00116, 1.0513e-6)
    viscosity_pa_s: float = MRF132DG_VISCOSITY_PA_S
    yield_scale: float = 1.0
    max_field_a_per_m: float = 300e3
    name: str = "MRF-132DG (cubic datasheet fit)"

    def __post_init__(self) -> None:
        positive("viscosity_pa_s", self.viscosity_pa_s)
        positive("yield_scale", self.yield_scale)
        positive("max_field_a_per_m", self.max_field_a_per_m)

    def with_yield_scale(self, scale: float) -> PolynomialFluid:
        """A copy with the yield-stress factor ``scale`` (dimensionless) in place of ``yield_scale``."""
        return replace(self, yield_scale=scale)

    def yield_stress_pa(self, field_a_per_m: float) -> float:
        """tau_y in Pa at H in A/m: ``yield_scale`` x the cubic (4.28) in |H| (kA/m), |H| clamped to
        ``max_field_a_per_m``; 0 at H = 0."""
        h_ka = min(abs(field_a_per_m), self.max_field_a_per_m) / 1e3
        if h_ka == 0.0:
            return 0.0
        c1, c2, c3, c4 = self.coefficients_kpa
        return self.yield_scale * 1e3 * (c1 + c2 * h_ka + c3 * h_ka**2 + c4 * h_ka**3)  # (4.28)

    @property
    def saturation_yield_stress_pa(self) -> float:
        """tau_y at ``max_field_a_per_m`` in Pa, the largest stress of the clamped cubic."""
        return self.yield_stress_pa(self.max_field_a_per_m)


FLUIDS: dict[str, type] = {"carlson": CarlsonFluid, "polynomial": PolynomialFluid}
