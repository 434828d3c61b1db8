"""The index (the requirement tree) and one page per requirement."""

from __future__ import annotations

import math
from html import escape
from typing import Any

from mrdamper.export.site import layout, links, tree
from mrdamper.export.site.context import Site
from mrdamper.export.traceability import format_number
from mrdamper.verify.baseline import MARGIN_TOLERANCE
from mrdamper.verify.verdicts import Verdict

FILTER_SCRIPT = (
    "document.getElementById('filter').addEventListener('input',function(e){"
    "var q=e.target.value.toLowerCase();"
    "document.querySelectorAll('#tree tbody tr').forEach(function(r){"
    "r.hidden=q!==''&&r.textContent.toLowerCase().indexOf(q)<0;});});"
)


def _accepted(site: Site, verdict: Verdict) -> str:
    return tree.accepted(site.run.project.model, verdict)


def _margin(verdict: Verdict, text: str) -> str:
    """The margin text, in red when the requirement is not met by it."""
    if not text:
        return "—"
    return (f'<span class="short">{escape(text)}</span>' if verdict.margin is not None and verdict.margin < 0
            else escape(text))


def _baseline_change(site: Site, verdict: Verdict) -> str:
    """What changed since the baseline: a regression in red, a status or margin change, or nothing."""
    old = site.baseline_rows.get(verdict.id)
    if old is None:
        return "new since the baseline"
    if verdict.id in site.regressions:
        return f'<span class="regression">{escape(site.regressions[verdict.id].what)}</span>'
    if old["status"] != verdict.status.value:
        return escape(f"status {old['status']} -> {verdict.status.value}")
    m0, m1 = old.get("margin"), verdict.margin
    if m0 is not None and m1 is not None and not math.isclose(m0, m1, rel_tol=MARGIN_TOLERANCE, abs_tol=1e-12):
        return escape(f"margin {format_number(m0)} -> {format_number(m1)} {verdict.unit}".rstrip())
    return '<span class="muted">unchanged</span>'


def _tree_row(site: Site, row: tree.TreeRow) -> list[str]:
    verdict = site.verdicts[row.id]
    indent = f'<td class="req" style="padding-left:{0.6 + 1.6 * row.depth:.1f}em">'
    cells = [f"{indent}{site.ref(row.id)}</td>", escape(row.name), f'<td class="num">{escape(row.value) or "—"}</td>',
             f'<td class="id">{escape(row.accepted)}</td>', f'<td class="num">{_margin(verdict, row.margin)}</td>']
    if site.baseline is not None:
        cells.append(_baseline_change(site, verdict))
    return cells


def _summary(data: dict[str, Any]) -> str:
    s = data["summary"]
    chips = [(f"{s['total']} requirements", None), (f"{s['pass']}", "PASS"), (f"{s['fail']}", "FAIL"),
             (f"{s['error']}", "ERROR"), (f"{s['not_verified']}", "NOT-VERIFIED")]
    return '<div class="summary">' + "".join(
        f"<span>{layout.badge(status) + ' ' if status else ''}{escape(text)}</span>"
        for text, status in chips) + "</div>"


def _regressions(site: Site) -> str:
    if site.baseline is None:
        return ""
    if not site.regressions:
        return "<p>Compared with the baseline: no requirement got worse.</p>"
    items = [f"{site.ref(r.id)} {escape(r.what)}" for r in site.regressions.values()]
    return f'<p class="regression">Compared with the baseline, {len(items)} got worse:</p>' + layout.bullet(items)


def index_page(site: Site) -> str:
    """The requirement tree: every requirement under the ones it derives from, with verdict,
    value, accepted values and margin (and the change since the baseline when one was given)."""
    rows = [_tree_row(site, row) for row in tree.tree_rows(site.run.project.model, site.run.verdicts)]
    headers = ["requirement", "name", "value", "accepted", "margin"]
    if site.baseline is not None:
        headers.append("since the baseline")
    coverage = len(site.run.project.coverage)
    body = (f"<h1>Requirements</h1>{_summary(site.data)}{_regressions(site)}"
            f'<p class="muted">Every requirement under the ones it derives from. {coverage} coverage '
            f'finding(s) on the <a href="{links.COVERAGE}">coverage page</a>.</p>'
            '<p><input id="filter" class="filter" type="search" placeholder="filter by id, name or status"></p>'
            + layout.table(headers, rows, "tree", "tree"))
    return site.page("Requirements", body, links.INDEX, script=FILTER_SCRIPT)


def _facts(site: Site, verdict: Verdict) -> str:
    criterion = f"<code>{escape(verdict.criterion)}</code>" if verdict.criterion else escape(_accepted(site, verdict))
    rows = [("level", escape(verdict.level)), ("source", escape(verdict.source)),
            ("rationale", escape(verdict.rationale)), ("criterion", criterion),
            ("value", layout.quantity(verdict.value, verdict.unit) if verdict.value is not None else ""),
            ("accepted", escape(_accepted(site, verdict)) if verdict.criterion else ""),
            ("margin", _margin(verdict, tree.margin_text(verdict)) if verdict.margin is not None else ""),
            ("note", escape(verdict.message))]
    if site.baseline is not None:
        rows.append(("since the baseline", _baseline_change(site, verdict)))
    return layout.facts(rows)


def _relations(site: Site, verdict: Verdict) -> str:
    groups = [("Derived from", verdict.derived_from), ("Derived requirements", verdict.children),
              ("Satisfied by", verdict.satisfied_by), ("Verified by", verdict.verified_by)]
    cells = [f"<div><h3>{title}</h3>{layout.bullet(site.named_ref(i) for i in ids)}</div>" for title, ids in groups]
    return '<div class="relations">' + "".join(cells) + "</div>"


def evidence_figures(paths: list[str]) -> str:
    """The evidence plots (their threshold lines drawn in red), each with its case as caption."""
    if not paths:
        return '<p class="muted">no time history belongs to this verdict</p>'
    return "".join(f'<figure><img src="{escape(p)}" alt="evidence {escape(p)}">'
                   f"<figcaption>{escape(p.rsplit('/', 1)[-1].removesuffix('.png'))}</figcaption></figure>"
                   for p in paths)


def _dependencies(site: Site, verdict: Verdict) -> str:
    model = site.run.project.model
    value_path = model.criterion_value(verdict.id)
    if value_path is None:
        return ('<p class="muted">Judged by its derived requirements; each of their pages lists the '
                "values it depends on.</p>")
    upstream = sorted(v for v in model.upstream(value_path) | {value_path} if model.kind(v) == "value")
    rows = []
    for value in upstream:
        record = site.run.evaluation.value(value)
        shown = layout.quantity(record.value, record.unit) if record is not None else "—"
        producer = model.producer(value)
        origin = f"computed by {site.ref(producer)}" if producer else "model input"
        rows.append([layout.ident(value, site.links.href(value)), f'<td class="num">{shown}</td>', origin])
    hint = ("<p class=\"muted\">A change to any of these values can change this verdict "
            "(<code>mrdamper impact VALUE</code> lists every requirement a value reaches).</p>")
    return hint + layout.table(["value", "now", "from"], rows)


def _chain(verdict: Verdict) -> str:
    if not verdict.chain:
        return ""
    return '<h2>Computation</h2><pre class="wrap">' + escape("\n".join(verdict.chain)) + "</pre>"


def requirement_page(site: Site, rid: str) -> str:
    """One requirement: text, facts, relations, evidence, the values it depends on, the computation."""
    verdict = site.verdicts[rid]
    title = f"{rid} {site.name(rid)}" if site.name(rid) != rid else rid
    body = (f"<h1>{layout.badge(verdict.status.value)} {layout.ident(rid)} {escape(site.name(rid))}</h1>"
            f"<blockquote>{escape(verdict.text)}</blockquote>{_facts(site, verdict)}"
            f"<h2>Relations</h2>{_relations(site, verdict)}"
            f"<h2>Evidence</h2>{evidence_figures(verdict.evidence)}"
            f"<h2>Values it depends on</h2>{_dependencies(site, verdict)}{_chain(verdict)}")
    return site.page(title, body, links.INDEX)
