import dataclasses

import numpy as np
import pytest

from mrdamper.errors import ParameterError
from mrdamper.solvers import design_limits, design_report, magnetic, pattern_search, spring, valve
from mrdamper.solvers import optimization as opt
from mrdamper.solvers.calibration import calibrated_fluid, thesis_geometry
from mrdamper.solvers.geometry import DEFAULT_BOUNDS_M, DESIGN_VARIABLES, DamperGeometry


def test_pattern_search_finds_the_minimum_of_a_shifted_quadratic():
    target = np.array([0.3, -1.2, 2.0])
    res = pattern_search.hooke_jeeves(lambda x: float(np.sum((x - target) ** 2)), [0, 0, 0], [-5] * 3, [5] * 3,
                                      min_step=1e-8)
    assert np.allclose(res.x, target, atol=1e-6)
    assert res.converged


def test_pattern_search_finds_the_rosenbrock_minimum():
    def rosen(x):
        return float(100 * (x[1] - x[0] ** 2) ** 2 + (1 - x[0]) ** 2)

    res = pattern_search.hooke_jeeves(rosen, [-1.2, 1.0], [-2, -2], [2, 2], min_step=1e-9, max_evaluations=200000)
    assert np.allclose(res.x, [1.0, 1.0], atol=1e-3)


def test_pattern_search_stops_on_the_bound_when_the_optimum_lies_outside():
    evaluated = []

    def f(x):
        evaluated.append(np.array(x))
        return float((x[0] - 3.0) ** 2 + (x[1] + 4.0) ** 2)

    res = pattern_search.hooke_jeeves(f, [0.5, 0.5], [0, 0], [1, 1], min_step=1e-8)
    assert res.x == pytest.approx((1.0, 0.0))
    points = np.array(evaluated)
    assert points.min() >= 0.0 and points.max() <= 1.0  # no evaluation left the box


def test_pattern_search_rejects_empty_bounds():
    with pytest.raises(ParameterError) as info:
        pattern_search.hooke_jeeves(lambda x: 0.0, [0], [1], [1])
    assert info.value.element == "bounds"


def test_damper_optimum_meets_every_constraint_and_bound():
    result = opt.optimize()
    best = result.best
    assert best.feasible, best.margins
    for name in DESIGN_VARIABLES:
        low, high = DEFAULT_BOUNDS_M[name]
        assert low - 1e-15 <= getattr(best.geometry, name) <= high + 1e-15
    for ev in result.history:
        for name in DESIGN_VARIABLES:
            low, high = DEFAULT_BOUNDS_M[name]
            assert low - 1e-15 <= getattr(ev.geometry, name) <= high + 1e-15
    assert best.objective >= opt.evaluate(thesis_geometry()).objective


def test_thesis_geometry_margins_follow_its_calibrated_forces_and_name_the_saturated_core():
    ev = opt.evaluate(thesis_geometry())
    assert ev.margins["off_state_force_N"] == pytest.approx(829.1039 - 826.0, rel=1e-6)
    assert ev.margins["on_state_force_N"] == pytest.approx(2187.4 - 2150.0, rel=1e-6)
    assert ev.margins["gap_flux_density_T"] == pytest.approx(1.5 - 1.3039, rel=1e-6)
    assert "link8_piston_core" in ev.saturated_links


def test_pareto_front_is_non_dominated_and_sorted():
    front = opt.pareto_front(points=4)
    assert len(front) >= 2
    offs = [p.off_state_force_n for p in front]
    ons = [p.on_state_force_n for p in front]
    assert offs == sorted(offs)
    assert ons == sorted(ons)  # more off-state force buys more on-state force


def test_a_current_above_two_amperes_is_rejected():
    with pytest.raises(ParameterError) as info:
        opt.DesignProblem(max_current_a=3.0)
    assert info.value.element == "max_current_a"


def test_saturation_aware_optimum_meets_every_requirement_with_the_nonlinear_circuit():
    result = opt.optimized_design()
    geo = result.geometry
    assert isinstance(geo, DamperGeometry)
    for name in DESIGN_VARIABLES:
        low, high = opt.DESIGN_ENVELOPE_M[name]
        assert low - 1e-15 <= getattr(geo, name) <= high + 1e-15
    low, high = opt.COIL_WIDTH_ENVELOPE_M
    assert low <= geo.coil_width_m <= high and geo.coil_width_m != thesis_geometry().coil_width_m  # z chosen
    # recompute the requirements independently of evaluate()
    off = valve.damper_force(geo, 0.0, 0.5, fluid=calibrated_fluid())
    on = valve.damper_force(geo, 2.0, 0.5, magnetic_model="nonlinear", fluid=calibrated_fluid())
    low, high = spring.realised_force_range(0.5)  # (4.6)-(4.7) as c / c_crit: 959 / 2494 N
    assert low <= off.total_n <= low * 1.05 * (1 + 1e-9)
    assert on.total_n >= high
    assert 0.0 < on.gap_flux_density_t <= design_limits.MAX_GAP_FLUX_DENSITY_T
    densities = [abs(on.magnetic.link_flux_density_t[i]) for i in magnetic.STEEL_LINKS]
    assert max(densities) <= 1.5  # with the network's leakage and distributed steel paths (docs/fem.md)
    assert on.magnetic.saturated_links == ()
    assert result.best.feasible, result.best.margins
    assert {"steel_flux_density_T", "coil_current_density_A_per_mm2", "outer_diameter_m",
            "coil_width_m_bound"} <= set(result.best.margins)
    assert opt.coil_current_density(geo, 2.0) <= design_limits.MAX_COIL_CURRENT_DENSITY_A_PER_M2 * (1 + 1e-9)


def test_the_calibrated_coil_width_leaves_the_saturation_aware_problem_infeasible():
    # z fixed at the calibration's 10 mm (the thesis's search): with the network's leakage no geometry of
    # the envelope reaches the on-state force with the steel at 1.5 T; the least violation is the steel
    fixed = dataclasses.replace(opt.saturation_aware_problem(), coil_width_bounds_m=None)
    result = opt.optimize(thesis_geometry(), fixed, min_step=1e-4)
    violated = {name for name, margin in result.best.margins.items() if margin < -1e-9}
    assert violated == {"steel_flux_density_T"}
    assert 1.5 < result.best.steel_max_flux_density_t < 1.8


def test_optimized_design_is_cached_and_deterministic():
    opt.optimized_design.cache_clear()
    first = opt.optimized_design()
    assert opt.optimized_design() is first
    opt.optimized_design.cache_clear()
    again = opt.optimized_design()
    assert again.geometry == first.geometry
    assert opt.optimized_geometry() == again.geometry


def test_thesis_box_admits_no_unsaturated_design_meeting_the_force_window():
    bound = design_report.thesis_box_bound()
    assert bound.infeasible
    assert bound.max_field_force_n < 0.5 * bound.needed_field_force_n
    # the bound holds at sampled designs: the nonlinear field force of every unsaturated one
    # stays under it
    base = thesis_geometry()
    for x in [(0.021, 0.009, 0.012, 0.001, 0.007), (0.015, 0.009, 0.012, 0.001, 0.010)]:
        on = valve.damper_force(base.with_design_vector(x), 2.0, 0.5, magnetic_model="nonlinear",
                                fluid=calibrated_fluid())
        if on.magnetic.steel_max_flux_density_t <= 1.5:
            assert on.field_n <= bound.max_field_force_n
    search = opt.optimize(problem=opt.saturation_aware_problem(DEFAULT_BOUNDS_M), min_step=1e-3)
    assert not search.best.feasible


def test_the_envelope_is_wider_than_the_thesis_box_in_every_variable():
    for name in DESIGN_VARIABLES:
        low, high = DEFAULT_BOUNDS_M[name]
        e_low, e_high = opt.DESIGN_ENVELOPE_M[name]
        assert e_low <= low and e_high > high


def test_thesis_geometry_saturates_and_fails_the_saturation_aware_problem():
    ev = opt.evaluate(thesis_geometry(), opt.saturation_aware_problem())
    assert ev.magnetic_model == "nonlinear"
    assert ev.margins["steel_flux_density_T"] < 0
    assert ev.margins["on_state_force_N"] < -800
    assert not ev.feasible
    linear = opt.evaluate(thesis_geometry())
    assert "steel_flux_density_T" not in linear.margins  # the thesis problem only reports it
    assert linear.steel_max_flux_density_t == pytest.approx(10.107, abs=1e-3)


def test_coil_current_density_matches_a_hand_calculation():
    geo = DamperGeometry(
        piston_radius_m=0.020, core_radius_m=0.008, pole_length_m=0.012, gap_m=0.001,
        cylinder_thickness_m=0.008, coil_width_m=0.010, coil_turns=300.0,
    )
    # 300 turns x 2 A over 0.6 x 12 mm x 10 mm = 600 A / 72 mm^2
    assert opt.coil_current_density(geo, 2.0) == pytest.approx(600.0 / 72e-6)
    with pytest.raises(ParameterError) as info:
        opt.coil_current_density(geo, 2.0, fill_factor=0.0)
    assert info.value.element == "fill_factor"


def test_an_unknown_magnetic_model_in_the_problem_is_rejected():
    with pytest.raises(ParameterError) as info:
        opt.DesignProblem(magnetic_model="fem")
    assert info.value.element == "magnetic_model"


def test_the_design_problem_takes_the_steel_and_the_fluid_of_its_limits():
    # a review found the optimizer on the default steel and fluid whatever the model said
    geometry = opt.optimized_geometry()
    default = opt.evaluate(geometry, opt.saturation_aware_problem())
    softer = opt.saturation_aware_problem(limits=design_limits.DesignLimits(steel_polarization_t=1.6))
    thinner = opt.saturation_aware_problem(limits=design_limits.DesignLimits(fluid_volume_fraction=0.28))
    assert softer.steel.saturation_polarization_t == 1.6 and thinner.fluid_volume_fraction == 0.28
    for problem in (softer, thinner):
        moved = opt.evaluate(geometry, problem)
        assert moved.margins["on_state_force_N"] < default.margins["on_state_force_N"] - 50.0
