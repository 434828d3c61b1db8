"""The look of the site: one inline style sheet, the page shell, badges, ids and tables.

Everything is inline (no CDN, no web font, no external script), so a page opens from a
zip or an artifact store as it does from disk. Ids never wrap (``white-space: nowrap``).
"""

from __future__ import annotations

from collections.abc import Iterable, Sequence
from html import escape

from mrdamper import __version__
from mrdamper.export.html import COLOURS
from mrdamper.export.site import links
from mrdamper.export.traceability import format_number

STYLE = """
:root{--ink:#1f2328;--muted:#59636e;--line:#d1d9e0;--soft:#f6f8fa;--link:#0b57d0}
*{box-sizing:border-box}
body{font:15px/1.5 system-ui,-apple-system,"Segoe UI",Roboto,sans-serif;color:var(--ink);margin:0;background:#fff}
header{background:#24292f;color:#fff;padding:10px 24px;display:flex;gap:24px;align-items:baseline;flex-wrap:wrap}
header .project{font-weight:600;font-size:16px;white-space:nowrap}
header nav a{color:#d0d7de;margin-right:18px;text-decoration:none;white-space:nowrap}
header nav a.here,header nav a:hover{color:#fff;text-decoration:underline}
main{padding:16px 24px 48px;max-width:1280px}
main.wide{max-width:none}
h1{font-size:24px;margin:8px 0 12px;font-weight:600}
h1 .id{font-size:21px}
h1 .badge{vertical-align:4px}
h2{font-size:18px;margin:28px 0 8px;padding-bottom:4px;border-bottom:1px solid var(--line);font-weight:600}
h3{font-size:16px;margin:20px 0 6px}
a{color:var(--link)}
p.lead{font-size:16px;margin:4px 0 16px;max-width:900px}
blockquote{margin:8px 0 16px;padding:8px 14px;border-left:4px solid var(--line);background:var(--soft);max-width:900px}
table{border-collapse:collapse;font-size:14px;margin:6px 0 12px}
th,td{border-bottom:1px solid var(--line);padding:5px 10px;text-align:left;vertical-align:top}
th{background:var(--soft);font-weight:600;white-space:nowrap}
table.facts th{width:11em;background:none;color:var(--muted);font-weight:500}
td.num{text-align:right;font-variant-numeric:tabular-nums;white-space:nowrap}
.id{white-space:nowrap;font-family:ui-monospace,SFMono-Regular,Menlo,Consolas,monospace;font-size:13px}
code,pre{font-family:ui-monospace,SFMono-Regular,Menlo,Consolas,monospace;font-size:13px}
pre{background:var(--soft);padding:8px 12px;overflow:auto}
pre.wrap{white-space:pre-wrap;overflow-wrap:anywhere}
.muted{color:var(--muted)}
.tree td.req{white-space:nowrap}
.tree td.name{min-width:14em}
.summary{display:flex;gap:10px;flex-wrap:wrap;margin:8px 0 16px}
.summary span{border:1px solid var(--line);border-radius:6px;padding:4px 10px;background:var(--soft)}
.relations{display:grid;grid-template-columns:repeat(auto-fill,minmax(300px,1fr));gap:0 24px}
.relations ul{padding-left:1.1em;margin:4px 0}
figure{margin:10px 0 20px}
figure img{max-width:100%;border:1px solid var(--line)}
figcaption{color:var(--muted);font-size:13px}
.diagram{overflow:auto;border:1px solid var(--line);background:#fff;margin:8px 0 24px;max-height:90vh}
.diagram svg{display:block}
.diagram a:hover polygon{stroke:#0b57d0;stroke-width:2}
.wide-table{overflow:auto;max-width:100%}
.toc{columns:3 18em;padding-left:1.1em}
.regression{color:#c62828;font-weight:600}
.short{color:#c62828}
input.filter{font:inherit;padding:4px 8px;width:22em;border:1px solid var(--line);border-radius:6px}
footer{color:var(--muted);font-size:13px;padding:0 24px 24px}
"""

NAV: tuple[tuple[str, str], ...] = (
    (links.INDEX, "Requirements"),
    (links.ELEMENTS, "Blocks and cases"),
    (links.DIAGRAMS, "Diagrams"),
    (links.COVERAGE, "Coverage"),
    (links.REPRODUCTION, "Reproduction"),
    (links.ROBUSTNESS, "Robustness"),
)


BADGE_STYLE = ("display:inline-block;color:#fff;font-weight:600;font-size:12px;line-height:18px;border-radius:10px;"
               "padding:0 8px;white-space:nowrap;text-align:center")


def badge(status: str) -> str:
    """A verdict badge in the colours of ``traceability.html`` (thesis figure 7.12), styled inline
    so that it looks the same in a notebook as on the site."""
    colour = COLOURS.get(status, "#57606a")
    return f'<span class="badge" style="{BADGE_STYLE};background:{colour}">{escape(status)}</span>'


def ident(node_id: str, href: str | None = None) -> str:
    """An id that never wraps, linked when it has a page."""
    text = escape(node_id)
    if href is None:
        return f'<span class="id">{text}</span>'
    return f'<a class="id" href="{escape(href)}">{text}</a>'


def quantity(value: object, unit: str) -> str:
    """A number with six significant digits and its unit, or a dash."""
    if value is None:
        return "—"
    if isinstance(value, str):
        return escape(value)
    return escape(f"{format_number(value)} {unit}".rstrip())


def percent(value: float | None) -> str:
    """A relative margin as a signed percentage, or nothing."""
    return "" if value is None else f"{100 * value:+.1f} %"


def table(headers: Sequence[str], rows: Iterable[Sequence[str]], css: str = "", table_id: str = "") -> str:
    """An HTML table; cells are HTML already (escape text before), a cell may bring its own ``<td>``."""
    head = "".join(f"<th>{escape(h)}</th>" for h in headers)
    body = "".join("<tr>" + "".join(_cell(c) for c in row) + "</tr>" for row in rows)
    attributes = (f' id="{table_id}"' if table_id else "") + (f' class="{css}"' if css else "")
    return f"<table{attributes}><thead><tr>{head}</tr></thead><tbody>{body}</tbody></table>"


def _cell(cell: str) -> str:
    if cell.startswith("<td"):
        return cell
    return f"<td>{cell}</td>"


def facts(rows: Iterable[tuple[str, str]]) -> str:
    """A two-column table of label and value (HTML), leaving out empty values."""
    body = "".join(f"<tr><th>{escape(k)}</th><td>{v}</td></tr>" for k, v in rows if v)
    return f'<table class="facts"><tbody>{body}</tbody></table>'


def bullet(items: Iterable[str], empty: str = "none") -> str:
    """A list of HTML items, or a muted ``empty`` text."""
    items = list(items)
    if not items:
        return f'<p class="muted">{escape(empty)}</p>'
    return "<ul>" + "".join(f"<li>{i}</li>" for i in items) + "</ul>"


def page(title: str, body: str, *, project: str, here: str, nav: Sequence[str], wide: bool = False,
         script: str = "") -> str:
    """A whole page: header with the project and the navigation (``nav``: the pages that exist), body, footer."""
    current = ' class="here"'
    menu = "".join(f'<a href="{href}"{current if href == here else ""}>{escape(label)}</a>'
                   for href, label in NAV if href in nav)
    tail = f"<script>{script}</script>" if script else ""
    opening = '<main class="wide">' if wide else "<main>"
    return ("<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">"
            "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">"
            f"<link rel=\"icon\" href=\"data:,\"><title>{escape(title)}</title><style>{STYLE}</style></head>\n"
            f"<body><header><span class=\"project\">{escape(project)}</span><nav>{menu}</nav></header>\n"
            f"{opening}{body}</main>\n"
            f"<footer>written by mrdamper {escape(__version__)} <code>mrdamper verify</code>; "
            f"every page works offline</footer>{tail}</body></html>\n")
