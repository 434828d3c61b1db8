"""Values of the model that a variant computes instead of stating (``generate:`` in variants/).

``optimized-geometry``: the saturation-aware optimizer's design
(:func:`mrdamper.solvers.optimization.optimized_geometry`, deterministic), never typed in;
docs/reproduction-design.md explains why it lies outside the thesis's search box. The search
takes seconds, so its result is kept in the evaluation cache folder, content-addressed by the
source of the solvers (any change of the optimizer or the physics it calls reruns it). The
variants themselves are data: ``variants/*.yaml``.
"""

from __future__ import annotations

import os
from pathlib import Path

from mrdamper.solvers import optimization, robust_design
from mrdamper.sysml.disk_cache import EvaluationCache, source_digest

from .structure import GEOMETRY_PATHS

CACHE_ENV = "MRDAMPER_CACHE_DIR"  # as for verification; else .mrdamper-cache beside model/

SOURCE = "computed by mrdamper.solvers.optimization.optimized_geometry (saturation-aware optimum)"


def _search() -> dict[str, float]:
    return optimization.optimized_geometry().design_lengths()


def _cached(name: str, compute) -> dict[str, float]:  # noqa: ANN001 - a () -> dict[str, float]
    folder = Path(os.environ.get(CACHE_ENV) or Path(__file__).resolve().parents[1] / ".mrdamper-cache")
    cache = EvaluationCache(folder)
    key = f"generator:{name}:" + source_digest([Path(optimization.__file__).resolve().parent])
    hit = cache.get(key)
    if hit is not None:
        return dict(hit[0])
    values = compute()
    cache.put(key, (values, {}, {}))
    return values


def optimized_geometry() -> dict[str, tuple[float, str, str]]:
    """{value path: (metres, "m", source)} of the optimized design variables and rod radius."""
    values = _cached("optimized-geometry", _search)
    return {GEOMETRY_PATHS[name]: (value, "m", SOURCE) for name, value in values.items()}


def _robust_search() -> dict[str, float]:
    return {path: value for path, (value, _, _) in robust_design.generated_geometry(GEOMETRY_PATHS).items()}


def robust_geometry() -> dict[str, tuple[float, str, str]]:
    """{value path: (metres, "m", source)} of the chance-constrained design
    (:func:`mrdamper.solvers.robust_design.robust_design`: every constraint kept with k-sigma
    margins under the default tolerances, checked by sampling)."""
    values = _cached("robust-geometry", _robust_search)
    return {path: (value, "m", robust_design.SOURCE) for path, value in values.items()}


GENERATORS = {"optimized-geometry": optimized_geometry, "robust-geometry": robust_geometry}
