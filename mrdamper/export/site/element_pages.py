"""One page per block and per constraint usage or analysis case, and the list of them."""

from __future__ import annotations

from collections.abc import Mapping
from html import escape


from mrdamper.export.site import layout, links
from mrdamper.export.site.context import Site
from mrdamper.export.site.requirement_pages import evidence_figures
from mrdamper.export.views import composition_parent
from mrdamper.sysml.elements import Block, ConstraintBlock, ConstraintUsage, Element
from mrdamper.verify.run import evidence_nodes, evidence_path


def _value_cell(value: float | str | Mapping[str, float | str], unit: str | None) -> str:
    """A number right-aligned with its unit; a block parameter's values (a road) as a list."""
    if isinstance(value, Mapping):
        return escape(", ".join(f"{k}={layout.quantity(v, '')}" for k, v in value.items()))
    return f'<td class="num">{layout.quantity(value, unit or "")}</td>'



def _anchored(node_id: str, cells: list[str]) -> list[str]:
    """A row whose first cell carries the anchor that :meth:`Links.href` points at."""
    return [f'<td id="{links.anchor(node_id)}">{cells[0]}</td>', *cells[1:]]


def _requirements_of(site: Site, node_id: str, relation: str) -> list[str]:
    return sorted(rid for rid, v in site.verdicts.items() if node_id in getattr(v, relation))


def _affected(site: Site, node_id: str) -> str:
    """The requirements depending on the element, linked with their verdicts."""
    affected = site.run.project.model.requirements_depending_on(node_id)
    return (f"<h2>Requirements depending on it</h2><p class=\"muted\">{len(affected)} requirement(s); "
            f"<code>mrdamper impact {escape(node_id)}</code> prints the same list.</p>"
            + layout.bullet(site.named_ref(r) for r in affected))


def _block_values(site: Site, block: Block) -> str:
    rows = []
    for value in block.values:
        vid = f"{block.id}.{value.name}"
        record = site.run.evaluation.value(vid)
        shown = (layout.quantity(record.value, record.unit) if record is not None
                 else layout.quantity(value.default, value.unit))
        bounds = f"[{value.bounds[0]:g}, {value.bounds[1]:g}]" if value.bounds else ""
        rows.append(_anchored(vid, [layout.ident(value.name), f'<td class="num">{shown}</td>',
                                    escape(f"{value.domain} {bounds}".strip()), escape(value.source or value.doc)]))
    return layout.table(["value", "now", "domain", "source"], rows) if rows else '<p class="muted">no values</p>'


def _block_ports(block: Block) -> str:
    rows = [_anchored(f"{block.id}.{p.name}", [layout.ident(p.name), escape(p.direction), escape(p.quantity),
                                               escape(p.unit)]) for p in block.ports]
    return layout.table(["port", "direction", "quantity", "unit"], rows) if rows else '<p class="muted">no ports</p>'


def block_page(site: Site, block_id: str) -> str:
    """A block: where it sits, its parts, values (now), ports and the requirements it serves."""
    block: Block = site.run.project.model.element(block_id)  # type: ignore[assignment]
    owner = composition_parent(site.run.project.model).get(block_id)
    parts = [f"{escape(p.name)}: {site.ref(p.type)}" for p in block.parts]
    body = (f"<h1>{layout.ident(block_id)}</h1><p class=\"lead\">block <strong>{escape(block.label)}</strong>"
            + (f": {escape(block.doc)}" if block.doc else "") + "</p>"
            + layout.facts([("part of", site.ref(owner) if owner else ""),
                            ("parts", ", ".join(parts))])
            + f"<h2>Values</h2>{_block_values(site, block)}<h2>Ports</h2>{_block_ports(block)}"
            + "<h2>Satisfies</h2>"
            + layout.bullet(site.named_ref(r) for r in _requirements_of(site, block_id, "satisfied_by"))
            + _affected(site, block_id))
    return site.page(block_id, body, links.ELEMENTS)


def _inputs(site: Site, case_id: str) -> str:
    result = site.run.evaluation.nodes.get(case_id)
    if result is None:
        return '<p class="muted">not evaluated</p>'
    rows = [[layout.ident(i.parameter), _value_cell(i.value, i.unit),
             "constant" if i.source == "constant" else site.ref(i.source)] for i in result.inputs]
    return layout.table(["parameter", "value", "from"], rows)


def _outputs(site: Site, case_id: str) -> str:
    rows = []
    for vid in sorted(site.run.project.model.values(case_id)):
        record = site.run.evaluation.value(vid)
        shown = layout.quantity(record.value, record.unit) if record is not None and record.value is not None else (
            escape(record.status.value) if record is not None else "—")
        rows.append(_anchored(vid, [layout.ident(vid.rsplit(".", 1)[-1]), f'<td class="num">{shown}</td>']))
    return layout.table(["output", "now"], rows) if rows else '<p class="muted">no outputs</p>'


def _case_facts(site: Site, usage: ConstraintUsage) -> str:
    model = site.run.project.model
    block = model.element(usage.type) if usage.type in model else None
    result = site.run.evaluation.nodes.get(usage.id)
    status = "" if result is None else escape(result.status.value + (f": {result.message}" if result.message else ""))
    return layout.facts([
        ("kind", "analysis case" if model.kind(usage.id) == "analysis" else "constraint usage"),
        ("type", layout.ident(usage.type)),
        ("equation", escape(block.equation) if isinstance(block, ConstraintBlock) else ""),
        ("doc", escape(block.doc) if isinstance(block, Element) and block.doc else ""),
        ("owner", site.ref(usage.owner) if usage.owner else ""), ("evaluation", status)])


def case_page(site: Site, case_id: str) -> str:
    """A constraint usage or analysis case: its type, inputs and where they come from, outputs,
    the requirements it verifies or feeds, and its evidence plot."""
    usage: ConstraintUsage = site.run.project.model.element(case_id)  # type: ignore[assignment]
    plotted = case_id in evidence_nodes(site.run.evaluation)
    body = (f"<h1>{layout.ident(case_id)}</h1><p class=\"lead\">{escape(usage.label)}</p>"
            + _case_facts(site, usage)
            + f"<h2>Inputs</h2>{_inputs(site, case_id)}<h2>Outputs</h2>{_outputs(site, case_id)}"
            + "<h2>Verifies</h2>"
            + layout.bullet(site.named_ref(r) for r in _requirements_of(site, case_id, "verified_by"))
            + (f"<h2>Evidence</h2>{evidence_figures([evidence_path(case_id)])}" if plotted else "")
            + _affected(site, case_id))
    return site.page(case_id, body, links.ELEMENTS)


def elements_page(site: Site) -> str:
    """Every block and every case with a page, with what it satisfies or verifies."""
    blocks = [[site.ref(b), escape(site.name(b)),
               f'<td class="num">{len(_requirements_of(site, b, "satisfied_by"))}</td>']
              for b in site.links.pages("block")]
    cases = []
    for kind in ("usage", "analysis"):
        for case_id in site.links.pages(kind):
            result = site.run.evaluation.nodes.get(case_id)
            cases.append([site.ref(case_id), escape(site.name(case_id)), escape(result.status.value if result else "—"),
                          ", ".join(site.ref(r) for r in _requirements_of(site, case_id, "verified_by"))])
    body = ("<h1>Blocks and cases</h1><h2>Blocks</h2>" + layout.table(["block", "name", "satisfies"], blocks)
            + "<h2>Constraint usages and analysis cases</h2>"
            + layout.table(["case", "name", "evaluation", "verifies"], cases))
    return site.page("Blocks and cases", body, links.ELEMENTS)
