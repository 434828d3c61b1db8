"""The coverage findings and the thesis reproduction reports, as pages of the site."""

from __future__ import annotations

from dataclasses import dataclass, field
from html import escape
from pathlib import Path, PurePosixPath

from mrdamper.export.site import layout, links, markdown
from mrdamper.export.site.context import Site
from mrdamper.sysml.rules import RULES

REPRODUCTION_GLOB = "reproduction-*.md"


def coverage_page(site: Site) -> str:
    """The coverage findings of the full rule set, grouped by rule with its rationale."""
    findings = site.run.project.coverage
    sections = []
    for rule_id in sorted({f.rule for f in findings}):
        rule = RULES.rule(rule_id)
        rows = [[site.ref(f.element) if f.element in site.run.project.model else layout.ident(f.element),
                 escape(f.message)] for f in findings if f.rule == rule_id]
        sections.append(f"<h2>{layout.ident(rule_id)} {escape(rule.name)}</h2>"
                        f'<p class="muted">{escape(rule.rationale)}</p>' + layout.table(["element", "finding"], rows))
    lead = ((f"{len(findings)} finding(s). They do not change a verdict; <code>mrdamper verify --strict</code> "
             "fails on them.") if findings
            else "No coverage finding: every leaf is verified, every block and case is used.")
    body = f"<h1>Coverage</h1><p class=\"lead\">{lead}</p>" + "".join(sections)
    return site.page("Coverage", body, links.COVERAGE)


def reproduction_reports(root: Path) -> list[Path]:
    """The project's ``docs/reproduction-*.md``, sorted (none for most projects)."""
    docs = root / "docs"
    return sorted(docs.glob(REPRODUCTION_GLOB)) if docs.is_dir() else []


@dataclass
class Figures:
    """The images the reproduction reports show, found beside them and copied into the site."""

    docs: Path
    copies: dict[str, Path] = field(default_factory=dict)  # site path -> source file

    def resolve(self, src: str) -> str | None:
        """The site path of an image the report references, or None when it is not a local file."""
        relative = PurePosixPath(src)
        if "://" in src or relative.is_absolute() or ".." in relative.parts:
            return None
        source = self.docs / relative
        if not source.is_file():
            return None
        target = f"{links.FIGURES}/{relative.as_posix()}"
        self.copies[target] = source
        return target


def reproduction_page(site: Site, reports: list[Path]) -> tuple[str, dict[str, Path]]:
    """The reproduction reports one after the other, and the images to copy (site path -> source)."""
    figures = Figures(reports[0].parent) if reports else Figures(Path())
    sections = []
    for report in reports:
        anchor = links.safe(report.stem)
        html = markdown.to_html(report.read_text(encoding="utf-8"), figures.resolve)
        sections.append(f'<section id="{anchor}">{html}</section>')
    toc = "".join(f'<li><a href="#{links.safe(r.stem)}">{escape(r.name)}</a></li>' for r in reports)
    body = ("<h1>Thesis reproduction</h1><p class=\"lead\">The thesis figure beside ours, with the deviation, as "
            f"<code>mrdamper reproduce</code> wrote them into <code>docs/</code>.</p><ul>{toc}</ul>"
            + "".join(sections))
    return site.page("Reproduction", body, links.REPRODUCTION), figures.copies
