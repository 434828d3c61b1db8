"""One batch of samples evaluated in one process: the unit of work a Dask task carries.

A process (a Dask worker, or the command itself on ``--scheduler serial``) loads the project
once (:func:`prepared`), evaluates the nominal design once and keeps those results as the base
of every sample: a node whose inputs a sample does not change (the calibration, a case that
depends on no sampled value) is then not recomputed. The samples of a batch are evaluated
together (:meth:`~mrdamper.sysml.evaluator.Evaluator.evaluate_batch`): node by node, the
samples a node computes go to its block's batch function in one call, with the node's nominal
call as its reference (the simulations run in one compiled kernel call, the field solutions
start from the nominal design's, so a sample's values do not depend on its batch). They
read the base through a :class:`SampleCache` that keeps the batch's own results (their values:
the time histories are dropped as each node returns) only as long as the batch, so memory stays
flat however many samples a worker runs, and nothing of a sample is written to disk. Each
sample's verdicts come from one :func:`mrdamper.verify.verdicts.judge`, reduced to a status
code, the value and the margin of every requirement.
"""

from __future__ import annotations

import functools
import hashlib
import math
from collections.abc import Iterable
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from mrdamper.errors import ModelError
from mrdamper.robust.adapt import study_model
from mrdamper.sysml import criteria
from mrdamper.sysml.evaluator import Evaluation, Evaluator
from mrdamper.sysml.graph import SystemModel
from mrdamper.verify.project import Project, load_project
from mrdamper.verify.verdicts import Status, Verdict, judge

#: Status codes of the per-sample arrays, in the order of :class:`~mrdamper.verify.verdicts.Status`.
STATUS_CODES: tuple[Status, ...] = (Status.PASS, Status.FAIL, Status.ERROR, Status.NOT_VERIFIED)
_CODE = {status: code for code, status in enumerate(STATUS_CODES)}


Entry = tuple[dict[str, float], dict[str, Any], dict[str, str]]  # outputs, series, measures


class ResultStore:
    """An in-memory store of node results in the evaluator's cache protocol (``get``, ``put``)."""

    def __init__(self) -> None:
        self._entries: dict[str, Entry] = {}

    def get(self, key: str) -> Entry | None:
        """The entry of ``key``, or None."""
        return self._entries.get(key)

    def put(self, key: str, entry: Entry) -> None:
        """Keep ``entry`` under ``key``."""
        self._entries[key] = entry

    def __len__(self) -> int:
        return len(self._entries)


class SampleCache:
    """One batch's view of the nominal results: reads fall through to ``base``; what the batch's
    samples compute is kept here and dropped with it."""

    def __init__(self, base: ResultStore) -> None:
        self._base = base
        self._own: dict[str, Entry] = {}

    def get(self, key: str) -> Entry | None:
        """The batch's own entry of ``key``, else the nominal one, else None."""
        return self._own.get(key) or self._base.get(key)

    def put(self, key: str, entry: Entry) -> None:
        """Keep a result for the rest of this batch only."""
        self._own[key] = entry


@dataclass(frozen=True)
class Nominal:
    """A project loaded in this process with its nominal evaluation and evaluator cache."""

    project: Project
    evaluation: Evaluation
    verdicts: list[Verdict]
    cache: ResultStore

    @property
    def requirement_ids(self) -> list[str]:
        """The requirement ids in verdict order (sorted by id)."""
        return [v.id for v in self.verdicts]


@dataclass(frozen=True)
class Prepared:
    """What a process needs to evaluate samples of one study on one project and variant."""

    nominal: Nominal
    model: SystemModel  # the project's model adapted to the study (mrdamper.robust.adapt)
    paths: tuple[str, ...]
    held: tuple[str, ...]
    reference: Evaluation  # the adapted model's evaluation at the nominal values (batch functions start there)


@dataclass(frozen=True)
class BatchTask:
    """Samples ``start`` .. ``start + len(values) - 1`` of a study: ``values`` (n, d) are the
    inputs at ``paths`` in each value's model unit; the ``held`` usages keep their nominal
    outputs. ``root`` None is the built-in project of the process that runs the task."""

    root: str | None
    variant: str | None
    paths: tuple[str, ...]
    held: tuple[str, ...]
    values: np.ndarray
    start: int


@dataclass(frozen=True)
class BatchResult:
    """Per sample and requirement (columns in id order): status code, value and margin in the
    criterion's unit (NaN when there is none); the first message of each requirement that did not
    pass or fail (an ERROR or NOT-VERIFIED), with its sample index; per node whose batch function
    failed as a whole (its samples then ran one by one), the first sample it failed on and why
    (``NodeResult.batch_fallback``); and the first ERROR message of each requirement that had one
    (``errors``: a NOT-VERIFIED message in an earlier sample is no error)."""

    start: int
    statuses: np.ndarray  # int8 (n, r)
    values: np.ndarray  # float (n, r)
    margins: np.ndarray  # float (n, r)
    messages: dict[str, tuple[int, str]]
    fallbacks: dict[str, tuple[int, str]] = field(default_factory=dict)
    errors: dict[str, tuple[int, str]] = field(default_factory=dict)


@functools.lru_cache(maxsize=4)
def loaded(root: str | None, variant: str | None) -> Project:
    """The project loaded once per process (cached), not yet evaluated."""
    return load_project(Path(root) if root is not None else None, variant)


@functools.lru_cache(maxsize=4)
def nominal(root: str | None, variant: str | None) -> Nominal:
    """The project loaded and evaluated once per process (cached)."""
    project = loaded(root, variant)
    cache = ResultStore()
    evaluation = Evaluator(cache=cache).evaluate(project.model)  # type: ignore[arg-type]
    return Nominal(project, evaluation, judge(project.model, evaluation), cache)


@functools.lru_cache(maxsize=4)
def prepared(root: str | None, variant: str | None, paths: tuple[str, ...], held: tuple[str, ...] = ()) -> Prepared:
    """The nominal project and the model a study over ``paths`` holding ``held`` evaluates
    (cached per process)."""
    base = nominal(root, variant)
    model = study_model(base.project.model, base.evaluation, sampled=paths, held=held)
    reference = base.evaluation
    if model is not base.project.model:  # the adapted model's own nominal results, as the base of every sample
        evaluator = Evaluator(cache=base.cache)  # type: ignore[arg-type]
        reference = evaluator.evaluate(model, nominal_overrides(base, paths))
    return Prepared(base, model, paths, held, reference)


def nominal_overrides(base: Nominal, paths: Iterable[str]) -> dict[str, float]:
    """The nominal value of each path (the variant's, or what the model computes) in its unit."""
    found: dict[str, float] = {}
    for path in paths:
        record = base.evaluation.value(path)
        if record is None or isinstance(record.value, str) or record.value is None:
            raise ModelError("has no nominal number to sample around "
                             f"({record.message if record is not None else 'nothing sets it'})", element=path)
        found[path] = float(record.value)
    return found


def warm(root: str | None, variant: str | None, paths: tuple[str, ...], held: tuple[str, ...] = ()) -> str:
    """Prepare this process for a study (``Client.run`` calls it on every worker); returns the
    :func:`fingerprint` of its nominal results, so a caller can check that every worker gives the
    study what the caller itself does."""
    return fingerprint(prepared(root, variant, paths, held).nominal)


def fingerprint(base: Nominal) -> str:
    """A digest of the nominal verdicts: the requirement ids and every status, value and margin to
    the bit. Processes that give a study the same results give the same one; another mrdamper,
    other project files or other numerical libraries almost always give another."""
    digest = hashlib.sha256("\n".join(base.requirement_ids).encode())
    for column in verdict_row(base.verdicts):
        digest.update(column.tobytes())
    return digest.hexdigest()[:16]


def verdict_row(verdicts: list[Verdict], infinite: dict[str, tuple[float, float]] | None = None
                ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """One sample's verdicts (in requirement id order) as a row of each per-sample array: status
    codes, values and margins in the criteria's units (NaN where a verdict has none); ``infinite``
    gives the value and margin, +/-inf, of a verdict judged on an infinite value (which a verdict
    itself carries only in its message: :func:`infinite_values`)."""
    infinite = infinite or {}
    statuses = np.array([_CODE[v.status] for v in verdicts], dtype=np.int8)
    values = np.array([v.value if v.value is not None else infinite.get(v.id, (np.nan,))[0] for v in verdicts])
    margins = np.array([v.margin if v.margin is not None else infinite.get(v.id, (0.0, np.nan))[1]
                        for v in verdicts])
    return statuses, values, margins


def infinite_values(model: SystemModel, evaluation: Evaluation, verdicts: list[Verdict]
                    ) -> dict[str, tuple[float, float]]:
    """The requirements judged (PASS or FAIL) on a value of +/-inf (a response that never
    settles), each with that value and its margin, +/-inf, in the criterion's unit."""
    found = {}
    for verdict in verdicts:
        if verdict.value is not None or verdict.status not in (Status.PASS, Status.FAIL):
            continue
        requirement = model.element(verdict.id)
        criterion = getattr(requirement, "criterion", None)
        record = None if criterion is None else evaluation.value(criterion.value)
        if record is not None and isinstance(record.value, float) and math.isinf(record.value):
            value = math.copysign(math.inf, record.value)  # any unit's conversion keeps the sign
            found[verdict.id] = (value, criteria.margin(criterion, value)[0])
    return found


def evaluate_batch(task: BatchTask) -> BatchResult:
    """Evaluate every sample of a batch (the function a Dask task runs)."""
    ready = prepared(task.root, task.variant, task.paths, task.held)
    n, r = task.values.shape[0], len(ready.nominal.requirement_ids)
    statuses = np.empty((n, r), dtype=np.int8)
    values = np.full((n, r), np.nan)
    margins = np.full((n, r), np.nan)
    messages: dict[str, tuple[int, str]] = {}
    errors: dict[str, tuple[int, str]] = {}
    samples = [{p: float(v) for p, v in zip(task.paths, row, strict=True)} for row in task.values]
    evaluator = Evaluator(cache=SampleCache(ready.nominal.cache), keep_series=False)  # type: ignore[arg-type]
    evaluations = evaluator.evaluate_batch(ready.model, samples, reference=ready.reference)
    fallbacks: dict[str, tuple[int, str]] = {}
    for row, evaluation in enumerate(evaluations):
        for node, result in evaluation.nodes.items():
            if result.batch_fallback and node not in fallbacks:
                fallbacks[node] = (task.start + row, result.batch_fallback)
        verdicts = judge(ready.model, evaluation, chains=False)
        statuses[row], values[row], margins[row] = verdict_row(verdicts, infinite_values(ready.model, evaluation,
                                                                                          verdicts))
        for verdict in verdicts:
            if verdict.status in (Status.ERROR, Status.NOT_VERIFIED) and verdict.id not in messages:
                messages[verdict.id] = (task.start + row, verdict.message)
            if verdict.status is Status.ERROR and verdict.id not in errors:
                errors[verdict.id] = (task.start + row, verdict.message)
    return BatchResult(task.start, statuses, values, margins, messages, fallbacks, errors)


__all__ = ["STATUS_CODES", "BatchResult", "BatchTask", "Nominal", "Prepared", "ResultStore", "SampleCache",
           "evaluate_batch", "fingerprint", "infinite_values", "loaded", "nominal", "nominal_overrides", "prepared",
           "verdict_row", "warm"]
