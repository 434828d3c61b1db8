"""One self-contained HTML page of the traceability matrix.

The requirement tree (derivation), status colours as in thesis figure 7.12 (green
satisfied, red violated; orange for a solver error, grey not verified), value,
threshold, margin, satisfied-by, verified-by, links to evidence plots and diagrams.
"""

from __future__ import annotations

from collections.abc import Sequence
from html import escape
from typing import Any

from mrdamper.export.site.tree import walk
from mrdamper.export.traceability import coverage_lines, criterion_label
from mrdamper.export.traceability import format_number as _num
from mrdamper.sysml.rules import Finding

COLOURS = {"PASS": "#2e7d32", "FAIL": "#c62828", "ERROR": "#ef6c00", "NOT-VERIFIED": "#757575"}

_STYLE = """
body{font-family:system-ui,sans-serif;margin:2em;color:#222}
table{border-collapse:collapse;width:100%;font-size:0.9em}
th,td{border:1px solid #ccc;padding:4px 6px;text-align:left;vertical-align:top}
th{background:#f0f0f0}
.status{color:#fff;font-weight:bold;border-radius:3px;padding:1px 5px;white-space:nowrap}
ul.tree{list-style:none;padding-left:1.2em} ul.tree li{margin:2px 0}
.num{text-align:right;font-variant-numeric:tabular-nums}
.id{white-space:nowrap}
"""


def _status(status: str) -> str:
    return f'<span class="status" style="background:{COLOURS[status]}">{escape(status)}</span>'


def _tree(rows: dict[str, dict[str, Any]]) -> str:
    """The derivation tree as nested lists (a requirement with two parents under both)."""
    out: list[str] = []
    depth = -1
    for level, rid in walk({r: row["children"] for r, row in rows.items()}):  # level grows by one at most
        out.append('<ul class="tree">' if level > depth else "</li>" + "</ul></li>" * (depth - level))
        row = rows[rid]
        name = f'<b>{escape(row["name"])}</b>: ' if row["name"] else ""
        out.append(f'<li>{_status(row["status"])} <a class="id" href="#{escape(rid)}">{escape(rid)}</a> '
                   f'{name}{escape(row["text"])}')
        depth = level
    if depth >= 0:
        out.append("</li>" + "</ul></li>" * depth + "</ul>")
    return "".join(out)


def render_html(data: dict[str, Any], diagrams: list[str] | None = None, site: str | None = None,
                coverage: Sequence[Finding] = (), study: str | None = None) -> str:
    """The page; ``diagrams`` are relative links to rendered views, ``site`` to the site's index,
    ``coverage`` the findings of the full rule set (listed after the matrix), ``study`` to the
    robustness study of the same design."""
    rows = {r["id"]: r for r in data["requirements"]}
    s = data["summary"]
    title = f"Traceability: {data['project']} ({data['variant']})"
    body = [
        f"<h1>{escape(title)}</h1>",
        (f"<p>{s['total']} requirements: {s['pass']} pass, {s['fail']} fail, {s['error']} error, "
         f"{s['not_verified']} not verified.</p>"),
        (f'<p>Browse the <a href="{escape(site)}">traceability site</a>: a page per requirement, block and '
         "case, and every diagram with linked boxes.</p>") if site else "",
        *([f'<p>The <a href="{escape(study)}">robustness study</a> of this design: the probability that each '
           "requirement holds under its tolerances.</p>"] if study else []),
        "<h2>Requirement tree</h2>", _tree(rows),
        "<h2>Matrix</h2>",
        ("<table><tr><th>id</th><th>name</th><th>level</th><th>status</th><th>value</th><th>criterion</th>"
         "<th>margin</th><th>satisfied by</th><th>verified by</th><th>evidence</th></tr>"),
    ]
    for r in data["requirements"]:
        evidence = " ".join(f'<a href="{escape(e)}">{escape(e.rsplit("/", 1)[-1])}</a>' for e in r["evidence"])
        value = _num(r["value"]) + (f" {escape(r['unit'])}" if r["value"] is not None and r["unit"] else "")
        body.append(
            f'<tr id="{escape(r["id"])}"><td class="id">{escape(r["id"])}</td><td>{escape(r["name"])}</td>'
            f'<td>{escape(r["level"])}</td><td>{_status(r["status"])}</td><td class="num">{value}</td>'
            f'<td>{escape(criterion_label(r))}<br><small>{escape(r["text"])}</small>'
            f'{"<br><small><em>" + escape(r["message"]) + "</em></small>" if r["message"] else ""}</td>'
            f'<td class="num">{_num(r["margin"])}</td><td>{escape(", ".join(r["satisfied_by"]))}</td>'
            f'<td>{escape(", ".join(r["verified_by"]))}</td><td>{evidence}</td></tr>'
        )
    body.append("</table>")
    body.append("<h2>Coverage findings</h2><ul>")
    body += [f"<li>{escape(line)}</li>" for line in coverage_lines(coverage)]
    body.append("</ul>")
    if diagrams:
        body.append("<h2>Diagrams</h2><ul>")
        body += [f'<li><a href="{escape(d)}">{escape(d)}</a></li>' for d in diagrams]
        body.append("</ul>")
    return ("<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">"
            f"<title>{escape(title)}</title><style>{_STYLE}</style></head><body>\n"
            + "\n".join(body) + "\n</body></html>\n")
