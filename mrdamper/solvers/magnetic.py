"""Magnetic circuit of the MR piston, thesis (4.11)-(4.25), linear and nonlinear.

Eight links (figure 4.1): 1 and 7 the radial flanges of the piston, 2 and 6 the MR-fluid gap,
3 and 5 the radial paths in the cylinder wall, 4 the axial return path in the cylinder wall,
8 the axial path through the piston core.

Readings of thesis slips (THESIS-NOTES):
- (4.18) A4 is the annulus of the cylinder wall, pi((R+g+t)^2 - (R+g)^2).
- (4.25) B = phi / A_gap (the printed mu0 phi / A2 is not a flux density).

The thesis's series circuit (``solve_linear`` by default; ``solve_nonlinear`` with
``fringing=False, window_leakage=False, steel_paths="thesis"``): one flux phi through the
eight links, constant permeabilities (fluid 5.5, steel 1600; reluctance sum (4.23), flux (4.24),
flux densities (4.25)) or B-H curves (N I = sum_i H_i(phi / A_i) L_i).

The branched network (beyond the thesis; the default of ``solve_nonlinear``, an option of
``solve_linear``): the gap's fringe, the coil window's leakage and the steel drops at the flux
each part carries, :mod:`mrdamper.solvers.magnetic_network` (its docstring has the paths and
their sources); the B-H curves are in :mod:`mrdamper.solvers.magnetic_materials`.

Against the FEM at 0.5, 1 and 2 A (docs/fem.md): gap flux density within 3.5 % on the thesis
and the optimized geometries and on variants of gap, wall and core (REQ-CMP-020's 5 %), the
steel maximum within 4 % of the FEM's section means. No constant is fitted to the FEM.
"""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass

from scipy.optimize import brentq

from mrdamper.errors import ParameterError, SolverError
from mrdamper.solvers.checks import finite
from mrdamper.solvers.geometry import DamperGeometry
from mrdamper.solvers.magnetic_materials import (  # re-exported: the circuit's materials
    FLUID_RELATIVE_PERMEABILITY,
    MU0,
    STEEL_RELATIVE_PERMEABILITY,
    FrohlichKennellySteel,
    LinearMaterial,
    MagneticMaterial,
)
from mrdamper.solvers.magnetic_network import Network, build_network

LINK_NAMES: tuple[str, ...] = (
    "link1_piston_flange",
    "link2_gap",
    "link3_cylinder_radial",
    "link4_cylinder_wall",
    "link5_cylinder_radial",
    "link6_gap",
    "link7_piston_flange",
    "link8_piston_core",
)
GAP_LINKS = (1, 5)  # zero-based indices of links 2 and 6
STEEL_LINKS = (0, 2, 3, 4, 6, 7)
STEEL_SATURATION_LIMIT_T = 1.5  # knee of low-carbon (1010/1018) steel curves


# ---------------------------------------------------------------- equations, any numeric type
def link_lengths(R, Rc, L, g, t, z):  # noqa: ANN001, ANN201, N803 - symbols as printed
    """Lengths of links 1..8 (m), (4.11)-(4.14). Accepts floats or pint quantities."""
    l1 = R - Rc / 2  # (4.11)
    l2 = g  # (4.12)
    l3 = t / 2  # (4.13)
    l4 = 2 * L + z  # (4.14)
    return (l1, l2, l3, l4, l3, l2, l1, l4)  # (4.11)-(4.14): L7=L1, L6=L2, L5=L3, L8=L4


def link_areas(R, Rc, L, g, t):  # noqa: ANN001, ANN201, N803
    """Cross-section areas of links 1..8 (m^2), (4.15)-(4.22)."""
    a1 = 2 * math.pi * L * (R - Rc / 4)  # (4.15), = A7 (4.21)
    a2 = 2 * math.pi * L * (R + g / 2)  # (4.16), = A6 (4.20)
    a3 = 2 * math.pi * L * (R + g + t / 4)  # (4.17), = A5 (4.19)
    a4 = math.pi * ((R + g + t) ** 2 - (R + g) ** 2)  # (4.18) read as the wall annulus
    a8 = math.pi * Rc**2  # (4.22)
    return (a1, a2, a3, a4, a3, a2, a1, a8)


def reluctance(length, relative_permeability, area):  # noqa: ANN001, ANN201
    """Reluctance L / (mu0 mu_r A) of one link in A/Wb (one term of (4.23))."""
    return length / (MU0 * relative_permeability * area)  # (4.23)


def flux_from_mmf(turns, current, total_reluctance):  # noqa: ANN001, ANN201
    """phi = N I / R_total in Wb, (4.24)."""
    return turns * current / total_reluctance  # (4.24)


def flux_density(flux, area):  # noqa: ANN001, ANN201
    """B = phi / A in T, (4.25) in its dimensionally consistent form."""
    return flux / area  # (4.25) read as phi / A (the printed mu0 phi / A2 is not a density)


def _solve_network(net: Network, current_a: float, method: str, limit: float) -> MagneticSolution:
    """Brent's method on the gap field H in [0, N I / 2g] (the loop's drops rise with it). At no
    current the fluxes are zero and the reluctances and the leakage fraction are the low-field
    limits: the same network with linear materials at the initial permeabilities, at 1 A-turn."""
    g = net.geometry
    mmf = g.coil_turns * abs(current_a)
    sign = 1.0 if current_a >= 0 else -1.0
    if mmf == 0.0:
        limit_net = dataclasses.replace(
            net, memo={},
            steel=LinearMaterial(relative_permeability=net.steel.initial_relative_permeability),
            fluid=LinearMaterial(relative_permeability=net.fluid.initial_relative_permeability))
        low = _solve_network(limit_net, 1.0 / g.coil_turns, method, limit)
        zero = (0.0,) * 8
        return dataclasses.replace(low, current_a=current_a, flux_wb=0.0, gap_flux_density_t=0.0, gap_field_a_per_m=0.0,
                                   link_flux_density_t=zero, steel_max_flux_density_t=0.0, saturated_links=(),
                                   gap_flux_wb=0.0, fringing_flux_wb=0.0, window_flux_wb=0.0)

    def residual(field: float) -> float:
        return net.state(field, mmf)["residual"]

    upper = mmf / (2.0 * g.gap_m)
    try:
        field = brentq(residual, 0.0, upper, xtol=1e-16 * upper, rtol=1e-13, maxiter=200)
    except ValueError as exc:
        raise SolverError(f"no flux found: {exc}", element="magnetic_circuit") from exc
    st = net.state(field, mmf)
    fluxes, sections = net.link_fluxes_areas(st)
    link_rel = tuple(d / f for d, f in zip(st["drops"], fluxes, strict=True))
    densities = tuple(sign * f / a for f, a in zip(fluxes, sections, strict=True))
    return _solution(
        method, g, current_a, densities, link_rel, limit,
        reluctance=mmf / st["core_flux"], core_flux=sign * st["core_flux"], gap_flux=sign * st["gap_flux"],
        gap_field=sign * field, fringing=sign * (st["end_fringe"] + st["coil_fringe"]), window=sign * st["window"],
        leakage_fraction=1.0 - st["gap_flux"] / st["core_flux"],
    )

# ---------------------------------------------------------------- solution
@dataclass(frozen=True)
class MagneticSolution:
    """Result of a magnetic-circuit solve (SI).

    reluctance_a_per_wb     total reluctance N I / phi_c (for the nonlinear solve the secant
                            value at the operating point)
    link_reluctance_a_per_wb drop / flux of links 1..8, each at the flux it carries
    flux_wb                 flux phi_c through the core (the coil's flux); the series circuit's
                            one flux when there is no leakage
    gap_flux_density_t      B in the fluid gap, phi_gap / A2
    gap_field_a_per_m       H in the fluid gap (drives the yield stress)
    link_flux_density_t     B in links 1..8, each from the flux that crosses it
    steel_max_flux_density_t largest B of the steel links
    saturated_links         names of steel links whose |B| exceeds the limit
    gap_flux_wb             flux through the gap over one pole (links 2 and 6)
    fringing_flux_wb        fringe flux of one pole (both its ends), gap to wall outside the pole
    window_flux_wb          flux across the coil window between the poles (negative: alongside
                            a saturated core)
    leakage_fraction        1 - gap flux / core flux (dimensionless; 0 for the series circuit;
                            below 0 when the window carries more flux beside a deeply saturated
                            core than the fringe takes, as the FEM shows for small cores)
    """

    method: str
    turns: float
    current_a: float
    reluctance_a_per_wb: float
    link_reluctance_a_per_wb: tuple[float, ...]
    flux_wb: float
    gap_flux_density_t: float
    gap_field_a_per_m: float
    link_flux_density_t: tuple[float, ...]
    steel_max_flux_density_t: float
    saturated_links: tuple[str, ...]
    saturation_limit_t: float
    gap_flux_wb: float = math.nan
    fringing_flux_wb: float = 0.0
    window_flux_wb: float = 0.0
    leakage_fraction: float = 0.0


def _solution(
    method: str, geometry: DamperGeometry, current_a: float, densities: tuple[float, ...],
    link_rel: tuple[float, ...], limit: float, *, reluctance: float, core_flux: float, gap_flux: float,
    gap_field: float, fringing: float = 0.0, window: float = 0.0, leakage_fraction: float = 0.0,
) -> MagneticSolution:
    steel_max = max(abs(densities[i]) for i in STEEL_LINKS)
    saturated = tuple(LINK_NAMES[i] for i in STEEL_LINKS if abs(densities[i]) > limit)
    return MagneticSolution(
        method=method, turns=geometry.coil_turns, current_a=current_a, reluctance_a_per_wb=reluctance,
        link_reluctance_a_per_wb=link_rel, flux_wb=core_flux, gap_flux_density_t=densities[1],
        gap_field_a_per_m=gap_field, link_flux_density_t=densities, steel_max_flux_density_t=steel_max,
        saturated_links=saturated, saturation_limit_t=limit, gap_flux_wb=gap_flux, fringing_flux_wb=fringing,
        window_flux_wb=window, leakage_fraction=leakage_fraction,
    )


def _lengths_areas(geometry: DamperGeometry) -> tuple[tuple[float, ...], tuple[float, ...]]:
    g = geometry
    lengths = link_lengths(
        g.piston_radius_m, g.core_radius_m, g.pole_length_m, g.gap_m,
        g.cylinder_thickness_m, g.coil_width_m,
    )
    areas = link_areas(
        g.piston_radius_m, g.core_radius_m, g.pole_length_m, g.gap_m, g.cylinder_thickness_m
    )
    if min(lengths) <= 0.0 or min(areas) <= 0.0:
        raise ParameterError("gives a non-positive magnetic link length or area", element="geometry")
    return lengths, areas


def _finish(
    method: str, geometry: DamperGeometry, current_a: float, flux: float,
    areas: tuple[float, ...], link_rel: tuple[float, ...], gap_field: float, limit: float,
) -> MagneticSolution:
    densities = tuple(flux_density(flux, a) for a in areas)  # (4.25) in every link
    total = geometry.coil_turns * current_a / flux if flux != 0.0 else sum(link_rel)
    return _solution(method, geometry, current_a, densities, link_rel, limit, reluctance=total,
                     core_flux=flux, gap_flux=flux, gap_field=gap_field)


def solve_linear(
    geometry: DamperGeometry,
    current_a: float,
    *,
    fluid_relative_permeability: float = FLUID_RELATIVE_PERMEABILITY,
    steel_relative_permeability: float = STEEL_RELATIVE_PERMEABILITY,
    saturation_limit_t: float = STEEL_SATURATION_LIMIT_T,
    fringing: bool = False,
    window_leakage: bool = False,
    steel_paths: str = "thesis",
) -> MagneticSolution:
    """The thesis's linear circuit (4.11)-(4.25) at a coil current in A.

    By default exactly the thesis's series circuit. ``fringing``, ``window_leakage`` and
    ``steel_paths="distributed"`` give the branched network of :func:`solve_nonlinear` with
    the constant permeabilities (beyond the thesis).
    """
    finite("current_a", current_a)
    if fringing or window_leakage or steel_paths != "thesis":
        steel = LinearMaterial(relative_permeability=steel_relative_permeability)
        fluid = LinearMaterial(relative_permeability=fluid_relative_permeability)
        net = build_network(geometry, steel, fluid, *_lengths_areas(geometry), fringing=fringing,
                            window_leakage=window_leakage, steel_paths=steel_paths)
        return _solve_network(net, current_a, "linear", saturation_limit_t)
    lengths, areas = _lengths_areas(geometry)
    mu = [steel_relative_permeability] * 8
    for i in GAP_LINKS:
        mu[i] = fluid_relative_permeability  # mu_2,6 = mu_mr, the rest mu_s (4.23)
    link_rel = tuple(reluctance(ln, m, a) for ln, m, a in zip(lengths, mu, areas, strict=True))
    total = sum(link_rel)  # (4.23)
    flux = flux_from_mmf(geometry.coil_turns, current_a, total)  # (4.24)
    gap_b = flux_density(flux, areas[1])  # (4.25)
    gap_field = gap_b / (MU0 * fluid_relative_permeability)
    return _finish("linear", geometry, current_a, flux, areas, link_rel, gap_field, saturation_limit_t)


def solve_nonlinear(
    geometry: DamperGeometry,
    current_a: float,
    *,
    steel: MagneticMaterial | None = None,
    fluid: MagneticMaterial | None = None,
    saturation_limit_t: float = STEEL_SATURATION_LIMIT_T,
    fringing: bool = True,
    window_leakage: bool = True,
    steel_paths: str = "distributed",
) -> MagneticSolution:
    """The piston's network with B-H curves at a coil current in A (beyond the thesis).

    Defaults: Frohlich-Kennelly low-carbon steel, Carlson's MRF-132DG curve, the gap's
    fringe tubes (``fringing``), the coil window's leakage (``window_leakage``) and the steel
    drops integrated over each part's flux distribution (``steel_paths="distributed"``); see
    the module docstring. With ``fringing=False, window_leakage=False, steel_paths="thesis"``
    it is the thesis's series circuit, N I = sum_i H_i(phi / A_i) L_i, with B-H curves.
    Solved by Brent's method on the gap field H (the loop's drops rise with it).
    """
    from mrdamper.solvers.fluid import CarlsonFluid  # noqa: PLC0415

    finite("current_a", current_a)
    steel = FrohlichKennellySteel() if steel is None else steel
    fluid = CarlsonFluid() if fluid is None else fluid
    net = build_network(geometry, steel, fluid, *_lengths_areas(geometry), fringing=fringing,
                        window_leakage=window_leakage, steel_paths=steel_paths)
    return _solve_network(net, current_a, "nonlinear", saturation_limit_t)


def solve(geometry: DamperGeometry, current_a: float, *, model: str = "linear") -> MagneticSolution:
    """Dispatch to :func:`solve_linear` or :func:`solve_nonlinear` by name."""
    if model == "linear":
        return solve_linear(geometry, current_a)
    if model == "nonlinear":
        return solve_nonlinear(geometry, current_a)
    raise ParameterError("must be 'linear' or 'nonlinear'", element="magnetic_model")


def turns_for_gap_flux_density(
    geometry: DamperGeometry,
    gap_flux_density_t: float,
    current_a: float,
    *,
    fluid_relative_permeability: float = FLUID_RELATIVE_PERMEABILITY,
    steel_relative_permeability: float = STEEL_RELATIVE_PERMEABILITY,
) -> float:
    """Coil turns N giving a gap flux density (T) at a current (A), linear circuit, (4.24)-(4.25)."""
    one = solve_linear(
        geometry.replace(coil_turns=1.0), current_a,
        fluid_relative_permeability=fluid_relative_permeability,
        steel_relative_permeability=steel_relative_permeability,
    )
    return gap_flux_density_t / one.gap_flux_density_t
