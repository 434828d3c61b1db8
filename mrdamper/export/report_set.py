"""The whole report set of one verification run, written as a set (the site included).

:func:`write_all` renders into a staging folder beside ``out`` and swaps it into place
(:func:`mrdamper.atomic.atomic_folder`): a run that fails half way leaves the previous
reports intact, never a mix. Nothing here evaluates the model; it reads the run.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import Any

from mrdamper import atomic
from mrdamper.export import render, traceability
from mrdamper.export.evidence import plot_series
from mrdamper.export.formats import write_diagrams
from mrdamper.export.html import render_html
from mrdamper.export.junit import render_junit
from mrdamper.export.site.build import SITE_FOLDER, write_site
from mrdamper.export.site.links import STUDY_PAGE
from mrdamper.sysml import criteria
from mrdamper.sysml.elements import Requirement
from mrdamper.verify.run import EVIDENCE_FOLDER, VerificationRun, evidence_nodes, evidence_path


@dataclass(frozen=True)
class ReportSet:
    """What :func:`write_all` wrote: the traceability data and the files, relative to ``out``."""

    data: dict
    files: list[str]


def thresholds_on(run: VerificationRun, node_id: str) -> list[tuple[str, float, str]]:
    """(series, value, label) for every requirement judged on an output that ``node_id`` reads
    off one of its series: the lines an evidence plot draws."""
    result = run.evaluation.nodes[node_id]
    lines: list[tuple[str, float, str]] = []
    for requirement in run.project.model.elements(Requirement):
        criterion = requirement.criterion
        if criterion is None or criterion.value.rpartition(".")[0] != node_id:
            continue
        series = result.measures.get(criterion.value.rpartition(".")[2])
        if series is None or series not in result.series:
            continue
        # the series is in the output's declared unit; a criterion in another unit is not drawn
        declared = run.project.model.element(criterion.value)
        if getattr(declared, "unit", None) != criterion.unit:
            continue
        for bound in criteria.thresholds(criterion):
            lines.append((series, bound, f"{requirement.id}: {criteria.describe(criterion, series)}"))
    return lines


MAIN_FILE = "traceability.json"  # what marks a folder as an earlier verification's reports
DIAGRAMS_FOLDER = "diagrams"
#: A verification's report folder: what :func:`write_all` writes at its top level (a test keeps it so).
REPORT_FOLDER = atomic.ReportFolder(MAIN_FILE, frozenset({
    MAIN_FILE, "traceability.md", "traceability.csv", "traceability.html", "junit.xml", DIAGRAMS_FOLDER,
    SITE_FOLDER, EVIDENCE_FOLDER}))
RENDER_FOLDER = "render"  # inside the run's cache folder: SVGs by renderer, format and DOT text


def write_all(run: VerificationRun, out: Path, baseline: dict[str, Any] | None = None) -> ReportSet:
    """Matrix (json, md, csv, html, junit), evidence plots, every diagram and the site, into ``out``
    (replaced whole); the site shows each requirement's change since ``baseline`` (a loaded
    traceability.json) when given."""
    with atomic.atomic_folder(out, REPORT_FOLDER) as staging:
        data = write_into(run, staging, baseline)
        files = sorted(str(p.relative_to(staging)) for p in staging.rglob("*") if p.is_file())
    return ReportSet(data, files)


def write_into(run: VerificationRun, staging: Path, baseline: dict[str, Any] | None = None, *,
               study: bool = False) -> dict:
    """The files of :func:`write_all` into ``staging``, a folder being written (another report
    set's, as the robustness study's, may hold them too: with ``study`` its page,
    ``site.links.STUDY_PAGE``, which the matrix and the site then link); the traceability data."""
    data = traceability.matrix(run.project.name, run.project.variant, run.verdicts)
    renders = None if run.cache_folder is None else run.cache_folder / RENDER_FOLDER
    with render.kept_in(renders):
        for node_id in evidence_nodes(run.evaluation):
            result = run.evaluation.nodes[node_id]
            plot_series(f"{node_id} ({run.project.variant})", result.series, staging / evidence_path(node_id),
                        thresholds=thresholds_on(run, node_id))
        atomic.write_text(staging / MAIN_FILE, traceability.render_json(data))
        atomic.write_text(staging / "traceability.md", traceability.render_markdown(data, run.project.coverage))
        atomic.write_text(staging / "traceability.csv", traceability.render_csv(data))
        diagrams = write_diagrams(run.project.model, staging / DIAGRAMS_FOLDER, verdicts=run.verdicts,
                                  evaluation=run.evaluation)
        links = sorted(str(p.relative_to(staging)) for p in diagrams)
        page = render_html(data, diagrams=links, site=f"{SITE_FOLDER}/index.html", coverage=run.project.coverage,
                           study=STUDY_PAGE if study else None)
        atomic.write_text(staging / "traceability.html", page)
        atomic.write_text(staging / "junit.xml", render_junit(data))
        write_site(run, data, staging, baseline, study=study)
    return data


def update_baseline(run: VerificationRun, data: dict) -> None:
    """Rewrite the project's committed ``reports/traceability.json`` and ``.md`` from ``data``."""
    reports = run.project.root / "reports"
    atomic.write_text(reports / "traceability.json", traceability.render_json(data))
    atomic.write_text(reports / "traceability.md", traceability.render_markdown(data, run.project.coverage))
