"""One verification run: load, evaluate, judge. Shared by the CLI commands."""

from __future__ import annotations

import time
from dataclasses import dataclass
from pathlib import Path

import mrdamper
from mrdamper.progress import Progress
from mrdamper.sysml.disk_cache import EvaluationCache, project_cache_folder, source_digest
from mrdamper.sysml.evaluator import Evaluation, Evaluator
from mrdamper.verify.project import Project, load_project
from mrdamper.verify.verdicts import Status, Verdict, judge


# One cache per folder and process: a node with the same function and inputs (a simulation
# that does not depend on the design variant, say) is computed once however many runs ask for it.
_CACHES: dict[Path, EvaluationCache] = {}


@dataclass
class VerificationRun:
    """One verification: the project, its evaluation, the verdicts and the wall time in s."""
    project: Project
    evaluation: Evaluation
    verdicts: list[Verdict]
    seconds: float
    cache_folder: Path | None = None  # where results are kept (None: --no-cache); reports keep renders there

    @property
    def passed(self) -> bool:
        """True when every requirement passes."""
        return all(v.status is Status.PASS for v in self.verdicts)


EVIDENCE_FOLDER = "evidence"


def evidence_path(node_id: str) -> str:
    """Where the reports keep the plot of a case's time histories (relative to the report folder)."""
    return f"{EVIDENCE_FOLDER}/{node_id}.png"


def evidence_nodes(evaluation: Evaluation) -> list[str]:
    """The cases that returned time histories worth a plot (``t`` and at least one series)."""
    return sorted(n for n, r in evaluation.nodes.items() if "t" in r.series and len(r.series) > 1)


def attach_evidence(project: Project, evaluation: Evaluation, verdicts: list[Verdict]) -> None:
    """Each verdict gets the plots of its verifying cases and of every case upstream of its value."""
    plotted = set(evidence_nodes(evaluation))
    model = project.model
    for verdict in verdicts:
        value = model.criterion_value(verdict.id)
        producers = set(verdict.verified_by) | (model.upstream(value) if value else set())
        verdict.evidence = sorted(evidence_path(p) for p in producers & plotted)


def evaluation_cache(root: Path, cache: bool | Path) -> EvaluationCache:
    """The cache a run uses: ``True`` the project's folder
    (:func:`~mrdamper.sysml.disk_cache.project_cache_folder`), a path that folder, ``False`` a fresh
    in-memory cache (every node is computed). One per folder and process, so runs in one process
    share results in memory too."""
    if cache is False:
        return EvaluationCache()
    folder = (project_cache_folder(root) if cache is True else Path(cache)).resolve()
    if folder not in _CACHES:
        _CACHES[folder] = EvaluationCache(folder)
    return _CACHES[folder]


def code_version(root: Path) -> str:
    """The digest of the code a project's results depend on: the whole mrdamper package and
    the project's ``model/`` folder (see :func:`~mrdamper.sysml.disk_cache.source_digest`).
    The whole package, not only the modules a constraint reaches: an import graph would
    miss a lazy import, and a needless recomputation is cheap beside a stale result."""
    return source_digest([Path(mrdamper.__file__).resolve().parent, Path(root) / "model"])


def verify(root: Path | None = None, variant: str | None = None, *, full_rules: bool = False,
           overrides: dict[str, float | str] | None = None, cache: bool | Path = True,
           progress: bool = False) -> VerificationRun:
    """Load the project, evaluate every constraint and analysis, judge every requirement and
    attach to each verdict the evidence plots the reports will hold.

    ``cache``: reuse results stored in the project's cache folder (``True``, the default),
    in another folder (a path), or compute every node afresh (``False``: ``--no-cache``).
    ``progress``: on a terminal, name the node being evaluated once the run takes longer
    than a second (on stderr; the CLI turns it off for ``--json``).
    """
    started = time.perf_counter()
    project = load_project(root, variant, full_rules=full_rules)
    store = evaluation_cache(project.root, cache)
    with Progress("evaluating", enabled=None if progress else False) as shown:
        evaluator = Evaluator(code_version(project.root), cache=store, progress=shown)
        evaluation = evaluator.evaluate(project.model, overrides)
    store.prune()
    return judged_run(project, evaluation, time.perf_counter() - started, store.folder)


def judged_run(project: Project, evaluation: Evaluation, seconds: float, folder: Path | None = None
               ) -> VerificationRun:
    """The verification of ``evaluation`` (made by :func:`verify`, or elsewhere: the robustness
    study's nominal one), its verdicts judged with the requirements' places and their evidence
    plots attached; ``seconds`` its wall time, ``folder`` its cache folder (None: none)."""
    verdicts = judge(project.model, evaluation, project.where)
    attach_evidence(project, evaluation, verdicts)
    return VerificationRun(project, evaluation, verdicts, seconds, folder)
