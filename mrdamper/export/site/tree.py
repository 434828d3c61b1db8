"""The requirement tree shared by the site, ``traceability.html``, the terminal and the notebook view.

:func:`walk` orders requirements by derivation; :func:`tree_rows` gives each one's columns
as plain text, which every renderer formats its own way.
"""

from __future__ import annotations

from collections.abc import Iterator, Mapping, Sequence
from dataclasses import dataclass

from mrdamper.export.traceability import format_number
from mrdamper.sysml import criteria
from mrdamper.sysml.elements import Requirement
from mrdamper.sysml.graph import SystemModel
from mrdamper.verify.verdicts import Status, Verdict


def roots(children: Mapping[str, Sequence[str]]) -> list[str]:
    """The ids no other id of ``children`` derives from, sorted."""
    derived = {c for kids in children.values() for c in kids}
    return sorted(r for r in children if r not in derived)


def walk(children: Mapping[str, Sequence[str]]) -> Iterator[tuple[int, str]]:
    """(depth, id) of every requirement in reading order: each root, then its derived
    requirements depth first (sorted). A requirement with two parents appears under both."""

    def visit(rid: str, depth: int, path: frozenset[str]) -> Iterator[tuple[int, str]]:
        yield depth, rid
        for child in sorted(children.get(rid, ())):
            if child in children and child not in path:  # derivation is acyclic; guard anyway
                yield from visit(child, depth + 1, path | {child})

    for root in roots(children):
        yield from visit(root, 0, frozenset({root}))


def _name(model: SystemModel, rid: str) -> str:
    label = model.element(rid).label
    return "" if label == rid else label


def accepted(model: SystemModel, verdict: Verdict) -> str:
    """The accepted values without the value path (``>= 826 N``), or how a parent is judged."""
    requirement = model.element(verdict.id)
    criterion = requirement.criterion if isinstance(requirement, Requirement) else None
    if criterion is not None:
        return criteria.describe(criterion, "").strip()
    return "worst of derived" if verdict.children else "no criterion"


def _value(verdict: Verdict) -> str:
    return "" if verdict.value is None else f"{format_number(verdict.value)} {verdict.unit}".rstrip()


def margin_text(verdict: Verdict) -> str:
    """The margin with its unit and, when defined, relative to the threshold: ``+41.3 N (+5.0 %)``."""
    if verdict.margin is None:
        return ""
    relative = "" if verdict.relative_margin is None else f" ({100 * verdict.relative_margin:+.1f} %)"
    return f"{verdict.margin:+.6g} {verdict.unit}".rstrip() + relative


@dataclass(frozen=True)
class TreeRow:
    """One requirement as the tree shows it: depth under its parents and its columns as text."""

    depth: int
    id: str
    status: Status
    name: str
    value: str
    accepted: str
    margin: str
    note: str  # why an error or a missing verification happened; empty otherwise


def tree_rows(model: SystemModel, verdicts: list[Verdict]) -> list[TreeRow]:
    """Every requirement under the ones it derives from (a requirement with two parents under both)."""
    by_id = {v.id: v for v in verdicts}
    rows = []
    for depth, rid in walk({v.id: v.children for v in verdicts}):
        verdict = by_id[rid]
        # an error, a missing verification or an own criterion with no finite value (a current never
        # reached) says why
        explained = ((verdict.status in (Status.ERROR, Status.NOT_VERIFIED) and not verdict.children)
                     or (verdict.value is None and bool(verdict.criterion) and bool(verdict.message)))
        rows.append(TreeRow(depth, rid, verdict.status, _name(model, rid), _value(verdict),
                            accepted(model, verdict), margin_text(verdict), verdict.message if explained else ""))
    return rows
