"""The branched reluctance network of magnetic.py: the gap's fringe tubes, the coil window's
leakage and the distributed steel drops, against the thesis's series circuit, an independent
hand calculation and the axisymmetric FEM."""

import math

import pytest
from scipy.integrate import quad

from mrdamper.errors import ParameterError
from mrdamper.solvers import magnetic, magnetic_network
from mrdamper.solvers.calibration import default_calibration, thesis_geometry
from mrdamper.solvers.geometry import DamperGeometry
from mrdamper.solvers.magnetic import LinearMaterial

MU0 = 4e-7 * math.pi
GEO = DamperGeometry(
    piston_radius_m=0.020, core_radius_m=0.008, pole_length_m=0.012, gap_m=0.001,
    cylinder_thickness_m=0.008, coil_width_m=0.010, coil_turns=300.0,
)
SERIES = {"fringing": False, "window_leakage": False, "steel_paths": "thesis"}
NETWORK = {"fringing": True, "window_leakage": True, "steel_paths": "distributed"}
STEEL, FLUID = LinearMaterial(relative_permeability=1600.0), LinearMaterial(relative_permeability=5.5)


def optimized_of_today() -> DamperGeometry:
    """The optimized design before the network saw leakage (R 29.08, Rc 18.71, L 11.55, g 1.53,
    t 9.39 mm; z and N of the calibration): the FEM judges its steel at 1.9 T."""
    return thesis_geometry().replace(
        piston_radius_m=0.0290760498046875, core_radius_m=0.018714775390625, pole_length_m=0.0115463623046875,
        gap_m=0.00153125, cylinder_thickness_m=0.00939267578125)


def _series_by_hand(geo: DamperGeometry) -> float:
    """Total reluctance (A/Wb) of (4.23) with mu_r 1600 / 5.5."""
    R, Rc, L, g, t, z = (geo.piston_radius_m, geo.core_radius_m, geo.pole_length_m, geo.gap_m,
                         geo.cylinder_thickness_m, geo.coil_width_m)
    steel, fluid = 1600 * MU0, 5.5 * MU0
    r1 = (R - Rc / 2) / (steel * 2 * math.pi * L * (R - Rc / 4))
    r2 = g / (fluid * 2 * math.pi * L * (R + g / 2))
    r3 = (t / 2) / (steel * 2 * math.pi * L * (R + g + t / 4))
    r4 = (2 * L + z) / (steel * math.pi * ((R + g + t) ** 2 - (R + g) ** 2))
    r8 = (2 * L + z) / (steel * math.pi * Rc**2)
    return 2 * (r1 + r2 + r3) + r4 + r8


def _network_by_hand(geo: DamperGeometry, current: float) -> dict[str, float]:
    """The branched network with linear materials, written out: permeances of the fringe tubes
    (Roters' quarter cylinder and quarter annuli), of the coil window (linear MMF across it) and
    the linear-steel reluctances of the distributed drops; then the loop and node equations as
    a 2 x 2 linear system in (core flux, gap MMF)."""
    R, Rc, L, g, t, z = (geo.piston_radius_m, geo.core_radius_m, geo.pole_length_m, geo.gap_m,
                         geo.cylinder_thickness_m, geo.coil_width_m)
    ni, mu_s, mu_f, h = geo.coil_turns * current, 1600 * MU0, 5.5 * MU0, z / 2
    ri, ro = R + g, R + g + t
    a_core, a_wall = math.pi * Rc**2, math.pi * (ro**2 - ri**2)
    p_gap = mu_f * 2 * math.pi * L * (R + g / 2) / g
    p_qc = mu_f * (math.pi * g**2 / 4) * 2 * math.pi * (R + g - 4 * g / (3 * math.pi)) / (1.22 * g) ** 2
    p_end = 4 * mu_f * ((R + g) * math.log((g + R) / g) - 2 * R / math.pi)  # int 2 pi rbar / (pi rho / 2) d rho

    def coil_tube(rho: float) -> float:
        theta = math.acos(g / rho)
        return 2 * math.pi * (R + g - 2 * rho / math.pi) / (rho * theta / MU0 + rho * (math.pi / 2 - theta) / mu_f)

    p_coil = quad(coil_tube, g, h, epsabs=0, epsrel=1e-13, limit=200)[0]
    p_top, p_fringe = p_qc + p_end, 2 * p_qc + p_end + p_coil
    rw = R - (h - g)
    p_w = MU0 * math.pi * (rw**2 - Rc**2) / z
    p_a = quad(lambda r: MU0 * 2 * math.pi * r * (r - Rc) / (R - Rc) / z, Rc, rw, epsabs=0, epsrel=1e-13)[0]
    r_z = z / (mu_s * a_core)
    hub_radial, ring = 1 / (8 * math.pi * L * mu_s), math.log(R / Rc) / (2 * math.pi * L * mu_s)
    c_core = r_z + 2 * L / (3 * mu_s * a_core) + 2 * (hub_radial + ring)  # core + hub axial, hub radial + ring
    c_radial = quad(lambda r: ((ro**2 - r**2) / (ro**2 - ri**2)) ** 2 / (2 * math.pi * r * L * mu_s), ri, ro,
                    epsabs=0, epsrel=1e-13)[0]
    # wall: z at the wall flux, over each pole the gap's height average of (phi_top + phi_gap s), the radial entry
    k_wall = ((p_gap + p_fringe) * z / (mu_s * a_wall) + 2 * L / (mu_s * a_wall) * (p_top / 2 + p_gap / 3)
              + 2 * p_gap * c_radial)
    # loop: N I = c_core phi_c + 2 F + F_wall(F);  node: phi_c = (p_gap + p_fringe) F + p_a N I - p_w r_z phi_c
    a11, a12, b1 = c_core, 2 + k_wall, ni
    a21, a22, b2 = 1 + p_w * r_z, -(p_gap + p_fringe), p_a * ni
    det = a11 * a22 - a12 * a21
    core = (b1 * a22 - a12 * b2) / det
    mmf = (a11 * b2 - a21 * b1) / det
    return {"core": core, "gap": p_gap * mmf, "gap_field": mmf / g, "fringing": p_fringe * mmf,
            "window": p_a * ni - p_w * r_z * core}


# (1) the thesis's series circuit is what is left with the paths switched off
@pytest.mark.parametrize("current", [0.5, 2.0, -1.0])
def test_with_linear_materials_and_no_leakage_the_network_is_the_thesis_series_circuit(current):
    total = _series_by_hand(GEO)
    for sol in (magnetic.solve_nonlinear(GEO, current, steel=STEEL, fluid=FLUID, **SERIES),
                magnetic.solve_linear(GEO, current, **SERIES), magnetic.solve_linear(GEO, current)):
        assert sol.reluctance_a_per_wb == pytest.approx(total, rel=1e-12)
        assert sol.flux_wb == pytest.approx(300 * current / total, rel=1e-12)
        assert sol.gap_flux_wb == pytest.approx(sol.flux_wb, rel=1e-12)
        assert sol.leakage_fraction == pytest.approx(0.0, abs=1e-12)
        assert sol.fringing_flux_wb == 0.0 and sol.window_flux_wb == 0.0
    old = magnetic.solve_linear(GEO, current)
    new = magnetic.solve_nonlinear(GEO, current, steel=STEEL, fluid=FLUID, **SERIES)
    for a, b in zip((*new.link_flux_density_t, *new.link_reluctance_a_per_wb, new.gap_field_a_per_m),
                    (*old.link_flux_density_t, *old.link_reluctance_a_per_wb, old.gap_field_a_per_m), strict=True):
        assert a == pytest.approx(b, rel=1e-12)


# (2) with linear materials the branched network is the hand-computed parallel-reluctance circuit
@pytest.mark.parametrize("geometry", [GEO, thesis_geometry()], ids=["plain", "thesis"])
def test_with_linear_materials_the_network_equals_the_hand_computed_parallel_paths(geometry):
    hand = _network_by_hand(geometry, 1.5)
    for sol in (magnetic.solve_nonlinear(geometry, 1.5, steel=STEEL, fluid=FLUID),
                magnetic.solve_linear(geometry, 1.5, **NETWORK)):
        assert sol.flux_wb == pytest.approx(hand["core"], rel=1e-9)
        assert sol.gap_flux_wb == pytest.approx(hand["gap"], rel=1e-9)
        assert sol.gap_field_a_per_m == pytest.approx(hand["gap_field"], rel=1e-9)
        assert sol.fringing_flux_wb == pytest.approx(hand["fringing"], rel=1e-9)
        assert sol.window_flux_wb == pytest.approx(hand["window"], rel=1e-9)
        assert sol.leakage_fraction == pytest.approx(1 - hand["gap"] / hand["core"], rel=1e-9)
        assert sol.reluctance_a_per_wb == pytest.approx(geometry.coil_turns * 1.5 / hand["core"], rel=1e-9)


def test_the_quarter_annulus_tubes_reduce_to_roters_log_formula_in_the_plane():
    g, extent, big = 1e-3, 5e-3, 1e3  # a pole edge of radius 1 km: the planar limit
    tubes = magnetic_network.quarter_annulus_tubes(big, g, extent)
    permeance_per_m = sum(a / ln for a, ln in tubes) / (2 * math.pi * big)  # mu = 1
    assert permeance_per_m == pytest.approx(2 / math.pi * math.log(1 + extent / g), rel=1e-6)
    area, length = magnetic_network.quarter_cylinder_tube(big, g)
    assert area / length / (2 * math.pi * big) == pytest.approx(0.528, abs=1e-3)  # Roters' 0.52 mu l


# (3) flux conservation, and every link's density from the flux that crosses it
@pytest.mark.parametrize("current", [1e-3, 0.5, 1.0, 2.0])
@pytest.mark.parametrize("geometry", [thesis_geometry(), optimized_of_today()], ids=["thesis", "optimized"])
def test_the_core_flux_is_the_gap_flux_plus_the_leakage(geometry, current):
    sol = magnetic.solve_nonlinear(geometry, current, fluid=default_calibration().fluid)
    assert sol.flux_wb == pytest.approx(sol.gap_flux_wb + sol.fringing_flux_wb + sol.window_flux_wb, rel=1e-9)
    assert sol.leakage_fraction == pytest.approx(1 - sol.gap_flux_wb / sol.flux_wb, rel=1e-12)
    R, Rc, L, g = (geometry.piston_radius_m, geometry.core_radius_m, geometry.pole_length_m,
                   geometry.gap_m)
    b = sol.link_flux_density_t
    assert b[7] == pytest.approx(sol.flux_wb / (math.pi * Rc**2), rel=1e-12)  # core
    assert b[0] == b[6] == pytest.approx(sol.flux_wb / (2 * math.pi * Rc * L), rel=1e-12)  # flange at r = Rc
    assert b[1] == b[5] == pytest.approx(sol.gap_flux_wb / (2 * math.pi * L * (R + g / 2)), rel=1e-12)
    wall = math.pi * ((R + g + geometry.cylinder_thickness_m) ** 2 - (R + g) ** 2)
    assert b[3] == pytest.approx((sol.gap_flux_wb + sol.fringing_flux_wb) / wall, rel=1e-12)  # the wall's return
    assert sol.steel_max_flux_density_t == max(abs(b[i]) for i in magnetic.STEEL_LINKS)


def test_no_current_gives_no_flux_and_the_low_field_leakage_and_a_reversed_current_reverses_the_fluxes():
    geo = thesis_geometry()
    zero, small = magnetic.solve_nonlinear(geo, 0.0), magnetic.solve_nonlinear(geo, 1e-6)
    assert zero.flux_wb == 0.0 and zero.link_flux_density_t == (0.0,) * 8 and zero.saturated_links == ()
    assert zero.leakage_fraction == pytest.approx(small.leakage_fraction, rel=1e-5)
    assert zero.reluctance_a_per_wb == pytest.approx(small.reluctance_a_per_wb, rel=1e-5)
    plus, minus = magnetic.solve_nonlinear(geo, 1.0), magnetic.solve_nonlinear(geo, -1.0)
    assert minus.flux_wb == pytest.approx(-plus.flux_wb, rel=1e-12)
    assert minus.gap_field_a_per_m == pytest.approx(-plus.gap_field_a_per_m, rel=1e-12)
    assert minus.window_flux_wb == pytest.approx(-plus.window_flux_wb, rel=1e-12)


def test_an_unknown_steel_path_reading_is_refused_naming_it():
    with pytest.raises(ParameterError) as err:
        magnetic.solve_nonlinear(GEO, 1.0, steel_paths="sketch")
    assert err.value.element == "steel_paths"


def test_the_steel_curve_inverts_far_beyond_saturation():
    steel = magnetic.FrohlichKennellySteel()
    for b in (2.0, 2.0013, 3.0, 1e3):
        h = steel.field_from_flux_density(b)
        assert math.isfinite(h) and steel.flux_density_t(h) == pytest.approx(b, rel=1e-12)


# (4) against the field solution, REQ-CMP-020's 5 % at 0.5, 1 and 2 A
@pytest.fixture(scope="module")
def field_solutions():
    from mrdamper.solvers.fem import solve_axisymmetric

    fluid = default_calibration().fluid
    return {(name, current): solve_axisymmetric(geo, current, fluid=fluid, check_convergence=False)
            for name, geo in (("thesis", thesis_geometry()), ("optimized", optimized_of_today()))
            for current in (0.5, 1.0, 2.0)}


@pytest.mark.parametrize("current", [0.5, 1.0, 2.0])
@pytest.mark.parametrize("name", ["thesis", "optimized"])
def test_the_network_is_within_five_percent_of_the_field_solution(field_solutions, name, current):
    geometry = {"thesis": thesis_geometry(), "optimized": optimized_of_today()}[name]
    field = field_solutions[(name, current)]
    sol = magnetic.solve_nonlinear(geometry, current, fluid=default_calibration().fluid)
    deviation = sol.gap_flux_density_t / field.gap_flux_density_t - 1.0
    print(f"{name} {current} A: network {sol.gap_flux_density_t:.4f} T, FEM {field.gap_flux_density_t:.4f} T, "
          f"{100 * deviation:+.2f} %; leakage {sol.leakage_fraction:.3f} (FEM {field.leakage_fraction:.3f}); "
          f"steel {sol.steel_max_flux_density_t:.3f} T (FEM section max {field.steel_section_max_t:.3f} T)")
    assert abs(deviation) <= 0.05
    assert sol.steel_max_flux_density_t == pytest.approx(field.steel_section_max_t, rel=0.05)


def test_the_series_circuit_misses_the_field_solution_by_more_than_five_percent(field_solutions):
    """The comparison can fail: the thesis's series circuit with B-H curves does (16.7 % at 2 A
    on the optimized design), and so do the leakage paths on the thesis's steel lengths."""
    fluid = default_calibration().fluid
    series = magnetic.solve_nonlinear(optimized_of_today(), 2.0, fluid=fluid, **SERIES)
    thesis_lengths = magnetic.solve_nonlinear(thesis_geometry(), 2.0, fluid=fluid, steel_paths="thesis")
    assert series.gap_flux_density_t / field_solutions[("optimized", 2.0)].gap_flux_density_t - 1 > 0.05
    assert thesis_lengths.gap_flux_density_t / field_solutions[("thesis", 2.0)].gap_flux_density_t - 1 < -0.05
