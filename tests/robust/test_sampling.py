"""Marginals against their closed forms, the sampling plans and the Gaussian copula."""

from __future__ import annotations

import decimal
import math

import numpy as np
import pytest
from scipy import integrate, stats

from mrdamper.errors import ParameterError
from mrdamper.robust import distributions as dist
from mrdamper.robust import sampling

U = np.array([0.02275013194817921, 0.5, 0.8413447460685429])  # Phi(-2), 1/2, Phi(1)


def test_normal_inverse_cdf_is_mean_plus_z_sigma() -> None:
    assert dist.Normal(10.0, 2.0).ppf(U) == pytest.approx([6.0, 10.0, 12.0])


def test_a_negative_sigma_is_refused_by_name() -> None:
    with pytest.raises(ParameterError, match="sigma"):
        dist.Normal(1.0, -0.1)


def test_lognormal_has_the_mean_and_sigma_it_was_given() -> None:
    law = dist.LogNormal(0.5, 0.1)
    reference = stats.lognorm(law.log_sigma, scale=math.exp(math.log(0.5) - law.log_sigma**2 / 2))
    assert reference.mean() == pytest.approx(0.5)
    assert reference.std() == pytest.approx(0.1)
    assert law.ppf(U) == pytest.approx(reference.ppf(U))


def test_truncated_normal_stays_inside_its_bounds() -> None:
    law = dist.TruncatedNormal(1.0, 0.1, 0.8, 1.2)
    values = law.ppf(np.linspace(1e-9, 1 - 1e-9, 101))
    assert values.min() >= 0.8 and values.max() <= 1.2
    assert law.ppf(np.array([0.5])) == pytest.approx([1.0])
    assert law.std() < 0.1


def test_uniform_mean_and_std() -> None:
    law = dist.Uniform(2.0, 4.0)
    assert law.ppf(U[1:2]) == pytest.approx([3.0])
    assert (law.mean(), law.std()) == pytest.approx((3.0, 2.0 / math.sqrt(12)))


def test_coil_heating_current_falls_with_the_copper_resistance() -> None:
    law = dist.CoilHeating(2.0, 0.00393, 0.0, 60.0)
    assert law.ppf(np.array([0.0, 1.0])) == pytest.approx([2.0 / (1 + 0.00393 * 60), 2.0])
    mean, _ = integrate.quad(lambda t: 2.0 / (1 + 0.00393 * t) / 60.0, 0.0, 60.0)
    second, _ = integrate.quad(lambda t: (2.0 / (1 + 0.00393 * t)) ** 2 / 60.0, 0.0, 60.0)
    assert law.mean() == pytest.approx(mean)
    assert law.std() == pytest.approx(math.sqrt(second - mean**2))


@pytest.mark.parametrize(("low", "high"), [(20.0, 20.1), (20.0, 20.001), (20.0, 20.00001), (0.0, 1e-7),
                                           (0.0, 2.5), (0.0, 2.6), (0.0, 1000.0)])
def test_coil_heating_keeps_its_mean_and_spread_on_a_narrow_rise_band(low: float, high: float) -> None:
    # the closed forms at 60 digits (in floats E[I^2] - E[I]^2 cancels: a review found std 0 at a
    # 0.001 K band and 6800 x too large at 1e-5 K); 2.5-2.6 K is either side of r = 0.01
    law = dist.CoilHeating(2.0, 0.00393, low, high)
    with decimal.localcontext() as context:
        context.prec = 60
        a, lo, hi = decimal.Decimal(0.00393), decimal.Decimal(low), decimal.Decimal(high)
        cold, warm = 1 + a * lo, 1 + a * hi
        mean = 2 * (warm / cold).ln() / (a * (hi - lo))
        std = (4 / (cold * warm) - mean * mean).sqrt()
    assert law.mean() == pytest.approx(float(mean), rel=1e-14)
    assert law.std() == pytest.approx(float(std), rel=1e-9)
    assert law.mean() < 2.0


def test_coil_heating_spread_does_not_underflow_on_a_vanishing_rise_band() -> None:
    # r = alpha dT / (1 + alpha lo) = 3.93e-163: r^2 underflows to 0, the spread must not; for
    # r -> 0 the current is I_nom (1 - r v) with v uniform, so sigma -> I_nom r / sqrt(12)
    law = dist.CoilHeating(2.0, 0.00393, 0.0, 1e-160)
    assert law.std() == pytest.approx(2.0 * 0.00393e-160 / math.sqrt(12.0), rel=1e-12, abs=0.0)


@pytest.mark.parametrize("method", sampling.PLANS)
def test_every_plan_gives_points_inside_the_open_cube(method: str) -> None:
    design = sampling.unit_design(method, 160, 3, seed=2)
    assert design.points.min() > 0.0 and design.points.max() < 1.0
    assert np.array_equal(design.points, sampling.unit_design(method, 160, 3, seed=2).points)


def test_latin_hypercube_puts_one_point_in_each_stratum() -> None:
    design = sampling.unit_design("latin-hypercube", 50, 2, seed=4)
    for column in design.points.T:
        assert sorted(np.floor(column * 50).astype(int)) == list(range(50))


def test_sobol_design_uses_a_power_of_two_base_and_marks_its_a_and_b_rows() -> None:
    design = sampling.unit_design("sobol", 100, 2, seed=1)  # d + 2 = 4: N = 16 -> 64 rows
    assert design.base == 16 and design.points.shape == (64, 2)
    assert design.independent.tolist()[:4] == [0, 3, 4, 7]
    with pytest.raises(ParameterError, match=r"over 2 inputs needs 64 samples \(N \(d \+ 2\) with N a power of two"):
        sampling.unit_design("sobol", 63, 2, seed=1)


@pytest.mark.parametrize(("dims", "smallest"), [(2, 16), (3, 32), (9, 64), (12, 256)])
def test_a_sobol_design_is_refused_below_the_base_its_dimensions_need(dims: int, smallest: int) -> None:
    assert sampling.smallest_sobol_base(dims) == smallest
    assert sampling.unit_design("sobol", smallest * (dims + 2), dims, seed=3).base == smallest
    with pytest.raises(ParameterError, match=f"needs {smallest * (dims + 2)} samples"):
        sampling.unit_design("sobol", smallest * (dims + 2) - 1, dims, seed=3)


def test_a_sobol_design_too_large_to_check_cheaply_names_a_lower_bound_and_bad_sizes_are_refused() -> None:
    with pytest.raises(ParameterError, match=r"over 100 inputs needs more than 1632 samples"):
        sampling.sobol_base(1000, 100)  # the check stops at 16 base points for 100 inputs (dims^2 N budget)
    with pytest.raises(ParameterError, match="needs 1 to 10600 inputs, got 0"):
        sampling.sobol_base(100, 0)
    with pytest.raises(ParameterError, match="needs 1 to 10600 inputs, got 20000"):
        sampling.sobol_base(10**9, 20000)


def test_below_that_base_a_pair_of_the_sequence_moves_together_whatever_the_scramble() -> None:
    # 9 inputs at N = 32 (the default study's 400 samples before): B's 5th and 9th columns of the
    # 18-dimensional scrambled Sobol' sequence correlate at about +/-0.8 for every seed
    found = [np.corrcoef(stats.qmc.Sobol(d=18, scramble=True, rng=seed).random(32)[:, [13, 17]].T)[0, 1]
             for seed in range(8)]
    assert min(abs(r) for r in found) > 0.5, found
    at_64 = [np.corrcoef(stats.qmc.Sobol(d=18, scramble=True, rng=seed).random(64)[:, [13, 17]].T)[0, 1]
             for seed in range(8)]
    assert max(abs(r) for r in at_64) < 0.5, at_64


def test_gaussian_copula_gives_the_asked_correlation_of_normal_marginals() -> None:
    design = sampling.unit_design("monte-carlo", 20000, 2, seed=9)
    matrix = np.array([[1.0, -0.55], [-0.55, 1.0]])
    points = sampling.correlate(design.points, matrix)
    values = sampling.draw(points, [dist.Normal(0.0, 1.0), dist.Normal(5.0, 2.0)])
    assert np.corrcoef(values.T)[0, 1] == pytest.approx(-0.55, abs=0.02)
    assert values[:, 1].std() == pytest.approx(2.0, rel=0.03)


def test_correlated_latin_hypercube_keeps_one_point_in_each_stratum() -> None:
    design = sampling.unit_design("latin-hypercube", 50, 3, seed=4)
    matrix = np.array([[1.0, -0.55, 0.0], [-0.55, 1.0, 0.39], [0.0, 0.39, 1.0]])
    points = sampling.correlate(design.points, matrix, keep_strata=True)
    for column in points.T:
        assert sorted(np.floor(column * 50).astype(int)) == list(range(50))
    assert np.array_equal(points[:, 0], design.points[:, 0])  # the first of a pair keeps its column
    assert not np.array_equal(points[:, 1], design.points[:, 1])
    plain = sampling.correlate(design.points, matrix)  # the copula itself leaves the strata
    assert len(set(np.floor(plain[:, 1] * 50).astype(int))) < 50


def test_correlated_latin_hypercube_has_the_copulas_rank_correlation() -> None:
    design = sampling.unit_design("latin-hypercube", 20000, 2, seed=9)
    matrix = np.array([[1.0, -0.55], [-0.55, 1.0]])
    points = sampling.correlate(design.points, matrix, keep_strata=True)
    rho = stats.spearmanr(points[:, 0], points[:, 1]).statistic
    assert rho == pytest.approx(6.0 / math.pi * math.asin(-0.55 / 2.0), abs=0.015)  # -0.532
    values = sampling.draw(points, [dist.Normal(0.0, 1.0), dist.Normal(5.0, 2.0)])
    assert np.corrcoef(values.T)[0, 1] == pytest.approx(-0.55, abs=0.015)


def test_a_correlation_matrix_that_is_not_positive_definite_is_refused() -> None:
    matrix = np.array([[1.0, 0.9, -0.9], [0.9, 1.0, 0.9], [-0.9, 0.9, 1.0]])
    with pytest.raises(ParameterError, match="positive-definite"):
        sampling.correlation_factor(matrix)
