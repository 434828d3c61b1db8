"""The damper's field solution: linearity against the linear reluctance network, convergence
under refinement, flux conservation across the gap, the force against the valve model."""

from __future__ import annotations

import numpy as np
import pytest

from mrdamper.solvers import magnetic, optimization, valve
from mrdamper.solvers.calibration import calibrated_fluid, default_calibration, thesis_geometry
from mrdamper.solvers.fem import solve_axisymmetric
from mrdamper.solvers.fluid import CarlsonFluid
from mrdamper.solvers.geometry import DamperGeometry

GEOMETRIES = {"thesis": thesis_geometry, "optimized": optimization.optimized_geometry}
LOW_CURRENT_A = 1e-4  # both B-H curves within 0.05 % of their initial permeability
#: The linear network may sit this far (relative) from the low-field FEM: it has no fringing at
#: the pole edges (more gap area: FEM higher), no leakage across the coil window (FEM lower) and
#: sketch-level steel paths (links 1, 7 and 8 of (4.11)-(4.22)); a lumped circuit of that kind is
#: a +-20 % tool. Measured: FEM / network 1.17 (thesis geometry), 1.05 (optimized).
NETWORK_BAND = 0.20


@pytest.fixture(scope="module", params=sorted(GEOMETRIES))
def geometry(request) -> DamperGeometry:
    return GEOMETRIES[request.param]()


@pytest.fixture(scope="module")
def at_2a(geometry):
    return solve_axisymmetric(geometry, 2.0)  # with the refinement check


def test_at_low_current_the_field_is_linear_in_the_current(geometry):
    one, two = (solve_axisymmetric(geometry, i * LOW_CURRENT_A, check_convergence=False) for i in (1, 2))
    assert two.gap_flux_density_t / one.gap_flux_density_t == pytest.approx(2.0, rel=1e-3)
    assert two.leakage_fraction == pytest.approx(one.leakage_fraction, rel=1e-3)


def test_at_low_current_the_fem_sits_within_the_stated_band_of_the_linear_network(geometry):
    fem = solve_axisymmetric(geometry, LOW_CURRENT_A, check_convergence=False)
    fluid = CarlsonFluid()  # the network with the curves' initial permeabilities (steel 1600)
    network = magnetic.solve_linear(geometry, LOW_CURRENT_A,
                                    fluid_relative_permeability=fluid.initial_relative_permeability)
    ratio = fem.gap_flux_density_t / network.gap_flux_density_t
    print(f"low field: FEM {fem.gap_flux_density_t:.4e} T, linear network {network.gap_flux_density_t:.4e} T, "
          f"ratio {ratio:.3f}, leakage {fem.leakage_fraction:.3f}")
    assert abs(ratio - 1.0) <= NETWORK_BAND
    assert 0.05 < fem.leakage_fraction < 0.5  # a real circuit leaks; the network assumes none


def test_the_damper_solution_changes_by_far_less_than_2_percent_on_refinement(at_2a):
    changes = at_2a.refinement_changes
    print(f"refinement changes at 2 A: {dict(changes)}; Newton {at_2a.newton_iterations} steps, "
          f"residual {at_2a.relative_residual:.1e}, {at_2a.elements} elements, {at_2a.dofs} dofs")
    assert at_2a.relative_change_on_refinement == changes["gap_flux_density"]
    assert changes["gap_flux_density"] < 2e-3
    assert changes["force_on"] < 2e-3
    assert changes["steel_section_max"] < 5e-3
    assert at_2a.relative_residual <= 1e-8


def test_flux_entering_the_gap_leaves_it_through_the_wall_or_its_ends(at_2a):
    # every flux is B integrated over a face of the gap over the pole (Gauss points per cell, from
    # grad A), not a difference of potentials: outward fluxes of the closed gap region sum to zero
    entry, exit_, (down, up) = at_2a.gap_entry_flux_wb, at_2a.gap_exit_flux_wb, at_2a.gap_end_flux_wb
    balance = entry - exit_ - up + down
    fringing = 1.0 - exit_ / entry
    print(f"gap entry {entry:.5e} Wb, exit {exit_:.5e} Wb (fringing through the ends {100 * fringing:.1f} %), "
          f"ends {down:.3e} / {up:.3e} Wb, balance {balance:.1e} Wb")
    assert abs(balance) <= 1e-6 * entry
    assert 0.0 < fringing < 0.10  # entry = exit to within the fringing flux at the pole edges
    assert exit_ < at_2a.gap_flux_wb < entry  # the mid-gap flux (from A) lies between


def test_the_force_is_the_valve_model_fed_by_the_field_solution(at_2a, geometry):
    off = valve.damper_force(geometry, 0.0, valve.DESIGN_VELOCITY_M_PER_S, fluid=calibrated_fluid())
    assert at_2a.viscous_force_n == pytest.approx(off.viscous_n, rel=1e-12)
    assert at_2a.force_on_n == pytest.approx(at_2a.viscous_force_n + at_2a.field_force_n, rel=1e-12)
    tau_max = default_calibration().fluid.saturation_yield_stress_pa  # c <= 3.07 in (4.30)
    assert 0.0 < at_2a.field_force_n < 3.07 * tau_max * geometry.pole_length_m * off.piston_area_m2 / geometry.gap_m
    profile = at_2a.gap_profile
    assert profile.weight_m.sum() == pytest.approx(geometry.pole_length_m, rel=1e-12)
    assert np.all(np.isfinite(profile.yield_stress_pa)) and np.all(profile.yield_stress_pa > 0.0)


def test_at_zero_current_there_is_no_field_and_the_force_is_the_viscous_one(geometry):
    zero = solve_axisymmetric(geometry, 0.0, check_convergence=False)
    assert zero.gap_flux_density_t == 0.0 and zero.steel_max_t == 0.0 and zero.field_force_n == 0.0
    assert zero.force_on_n == pytest.approx(valve.damper_force(geometry, 0.0, 0.5, fluid=calibrated_fluid()).total_n,
                                            rel=1e-12)
    assert 0.05 < zero.leakage_fraction < 0.5  # the low-field limit
