"""MR damper geometry, thesis section 4.3 and figure 4.1, as a frozen, validated object.

All lengths are SI metres; ``coil_turns`` is a count. The five *design variables* of the
thesis optimization (R, Rc, L, g, t) have the bounds of Tables 4.1/4.2 as defaults. The
coil width z and the coil turns N are not printed in the thesis; their values come from
:mod:`mrdamper.solvers.calibration` (a rerunnable least-squares fit, never typed in).
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass
from types import MappingProxyType

from mrdamper.errors import ParameterError
from mrdamper.solvers.checks import positive

MM = 1e-3


def _mm(value: float) -> float:
    """Millimetres to metres without the round-off of value * 1e-3 (9 mm -> 0.009 m)."""
    return value / 1000.0

#: The five geometric design variables of (4.32), in the thesis's order of Table 4.1.
DESIGN_VARIABLES: tuple[str, ...] = (
    "piston_radius_m",
    "core_radius_m",
    "pole_length_m",
    "gap_m",
    "cylinder_thickness_m",
)

#: Short thesis symbols of the design variables, for tables and plots.
SYMBOLS = MappingProxyType(
    {
        "piston_radius_m": "R",
        "core_radius_m": "Rc",
        "pole_length_m": "L",
        "gap_m": "g",
        "cylinder_thickness_m": "t",
        "coil_width_m": "z",
        "rod_radius_m": "r_rod",
        "coil_turns": "N",
    }
)

#: Bounds (lower, upper) in metres of the design variables: first and last rows of
#: Tables 4.1 and 4.2 (R 15-21 mm, Rc 6-9, L 12-14.5, g 1.0-1.3, t 7-10).
DEFAULT_BOUNDS_M = MappingProxyType(
    {
        "piston_radius_m": (_mm(15.0), _mm(21.0)),
        "core_radius_m": (_mm(6.0), _mm(9.0)),
        "pole_length_m": (_mm(12.0), _mm(14.5)),
        "gap_m": (_mm(1.0), _mm(1.3)),
        "cylinder_thickness_m": (_mm(7.0), _mm(10.0)),
    }
)

#: The thesis's optimized design variables, Table 4.3 (R 21, Rc 9, L 14.5, g 1.3, t 10 mm).
THESIS_DESIGN_M = MappingProxyType(
    {
        "piston_radius_m": _mm(21.0),
        "core_radius_m": _mm(9.0),
        "pole_length_m": _mm(14.5),
        "gap_m": _mm(1.3),
        "cylinder_thickness_m": _mm(10.0),
    }
)


@dataclass(frozen=True, kw_only=True)
class DamperGeometry:
    """Geometry of the single-coil MR piston of thesis figure 4.1 (metres).

    piston_radius_m       R, outer radius of the piston (inner edge of the annular gap)
    core_radius_m         Rc, radius of the piston core carrying the flux axially (link 8)
    pole_length_m         L, axial length of one pole
    gap_m                 g, radial thickness of the annular MR-fluid gap
    cylinder_thickness_m  t, wall thickness of the cylinder (return path, link 4)
    coil_width_m          z, axial width of the coil
    coil_turns            N, number of turns of the coil
    rod_radius_m          radius of the piston rod subtracted from the piston area in
                          (4.26); ``None`` reads the printed Rc^2/4 as (Rc/2)^2, i.e. a rod
                          of radius Rc/2.
    """

    piston_radius_m: float
    core_radius_m: float
    pole_length_m: float
    gap_m: float
    cylinder_thickness_m: float
    coil_width_m: float
    coil_turns: float
    rod_radius_m: float | None = None

    def __post_init__(self) -> None:
        for field in dataclasses.fields(self):
            value = getattr(self, field.name)
            if field.name == "rod_radius_m" and value is None:
                continue
            positive(field.name, value)
        if self.core_radius_m >= self.piston_radius_m:
            raise ParameterError(
                f"core radius {self.core_radius_m} m must be smaller than the piston radius "
                f"{self.piston_radius_m} m",
                element="core_radius_m",
            )
        if self.rod_radius_m is not None and self.rod_radius_m >= self.piston_radius_m:
            raise ParameterError(
                f"rod radius {self.rod_radius_m} m must be smaller than the piston radius "
                f"{self.piston_radius_m} m",
                element="rod_radius_m",
            )

    @property
    def effective_rod_radius_m(self) -> float:
        """Rod radius in m used in (4.26): the given one, else Rc/2."""
        return self.core_radius_m / 2.0 if self.rod_radius_m is None else self.rod_radius_m

    def replace(self, **changes: float | None) -> DamperGeometry:
        """A copy with some fields changed (validated again)."""
        unknown = set(changes) - {f.name for f in dataclasses.fields(self)}
        if unknown:
            name = sorted(unknown)[0]
            raise ParameterError("is not a geometry parameter", element=name)
        return dataclasses.replace(self, **changes)

    def design_vector(self) -> tuple[float, ...]:
        """(R, Rc, L, g, t) in metres, the order of :data:`DESIGN_VARIABLES`."""
        return tuple(getattr(self, name) for name in DESIGN_VARIABLES)

    def with_design_vector(self, values: tuple[float, ...] | list[float]) -> DamperGeometry:
        """A copy with (R, Rc, L, g, t) in metres replaced."""
        if len(values) != len(DESIGN_VARIABLES):
            raise ParameterError(
                f"needs {len(DESIGN_VARIABLES)} values (R, Rc, L, g, t), got {len(values)}",
                element="design_vector",
            )
        return self.replace(**{n: float(v) for n, v in zip(DESIGN_VARIABLES, values, strict=True)})

    def design_lengths(self) -> dict[str, float]:
        """The design variables, the coil width and the effective rod radius in metres, keyed by
        their names without the unit (``gap``, ..., ``coil_width``, ``rod_radius``): what a
        generated variant sets."""
        lengths = {name.removesuffix("_m"): getattr(self, name) for name in DESIGN_VARIABLES}
        return {**lengths, "coil_width": self.coil_width_m, "rod_radius": self.effective_rod_radius_m}

    def as_mm(self) -> dict[str, float]:
        """Lengths in mm keyed without the ``_m`` suffix (``coil_turns`` as a count)."""
        out: dict[str, float] = {}
        for field in dataclasses.fields(self):
            value = getattr(self, field.name)
            if field.name == "coil_turns":
                out["coil_turns"] = float(value)
            elif field.name == "rod_radius_m":
                out["rod_radius_mm"] = self.effective_rod_radius_m * 1000.0
            else:
                out[field.name[:-2] + "_mm"] = value * 1000.0
        return out


def length_fields() -> dict[str, str]:
    """The geometry's lengths by their name without the unit (``gap`` -> ``gap_m``), in metres:
    the names a geometry file or the model uses for them."""
    return {f.name.removesuffix("_m"): f.name for f in dataclasses.fields(DamperGeometry) if f.name.endswith("_m")}


def check_within_bounds(
    geometry: DamperGeometry,
    bounds: dict[str, tuple[float, float]] | MappingProxyType = DEFAULT_BOUNDS_M,
    *,
    tolerance_m: float = 1e-12,
) -> None:
    """Raise :class:`ParameterError` naming the first design variable outside its bounds."""
    for name, (low, high) in bounds.items():
        value = getattr(geometry, name)
        if value < low - tolerance_m or value > high + tolerance_m:
            raise ParameterError(
                f"{value / MM:.4g} mm is outside the bounds {low / MM:.4g}-{high / MM:.4g} mm",
                element=name,
            )
