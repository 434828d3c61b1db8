"""One robustness study: load, draw the samples, evaluate them in batches, collect the arrays.

:func:`run_study` loads the project and the study, evaluates the nominal design (the centre of
every distribution that does not state its mean), draws the plan's points, maps them through
the copula and the marginals, cuts the samples into batches (:class:`~mrdamper.robust.batch.
BatchTask`), hands them to an executor (:mod:`mrdamper.robust.executors`) and joins the results
by sample index. :mod:`mrdamper.robust.summary` turns the arrays into the reports' plain data.
"""

from __future__ import annotations

import time
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from mrdamper.robust import sampling
from mrdamper.robust.batch import (
    BatchResult,
    BatchTask,
    Nominal,
    loaded,
    nominal,
    nominal_overrides,
)
from mrdamper.robust.distributions import Distribution
from mrdamper.robust.document import Study, load_study, study_path
from mrdamper.robust.executors import ClusterError, Progress, describe, run_batches
from mrdamper.robust.sampling import UnitDesign


@dataclass(frozen=True)
class StudyResult:
    """Every sample of a study and what each requirement did on it.

    ``inputs`` (n, d) in each value's model unit, columns in the study's input order;
    ``statuses`` (n, r) codes of :data:`mrdamper.robust.batch.STATUS_CODES`, ``values`` and
    ``margins`` (n, r) in each criterion's unit (NaN when there is none), columns in
    requirement id order; ``messages`` the first ERROR/NOT-VERIFIED message of a requirement;
    ``fallbacks`` per node whose batch function failed as a whole, the first sample and why (its
    samples ran one by one: the same verdicts, at the cost of the batching); ``errors`` the first
    ERROR message of each requirement that had one.
    """

    study: Study
    nominal: Nominal
    marginals: list[Distribution]
    nominal_inputs: dict[str, float]
    design: UnitDesign
    inputs: np.ndarray
    statuses: np.ndarray
    values: np.ndarray
    margins: np.ndarray
    messages: dict[str, tuple[int, str]]
    where: str
    seconds: float
    fallbacks: dict[str, tuple[int, str]] = field(default_factory=dict)
    errors: dict[str, tuple[int, str]] = field(default_factory=dict)

    @property
    def requirement_ids(self) -> list[str]:
        """The requirement ids of the nominal verdicts (the order of the columns of ``statuses``)."""
        return self.nominal.requirement_ids


def draw_inputs(study: Study, nominal_inputs: dict[str, float]) -> tuple[list[Distribution], UnitDesign, np.ndarray]:
    """The marginals (centred on the nominal values), the plan's unit design and the input sample."""
    marginals = study.marginals(nominal_inputs)
    plan = study.plan
    design = sampling.unit_design(plan.method, plan.samples, len(marginals), plan.seed)
    points = sampling.correlate(design.points, study.correlation, keep_strata=design.method == "latin-hypercube")
    return marginals, design, sampling.draw(points, marginals)


def batches(root: str | None, variant: str | None, study: Study, inputs: np.ndarray) -> list[BatchTask]:
    """The input sample cut into tasks of ``study.plan.batch`` rows."""
    size = study.plan.batch
    return [BatchTask(root, variant, study.paths, study.held, inputs[start:start + size], start)
            for start in range(0, inputs.shape[0], size)]


def _first(found: list[dict[str, tuple[int, str]]]) -> dict[str, tuple[int, str]]:
    """Per key, the (sample, text) of the smallest sample index."""
    first: dict[str, tuple[int, str]] = {}
    for entries in found:
        for key, (index, text) in entries.items():
            if key not in first or index < first[key][0]:
                first[key] = (index, text)
    return first


def join(results: list[BatchResult], samples: int, requirements: int
         ) -> tuple[np.ndarray, np.ndarray, np.ndarray, dict[str, tuple[int, str]]]:
    """The batches' arrays in sample order and the first message of each requirement;
    ClusterError unless every sample is there once."""
    starts = [r.start for r in results]
    sizes = [r.statuses.shape[0] for r in results]
    expected = list(np.cumsum([0, *sizes[:-1]]))
    if starts != expected or sum(sizes) != samples or any(r.statuses.shape[1] != requirements for r in results):
        raise ClusterError(f"the batches do not cover the {samples} samples exactly once")
    messages = _first([r.messages for r in results])
    return (np.concatenate([r.statuses for r in results]), np.concatenate([r.values for r in results]),
            np.concatenate([r.margins for r in results]), messages)


def run_study(root: Path | None = None, variant: str | None = None, *, study_file: Path | None = None,
              samples: int | None = None, seed: int | None = None, method: str | None = None,
              scheduler: str | None = None,
              workers: int | None = None, progress: Progress | None = None) -> StudyResult:
    """Run a study (default ``<project>/robustness/default.yaml``) with the plan's sample count,
    seed and method unless given; ``scheduler`` is ``"serial"`` (in this process, whose allocator then
    keeps freed memory for reuse: :func:`~mrdamper.robust.allocator.keep_freed_memory`), None (a
    local Dask cluster of ``workers`` processes) or the address of a Dask scheduler."""
    started = time.perf_counter()
    key = None if root is None else str(Path(root).resolve())
    project = loaded(key, variant)  # the study is checked before the model is evaluated
    study = load_study(study_file or study_path(project.root), project.model).with_plan(samples=samples, seed=seed,
                                                                                        method=method)
    base = nominal(key, variant)
    centre = nominal_overrides(base, study.paths)
    marginals, design, inputs = draw_inputs(study, centre)
    tasks = batches(key, variant, study, inputs)
    results = run_batches(tasks, scheduler=scheduler, workers=workers, progress=progress)
    statuses, values, margins, messages = join(results, inputs.shape[0], len(base.requirement_ids))
    return StudyResult(study, base, marginals, centre, design, inputs, statuses, values, margins, messages,
                       describe(scheduler, workers), time.perf_counter() - started,
                       _first([r.fallbacks for r in results]), _first([r.errors for r in results]))


__all__ = ["StudyResult", "batches", "draw_inputs", "join", "run_study"]
