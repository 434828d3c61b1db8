"""Sampling plans in the unit cube, the Gaussian copula and the inputs they give.

Plans (``plan.method`` of a study):

- ``monte-carlo``: independent uniform points from ``numpy.random.default_rng(seed)``;
- ``latin-hypercube``: ``scipy.stats.qmc.LatinHypercube`` (one point per stratum of every axis,
  correlated inputs included: see :func:`correlate`);
- ``sobol``: the cross-sampling design of Saltelli (2002) on a scrambled Sobol' sequence
  (``SALib.sample.sobol``, which draws it with ``scipy.stats.qmc.Sobol``): base matrices A and B
  of N rows and, for each input i, A with column i from B. N is the largest power of two with
  N (d + 2) <= samples. The A and B rows are the counted samples of the joint distribution (they
  give P(PASS) and the quantiles); every row feeds the Sobol' indices.

Correlated inputs follow a Gaussian copula: z = Phi^-1(u), z' = L z with L L^T the correlation
matrix, u' = Phi(z') (on a Latin hypercube, the column's own points in the order of z'); each input
is then its marginal's inverse CDF at u'. With correlation the
Sobol' indices belong to the independent coordinates u, the first input of a correlated pair
carrying the shared part.
"""

from __future__ import annotations

import functools
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
from scipy import special
from scipy.stats import qmc

from mrdamper.errors import ParameterError
from mrdamper.robust.distributions import Distribution
from mrdamper.robust.estimators import salib
from mrdamper.solvers._checks import choice, count

PLANS: tuple[str, ...] = ("monte-carlo", "latin-hypercube", "sobol")
#: The unit sample is kept this far inside (0, 1), so no inverse CDF returns an infinity.
EDGE = 2.0**-53


@dataclass(frozen=True)
class UnitDesign:
    """Points in the unit cube (rows) and which rows are the counted draws of the joint law (every
    row, or a Sobol' design's A and B rows; only Monte Carlo rows are independent)."""

    points: np.ndarray  # (n, d) in (0, 1)
    independent: np.ndarray  # row indices: every row, or the A and B rows of a Sobol' design
    method: str
    base: int | None = None  # N of a Sobol' design


#: Scrambles that :func:`smallest_sobol_base` looks at, and the spread of a pair's correlation
#: over them, in units of 1/sqrt(N) (about 1 for independent columns), it lets pass.
_BASE_SCRAMBLES = 32
_BASE_SPREAD = 3.0


@functools.lru_cache(maxsize=64)
def smallest_sobol_base(dims: int) -> int:
    """The smallest N (a power of two, at least 16) at which no two of the 2 ``dims`` dimensions of
    the scrambled Sobol' sequence behind a Saltelli design (A's and B's columns) move together.

    With too few points of a high-dimensional Sobol' sequence, some pairs of its dimensions are
    nearly collinear for every scramble (correlation about +/-0.8 with a random sign: over 9
    inputs at N = 32, A's piston radius with B's gap, B's wall with B's coil current). The
    cross-sampling estimators assume A and B independent, so the indices of such a design are
    wrong by up to their own size, and its counted rows do not have the joint law. The check is
    the standard deviation, over fixed scrambles, of each pair's sample correlation: at most
    :data:`_BASE_SPREAD` / sqrt(N); independent columns give about 1 / sqrt(N). It needs no seed
    of the study, so the smallest N depends on ``dims`` alone. Below 16 points the test says
    nothing (a correlation's spread cannot exceed 1 = 3 / sqrt(9)), and so few are too few anyway."""
    columns = 2 * dims
    base = 16
    while True:
        correlations = np.array([np.corrcoef(qmc.Sobol(d=columns, scramble=True, rng=k).random(base).T)
                                 for k in range(_BASE_SCRAMBLES)])
        if correlations.std(axis=0).max() <= _BASE_SPREAD / np.sqrt(base):
            return base
        base *= 2


def sobol_base(samples: int, dims: int) -> int:
    """N of a Sobol' design: the largest power of two with N (dims + 2) <= samples, at least
    :func:`smallest_sobol_base` (ParameterError, naming the samples needed, when it does not fit)."""
    per_base = dims + 2
    smallest = smallest_sobol_base(dims)
    if samples < smallest * per_base:
        raise ParameterError(f"a Sobol' plan over {dims} inputs needs at least {smallest * per_base} samples "
                             f"(N (d + 2) with N >= {smallest}: with fewer points, pairs of its Sobol' sequence's "
                             f"dimensions are nearly collinear and the indices come out wrong), got {samples}",
                             element="samples")
    return 1 << int(np.floor(np.log2(samples // per_base)))


def unit_design(method: str, samples: int, dims: int, seed: int) -> UnitDesign:
    """The plan's points in the unit cube; ``samples`` is the number of model evaluations asked for
    (a Sobol' design uses N (d + 2) of them)."""
    choice("method", method, PLANS)
    samples, dims, seed = count("samples", samples), count("inputs", dims), count("seed", seed)
    if samples < 1 or dims < 1:
        raise ParameterError("a study needs at least one sample of at least one input", element="samples")
    if method == "monte-carlo":
        points = np.random.default_rng(seed).random((samples, dims))
        return UnitDesign(_inside(points), np.arange(samples), method)
    if method == "latin-hypercube":
        points = qmc.LatinHypercube(d=dims, rng=seed).random(samples)
        return UnitDesign(_inside(points), np.arange(samples), method)
    saltelli = salib("sample.sobol")  # optional extra, heavy import
    base = sobol_base(samples, dims)
    problem = {"num_vars": dims, "names": [f"x{i}" for i in range(dims)], "bounds": [[0.0, 1.0]] * dims}
    points = saltelli.sample(problem, base, calc_second_order=False, scramble=True, seed=seed)
    groups = np.arange(base) * (dims + 2)
    independent = np.sort(np.concatenate([groups, groups + dims + 1]))
    return UnitDesign(_inside(points), independent, method, base)


def _inside(points: np.ndarray) -> np.ndarray:
    return np.clip(np.asarray(points, float), EDGE, 1.0 - EDGE)


def correlation_factor(matrix: np.ndarray) -> np.ndarray:
    """Lower Cholesky factor of a correlation matrix; ParameterError unless it is symmetric,
    has a unit diagonal, entries in [-1, 1] and is positive definite."""
    m = np.asarray(matrix, float)
    if m.ndim != 2 or m.shape[0] != m.shape[1] or not np.allclose(m, m.T) or not np.allclose(np.diag(m), 1.0):
        raise ParameterError("must be a symmetric matrix with a unit diagonal", element="correlations")
    if np.any(np.abs(m) > 1.0):
        raise ParameterError("correlations must lie in [-1, 1]", element="correlations")
    try:
        return np.linalg.cholesky(m)
    except np.linalg.LinAlgError:
        raise ParameterError("the correlations do not form a positive-definite matrix",
                             element="correlations") from None


def correlate(points: np.ndarray, matrix: np.ndarray, *, keep_strata: bool = False) -> np.ndarray:
    """Unit points with the dependence of a Gaussian copula of correlation ``matrix``: ``matrix``
    is the correlation of the normal scores Phi^-1(u), so the Pearson correlation of normal
    marginals; other marginals get the copula's rank correlation (6/pi) asin(rho/2), and a Pearson
    correlation that depends on their shape. The identity returns the points unchanged.

    ``keep_strata`` (a Latin hypercube): each column keeps its own values, one per stratum, put
    in the order of the correlated scores' ranks (a re-pairing in the manner of Iman and Conover,
    1982, with the copula's scores of the points themselves and no correction of their sample
    correlation), so the rank dependence is the copula's and every stratum still holds one point;
    an input correlated with no earlier one keeps its column as it was."""
    if np.array_equal(matrix, np.eye(matrix.shape[0])):
        return points
    factor = correlation_factor(matrix)
    scores = special.ndtri(points) @ factor.T
    if keep_strata:
        ranks = np.argsort(np.argsort(scores, axis=0, kind="stable"), axis=0, kind="stable")
        return np.take_along_axis(np.sort(points, axis=0), ranks, axis=0)
    return _inside(special.ndtr(scores))


def draw(points: np.ndarray, marginals: Sequence[Distribution]) -> np.ndarray:
    """Each column of the unit points through its marginal's inverse CDF: the input sample
    (n, d), each column in its model value's unit."""
    if points.shape[1] != len(marginals):
        raise ParameterError(f"needs {points.shape[1]} marginals, got {len(marginals)}", element="marginals")
    return np.column_stack([m.ppf(points[:, i]) for i, m in enumerate(marginals)])


__all__ = ["PLANS", "UnitDesign", "correlate", "correlation_factor", "draw", "sobol_base", "unit_design"]
