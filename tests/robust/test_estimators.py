"""The estimators against known answers: Wilson intervals from Newcombe's table, quantiles of a
known sample, rank correlations of a monotone function and the permutation test of the strongest
against full enumeration, Sobol' indices of a linear function."""

from __future__ import annotations

import itertools
import math
from collections.abc import Callable

import numpy as np
import pytest
from scipy import stats

from mrdamper.errors import ParameterError
from mrdamper.robust import estimators, sampling

# Newcombe, "Two-sided confidence intervals for the single proportion: comparison of seven
# methods", Statistics in Medicine 17 (1998) 857-872: the paper's worked examples for method 3
# (Wilson score interval without continuity correction), 95 %.
NEWCOMBE = [((81, 263), (0.2553, 0.3662)), ((15, 148), (0.0624, 0.1605)), ((0, 20), (0.0, 0.1611)),
            ((1, 29), (0.0061, 0.1718))]


@pytest.mark.parametrize(("counts", "expected"), NEWCOMBE)
def test_wilson_interval_matches_newcombes_table(counts: tuple[int, int], expected: tuple[float, float]) -> None:
    lower, upper = estimators.wilson_interval(*counts)
    assert (round(lower, 4), round(upper, 4)) == expected


def test_wilson_interval_of_all_passes_reaches_one_and_bounds_below() -> None:
    lower, upper = estimators.wilson_interval(400, 400)
    assert upper == 1.0
    assert lower == pytest.approx(400 / (400 + estimators.Z95**2))  # k = n: lower = n / (n + z^2)
    assert lower > 0.99


def test_wilson_interval_refuses_more_passes_than_samples() -> None:
    with pytest.raises(ParameterError):
        estimators.wilson_interval(5, 4)


def test_quantiles_ignore_nan_and_match_numpy() -> None:
    values = np.array([np.nan, *range(101)], float)
    found = estimators.quantiles(values)
    assert found == {"p05": 5.0, "p50": 50.0, "p95": 95.0}
    assert estimators.quantiles(np.array([np.nan])) is None


def test_histogram_counts_every_finite_value() -> None:
    values = np.array([0.0, 1.0, 1.0, 2.0, np.inf, np.nan])
    found = estimators.histogram(values, bins=4)
    assert sum(found["counts"]) == 4
    assert found["edges"][0] == 0.0 and found["edges"][-1] == 2.0


def test_rank_correlation_finds_the_input_a_monotone_output_follows() -> None:
    rng = np.random.default_rng(3)
    inputs = rng.random((300, 3))
    rho = estimators.rank_correlations(inputs, np.exp(4 * inputs[:, 1]))
    assert rho[1] == pytest.approx(1.0)
    assert max(abs(rho[0]), abs(rho[2])) < 0.2


def test_rank_correlations_are_scipys_spearman_rho_with_ties_and_zero_for_a_constant_column() -> None:
    rng = np.random.default_rng(8)
    inputs = np.column_stack([rng.random(40), np.round(rng.random(40), 1), np.full(40, 2.0)])
    output = inputs[:, 0] + rng.random(40)
    found = estimators.rank_correlations(inputs, output)
    assert found[:2] == pytest.approx([stats.spearmanr(inputs[:, i], output).statistic for i in range(2)], abs=1e-14)
    assert found[2] == 0.0


def test_the_strongest_rank_correlation_test_agrees_with_full_enumeration() -> None:
    # n = 6, two inputs (one with ties): the exact p of the largest |rho| over all 720 orderings
    rng = np.random.default_rng(11)
    inputs = np.column_stack([rng.random(6), [1.0, 1.0, 2.0, 3.0, 3.0, 4.0]])
    output = inputs[:, 0] + 0.3 * rng.random(6)

    def strongest(y: np.ndarray) -> float:
        return max(abs(stats.spearmanr(inputs[:, i], y).statistic) for i in range(2))

    observed = strongest(output)
    exact = np.mean([strongest(output[list(order)]) >= observed - 1e-12 for order in itertools.permutations(range(6))])
    found = estimators.strongest_rank_correlation_p(inputs, output, seed=1, permutations=9999)
    assert found == pytest.approx(exact, abs=3 * math.sqrt(exact * (1 - exact) / 9999) + 1e-4)


def test_the_strongest_rank_correlation_is_significant_at_its_level_under_no_dependence() -> None:
    rng = np.random.default_rng(5)
    found = [estimators.strongest_rank_correlation_p(rng.random((30, 5)), rng.random(30), seed=k, permutations=199)
             for k in range(300)]
    assert 3 <= sum(p < 0.05 for p in found) <= 27  # 5 % of 300 = 15, +/- 3 binomial sigma


def test_a_perfect_rank_correlation_of_four_samples_is_not_significant() -> None:
    inputs = np.array([[0.1, 0.7, 0.2], [0.4, 0.1, 0.9], [0.6, 0.5, 0.4], [0.9, 0.3, 0.6]])
    output = 2.0 * inputs[:, 0]  # rho = 1 with the first input: 2 of 24 orderings reach it alone
    assert estimators.rank_correlations(inputs, output)[0] == pytest.approx(1.0)
    assert estimators.strongest_rank_correlation_p(inputs, output, seed=0) > 0.05
    many = np.random.default_rng(2).random((60, 4))
    assert estimators.strongest_rank_correlation_p(many, many[:, 2] ** 3, seed=0) == pytest.approx(1 / 1000)
    assert estimators.strongest_rank_correlation_p(many, np.ones(60), seed=0) == 1.0
    with pytest.raises(ParameterError, match="at least one reordering"):
        estimators.strongest_rank_correlation_p(many, many[:, 2], seed=0, permutations=0)


def test_sobol_indices_of_a_linear_function_are_its_variance_shares() -> None:
    # y = x1 + 2 x2 with x1, x2 uniform on (0, 1): Var = 1/12 + 4/12, S1 = ST = (1/5, 4/5)
    design = sampling.unit_design("sobol", 4096 * 4, 2, seed=5)
    y = design.points[:, 0] + 2 * design.points[:, 1]
    found = estimators.sobol_indices(y, 2, seed=5)
    assert found["S1"] == pytest.approx([0.2, 0.8], abs=0.03)
    assert found["ST"] == pytest.approx([0.2, 0.8], abs=0.03)


def _worst_of_pairs(points_of: Callable[[int], np.ndarray], dims: int) -> tuple[float, float]:
    """For y = x_i + x_j of every pair of ``dims`` uniform inputs (S1 = ST = 1/2 for both) and
    seeds 0 and 1: the share of S1 and ST intervals that hold 1/2, and the largest error."""
    held, errors = [], []
    for seed in (0, 1):
        points = points_of(seed)
        for i, j in itertools.combinations(range(dims), 2):
            found = estimators.sobol_indices(points[:, i] + points[:, j], dims, seed=seed)
            for index in ("S1", "ST"):
                for k in (i, j):
                    errors.append(abs(found[index][k] - 0.5))
                    held.append(errors[-1] <= found[f"{index}_conf"][k])
    return float(np.mean(held)), max(errors)


@pytest.mark.parametrize("dims", [3, 9])
def test_sobol_indices_at_the_smallest_balanced_base_are_right_and_half_of_it_is_not(dims: int) -> None:
    # at the smallest base the check accepts, every pair's indices are near 1/2 and their
    # intervals hold it; at half of it (a design the check refuses: SALib's own, unchecked) some
    # pair of the Sobol' sequence's dimensions is nearly collinear and an index is far off (a
    # review found S1 over [-0.09, 1.15] for 9 inputs at N = 32, the default study's former plan)
    from SALib.sample import sobol

    base = sampling.smallest_sobol_base(dims)
    held, worst = _worst_of_pairs(lambda seed: sampling.unit_design("sobol", base * (dims + 2), dims, seed).points,
                                  dims)
    assert held >= 0.97 and worst < 0.3, (held, worst)
    problem = {"num_vars": dims, "names": [f"x{i}" for i in range(dims)], "bounds": [[0.0, 1.0]] * dims}
    _, worst_at_half = _worst_of_pairs(
        lambda seed: sobol.sample(problem, base // 2, calc_second_order=False, scramble=True, seed=seed), dims)
    assert worst_at_half > 0.35, worst_at_half


@pytest.mark.parametrize("seed", [0, 1, 20240613])
def test_sobol_intervals_are_the_same_for_the_same_seed_zero_included(seed: int) -> None:
    # SALib seeds its bootstrap only for a truthy seed; seed 0 drew from NumPy's global state
    design = sampling.unit_design("sobol", 64 * 5, 3, seed=seed)
    y = design.points[:, 0] + 3 * design.points[:, 1] ** 2
    np.random.seed(1)
    first = estimators.sobol_indices(y, 3, seed=seed)
    np.random.seed(2)  # the global state must not matter
    assert estimators.sobol_indices(y, 3, seed=seed) == first


def test_sobol_intervals_of_a_non_zero_seed_are_salibs_own() -> None:
    from SALib.analyze import sobol

    design = sampling.unit_design("sobol", 64 * 5, 3, seed=7)
    y = design.points[:, 0] * design.points[:, 2] + design.points[:, 1]
    problem = {"num_vars": 3, "names": ["a", "b", "c"], "bounds": [[0.0, 1.0]] * 3}
    plain = sobol.analyze(problem, y, calc_second_order=False, num_resamples=200, conf_level=0.95, seed=7)
    found = estimators.sobol_indices(y, 3, seed=7)
    assert found["ST_conf"] == [float(v) for v in plain["ST_conf"]]


@pytest.mark.parametrize("target", [0.5, 0.8, 0.95, 0.99, 0.999])
def test_samples_to_show_a_target_is_the_fewest_whose_all_pass_bound_reaches_it(target: float) -> None:
    n = estimators.samples_to_show(target)
    assert estimators.wilson_interval(n, n)[0] >= target > estimators.wilson_interval(n - 1, n - 1)[0]


def test_samples_to_show_refuses_a_target_of_one() -> None:
    with pytest.raises(ParameterError, match="target"):
        estimators.samples_to_show(1.0)


def test_z95_is_the_normal_quantile() -> None:
    assert estimators.Z95 == pytest.approx(1.959963984540054)
    assert 0.5 * math.erfc(-estimators.Z95 / math.sqrt(2)) == pytest.approx(0.975)


def test_quantiles_are_numpys_bits_on_finite_values_and_take_infinities_at_their_ends() -> None:
    rng = np.random.default_rng(3)
    for _ in range(200):
        x = rng.normal(size=int(rng.integers(1, 30)))
        x[rng.random(x.size) < 0.3] = 0.0
        x[rng.random(x.size) < 0.3] = -0.0
        found = estimators.quantiles(np.append(x, np.nan), (0.05, 0.5, 0.95))
        assert np.array(list(found.values())).tobytes() == np.quantile(x, (0.05, 0.5, 0.95)).tobytes()
    assert estimators.quantiles(np.array([1.0, 2.0, 3.0, np.inf, np.inf])) == {"p05": 1.2, "p50": 3.0, "p95": np.inf}
    assert estimators.quantiles(np.array([-np.inf, 1.0, 2.0, 3.0]), (0.0, 0.05, 0.5)) == {
        "p00": -np.inf, "p05": -np.inf, "p50": 1.5}
    assert estimators.quantiles(np.array([-np.inf, np.inf]), (0.25, 0.5, 0.75)) == {
        "p25": -np.inf, "p50": np.inf, "p75": np.inf}  # the nearer of two opposite infinities
    assert estimators.quantiles(np.array([np.nan, np.nan])) is None
