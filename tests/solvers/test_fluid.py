import math

import pytest

from mrdamper.errors import ParameterError
from mrdamper.solvers.fluid import MU0, CarlsonFluid, FluidModel, PolynomialFluid


def test_both_fluid_fits_are_fluid_models_with_the_datasheet_viscosity():
    for fluid in (CarlsonFluid(), PolynomialFluid()):
        assert isinstance(fluid, FluidModel)
        assert fluid.viscosity_pa_s == 0.112


def test_carlson_yield_stress_matches_the_published_formula_at_200_ka_per_m():
    expected = 271700 * 0.32**1.5239 * math.tanh(6.33e-6 * 200e3)
    assert CarlsonFluid().yield_stress_pa(200e3) == pytest.approx(expected)
    assert 35e3 < expected < 50e3  # MRF-132DG datasheet: about 40-45 kPa near 200 kA/m


def test_the_two_fits_agree_within_fifteen_percent_at_the_thesis_gap_field():
    h = 1.3039 / (MU0 * 5.5)
    a, b = CarlsonFluid().yield_stress_pa(h), PolynomialFluid().yield_stress_pa(h)
    assert abs(a - b) / b < 0.15


def test_yield_stress_rises_monotonically_and_is_zero_without_field():
    for fluid in (CarlsonFluid(), PolynomialFluid()):
        assert fluid.yield_stress_pa(0.0) == 0.0
        values = [fluid.yield_stress_pa(h) for h in range(1000, 400_000, 5000)]
        assert all(b >= a for a, b in zip(values, values[1:], strict=False))
        assert max(values) <= fluid.saturation_yield_stress_pa + 1e-9


def test_carlson_bh_curve_inverts_and_has_its_initial_permeability():
    fluid = CarlsonFluid()
    for h in (1.0, 1e4, 2e5, 6e5):
        assert fluid.field_from_flux_density(fluid.flux_density_t(h)) == pytest.approx(h, rel=1e-8)
    h = 1e-2
    assert fluid.flux_density_t(h) / (MU0 * h) == pytest.approx(fluid.initial_relative_permeability, rel=1e-6)


def test_negative_viscosity_is_rejected_naming_it():
    with pytest.raises(ParameterError) as info:
        CarlsonFluid(viscosity_pa_s=-1.0)
    assert info.value.element == "viscosity_pa_s"


def test_the_bh_curve_depends_on_the_volume_fraction_alone():
    """Fluids of another viscosity or yield-stress factor share one B-H curve (one FEM table)."""
    from mrdamper.solvers.fem.materials import reluctivity_of  # noqa: PLC0415

    nominal, spread = CarlsonFluid(), CarlsonFluid(viscosity_pa_s=0.09, yield_scale=1.2)
    assert spread.magnetic_curve == nominal.magnetic_curve
    assert reluctivity_of(spread.magnetic_curve) is reluctivity_of(nominal.magnetic_curve)
    assert CarlsonFluid(volume_fraction=0.4).magnetic_curve != nominal.magnetic_curve
    for b in (0.1, 0.5, 0.9):
        assert spread.field_from_flux_density(b) == nominal.magnetic_curve.field_from_flux_density(b)
        assert spread.flux_density_t(1e5) == nominal.magnetic_curve.flux_density_t(1e5)
