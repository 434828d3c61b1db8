"""The diagram pages: each SysML view inline as SVG, nodes linked, big views in parts."""

from __future__ import annotations

import os
from concurrent.futures import ThreadPoolExecutor
from html import escape
from pathlib import Path

from mrdamper.export import dot, render
from mrdamper.export.site import layout, links, markdown
from mrdamper.export.site.context import Site
from mrdamper.export.site.diagram_views import Part, site_views
from mrdamper.export.site.svg_links import linked_svg
from mrdamper.export.views import VIEWS, Results, View

Views = dict[str, tuple[View, list[Part]]]
MAX_RENDERERS = 4  # renderer processes at once


def _svgs(views: Views, diagrams: Path, renderer: render.Renderer | None) -> dict[tuple[str, str], bytes | None]:
    """The SVG of every part by (view, anchor): the file verify wrote for a whole view, the split
    parts rendered here (several renderer processes at once); None when there is no renderer."""
    found: dict[tuple[str, str], bytes | None] = {}
    pending: list[tuple[tuple[str, str], str]] = []
    for name, (_, parts) in views.items():
        for part in parts:
            if part.view is None:
                path = diagrams / f"{name}.svg"
                found[name, part.anchor] = path.read_bytes() if path.is_file() else None
            elif renderer is None:
                found[name, part.anchor] = None
            else:
                pending.append(((name, part.anchor), dot.render(part.view)))
    workers = max(1, min(MAX_RENDERERS, os.cpu_count() or 1))
    with ThreadPoolExecutor(max_workers=workers) as pool:
        outputs = pool.map(lambda text: render.render(text, "svg", using=renderer).output, [t for _, t in pending])
        found |= dict(zip((key for key, _ in pending), outputs, strict=True))
    return found


def _part_html(site: Site, part: Part, svg: bytes | None) -> str:
    if svg is None:
        return (f'<p class="muted">No SVG: neither Graphviz nor graphviz-pure is installed '
                f"({escape(render.INSTALL_HINT)}).</p>")
    return f'<div class="diagram">{linked_svg(svg, site.links.href, part.caption)}</div>'


def _about(view_name: str) -> str:
    """The first line of the view builder's docstring (its *emphasis* rendered)."""
    doc = (VIEWS[view_name].__doc__ or "").strip().splitlines()
    return markdown.inline(doc[0], lambda src: None) if doc else ""


def diagram_page(site: Site, view: View, parts: list[Part], svgs: dict[tuple[str, str], bytes | None],
                 renderer: render.Renderer | None) -> str:
    """One view: what it shows, then each of its parts as an inline SVG whose boxes link to their pages."""
    drawn = f"drawn by {renderer.name}" if renderer else "not drawn"
    toc = ""
    if len(parts) > 1:
        toc = ('<ul class="toc">' + "".join(f'<li><a href="#{escape(p.anchor)}">{escape(p.caption)}</a></li>'
                                             for p in parts) + "</ul>")
    sections = "".join(
        (f'<h2 id="{escape(p.anchor)}">{escape(p.caption)}</h2>' if len(parts) > 1 else "")
        + _part_html(site, p, svgs[view.name, p.anchor]) for p in parts)
    body = (f"<h1>{escape(view.title)}</h1><p class=\"lead\">{_about(view.name)}</p>"
            f'<p class="muted">{len(view.nodes)} elements, {drawn}; every box links to its page.</p>'
            f"{toc}{sections}")
    return site.page(view.title, body, links.DIAGRAMS, wide=True)


def diagram_pages(site: Site, diagrams: Path) -> dict[str, str]:
    """Every diagram page and the diagram index, by file name."""
    renderer = render.renderer()
    views = site_views(site.run.project.model, Results.of(site.run.verdicts, site.run.evaluation))
    svgs = _svgs(views, diagrams, renderer)
    pages = {links.diagram_page(name): diagram_page(site, view, parts, svgs, renderer)
             for name, (view, parts) in views.items()}
    rows = [[f'<a href="{links.diagram_page(name)}">{escape(view.title)}</a>', _about(name),
             f'<td class="num">{len(view.nodes)}</td>', f'<td class="num">{len(parts)}</td>']
            for name, (view, parts) in views.items()]
    body = "<h1>Diagrams</h1>" + layout.table(["view", "what it shows", "elements", "diagrams"], rows)
    pages[links.DIAGRAMS] = site.page("Diagrams", body, links.DIAGRAMS)
    return pages
