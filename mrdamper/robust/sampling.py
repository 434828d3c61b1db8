"""Sampling plans in the unit cube, the Gaussian copula and the inputs they give.

Plans (``plan.method`` of a study):

- ``monte-carlo``: independent uniform points from ``numpy.random.default_rng(seed)``;
- ``latin-hypercube``: ``scipy.stats.qmc.LatinHypercube`` (one point per stratum of every axis,
  correlated inputs included: see :func:`correlate`);
- ``sobol``: the cross-sampling design of Saltelli (2002) on a scrambled Sobol' sequence
  (``SALib.sample.sobol``, which draws it with ``scipy.stats.qmc.Sobol``): base matrices A and B
  of N rows and, for each input i, A with column i from B. N is the largest power of two with
  N (d + 2) <= samples, and a plan is refused unless N reaches the smallest at which the Sobol'
  sequence is balanced (:func:`smallest_sobol_base`: 64 for 9 inputs). The A and B rows are the
  counted samples of the joint distribution (they give P(PASS) and the quantiles); every row
  feeds the Sobol' indices.

Correlated inputs follow a Gaussian copula: z = Phi^-1(u), z' = L z with L L^T the correlation
matrix, u' = Phi(z') (on a Latin hypercube, the column's own points in the order of z'); each input
is then its marginal's inverse CDF at u'. With correlation the
Sobol' indices belong to the independent coordinates u, the first input of a correlated pair
carrying the shared part.
"""

from __future__ import annotations

import functools
import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
from scipy import special
from scipy.stats import qmc

from mrdamper.errors import ParameterError
from mrdamper.robust.distributions import Distribution
from mrdamper.robust.estimators import salib
from mrdamper.solvers.checks import choice, count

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


#: Scrambles that :func:`balanced_sobol_base` looks at, and the largest root mean square of a
#: pair's correlation over them that it lets pass: 3 / sqrt(N) (about 1 / sqrt(N) for independent
#: columns) and never more than 0.3.
_BASE_SCRAMBLES = 32
_BASE_SPREAD = 3.0
_BASE_CAP = 0.3
#: The fewest base points a Sobol' design may have, and the most dimensions scipy's Sobol' has.
SMALLEST_BASE = 16
_SOBOL_MAX_DIMS = 21201
#: How far a refused plan's needed N is looked for: up to dims^2 N of this (about a second).
_CHECK_BUDGET = 1 << 17


@functools.lru_cache(maxsize=256)
def balanced_sobol_base(dims: int, base: int) -> bool:
    """Whether no two of the 2 ``dims`` dimensions of the scrambled Sobol' sequence behind a
    Saltelli design (A's and B's columns) move together at ``base`` points.

    With too few points of a high-dimensional Sobol' sequence, some pairs of its dimensions are
    nearly collinear for every scramble (correlation about +/-0.8: over 9 inputs at N = 32, A's
    piston radius with B's gap and B's wall with B's coil current; over 3 inputs at N = 16, A's
    first column with B's third). The cross-sampling estimators assume A and B independent, so
    the indices of such a design are wrong by up to their own size, and its counted rows do not
    have the joint law. The check: over fixed scrambles, the root mean square of each pair's
    sample correlation is at most min(:data:`_BASE_SPREAD` / sqrt(N), :data:`_BASE_CAP`). It needs
    no seed of the study, so it depends on ``dims`` and ``base`` alone. Its cost grows as dims^2
    base (0.1 s for 9 inputs at 64, a second for 30 at 512)."""
    points = [qmc.Sobol(d=2 * dims, scramble=True, rng=k).random(base) for k in range(_BASE_SCRAMBLES)]
    correlations = np.array([np.corrcoef(p.T) for p in points])
    np.einsum("kii->ki", correlations)[...] = 0.0  # a column with itself
    rms = np.sqrt(np.mean(correlations**2, axis=0)).max()
    return bool(rms <= min(_BASE_SPREAD / math.sqrt(base), _BASE_CAP))


def smallest_sobol_base(dims: int, largest: int = 1 << 16) -> int | None:
    """The smallest N (a power of two from :data:`SMALLEST_BASE`) up to ``largest`` at which the
    Sobol' sequence behind a Saltelli design over ``dims`` inputs is balanced
    (:func:`balanced_sobol_base`), or None when none up to ``largest`` is."""
    base = SMALLEST_BASE
    while base <= largest:
        if balanced_sobol_base(dims, base):
            return base
        base *= 2
    return None


def sobol_base(samples: int, dims: int) -> int:
    """N of a Sobol' design: the largest power of two with N (dims + 2) <= samples, if the design
    at the smallest balanced N fits (:func:`smallest_sobol_base`, looked for up to the N that
    fits, so the check costs no more than the samples asked); ParameterError otherwise, naming
    the samples needed (looked for further as long as the check stays cheap) or a lower bound."""
    dims, samples = count("inputs", dims), count("samples", samples)
    if not 1 <= dims <= _SOBOL_MAX_DIMS // 2:
        raise ParameterError(f"a Sobol' plan needs 1 to {_SOBOL_MAX_DIMS // 2} inputs, got {dims}", element="inputs")
    per_base = dims + 2
    fits = 1 << int(math.log2(samples // per_base)) if samples >= per_base else 0
    if fits >= SMALLEST_BASE and smallest_sobol_base(dims, fits) is not None:
        return fits
    searched = max(fits, SMALLEST_BASE, 1 << max(0, int(math.log2(max(1, _CHECK_BUDGET // dims**2)))))
    needed = smallest_sobol_base(dims, searched)
    amount = f"{needed * per_base}" if needed else f"more than {searched * per_base}"
    inputs = "1 input" if dims == 1 else f"{dims} inputs"
    raise ParameterError(f"a Sobol' plan over {inputs} needs {amount} samples (N (d + 2) with N a power of two from "
                         f"{SMALLEST_BASE} at which no two dimensions of its Sobol' sequence move together; with fewer "
                         f"points some pairs are nearly collinear and the indices come out wrong), got {samples}",
                         element="samples")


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


__all__ = ["PLANS", "SMALLEST_BASE", "UnitDesign", "balanced_sobol_base", "correlate", "correlation_factor", "draw",
           "smallest_sobol_base", "sobol_base", "unit_design"]
