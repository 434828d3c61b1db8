"""Writing the site: every page, the evidence plots and the reproduction figures, into ``site/``.

The site is written into the report folder ``mrdamper verify`` fills (beside ``evidence/``
and ``diagrams/``, whose files it reads) and holds copies of the images it shows, so the
``site/`` folder alone can be published as an artifact.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

from mrdamper import atomic
from mrdamper.export.site import links
from mrdamper.export.site.context import PAGES_ALWAYS, Site
from mrdamper.export.site.diagram_pages import diagram_pages
from mrdamper.export.site.element_pages import block_page, case_page, elements_page
from mrdamper.export.site.report_pages import (
    coverage_page,
    reproduction_page,
    reproduction_reports,
)
from mrdamper.export.site.requirement_pages import index_page, requirement_page
from mrdamper.verify.run import VerificationRun, evidence_nodes, evidence_path

SITE_FOLDER = "site"


def _element_pages(site: Site) -> dict[str, str]:
    pages: dict[str, str] = {}
    for rid in site.links.pages("requirement"):
        pages[site.links.page(rid)] = requirement_page(site, rid)  # type: ignore[index]
    for block_id in site.links.pages("block"):
        pages[site.links.page(block_id)] = block_page(site, block_id)  # type: ignore[index]
    for case_id in site.links.pages("usage") + site.links.pages("analysis"):
        pages[site.links.page(case_id)] = case_page(site, case_id)  # type: ignore[index]
    pages[links.ELEMENTS] = elements_page(site)
    return pages


def write_site(run: VerificationRun, data: dict[str, Any], out: Path,
               baseline: dict[str, Any] | None = None, *, study: bool = False) -> list[Path]:
    """Write the site of one run into ``out/site`` (``out`` holds ``evidence/`` and ``diagrams/``
    already, and with ``study`` a robustness study's page, which the navigation then links); the
    written files."""
    folder = out / SITE_FOLDER
    reports = reproduction_reports(run.project.root)
    site = Site(run, data, baseline, nav=PAGES_ALWAYS + ([links.REPRODUCTION] if reports else [])
                + ([links.ROBUSTNESS] if study else []))
    pages = {links.INDEX: index_page(site), links.COVERAGE: coverage_page(site)}
    pages |= _element_pages(site)
    pages |= diagram_pages(site, out / "diagrams")
    copies = {evidence_path(n): out / evidence_path(n) for n in evidence_nodes(run.evaluation)}
    if reports:
        pages[links.REPRODUCTION], figures = reproduction_page(site, reports)
        copies |= figures
    written = [atomic.write_text(folder / name, html) for name, html in sorted(pages.items())]
    written += [atomic.write_bytes(folder / name, source.read_bytes()) for name, source in sorted(copies.items())]
    return written
