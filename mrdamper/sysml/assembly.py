"""Assembly: the graph of a model built from its element declarations.

Every reference an element makes (part types, connector ends, bindings, satisfy/verify/
derive links, ...) becomes a typed edge; duplicates and dangling references become
:class:`AssemblyIssue` records, so that validation reports all of them at once.
"""

from __future__ import annotations

from collections.abc import Iterable, Iterator
from dataclasses import dataclass

from mrdamper.sysml.elements import (
    AnalysisCase,
    Binding,
    Block,
    ConstraintBlock,
    ConstraintUsage,
    Element,
    External,
    Feature,
    Function,
    ItemFlow,
    RelationKind,
    Requirement,
    ValueProperty,
)
from mrdamper.sysml.graph import DanglingReferenceError, DuplicateIdError, SystemModel
from mrdamper.sysml.names import did_you_mean


@dataclass(frozen=True)
class Reference:
    """A reference from one element to another, found while assembling the graph."""

    source: str
    target: str
    kind: RelationKind
    field: str
    attrs: tuple[tuple[str, str], ...] = ()


def _features(element: Element) -> Iterable[tuple[str, Feature]]:
    if isinstance(element, Block):
        for feature in (*element.parts, *element.ports, *element.values):
            yield feature.kind, feature
    elif isinstance(element, External):
        for port in element.ports:
            yield "port", port


def _block_binding(usage: ConstraintUsage, parameter: str, block_id: str,
                   blocks: dict[str, Block]) -> Iterator[Reference]:
    """A block parameter depends on every value of the bound block: one bind edge each."""
    attrs = (("name", parameter), ("direction", "in"), ("block", block_id))
    block = blocks.get(block_id)
    if block is None:  # not a block: reported as dangling (or as not a block, MR-007)
        yield Reference(block_id, usage.id, RelationKind.BIND, f"bindings.{parameter}", attrs)
        return
    for value in block.values:
        yield Reference(f"{block_id}.{value.name}", usage.id, RelationKind.BIND, f"bindings.{parameter}", attrs)


def with_default_bindings(usage: ConstraintUsage, block: ConstraintBlock | None) -> ConstraintUsage:
    """The usage with its block's default bindings for every input it neither binds nor sets."""
    if block is None or not block.defaults:
        return usage
    bound = {b.parameter for b in usage.bindings} | set(usage.constants)
    extra = [Binding(parameter=p, value=v) for p, v in block.defaults.items() if p not in bound]
    return usage.model_copy(update={"bindings": [*usage.bindings, *extra]}) if extra else usage


def _references(element: Element, constraints: dict[str, ConstraintBlock],
                blocks: dict[str, Block]) -> Iterator[Reference]:
    eid = element.id
    if isinstance(element, Block):
        for part in element.parts:
            yield Reference(eid, part.type, RelationKind.COMPOSITION, f"parts.{part.name}", (("name", part.name),))
        for conn in element.connectors:
            ends = tuple(_connector_end(element, end) for end in (conn.source, conn.target))
            yield Reference(ends[0], ends[1], RelationKind.CONNECT, f"connectors.{conn.name}",
                            (("name", conn.name), ("owner", eid)))
    elif isinstance(element, ItemFlow):
        yield Reference(element.source, element.target, RelationKind.FLOW, "source",
                        (("name", eid), ("item", element.item)))
    elif isinstance(element, ConstraintUsage):
        yield Reference(eid, element.type, RelationKind.REFINE, "type")
        if element.owner:
            yield Reference(element.owner, eid, RelationKind.COMPOSITION, "owner", (("name", eid),))
        block = constraints.get(element.type)
        for binding in element.bindings:
            param = block.parameter(binding.parameter) if block else None
            if param is not None and param.block:
                yield from _block_binding(element, binding.parameter, binding.value, blocks)
            elif param is not None and param.direction == "out":
                yield Reference(eid, binding.value, RelationKind.BIND, f"bindings.{binding.parameter}",
                                (("name", binding.parameter), ("direction", "out")))
            else:
                yield Reference(binding.value, eid, RelationKind.BIND, f"bindings.{binding.parameter}",
                                (("name", binding.parameter), ("direction", "in")))
        if isinstance(element, AnalysisCase):
            for req in element.verifies:
                yield Reference(eid, req, RelationKind.VERIFY, "verifies")
    elif isinstance(element, Requirement):
        for parent in element.derived_from:
            yield Reference(eid, parent, RelationKind.DERIVE, "derived_from")
        for block in element.satisfied_by:
            yield Reference(block, eid, RelationKind.SATISFY, "satisfied_by")
        for case in element.verified_by:
            yield Reference(case, eid, RelationKind.VERIFY, "verified_by")
        if element.criterion is not None:
            yield Reference(eid, element.criterion.value, RelationKind.TRACE, "criterion.value",
                            (("name", "criterion"),))
    elif isinstance(element, Function):
        for child in element.how:
            yield Reference(eid, child, RelationKind.COMPOSITION, "how", (("name", child),))
        for block in element.allocated_to:
            yield Reference(eid, block, RelationKind.ALLOCATE, "allocated_to")


def _connector_end(block: Block, end: str) -> str:
    """Resolve ``part.port`` to ``<part type>.<port>`` and a bare ``port`` to ``<block>.<port>``."""
    if "." in end:
        part_name, port = end.split(".", 1)
        part = next((p for p in block.parts if p.name == part_name), None)
        return f"{part.type}.{port}" if part else f"{block.id}.{part_name}.{port}"
    return f"{block.id}.{end}"


@dataclass(frozen=True)
class AssemblyIssue:
    """A problem met while assembling: a duplicate id or a dangling reference."""

    rule: str
    element: str
    message: str
    field: str = ""


def assemble(name: str, elements: Iterable[Element]) -> tuple[SystemModel, list[AssemblyIssue]]:
    """Build the graph from declarations; duplicates and dangling references are returned.

    Edges whose end is unknown are not added (the facade refuses them); each becomes
    an :class:`AssemblyIssue` so validation can report all of them at once.
    """
    model = SystemModel(name)
    issues: list[AssemblyIssue] = []
    accepted: list[Element] = []
    elements = list(elements)
    declared = {e.id: e for e in elements if isinstance(e, ConstraintBlock)}
    elements = [with_default_bindings(e, declared.get(e.type)) if isinstance(e, ConstraintUsage) else e
                for e in elements]
    for element in elements:
        try:
            model.add_node(element.id, element.kind, element)
        except DuplicateIdError:
            issues.append(AssemblyIssue("MR-001", element.id, f"duplicate id {element.id!r}"))
            continue
        accepted.append(element)
        for kind, feature in _features(element):
            fid = f"{element.id}.{feature.name}"
            try:
                model.add_node(fid, kind, feature, owner=element.id)
            except DuplicateIdError:
                issues.append(AssemblyIssue("MR-001", fid, f"duplicate id {fid!r}"))
    constraints = {e.id: e for e in accepted if isinstance(e, ConstraintBlock)}
    blocks = {e.id: e for e in accepted if isinstance(e, Block)}
    for element in accepted:
        if isinstance(element, ConstraintUsage):
            _add_usage_outputs(model, element, constraints, issues)
    for element in accepted:
        for ref in _references(element, constraints, blocks):
            try:
                model.relate(ref.source, ref.target, ref.kind, **dict(ref.attrs))
            except DanglingReferenceError:
                missing = ref.target if ref.source in model else ref.source
                issues.append(AssemblyIssue("MR-002", element.id, f"{ref.field} refers to unknown element "
                                            f"{missing!r}{did_you_mean(missing, model.graph)}", ref.field))
    return model, issues


def _add_usage_outputs(model: SystemModel, usage: ConstraintUsage, constraints: dict[str, ConstraintBlock],
                       issues: list[AssemblyIssue]) -> None:
    """Give every unbound output of a usage a value node ``<usage>.<parameter>``."""
    block = constraints.get(usage.type)
    if block is None:
        return
    bound = {b.parameter for b in usage.bindings}
    for param in block.outputs:
        if param.name in bound:
            continue
        vid = f"{usage.id}.{param.name}"
        value = ValueProperty(name=param.name, unit=param.unit or "", doc=param.doc)
        try:
            model.add_node(vid, "value", value, owner=usage.id)
            model.relate(usage.id, vid, RelationKind.BIND, name=param.name, direction="out")
        except DuplicateIdError:
            issues.append(AssemblyIssue("MR-001", vid, f"duplicate id {vid!r}"))
