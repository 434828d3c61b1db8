"""Calibration of the constants the thesis does not print: coil width z, coil turns N,
and a scale on the fluid's yield-stress fit (or the viscosity instead of z).

Data: Table 4.1 (0 A), Table 4.2 (2 A), both at 0.5 m/s, and B = 1.3039 T in the gap at
2 A for the thesis geometry (section 4.3).

Identifiability (what the data can pin down):
- Table 4.1 is purely viscous: (4.29) is proportional to eta (2L + z), so the viscosity and
  the coil width are not separately identifiable; one of them is fixed (eta 0.112 Pa s by
  default) and the other fitted.
- Given z, B = 1.3039 T at 2 A fixes N exactly through the linear circuit (4.23)-(4.25).
- Given z and N, Table 4.2 (minus the viscous part) fixes the yield-stress scale.
So the fit is two-dimensional (z or eta, and the yield scale) with N solved exactly on
every evaluation.

Default: z fixed at 10 mm, eta fitted (about 0.57 Pa s). The alternative, eta fixed at the
MRF-132DG datasheet 0.112 Pa s and z fitted, needs z = 169 mm: a piston 2L + z = 198 mm
long with an 831-turn coil, which no monotube damper has, and a steel core and wall that
long also change the magnetic circuit (links 4 and 8 have length 2L + z). The geometry is
hard to argue with; the viscosity of (4.29) is not: it is an *effective* viscosity of a
Newtonian parallel-plate formula that leaves out the off-state yield stress, the
shear-thinning of the fluid, entry and exit losses of the valve and the temperature (the
datasheet figure is at 40 C, from the slope at 800-1200 1/s). So the fitted product
eta (2L + z) is attributed to the fluid: eta_eff = 5.1 x the datasheet value. Both
variants reproduce the design-point rows exactly; the default also has the smaller
residual over the twelve table rows (45 % against 53 % RMS). Read the effective viscosity
as a statement about Table 4.1, not about MRF-132DG: with the datasheet viscosity and a
buildable piston the thesis's off-state force would be about a fifth of 829 N.
Two row selections are offered: ``"design_point"`` fits only the
thesis geometry's rows (the last row of each table, the design the rest of the model
uses; two equations, two unknowns) and reports the other ten rows as residuals;
``"all"`` fits all twelve rows in relative least squares.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from functools import lru_cache

import numpy as np
from scipy.optimize import least_squares

from mrdamper.errors import ParameterError, SolverError
from mrdamper.solvers import magnetic, valve
from mrdamper.solvers.fluid import CarlsonFluid, FluidModel
from mrdamper.solvers.geometry import (
    DESIGN_VARIABLES,
    MM,
    THESIS_DESIGN_M,
    DamperGeometry,
)

#: Table 4.1 / 4.2 geometries (R, Rc, L, g, t in mm) and forces in N.
TABLE_GEOMETRIES_MM: tuple[tuple[float, float, float, float, float], ...] = (
    (15.0, 6.0, 12.0, 1.00, 7.0),
    (16.2, 6.6, 12.5, 1.06, 7.6),
    (17.4, 7.2, 13.0, 1.12, 8.2),
    (18.6, 7.8, 13.5, 1.18, 8.8),
    (19.8, 8.4, 14.0, 1.24, 9.4),
    (21.0, 9.0, 14.5, 1.30, 10.0),
)
TABLE_4_1_FORCE_N = (278.4769, 386.2712, 492.2786, 594.0756, 690.5025, 829.1039)  # 0 A
TABLE_4_2_FORCE_N = (879.4, 1138.6, 1374.8, 1585.1, 1769.3, 2187.4)  # 2 A
THESIS_GAP_FLUX_DENSITY_T = 1.3039  # at 2 A, thesis geometry (section 4.3)
CALIBRATION_CURRENT_A = 2.0
#: Coil width z of the default calibration, m. Not printed in the thesis; 10 mm is a coil
#: of the size the piston of Table 4.3 can hold: with R - Rc = 12 mm the window 12 x 10 mm
#: takes the 373 calibrated turns at 2 A at about 10 A/mm^2 (fill factor 0.6), and the
#: piston is 2L + z = 39 mm long, the length of an ordinary damper piston.
DEFAULT_COIL_WIDTH_M = 10.0 * MM
CALIBRATION_VELOCITY_M_PER_S = 0.5


@dataclass(frozen=True)
class CalibrationRow:
    """One datum: where it comes from, the thesis value, ours and the residual."""

    source: str
    thesis: float
    model: float
    fitted: bool

    @property
    def residual(self) -> float:
        """Ours minus the thesis's, in the datum's unit (N for a table force, T for the flux density)."""
        return self.model - self.thesis

    @property
    def relative_residual(self) -> float:
        """The residual as a fraction of the thesis value (dimensionless)."""
        return self.residual / self.thesis


@dataclass(frozen=True)
class Calibration:
    """Fitted constants and the residual of every datum."""

    rows_mode: str
    free_viscous: str
    coil_width_m: float
    coil_turns: float
    viscosity_pa_s: float
    yield_scale: float
    fluid: FluidModel
    rows: tuple[CalibrationRow, ...]
    jacobian_condition: float
    identifiability: str

    def geometry(self, **design_m: float) -> DamperGeometry:
        """A geometry with the calibrated z and N and the given design variables (m)."""
        missing = [n for n in DESIGN_VARIABLES if n not in design_m]
        if missing:
            raise ParameterError("is required", element=missing[0])
        return DamperGeometry(
            coil_width_m=self.coil_width_m, coil_turns=self.coil_turns, **design_m
        )

    @property
    def rms_relative_residual(self) -> float:
        """RMS of the relative residuals of the Table 4.1/4.2 forces (dimensionless; the flux
        density datum is left out)."""
        table = [r.relative_residual for r in self.rows if r.source.startswith("Table")]
        return math.sqrt(sum(x * x for x in table) / len(table))

    def as_dict(self) -> dict:
        """The calibration as JSON data: the fitted constants (coil width in mm, viscosity in Pa s) and
        every datum with its relative residual."""
        return {
            "rows": self.rows_mode,
            "free_viscous_parameter": self.free_viscous,
            "coil_width_mm": self.coil_width_m / MM,
            "coil_turns": self.coil_turns,
            "viscosity_Pa_s": self.viscosity_pa_s,
            "yield_stress_scale": self.yield_scale,
            "fluid": self.fluid.name,
            "rms_relative_residual": self.rms_relative_residual,
            "residuals": [
                {
                    "source": r.source,
                    "thesis": r.thesis,
                    "model": r.model,
                    "relative_residual": r.relative_residual,
                    "fitted": r.fitted,
                }
                for r in self.rows
            ],
        }


def _geometry(row_mm: tuple[float, ...], coil_width_m: float, turns: float) -> DamperGeometry:
    design = {n: v / 1000.0 for n, v in zip(DESIGN_VARIABLES, row_mm, strict=True)}
    return DamperGeometry(coil_width_m=coil_width_m, coil_turns=turns, **design)


def _turns(coil_width_m: float) -> float:
    thesis = DamperGeometry(coil_width_m=coil_width_m, coil_turns=1.0, **THESIS_DESIGN_M)
    return magnetic.turns_for_gap_flux_density(
        thesis, THESIS_GAP_FLUX_DENSITY_T, CALIBRATION_CURRENT_A
    )  # (4.24)-(4.25) solved for N


def _predict(
    coil_width_m: float, viscosity: float, scale: float, base_fluid: FluidModel, velocity: float
) -> tuple[float, FluidModel, list[float], list[float]]:
    fluid = base_fluid.with_yield_scale(scale)  # type: ignore[attr-defined]
    from dataclasses import replace  # noqa: PLC0415

    fluid = replace(fluid, viscosity_pa_s=viscosity)
    turns = _turns(coil_width_m)
    off, on = [], []
    for row in TABLE_GEOMETRIES_MM:
        geo = _geometry(row, coil_width_m, turns)
        off.append(valve.damper_force(geo, 0.0, velocity, fluid=fluid).total_n)
        on.append(valve.damper_force(geo, CALIBRATION_CURRENT_A, velocity, fluid=fluid).total_n)
    return turns, fluid, off, on


def calibrate(
    *,
    rows: str = "design_point",
    free_viscous: str = "viscosity",
    viscosity_pa_s: float = 0.112,
    coil_width_m: float = DEFAULT_COIL_WIDTH_M,
    fluid: FluidModel | None = None,
    velocity_m_per_s: float = CALIBRATION_VELOCITY_M_PER_S,
) -> Calibration:
    """Fit z (or eta), solve N, fit the yield scale; see the module docstring.

    rows            ``"design_point"`` (thesis geometry rows only) or ``"all"``
    free_viscous    ``"viscosity"`` (default: fit eta, z fixed at ``coil_width_m``) or
                    ``"coil_width"`` (fit z, eta fixed at ``viscosity_pa_s``)
    fluid           base fluid model (Carlson's MRF-132DG fit by default); its
                    ``with_yield_scale`` gives the scaled one
    """
    if rows not in ("design_point", "all"):
        raise ParameterError("must be 'design_point' or 'all'", element="rows")
    if free_viscous not in ("coil_width", "viscosity"):
        raise ParameterError("must be 'coil_width' or 'viscosity'", element="free_viscous")
    base = CarlsonFluid() if fluid is None else fluid
    fitted_idx = [5] if rows == "design_point" else list(range(6))

    def unpack(p: np.ndarray) -> tuple[float, float, float]:
        first, scale = math.exp(p[0]), math.exp(p[1])
        if free_viscous == "coil_width":
            return first, viscosity_pa_s, scale
        return coil_width_m, first, scale

    def residuals(p: np.ndarray) -> np.ndarray:
        z, eta, scale = unpack(p)
        _, _, off, on = _predict(z, eta, scale, base, velocity_m_per_s)
        res = [off[i] / TABLE_4_1_FORCE_N[i] - 1.0 for i in fitted_idx]
        res += [on[i] / TABLE_4_2_FORCE_N[i] - 1.0 for i in fitted_idx]
        return np.asarray(res)

    start = np.log([0.1 if free_viscous == "coil_width" else 0.5, 1.0])
    result = least_squares(
        residuals, start, bounds=(np.log([1e-4, 1e-3]), np.log([1.0, 1e3])),
        xtol=1e-12, ftol=1e-12, gtol=1e-12,
    )
    if not result.success or not np.all(np.isfinite(result.x)):
        raise SolverError(f"calibration did not converge: {result.message}", element="calibration")
    z, eta, scale = unpack(result.x)
    turns, fitted_fluid, off, on = _predict(z, eta, scale, base, velocity_m_per_s)
    out_rows: list[CalibrationRow] = []
    for i, row in enumerate(TABLE_GEOMETRIES_MM):
        label = "R {} Rc {} L {} g {} t {} mm".format(*row)
        out_rows.append(CalibrationRow(f"Table 4.1 row {i + 1} ({label}), 0 A", TABLE_4_1_FORCE_N[i], off[i],
                                       i in fitted_idx))
    for i, row in enumerate(TABLE_GEOMETRIES_MM):
        label = "R {} Rc {} L {} g {} t {} mm".format(*row)
        out_rows.append(CalibrationRow(f"Table 4.2 row {i + 1} ({label}), 2 A", TABLE_4_2_FORCE_N[i], on[i],
                                       i in fitted_idx))
    thesis_geo = _geometry(TABLE_GEOMETRIES_MM[5], z, turns)
    b = magnetic.solve_linear(thesis_geo, CALIBRATION_CURRENT_A).gap_flux_density_t
    out_rows.append(CalibrationRow("gap flux density at 2 A, thesis geometry (T)", THESIS_GAP_FLUX_DENSITY_T, b, True))
    jac = np.asarray(result.jac)
    sv = np.linalg.svd(jac, compute_uv=False)
    condition = float(sv[0] / sv[-1]) if sv[-1] > 0 else math.inf
    fixed = "viscosity" if free_viscous == "coil_width" else "coil width"
    note = (
        f"eta and z enter Table 4.1 only as eta*(2L+z): {fixed} fixed, the other fitted; "
        "N solved exactly from B = 1.3039 T at 2 A; yield scale fitted to Table 4.2"
        f" ({'thesis-geometry rows' if rows == 'design_point' else 'all rows'}); "
        f"Jacobian condition number {condition:.3g}"
    )
    return Calibration(
        rows_mode=rows,
        free_viscous=free_viscous,
        coil_width_m=z,
        coil_turns=turns,
        viscosity_pa_s=eta,
        yield_scale=scale,
        fluid=fitted_fluid,
        rows=tuple(out_rows),
        jacobian_condition=condition,
        identifiability=note,
    )


@lru_cache(maxsize=1)
def default_calibration() -> Calibration:
    """The calibration the rest of mrdamper uses: thesis-geometry rows, z fixed at
    :data:`DEFAULT_COIL_WIDTH_M` (10 mm), the effective viscosity fitted, N from 1.3039 T
    at 2 A (linear circuit), Carlson's fluid fit scaled. Rerun once per process (cached).
    The alternative (eta 0.112 Pa s, z fitted) is ``calibrate(free_viscous="coil_width")``.
    """
    return calibrate(free_viscous="viscosity", coil_width_m=DEFAULT_COIL_WIDTH_M)


def thesis_geometry() -> DamperGeometry:
    """The thesis's optimized geometry (Table 4.3) with the calibrated coil width z and turns N
    (neither is printed in the thesis; :func:`default_calibration`, cached per process)."""
    return default_calibration().geometry(**THESIS_DESIGN_M)


def calibrated_fluid() -> FluidModel:
    """The calibrated MRF-132DG model (effective viscosity, scaled Carlson yield stress) of
    :func:`default_calibration`."""
    return default_calibration().fluid
