"""Spring and damping-force sizing, thesis (4.2)-(4.10)."""

from __future__ import annotations

import math

import pytest

from mrdamper.errors import ParameterError
from mrdamper.solvers import spring


def test_the_section_4_3_inputs_give_the_printed_3306_n_and_the_826_to_2150_n_range():
    sizing = spring.thesis_sizing()
    assert sizing["max_force_N"] == pytest.approx(3306, abs=0.5)
    low, high = sizing["force_range_N"]
    assert low == pytest.approx(0.25 * sizing["max_force_N"]) and low == pytest.approx(826.5, abs=0.1)
    assert high == pytest.approx(2149, abs=0.5)
    assert sizing["velocity_m_per_s"] == pytest.approx(0.07 * 2 * math.pi * 1.2)  # 0.528 m/s


def test_the_damping_force_for_a_ratio_inverts_the_realised_ratio_and_reads_4_6_as_c_over_c_crit():
    k = spring.spring_rate(1.2, 508.8, 1.0)
    force = spring.damping_force_for_ratio(0.25, 0.5, k, 508.8)
    assert spring.realised_damping_ratio(force, 0.5, k, 508.8) == pytest.approx(0.25, rel=1e-12)
    assert force == pytest.approx(0.25 * 2 * math.sqrt(k * 508.8) * 0.5, rel=1e-12)  # 959 N
    low, high = spring.realised_force_range(0.5)
    assert (low, high) == pytest.approx((959.07, 2493.57), abs=0.01)
    # the thesis's zeta x F_max (826 N) gives the same corner only 0.215
    assert spring.realised_damping_ratio(826.0, 0.5, k, 508.8) == pytest.approx(0.2153, abs=1e-4)


def test_ride_frequency_inverts_the_spring_rate():
    k = spring.spring_rate(1.2, 508.8, 0.8)
    assert spring.ride_frequency(k, 508.8, 0.8) == pytest.approx(1.2, rel=1e-12)
    assert k == pytest.approx(4 * math.pi**2 * 1.44 * 508.8 * 0.64, rel=1e-12)


def test_the_spring_force_is_stiffness_times_the_allowed_deflection():
    deflection = spring.max_deflection(15 * spring.INCH_M, 10.5 * spring.INCH_M)
    assert deflection == pytest.approx(4.5 * 0.0254)
    assert spring.max_spring_force(28_000.0, deflection) == pytest.approx(28_000.0 * 0.1143)


@pytest.mark.parametrize(("call", "name"), [
    (lambda: spring.spring_rate(-1.0, 500.0, 1.0), "ride_frequency_hz"),
    (lambda: spring.spring_rate(1.2, float("nan"), 1.0), "sprung_mass_kg"),
    (lambda: spring.max_deflection(0.1, 0.2), "deflected_length_m"),
    (lambda: spring.damping_force_range(3306.0, 0.7, 0.25), "damping_ratio_min"),
    (lambda: spring.max_piston_velocity(0.07, 0.0), "road_frequency_hz"),
])
def test_impossible_inputs_are_refused_by_name(call, name):
    with pytest.raises(ParameterError) as err:
        call()
    assert err.value.element == name
