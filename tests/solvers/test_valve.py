import math

import pint
import pytest

from mrdamper.solvers import valve
from mrdamper.solvers.calibration import calibrated_fluid, thesis_geometry
from mrdamper.solvers.fluid import CarlsonFluid
from mrdamper.solvers.geometry import DamperGeometry

ureg = pint.UnitRegistry()
FLUID = CarlsonFluid()
GEO = DamperGeometry(
    piston_radius_m=0.020, core_radius_m=0.008, pole_length_m=0.012, gap_m=0.001,
    cylinder_thickness_m=0.008, coil_width_m=0.010, coil_turns=300.0,
)


def test_viscous_force_matches_the_parallel_plate_closed_form():
    # Pressure drop of laminar flow Q between plates of width w, gap g, length l:
    # dp = 12 eta Q l / (w g^3); the force is dp on the piston area (4.29 without the
    # wall-shear bracket) -- the bracket adds the shear on the piston wall, w g / (2 Ap).
    v = 0.3
    ap = math.pi * (0.020**2 - 0.004**2)
    q = ap * v
    w = 2 * math.pi * 0.0205
    length = 2 * 0.012 + 0.010
    dp = 12 * 0.112 * q * length / (w * 0.001**3)
    expected = dp * ap * (1 + w * 0.001 / (2 * ap))
    force = valve.damper_force(GEO, 0.0, v, fluid=FLUID)
    assert force.viscous_n == pytest.approx(expected, rel=1e-12)
    assert force.field_n == 0.0
    assert force.total_n == pytest.approx(expected)


def test_force_increases_with_current_at_the_design_velocity():
    curve = valve.force_current_curve(GEO, 0.5, fluid=FLUID, points=11)
    totals = [f.total_n for f in curve]
    assert all(b > a for a, b in zip(totals, totals[1:], strict=False))


@pytest.mark.parametrize("current", [0.0, 1.0, 2.0])
def test_force_falls_as_the_gap_widens(current):
    forces = [
        valve.damper_force(GEO.replace(gap_m=g), current, 0.5, fluid=FLUID).total_n
        for g in (0.0008, 0.001, 0.0012, 0.0014)
    ]
    assert all(b < a for a, b in zip(forces, forces[1:], strict=False))


def test_force_is_odd_in_velocity_and_zero_at_rest():
    up = valve.damper_force(GEO, 2.0, 0.4, fluid=FLUID)
    down = valve.damper_force(GEO, 2.0, -0.4, fluid=FLUID)
    assert down.total_n == pytest.approx(-up.total_n)
    assert valve.damper_force(GEO, 2.0, 0.0, fluid=FLUID).total_n == 0.0


def test_field_coefficient_lies_between_2_07_and_3_07():
    f = valve.damper_force(GEO, 1.0, 0.5, fluid=FLUID)
    assert 2.07 < f.field_coefficient < 3.07


def test_the_calibration_converges_on_the_thesis_design_point_rows():
    geo = thesis_geometry()
    assert valve.damper_force(geo, 0.0, 0.5, fluid=calibrated_fluid()).total_n == pytest.approx(829.1039, rel=1e-6)
    assert valve.damper_force(geo, 2.0, 0.5, fluid=calibrated_fluid()).total_n == pytest.approx(2187.4, rel=1e-6)
    assert valve.dynamic_range(geo, fluid=calibrated_fluid()) == pytest.approx(2187.4 / 829.1039, rel=1e-6)


def test_nonlinear_magnetic_option_gives_less_force_at_two_amperes():
    geo = thesis_geometry()
    lin = valve.damper_force(geo, 2.0, 0.5, fluid=calibrated_fluid())
    non = valve.damper_force(geo, 2.0, 0.5, magnetic_model="nonlinear", fluid=calibrated_fluid())
    assert non.field_n < lin.field_n


def test_valve_equations_have_consistent_units():
    R, rod, g, L = 20 * ureg.mm, 4 * ureg.mm, 1 * ureg.mm, 12 * ureg.mm
    eta = 0.112 * ureg.pascal * ureg.second
    v = 0.5 * ureg.meter / ureg.second
    tau = 40 * ureg.kPa
    ap = valve.piston_area(R, rod)
    assert ap.check("[area]")  # (4.26)
    q = valve.flow_rate(ap, v)
    assert q.check("[volume] / [time]")  # (4.27)
    w = valve.gap_width(R, g)
    fv = valve.viscous_force(eta, q, 2 * L + 10 * ureg.mm, ap, w, g)
    assert fv.check("[force]")  # (4.29)
    c = valve.field_coefficient(q, eta, w, g, tau)
    assert c.to("dimensionless").check("")  # (4.30) with g^2
    assert 2.07 < c.to("").magnitude < 3.07
    assert valve.field_force(c, tau, L, ap, g, v.magnitude).check("[force]")  # (4.30)


def _total(current: float) -> float:
    return valve.damper_force(GEO, current, 0.5, fluid=FLUID, magnetic_model="nonlinear").total_n


@pytest.mark.parametrize("current", [0.05, 0.7, 1.9])
def test_current_for_force_is_at_most_one_tolerance_above_the_crossing(current):
    # the force of a known current asked back: the answer reaches it, and one tolerance less does not
    tolerance = 1e-6
    found = valve.current_for_force(GEO, _total(current), 0.5, fluid=FLUID, tolerance_a=tolerance)
    assert current <= found < current + tolerance
    assert _total(found) >= _total(current) > _total(found - tolerance)


def test_current_for_force_is_zero_or_infinite_outside_the_current_range():
    assert valve.current_for_force(GEO, 0.5 * _total(0.0), 0.5, fluid=FLUID) == 0.0
    assert valve.current_for_force(GEO, 2.0 * _total(2.0), 0.5, fluid=FLUID, max_current_a=2.0) == math.inf
    with pytest.raises(valve.ParameterError, match="tolerance_a"):
        valve.current_for_force(GEO, _total(1.0), 0.5, fluid=FLUID, tolerance_a=0.0)


def test_current_for_force_evaluates_no_force_twice(monkeypatch):
    # brentq starts at the bracket's ends, which are known; a force the damper makes off needs one
    calls = []
    force = valve.damper_force
    target, small = _total(0.7), 0.5 * _total(0.0)
    monkeypatch.setattr(valve, "damper_force", lambda geometry, current, *a, **k: calls.append(current) or
                        force(geometry, current, *a, **k))
    assert valve.current_for_force(GEO, small, 0.5, fluid=FLUID) == 0.0
    assert calls == [0.0]
    calls.clear()
    valve.current_for_force(GEO, target, 0.5, fluid=FLUID)
    assert len(calls) == len(set(calls)) and calls[:2] == [0.0, valve.CURRENT_CHECK_LIMIT_A]
