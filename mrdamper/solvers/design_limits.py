"""The limits a damper design is held to (SI): coil current, flux densities, coil current
density (with the coil's fill factor it is computed with) and package diameter, one
:class:`DesignLimits` for the saturation-aware search and its chance-constrained rerun. The
defaults are the built-in project's requirement thresholds (REQ-CMP-002/003/005/006), coil
current and fill factor; the project's variant generators pass its own. With the two measures
the limits are judged by: the coil current density and the outer diameter.
"""

from __future__ import annotations

from dataclasses import dataclass

from mrdamper.errors import ParameterError
from mrdamper.solvers import magnetic, valve
from mrdamper.solvers.checks import positive
from mrdamper.solvers.fluid import CarlsonFluid
from mrdamper.solvers.geometry import DESIGN_VARIABLES, MM, DamperGeometry
from mrdamper.solvers.magnetic_materials import STEEL_RELATIVE_PERMEABILITY, FrohlichKennellySteel

#: Copper fill factor of the coil window: round enamelled wire, layer wound (0.5-0.7 usual; 0.6).
COIL_FILL_FACTOR = 0.6

MAX_GAP_FLUX_DENSITY_T = 1.5  # B_max of (4.34); the linear circuit, MRF-132DG near saturation
MAX_STEEL_FLUX_DENSITY_T = magnetic.STEEL_SATURATION_LIMIT_T  # 1.5 T, low-carbon steel knee
#: Largest coil current density at I_max, A/m^2 (12 A/mm^2). An engineering judgement, not a
#: cited number: above the 3-6 A/mm^2 of continuously rated coils, acceptable for a coil
#: that sees 2 A only in short bursts and sits in oil. The thesis geometry's coil (the
#: calibrated 373 turns, z 10 mm, window 12 x 10 mm) runs at 10.4 A/mm^2 by this measure.
MAX_COIL_CURRENT_DENSITY_A_PER_M2 = 12e6
#: Package limit on the outer diameter 2 (R + g + t) of the damper body, m (80 mm). An
#: engineering judgement: the envelope bounds each variable, but the thesis objective
#: (4.33) only rewards force, so without a coupled size limit the search goes to the
#: corner R = 32, t = 15 mm (a 98 mm body). 80 mm leaves room for a coil-over spring seat
#: in a passenger-car strut.
MAX_OUTER_DIAMETER_M = 80.0 * MM


@dataclass(frozen=True, kw_only=True)
class DesignLimits:
    """What a design must keep: the coil current I_max (A, 0 < I <= 2 A of (4.34)), the gap and
    steel flux densities at I_max (T), the coil current density at I_max (A/m^2) and the outer
    diameter 2 (R + g + t) (m); and what those are computed with: the coil's fill factor, the
    envelope, the steel's B-H curve (initial relative permeability, saturation polarization J_s
    in T) and the fluid's iron volume fraction."""

    max_current_a: float = valve.MAX_CURRENT_A
    max_gap_flux_density_t: float = MAX_GAP_FLUX_DENSITY_T
    max_steel_flux_density_t: float = MAX_STEEL_FLUX_DENSITY_T
    max_coil_current_density_a_per_m2: float = MAX_COIL_CURRENT_DENSITY_A_PER_M2
    max_outer_diameter_m: float = MAX_OUTER_DIAMETER_M
    #: k of the current density N I / (k (R - Rc) z): the copper's share of the coil window
    coil_fill_factor: float = COIL_FILL_FACTOR
    #: (low, high) of R, Rc, L, g and t in m (geometry.DESIGN_VARIABLES' order): the envelope the
    #: design is searched in (None: optimization.DESIGN_ENVELOPE_M)
    envelope_m: tuple[tuple[float, float], ...] | None = None
    steel_relative_permeability: float = STEEL_RELATIVE_PERMEABILITY
    steel_polarization_t: float = FrohlichKennellySteel.saturation_polarization_t
    fluid_volume_fraction: float = CarlsonFluid.volume_fraction

    @property
    def steel(self) -> FrohlichKennellySteel:
        """The steel of the B-H circuit (Frohlich-Kennelly with these two numbers)."""
        return FrohlichKennellySteel(initial_relative_permeability=self.steel_relative_permeability,
                                     saturation_polarization_t=self.steel_polarization_t)

    def __post_init__(self) -> None:
        if not 0.0 < self.max_current_a <= valve.MAX_CURRENT_A:
            raise ParameterError(f"must satisfy 0 < I <= {valve.MAX_CURRENT_A:g} A (4.34), got {self.max_current_a!r}",
                                 element="max_current_a")
        for name in ("max_gap_flux_density_t", "max_steel_flux_density_t", "max_coil_current_density_a_per_m2",
                     "max_outer_diameter_m"):
            positive(name, getattr(self, name))
        if not 0.0 < self.coil_fill_factor <= 1.0:
            raise ParameterError(f"must be in (0, 1], got {self.coil_fill_factor!r}", element="coil_fill_factor")
        self.steel  # noqa: B018 - the materials' own checks of their numbers, naming them
        CarlsonFluid(volume_fraction=self.fluid_volume_fraction)
        box = self.envelope_m
        if box is not None and (len(box) != len(DESIGN_VARIABLES) or not all(0.0 < lo < hi for lo, hi in box)):
            raise ParameterError(f"must be {len(DESIGN_VARIABLES)} bands 0 < low < high (m) of "
                                 f"{', '.join(DESIGN_VARIABLES)}, got {box!r}", element="envelope_m")


def coil_current_density(
    geometry: DamperGeometry, current_a: float, *, fill_factor: float = COIL_FILL_FACTOR
) -> float:
    """Current density in the copper of the coil, A/m^2: N I / (k (R - Rc) z).

    The coil of figure 4.1 is wound on the core (radius Rc) up to the piston radius R over
    the coil width z, so its window is (R - Rc) z and the copper takes a fraction k of it.
    """
    if not 0.0 < fill_factor <= 1.0:
        raise ParameterError(f"must be in (0, 1], got {fill_factor!r}", element="fill_factor")
    window = (geometry.piston_radius_m - geometry.core_radius_m) * geometry.coil_width_m
    return geometry.coil_turns * abs(current_a) / (fill_factor * window)


def outer_diameter(geometry: DamperGeometry) -> float:
    """Outer diameter of the damper body 2 (R + g + t), m."""
    return 2.0 * (geometry.piston_radius_m + geometry.gap_m + geometry.cylinder_thickness_m)


DEFAULT_LIMITS = DesignLimits()

__all__ = ["COIL_FILL_FACTOR", "DEFAULT_LIMITS", "MAX_COIL_CURRENT_DENSITY_A_PER_M2", "MAX_GAP_FLUX_DENSITY_T",
           "MAX_OUTER_DIAMETER_M", "MAX_STEEL_FLUX_DENSITY_T", "DesignLimits", "coil_current_density", "outer_diameter"]
