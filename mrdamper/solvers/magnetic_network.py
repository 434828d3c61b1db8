"""The piston's branched magnetic network (beyond the thesis), which
:func:`mrdamper.solvers.magnetic.solve_nonlinear` solves by default (and ``solve_linear`` on
request). The thesis's series circuit has neither leakage nor fringing, and its steel lengths
2L + z (4.14) run the full core flux to the far end of both poles; against the axisymmetric FEM
(:mod:`mrdamper.solvers.fem`, docs/fem.md) it is 10-17 % high at 2 A. The network:

- Topology: the core (link 8) and the flanges (1, 7) carry the core flux phi_c; at each pole
  it splits into the gap flux (links 2, 6) and the fringe flux of the pole's two ends, both
  driven by the gap MMF F_s = H_gap g and closing on the wall (links 3-5, which carry gap +
  fringe); the coil window carries the rest between the two poles. Node: phi_c = phi_gap +
  phi_fringe + phi_window; loop: N I = sum of the link drops through the gap.
- Gap fringing (``fringing``), by Roters' flux-tube method (H. C. Roters, *Electromagnetic
  Devices*, Wiley 1941, ch. 5, the permeance of probable flux paths; the pole facing a plane is
  half of his facing-poles case): at each pole end a quarter cylinder of radius g (mean path
  1.22 g, permeance 0.53 mu l) and quarter-annulus tubes of radius rho > g (length pi rho / 2,
  planar permeance (2 mu l / pi) ln(1 + t / g)); at the outer end over the whole end face in
  the fluid above the piston, each tube on the fluid's B-H curve at H = F_s / its length; at
  the coil end through the coil window (mu0) and the fluid beside the coil, for rho < z/2 (the
  tubes reach the wall above the mid-plane). Circumferences at the centroids (Pappus).
- Window leakage (``window_leakage``): by Ampere's law the axial MMF across the window at
  radius r is N I (r - Rc)/(R - Rc) - F_z (the coil's MMF rises linearly across its window,
  F_z the drop of the core under the coil); in mu0 over the length z it carries
  phi_w = P_a N I - P_w F_z (:func:`window_permeances`). This is the flux (the energy
  permeance of the window has the classic 1/3 instead of the flux's 1/2); when the core
  saturates F_z grows and the window carries flux beside the core.
- Steel drops (``steel_paths="distributed"``): each part at the flux that crosses it. The
  hub r < Rc of a pole: the flux leaves it uniformly over L (the gap's), so B_z = B_c (1 - zeta/L),
  B_r = B_c r / (2L) (divergence- and curl-free: exact for linear steel); the ring Rc < r < R at
  phi_c / (2 pi r L); the wall beside the coil at the wall flux, over the pole falling linearly
  by the gap flux, and its radial entry; each drop is averaged over the gap's height (axial) or
  the flux it carries (radial), by Gauss quadrature on the B-H curve. For linear steel these
  are the reluctances L/(3 mu A), 1/(8 pi L mu), ln(R/Rc)/(2 pi L mu) of the hub and ring.
  ``"thesis"`` keeps (4.11)-(4.22) (core and flanges at phi_c, the wall at gap + fringe).
- Reported densities: each link's from the flux that crosses it (the flange at r = Rc, the
  wall's radial links at its inner face: the densest sections, the FEM's section means);
  ``leakage_fraction`` = 1 - gap flux / core flux.
- Solution: Brent's method on H_gap in [0, N I / 2g] (the loop's drops rise with it); the node
  balance with the window path (monotone in phi_c) by bracketed secant steps inside each
  evaluation. With linear materials it is the linear network (tests/solvers/test_magnetic_leakage.py
  checks it against the hand-written circuit); without the paths and with the thesis lengths it
  is the series circuit.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from mrdamper.errors import ParameterError, SolverError
from mrdamper.solvers.geometry import DamperGeometry
from mrdamper.solvers.magnetic_materials import MU0, MagneticMaterial, flux_density_at

#: Roters (1941), ch. 5: the quarter cylinder of radius g beside a pole edge facing a plane has
#: the mean flux path 1.22 g (its permeance mu (pi g^2 / 4) l / (1.22 g)^2 = 0.53 mu l, "0.52 mu l").
QUARTER_CYLINDER_MEAN_PATH = 1.22
STEEL_PATHS = ("distributed", "thesis")


def _gauss01(points: int) -> tuple[tuple[float, float], ...]:
    """Gauss-Legendre nodes and weights on [0, 1]."""
    x, w = np.polynomial.legendre.leggauss(points)
    return tuple((0.5 * (float(xi) + 1.0), 0.5 * float(wi)) for xi, wi in zip(x, w, strict=True))


_GAUSS_STEEL = _gauss01(5)  # steel drops along a link (smooth integrands; linear steel: exact or 1e-10)
_GAUSS_TUBES = _gauss01(8)  # flux tubes of the pole-end fringe (in ln rho: exact to 1e-12 for linear fluid)
_GAUSS_FIXED = _gauss01(16)  # linear paths, computed once per solve


def quarter_cylinder_tube(R: float, g: float) -> tuple[float, float]:
    """(area m^2, length m) of the flux tube equivalent to Roters' quarter cylinder of radius g
    (m) at a pole edge of radius R (m): volume (pi g^2 / 4) 2 pi r_c (Pappus, centroid radius
    r_c = R + g - 4 g / (3 pi)) over the mean path 1.22 g; permeance mu area / length."""
    length = QUARTER_CYLINDER_MEAN_PATH * g
    centroid = R + g - 4.0 * g / (3.0 * math.pi)
    return math.pi * g * g / 4.0 * 2.0 * math.pi * centroid / length, length


def quarter_annulus_tubes(R: float, g: float, extent: float) -> tuple[tuple[float, float], ...]:
    """(area m^2, length m) of Roters' quarter-annulus flux tubes from a pole's end face to the
    plane across a gap g: the face element at distance s = rho - g from the edge (0 < s <
    extent, m) reaches the plane by a quarter circle of radius rho, length pi rho / 2, centred on
    the plane opposite the edge; its circumference is 2 pi (R + g - 2 rho / pi) (the arc's
    centroid, Pappus). Planar limit: permeance (2 mu l / pi) ln(1 + extent / g). Gauss points in
    ln rho."""
    if extent <= 0.0:
        return ()
    lo, hi = math.log(g), math.log(g + extent)
    tubes = []
    for x, w in _GAUSS_TUBES:
        rho = math.exp(lo + (hi - lo) * x)
        width = rho * (hi - lo) * w  # d rho
        tubes.append((2.0 * math.pi * (R + g - 2.0 * rho / math.pi) * width, math.pi * rho / 2.0))
    return tuple(tubes)


def coil_side_annulus_permeance(R: float, g: float, half_coil: float, fluid_mu_r: float) -> float:
    """Permeance (H) of the quarter-annulus tubes from a pole's coil-side face to the cylinder
    wall (radii g < rho < z/2, so that they reach the wall above the mid-plane; m): each runs
    rho theta1 through the coil window (mu0) and rho (pi/2 - theta1) through the fluid beside
    the coil (initial mu_r of the fluid: these tubes carry < 0.2 T), cos theta1 = g / rho;
    circumference 2 pi (R + g - 2 rho / pi). Integrated in theta1 (rho = g / cos theta1)."""
    if half_coil <= g:
        return 0.0
    top = math.acos(g / half_coil)
    total = 0.0
    for x, w in _GAUSS_FIXED:
        theta = top * x
        rho = g / math.cos(theta)
        d_rho = g * math.sin(theta) / math.cos(theta) ** 2 * top * w
        path = rho * theta / MU0 + rho * (math.pi / 2.0 - theta) / (MU0 * fluid_mu_r)  # A/Wb per m^2 of tube
        total += 2.0 * math.pi * (R + g - 2.0 * rho / math.pi) * d_rho / path
    return total


def window_permeances(R: float, Rc: float, g: float, z: float) -> tuple[float, float]:
    """(P_a, P_w) in H of the axial leakage across the coil window, Rc < r < R_w with
    R_w = R - max(0, z/2 - g) (beyond R_w the coil-side fringe tubes take the window):
    the window flux is P_a N I - P_w F_z, F_z the drop of the core under the coil.

    Ampere's law round the window at radius r, the pole faces and the core under the coil:
    the axial MMF across the window is N I (r - Rc)/(R - Rc) - F_z (the coil's MMF rises
    linearly across its window); over the length z in mu0 it carries mu0 F(r) 2 pi r dr / z.
    This is the flux; the energy-equivalent (inductance) permeance of the same window has
    the classic factor 1/3 instead of the 1/2 of the flux in the planar limit.
    """
    rw = max(Rc, R - max(0.0, z / 2.0 - g))
    pw = MU0 * math.pi * (rw**2 - Rc**2) / z
    pa = MU0 * 2.0 * math.pi / (z * (R - Rc)) * ((rw**3 - Rc**3) / 3.0 - Rc * (rw**2 - Rc**2) / 2.0)
    return pa, pw


@dataclass(frozen=True)
class Network:
    """The piston's branched network (beyond the thesis), SI.

    The core (link 8) and the flanges (1, 7) carry the core flux phi_c; at each pole it splits
    into the gap flux (links 2, 6) and the fringe flux of the pole's two ends, which both close
    on the cylinder wall (links 3-5); the coil window carries phi_c - gap - fringe between the
    two poles. The gap MMF F_s = H_gap g drives the gap and the fringe tubes.
    """

    geometry: DamperGeometry
    steel: MagneticMaterial
    fluid: MagneticMaterial
    distributed: bool
    lengths: tuple[float, ...]
    areas: tuple[float, ...]
    end_tubes: tuple[tuple[float, float], ...]  # (area, length): fluid tubes of one pole's outer end
    coil_tube: tuple[float, float] | None  # the quarter cylinder beside the coil (fluid)
    coil_permeance: float  # H, the coil-side quarter annulus of one pole
    window_mmf_permeance: float  # H, P_a
    window_permeance: float  # H, P_w
    memo: dict[str, float] = field(default_factory=dict, compare=False, repr=False)  # last window root

    def fringe_fluxes(self, mmf_gap: float) -> tuple[float, float]:
        """(outer-end, coil-side) fringe flux in Wb of one pole at the gap MMF F_s (A): each fluid
        tube at H = F_s / its length on the fluid's B-H curve."""
        fluid = self.fluid
        outer = sum(a * flux_density_at(fluid, mmf_gap / ln) for a, ln in self.end_tubes)
        coil = self.coil_permeance * mmf_gap
        if self.coil_tube is not None:
            coil += self.coil_tube[0] * flux_density_at(fluid, mmf_gap / self.coil_tube[1])
        return outer, coil

    def core_coil_drop(self, core_flux: float) -> float:
        """F_z (A): the drop of the core under the coil, length z at phi_c / (pi Rc^2)."""
        return self.steel.field_from_flux_density(core_flux / self.areas[7]) * self.geometry.coil_width_m

    def core_drops(self, core_flux: float) -> tuple[float, float]:
        """(link 8, one flange) drops in A at the core flux (Wb)."""
        if not self.distributed:
            ln, ar = self.lengths, self.areas
            return (self.steel.field_from_flux_density(core_flux / ar[7]) * ln[7],
                    self.steel.field_from_flux_density(core_flux / ar[0]) * ln[0])  # (4.11), (4.14) at phi_c
        g = self.geometry
        rc, pole, r = g.core_radius_m, g.pole_length_m, g.piston_radius_m
        b_core = core_flux / self.areas[7]
        h = self.steel.field_from_flux_density
        # hub r < Rc of each pole: B_z = B_c (1 - zeta/L), B_r = B_c r / (2L), the flux leaving over L;
        # drops averaged over the gap's height (axial) and the entering flux (radial): exact for linear steel
        hub_axial = pole * sum(w * h(b_core * s) * s for s, w in _GAUSS_STEEL)
        hub_radial = rc * sum(w * h(b_core * rc * u / (2.0 * pole)) * u * u for u, w in _GAUSS_STEEL)
        log_span = math.log(r / rc)
        ring = 0.0  # Rc < r < R: phi_c through 2 pi r L, integrated in ln r
        for u, w in _GAUSS_STEEL:
            radius = rc * math.exp(log_span * u)
            ring += w * h(core_flux / (2.0 * math.pi * radius * pole)) * radius * log_span
        return self.core_coil_drop(core_flux) + 2.0 * hub_axial, hub_radial + ring

    def wall_drops(self, gap_flux: float, end_flux: float, wall_flux: float) -> tuple[float, float]:
        """(link 4, one radial link 3/5) drops in A: the wall carries wall_flux (Wb) beside the
        coil, the gap flux enters it over the pole and the outer-end fringe beyond the pole."""
        if not self.distributed:
            ln, ar = self.lengths, self.areas
            return (self.steel.field_from_flux_density(wall_flux / ar[3]) * ln[3],
                    self.steel.field_from_flux_density(wall_flux / ar[2]) * ln[2])  # (4.13), (4.14) at the wall flux
        g = self.geometry
        inner = g.piston_radius_m + g.gap_m
        outer = inner + g.cylinder_thickness_m
        annulus, pole = self.areas[3], g.pole_length_m
        h = self.steel.field_from_flux_density
        beside_coil = h(wall_flux / annulus) * g.coil_width_m
        # over the pole the axial flux falls linearly by the gap flux (the gap's height average)
        axial = pole * sum(w * h((end_flux + gap_flux * s) / annulus) * s for s, w in _GAUSS_STEEL)
        log_span = math.log(outer / inner)
        radial = 0.0  # the gap flux turns axial uniformly over the wall's section
        for u, w in _GAUSS_STEEL:
            radius = inner * math.exp(log_span * u)
            beyond = (outer**2 - radius**2) / (outer**2 - inner**2)
            radial += w * h(gap_flux * beyond / (2.0 * math.pi * radius * pole)) * beyond * radius * log_span
        return beside_coil + 2.0 * axial, radial

    def core_flux(self, supply: float, mmf: float) -> float:
        """phi_c (Wb) from the node balance phi_c = supply + P_a N I - P_w F_z(phi_c), supply the
        gap and fringe flux (Wb), N I in A: the balance rises with phi_c, its root lies between 0
        and the free value supply + P_a N I. Secant steps (the first from the last root and its
        slope) kept inside that bracket, bisection when a step leaves it; relative tolerance 1e-14."""
        free = supply + self.window_mmf_permeance * mmf
        if self.window_permeance == 0.0 or free == 0.0:
            return free
        low, high = (0.0, free) if free > 0.0 else (free, 0.0)
        drop, pw = self.core_coil_drop, self.window_permeance
        flux = min(max(self.memo.get("core_flux", free), low), high)
        slope = self.memo.get("slope", 1.0)
        previous = None
        for _ in range(100):
            value = flux + pw * drop(flux) - free
            if value == 0.0:
                break
            if value > 0.0:
                high = flux
            else:
                low = flux
            if previous is not None and flux != previous[0]:
                slope = (value - previous[1]) / (flux - previous[0])
            new = flux - value / slope if slope > 0.0 else 0.5 * (low + high)
            if not low <= new <= high:
                new = 0.5 * (low + high)
            previous = (flux, value)
            if abs(new - flux) <= 1e-14 * abs(new) or high - low <= 1e-14 * abs(new):
                flux = new
                break
            flux = new
        else:
            raise SolverError("the window's flux balance did not converge", element="magnetic_circuit")
        self.memo["core_flux"], self.memo["slope"] = flux, slope
        return flux

    def state(self, gap_field: float, mmf: float) -> dict[str, float]:
        """Every flux (Wb) and drop (A) of the network at the gap field H (A/m) and the coil's
        N I (A); ``residual`` is the loop's drops minus N I (zero at the solution)."""
        g = self.geometry
        gap_flux = flux_density_at(self.fluid, gap_field) * self.areas[1]
        mmf_gap = gap_field * g.gap_m
        end, coil = self.fringe_fluxes(mmf_gap) if self.end_tubes else (0.0, 0.0)
        wall_flux = gap_flux + end + coil
        wall_axial, wall_radial = self.wall_drops(gap_flux, end, wall_flux)
        core_flux = self.core_flux(wall_flux, mmf)  # node: core = gap + fringe + window, in place of one phi (4.24)
        window = self.window_mmf_permeance * mmf - self.window_permeance * self.core_coil_drop(core_flux)
        core, flange = self.core_drops(core_flux)
        drops = (flange, mmf_gap, wall_radial, wall_axial, wall_radial, mmf_gap, flange, core)  # loop, not (4.23)
        return {"gap_flux": gap_flux, "end_fringe": end, "coil_fringe": coil, "wall_flux": wall_flux,
                "core_flux": core_flux, "window": window, "drops": drops, "residual": sum(drops) - mmf}

    def link_fluxes_areas(self, st: dict[str, float]) -> tuple[tuple[float, ...], tuple[float, ...]]:
        """Flux (Wb) and the section (m^2) it crosses, links 1..8 (distributed: the flange at
        r = Rc and the wall's radial links at its inner face, the densest sections)."""
        c, gp, w = st["core_flux"], st["gap_flux"], st["wall_flux"]  # (4.25) at each link's own flux
        if not self.distributed:
            return (c, gp, w, w, w, gp, c, c), self.areas
        g = self.geometry
        flange = 2.0 * math.pi * g.core_radius_m * g.pole_length_m
        entry = 2.0 * math.pi * (g.piston_radius_m + g.gap_m) * g.pole_length_m
        a = self.areas
        return (c, gp, gp, w, gp, gp, c, c), (flange, a[1], entry, a[3], entry, a[5], flange, a[7])


def build_network(
    geometry: DamperGeometry, steel: MagneticMaterial, fluid: MagneticMaterial, lengths: tuple[float, ...],
    areas: tuple[float, ...], *, fringing: bool, window_leakage: bool, steel_paths: str,
) -> Network:
    """The network of ``geometry`` with the thesis's link ``lengths`` (m) and ``areas`` (m^2),
    (4.11)-(4.22): its fringe tubes when ``fringing``, the window's permeances when
    ``window_leakage``, the steel drops by ``steel_paths`` (:data:`STEEL_PATHS`)."""
    if steel_paths not in STEEL_PATHS:
        raise ParameterError(f"must be one of {', '.join(STEEL_PATHS)}, got {steel_paths!r}", element="steel_paths")
    g = geometry
    r, gap, half = g.piston_radius_m, g.gap_m, g.coil_width_m / 2.0
    end_tubes: tuple[tuple[float, float], ...] = ()
    coil_tube, coil_permeance = None, 0.0
    if fringing:
        end_tubes = (quarter_cylinder_tube(r, gap), *quarter_annulus_tubes(r, gap, r))  # the whole end face
        if half >= gap:
            coil_tube = quarter_cylinder_tube(r, gap)
        coil_permeance = coil_side_annulus_permeance(r, gap, half, fluid.initial_relative_permeability)
    pa, pw = window_permeances(r, g.core_radius_m, gap, g.coil_width_m) if window_leakage else (0.0, 0.0)
    return Network(geometry=geometry, steel=steel, fluid=fluid, distributed=steel_paths == "distributed",
                   lengths=lengths, areas=areas, end_tubes=end_tubes, coil_tube=coil_tube,
                   coil_permeance=coil_permeance, window_mmf_permeance=pa, window_permeance=pw)
