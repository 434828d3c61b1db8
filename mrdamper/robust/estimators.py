"""Estimators of a robustness study: P(PASS) with its Wilson interval, quantiles, histograms
and the input that drives a requirement (Sobol' indices or rank correlation).

- Wilson score interval (Wilson 1927; Newcombe 1998, method 3): for k passes in n independent
  samples, p = k/n and z the normal quantile of the confidence level,
  centre = (p + z^2/2n) / (1 + z^2/n), half = z / (1 + z^2/n) sqrt(p (1 - p)/n + z^2/4n^2).
  Unlike the normal (Wald) interval it stays inside [0, 1] and is not empty at k = 0 or k = n.
- Sobol' first-order S1 and total ST indices by SALib (``SALib.analyze.sobol``: Saltelli 2010
  for S1, Jansen 1999 for ST, bootstrap confidence intervals) on a ``sobol`` plan.
- Spearman rank correlation of each input with the output on the other plans: it measures a
  monotone influence and says nothing of interactions. Whether the strongest of them is more
  than chance is one permutation test of the largest |rho| over all the inputs (the maximum
  statistic of Westfall and Young 1993): reorder the output at random, which leaves it tied to
  no input, and count how often the largest |rho| of a reordering reaches the data's. It
  assumes nothing of the distributions, holds with ties and at any sample count, and the
  choice of the strongest among d inputs is inside the test, not a multiple comparison.
"""

from __future__ import annotations

import importlib
import math
from collections.abc import Sequence
from types import ModuleType

import numpy as np
from scipy import stats

from mrdamper.errors import ParameterError, UsageError
from mrdamper.solvers.checks import count, in_range

#: Two-sided 95 % normal quantile, Phi^-1(0.975).
Z95 = float(stats.norm.ppf(0.975))
QUANTILES: tuple[float, ...] = (0.05, 0.5, 0.95)
#: Random reorderings of the output in the permutation test of the strongest rank correlation.
PERMUTATIONS = 999
_PERMUTATION_CHUNK = 64  # reorderings at a time (memory: chunk x samples floats)


def salib(module: str) -> ModuleType:
    """``SALib.<module>`` (the robust extra), or a UsageError that says how to install it."""
    try:
        return importlib.import_module(f"SALib.{module}")
    except ImportError:
        raise UsageError("a sobol plan needs SALib, which the robust extra installs: "
                         "pip install 'mrdamper[robust]' (in a checkout: pip install -e '.[robust]')") from None


def wilson_interval(passes: int, samples: int, z: float = Z95) -> tuple[float, float]:
    """Wilson score interval (lower, upper) of a proportion: ``passes`` of ``samples``."""
    k, n = count("passes", passes), count("samples", samples)
    if n == 0 or k > n:
        raise ParameterError(f"needs 0 <= passes <= samples and samples > 0, got {k} of {n}", element="samples")
    p = k / n
    denominator = 1.0 + z * z / n
    centre = (p + z * z / (2 * n)) / denominator
    half = z / denominator * math.sqrt(p * (1.0 - p) / n + z * z / (4 * n * n))
    lower, upper = max(0.0, centre - half), min(1.0, centre + half)
    return (0.0 if k == 0 else lower), (1.0 if k == n else upper)


def samples_to_show(target: float, z: float = Z95) -> int:
    """The fewest samples whose Wilson lower bound can reach ``target`` in (0, 1): all of them
    passing, n / (n + z^2) >= target, so n >= z^2 target / (1 - target) (381 for 0.99)."""
    if not 0.0 < target < 1.0:
        raise ParameterError(f"must lie in (0, 1), got {target!r}", element="target")
    n = max(1, math.ceil(z * z * target / (1.0 - target)))
    while n > 1 and wilson_interval(n - 1, n - 1, z)[0] >= target:  # the rounding of the bound itself
        n -= 1
    while wilson_interval(n, n, z)[0] < target:
        n += 1
    return n


def quantiles(values: np.ndarray, levels: Sequence[float] = QUANTILES) -> dict[str, float] | None:
    """Quantiles ``p05``, ``p50``, ... of the values that are numbers (NaN, a sample without a
    value, left out; None when there is none), by ``numpy.quantile``'s linear interpolation
    (Hyndman and Fan's type 7). A value of +/-inf (a response that never settles) takes its
    place at its end of the order: a quantile that reaches it is +/-inf (numpy would give NaN),
    and one between a -inf and a +inf is the nearer of the two."""
    data = np.asarray(values, float)
    data = data[~np.isnan(data)]
    if data.size == 0:
        return None
    q = np.array([in_range("level", q, 0.0, 1.0) for q in levels])
    if np.all(np.isfinite(data)):
        found = np.quantile(data, q)  # on the data as given: numpy's order of -0.0 and 0.0
    else:
        data = np.sort(data)
        position = (data.size - 1) * q
        below = np.floor(position).astype(int)
        weight = position - below
        a, b = data[below], data[np.minimum(below + 1, data.size - 1)]
        # an infinite neighbour with weight wins; between -inf and +inf, the nearer (+inf at halfway)
        found = np.where((weight == 0.0) | (np.isinf(a) & (np.isfinite(b) | (weight < 0.5))), a, b)
        both = np.isfinite(a) & np.isfinite(b)
        found[both] = _lerp(a[both], b[both], weight[both])
    return {f"p{round(100 * level):02d}": float(v) for level, v in zip(levels, found, strict=True)}


def _lerp(a: np.ndarray, b: np.ndarray, t: np.ndarray) -> np.ndarray:
    """``a + (b - a) t`` as ``numpy.quantile`` computes it (from ``b`` for t >= 0.5), so that the
    quantiles of finite neighbours are numpy's to the bit."""
    diff = b - a
    out = a + diff * t
    np.subtract(b, diff * (1.0 - t), out=out, where=t >= 0.5)
    return out


def histogram(values: np.ndarray, bins: int = 30) -> dict[str, list[float]] | None:
    """Bin ``edges`` and ``counts`` of the finite values (None when there is none)."""
    finite = np.asarray(values, float)
    finite = finite[np.isfinite(finite)]
    if finite.size == 0:
        return None
    lo, hi = float(finite.min()), float(finite.max())
    if lo == hi:
        pad = abs(lo) * 1e-9 or 1e-12
        lo, hi = lo - pad, hi + pad
    counts, edges = np.histogram(finite, bins=count("bins", bins), range=(lo, hi))
    return {"edges": [float(e) for e in edges], "counts": [int(c) for c in counts]}


def varies(output: np.ndarray) -> bool:
    """Whether an output takes more than one value, so that a sensitivity exists (NaN left out;
    +/-inf are values: +inf and -inf differ, an output all at +inf does not vary)."""
    values = np.asarray(output, float).ravel()
    values = values[~np.isnan(values)]
    return bool(values.size > 1 and np.any(values != values[0]))  # compared, not subtracted: no inf - inf


def rank_correlations(inputs: np.ndarray, output: np.ndarray) -> list[float]:
    """Spearman's rho of each input column with the output (no NaN: +/-inf rank at their end, ties
    share their average rank; at least 3 rows; 0 for a column or an output that does not vary): the
    product of their centred, scaled average ranks."""
    if inputs.shape[0] != output.shape[0] or output.shape[0] < 3:
        raise ParameterError("needs one output per sample and at least 3 samples", element="output")
    return [float(rho) for rho in _output_ranks(output) @ _centred_ranks(np.asarray(inputs, float))]


def strongest_rank_correlation_p(inputs: np.ndarray, output: np.ndarray, seed: int,
                                 permutations: int = PERMUTATIONS) -> float:
    """The permutation p-value of the largest |Spearman rho| of any input column with the output,
    against "the output depends on no input": (1 + the reorderings whose largest |rho| reaches the
    data's) / (1 + ``permutations``), the output reordered at random (generator seeded with
    ``seed``, so every scheduler gets the same p). 1 when the output does not vary."""
    if inputs.shape[0] != output.shape[0] or output.shape[0] < 3:
        raise ParameterError("needs one output per sample and at least 3 samples", element="output")
    permutations = count("permutations", permutations)
    if permutations < 1:
        raise ParameterError("needs at least one reordering", element="permutations")
    if not varies(output):
        return 1.0
    ranks = _centred_ranks(np.asarray(inputs, float))
    target = _output_ranks(output)
    observed = float(np.max(np.abs(target @ ranks)))
    rng = np.random.default_rng(seed)
    reached = 0
    for start in range(0, permutations, _PERMUTATION_CHUNK):
        size = min(_PERMUTATION_CHUNK, permutations - start)
        shuffled = target[rng.permuted(np.tile(np.arange(target.size), (size, 1)), axis=1)]
        reached += int(np.count_nonzero(np.max(np.abs(shuffled @ ranks), axis=1) >= observed * (1.0 - 1e-12)))
    return (1 + reached) / (1 + permutations)


def _output_ranks(output: np.ndarray) -> np.ndarray:
    return _centred_ranks(np.asarray(output, float)[:, None])[:, 0]


def _centred_ranks(columns: np.ndarray) -> np.ndarray:
    """Each column's average ranks, centred and scaled to unit length (a constant column is 0),
    so that the product of two such columns is their Spearman rho."""
    ranks = stats.rankdata(columns, axis=0)
    ranks -= ranks.mean(axis=0)
    length = np.sqrt(np.sum(ranks * ranks, axis=0))
    return np.divide(ranks, length, out=np.zeros_like(ranks), where=length > 0.0)


def sobol_indices(output: np.ndarray, dims: int, seed: int) -> dict[str, list[float]]:
    """First-order and total Sobol' indices (``S1``, ``ST``) with their 95 % bootstrap half-widths
    (``S1_conf``, ``ST_conf``) of an output over a Saltelli design of ``dims`` inputs, rows in the
    order of :func:`mrdamper.robust.sampling.unit_design`. The bootstrap is seeded with ``seed``
    (0 included: SALib seeds only a truthy ``seed`` and takes NumPy's global state otherwise, so it
    is given a generator, which for a non-zero seed draws what the integer would)."""
    sobol = salib("analyze.sobol")  # optional extra, heavy import
    if output.shape[0] % (dims + 2) != 0:
        raise ParameterError(f"needs N ({dims} + 2) outputs, got {output.shape[0]}", element="output")
    problem = {"num_vars": dims, "names": [f"x{i}" for i in range(dims)], "bounds": [[0.0, 1.0]] * dims}
    found = sobol.analyze(problem, np.asarray(output, float), calc_second_order=False, num_resamples=200,
                          conf_level=0.95, print_to_console=False,
                          seed=np.random.default_rng(seed))
    return {key: [float(v) for v in found[key]] for key in ("S1", "S1_conf", "ST", "ST_conf")}


__all__ = ["PERMUTATIONS", "QUANTILES", "Z95", "histogram", "quantiles", "rank_correlations", "salib",
           "samples_to_show", "sobol_indices", "strongest_rank_correlation_p", "varies", "wilson_interval"]
