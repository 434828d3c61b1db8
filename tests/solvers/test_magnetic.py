import math

import pint
import pytest

from mrdamper.solvers import magnetic
from mrdamper.solvers.calibration import thesis_geometry
from mrdamper.solvers.fluid import CarlsonFluid
from mrdamper.solvers.geometry import DamperGeometry
from mrdamper.solvers.magnetic import FrohlichKennellySteel, LinearMaterial

MU0 = 4e-7 * math.pi
GEO = DamperGeometry(
    piston_radius_m=0.020, core_radius_m=0.008, pole_length_m=0.012, gap_m=0.001,
    cylinder_thickness_m=0.008, coil_width_m=0.010, coil_turns=300.0,
)
ureg = pint.UnitRegistry()
SERIES = {"fringing": False, "window_leakage": False, "steel_paths": "thesis"}  # the thesis's series circuit
NETWORK = {"fringing": True, "window_leakage": True, "steel_paths": "distributed"}  # solve_nonlinear's defaults


def test_reluctance_network_matches_a_hand_calculation():
    # lengths: L1 = 20 - 4 = 16 mm, L2 = 1 mm, L3 = 4 mm, L4 = L8 = 24 + 10 = 34 mm
    # areas: A1 = 2 pi 12 (20 - 2) mm^2, A2 = 2 pi 12 (20.5), A3 = 2 pi 12 (23),
    #        A4 = pi (29^2 - 21^2) = 400 pi mm^2, A8 = 64 pi mm^2
    mm2 = 1e-6
    r1 = 0.016 / (1600 * MU0 * 2 * math.pi * 12 * 18 * mm2)
    r2 = 0.001 / (5.5 * MU0 * 2 * math.pi * 12 * 20.5 * mm2)
    r3 = 0.004 / (1600 * MU0 * 2 * math.pi * 12 * 23 * mm2)
    r4 = 0.034 / (1600 * MU0 * 400 * math.pi * mm2)
    r8 = 0.034 / (1600 * MU0 * 64 * math.pi * mm2)
    hand = 2 * (r1 + r2 + r3) + r4 + r8
    assert hand == pytest.approx(298798.4, rel=1e-6)
    sol = magnetic.solve_linear(GEO, 1.0)
    assert sol.reluctance_a_per_wb == pytest.approx(hand, rel=1e-12)
    assert sol.flux_wb == pytest.approx(300.0 / hand)
    assert sol.gap_flux_density_t == pytest.approx(300.0 / hand / (2 * math.pi * 12 * 20.5 * mm2))


def test_flux_is_linear_in_ampere_turns_in_the_linear_option():
    base = magnetic.solve_linear(GEO, 0.5).flux_wb
    assert magnetic.solve_linear(GEO, 1.5).flux_wb == pytest.approx(3 * base)
    doubled = GEO.replace(coil_turns=600.0)
    assert magnetic.solve_linear(doubled, 0.75).flux_wb == pytest.approx(3 * base)


def test_nonlinear_solver_with_linear_materials_equals_the_closed_form():
    lin = magnetic.solve_linear(GEO, 2.0)
    non = magnetic.solve_nonlinear(
        GEO, 2.0, steel=LinearMaterial(relative_permeability=1600.0),
        fluid=LinearMaterial(relative_permeability=5.5), **SERIES,
    )
    assert non.flux_wb == pytest.approx(lin.flux_wb, rel=1e-9)
    assert non.gap_field_a_per_m == pytest.approx(lin.gap_field_a_per_m, rel=1e-9)


def test_nonlinear_circuit_reduces_to_the_linear_one_at_low_current():
    fluid, steel = CarlsonFluid(), FrohlichKennellySteel()
    gaps = []
    for current in (1e-4, 1e-5, 1e-6):
        lin = magnetic.solve_linear(
            GEO, current, fluid_relative_permeability=fluid.initial_relative_permeability,
            steel_relative_permeability=steel.initial_relative_permeability, **NETWORK,
        )
        non = magnetic.solve_nonlinear(GEO, current, steel=steel, fluid=fluid)
        gaps.append(abs(non.flux_wb / lin.flux_wb - 1.0))
    assert gaps[-1] < 1e-5
    assert gaps[2] < gaps[1] < gaps[0]  # the difference vanishes as the current falls


def test_nonlinear_circuit_saturates_below_the_linear_flux_at_two_amperes():
    geo = thesis_geometry()
    lin = magnetic.solve_linear(geo, 2.0)
    non = magnetic.solve_nonlinear(geo, 2.0)
    assert non.flux_wb < 0.5 * lin.flux_wb
    assert "link8_piston_core" in lin.saturated_links


def test_steel_curve_inverts_and_approaches_its_saturation_polarization():
    steel = FrohlichKennellySteel()
    for b in (0.1, 1.0, 1.8, 2.5):
        assert steel.flux_density_t(steel.field_from_flux_density(b)) == pytest.approx(b)
    h = 1e7
    assert steel.flux_density_t(h) - MU0 * h == pytest.approx(2.0, rel=1e-3)


def test_magnetic_equations_have_consistent_units():
    m = ureg.meter
    R, Rc, L, g, t, z = 20 * ureg.mm, 8 * ureg.mm, 12 * ureg.mm, 1 * ureg.mm, 8 * ureg.mm, 10 * ureg.mm
    for length in magnetic.link_lengths(R, Rc, L, g, t, z):
        assert length.check("[length]")
    areas = magnetic.link_areas(R, Rc, L, g, t)
    for area in areas:
        assert area.check("[area]")
    mu0 = MU0 * ureg.henry / m
    rel = 0.001 * m / (mu0 * 5.5 * areas[1])
    assert rel.to("ampere / weber").check("[current] / [magnetic_flux]")
    flux = 300 * ureg.ampere / rel  # (4.24), turns dimensionless
    assert flux.to("weber").check("[magnetic_flux]")
    assert (flux / areas[1]).to("tesla").check("[magnetic_field]")  # (4.25)
