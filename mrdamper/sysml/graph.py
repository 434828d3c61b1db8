"""The graph facade: typed elements and relations over a ``networkx.MultiDiGraph``.

Nodes are string ids; each carries ``kind`` and ``element`` (the pydantic object).
Owned features (ports, value properties, parts, parameters of a usage's outputs) are
nodes too, with id ``<owner>.<name>`` and an ``owns`` edge from their owner. Unlike
``networkx.add_edge``, :meth:`SystemModel.relate` refuses an edge to an unknown node.
"""

from __future__ import annotations

from collections.abc import Iterator

import networkx as nx

from mrdamper.errors import ModelError
from mrdamper.sysml.names import did_you_mean
from mrdamper.sysml.elements import (
    Block,
    ConstraintBlock,
    ConstraintUsage,
    Element,
    Feature,
    Parameter,
    Port,
    RelationKind,
)


class DuplicateIdError(ModelError):
    """Two elements share one id."""


class DanglingReferenceError(ModelError):
    """A relation names an element that does not exist."""


class SystemModel:
    """A typed view of the model graph. Build it with :func:`assemble`."""

    def __init__(self, name: str) -> None:
        self.name = name
        self.graph = nx.MultiDiGraph(name=name)
        self._flow: nx.DiGraph | None = None  # the dataflow, rebuilt after a change
        self._views: dict[RelationKind, nx.DiGraph] = {}  # one relation as a graph, rebuilt after a change
        self._ids: dict[str, list[str]] = {}  # node ids by kind, sorted, rebuilt after a change
        self._edges: dict[RelationKind, list[tuple[str, str, dict]]] = {}  # edges by kind, sorted, likewise

    # -- construction ---------------------------------------------------------------
    def add_node(self, node_id: str, kind: str, element: Element | Feature, owner: str | None = None) -> None:
        """Add one node; :class:`DuplicateIdError` if the id exists."""
        if node_id in self.graph:
            raise DuplicateIdError("duplicate id", element=node_id)
        self.graph.add_node(node_id, kind=kind, element=element, owner=owner)
        self._changed()
        if owner is not None:
            self.relate(owner, node_id, RelationKind.OWNS)

    def relate(self, source: str, target: str, kind: RelationKind, **attrs: str) -> None:
        """Add a typed edge; :class:`DanglingReferenceError` if either end is unknown."""
        for end in (source, target):
            if end not in self.graph:
                raise DanglingReferenceError(f"{kind.value} relation to unknown element {end!r}", element=source)
        self.graph.add_edge(source, target, key=f"{kind.value}:{attrs.get('name', '')}", kind=kind.value, **attrs)
        self._changed()

    def _changed(self) -> None:
        """Forget every view derived from the graph (called on each change)."""
        self._flow, self._views, self._ids, self._edges = None, {}, {}, {}

    # -- lookup ---------------------------------------------------------------------
    def __contains__(self, node_id: object) -> bool:
        return node_id in self.graph

    def element(self, node_id: str) -> Element | Feature:
        """The pydantic element or feature of a node; ModelError if there is no such node."""
        if node_id not in self.graph:
            raise ModelError("no such element", element=node_id)
        return self.graph.nodes[node_id]["element"]

    def kind(self, node_id: str) -> str:
        """The kind of a node (``block``, ``value``, ``usage``...)."""
        return self.graph.nodes[node_id]["kind"]

    def owner(self, node_id: str) -> str | None:
        """The id of the element owning a feature node, None for a top-level element."""
        return self.graph.nodes[node_id].get("owner")

    def ids(self, kind: str) -> list[str]:
        """All node ids of one kind, sorted (a new list; the sorted ids are kept until a change)."""
        if kind not in self._ids:
            self._ids[kind] = sorted(n for n, k in self.graph.nodes(data="kind") if k == kind)
        return list(self._ids[kind])

    def elements(self, cls: type) -> Iterator:
        """The elements that are instances of ``cls``, in id order."""
        for node_id in sorted(self.graph):
            element = self.graph.nodes[node_id]["element"]
            if isinstance(element, cls):
                yield element

    def edges(self, kind: RelationKind) -> list[tuple[str, str, dict]]:
        """All edges of one kind as (source, target, attrs), sorted (a new list, kept until a change;
        callers must not modify the attrs)."""
        if kind not in self._edges:
            found = [(u, v, d) for u, v, d in self.graph.edges(data=True) if d["kind"] == kind.value]
            self._edges[kind] = sorted(found, key=lambda e: (e[0], e[1], sorted((k, str(x)) for k, x in e[2].items())))
        return list(self._edges[kind])

    def _neighbours(self, node_id: str, kind: RelationKind, incoming: bool) -> list[str]:
        view = self.graph.in_edges(node_id, data="kind") if incoming else self.graph.out_edges(node_id, data="kind")
        return sorted({(u if incoming else v) for u, v, k in view if k == kind.value})

    # -- structure queries ----------------------------------------------------------
    def parts(self, block_id: str) -> list[tuple[str, str]]:
        """(part name, block id) of each part of a block."""
        block = self.element(block_id)
        return [(p.name, p.type) for p in block.parts] if isinstance(block, Block) else []

    def ports(self, owner_id: str) -> list[str]:
        """The ids of the ports an element owns, sorted."""
        return [n for n in self._neighbours(owner_id, RelationKind.OWNS, False) if self.kind(n) == "port"]

    def values(self, owner_id: str) -> list[str]:
        """The ids of the value properties (or usage outputs) an element owns, sorted."""
        return [n for n in self._neighbours(owner_id, RelationKind.OWNS, False) if self.kind(n) == "value"]

    def satisfied_by(self, requirement_id: str) -> list[str]:
        """The blocks that satisfy a requirement, sorted."""
        return self._neighbours(requirement_id, RelationKind.SATISFY, True)

    def verified_by(self, requirement_id: str) -> list[str]:
        """The analyses that verify a requirement, sorted."""
        return self._neighbours(requirement_id, RelationKind.VERIFY, True)

    def derived_children(self, requirement_id: str) -> list[str]:
        """The requirements derived from a requirement, sorted."""
        return self._neighbours(requirement_id, RelationKind.DERIVE, True)

    def derived_from(self, requirement_id: str) -> list[str]:
        """The requirements a requirement is derived from, sorted."""
        return self._neighbours(requirement_id, RelationKind.DERIVE, False)

    # -- parametric dataflow --------------------------------------------------------
    def dataflow(self) -> nx.DiGraph:
        """Values and usages joined by their bindings: value -> usage -> value.

        Built once and kept until the graph changes; callers must not modify it.
        """
        if self._flow is None:
            flow = nx.DiGraph()
            flow.add_edges_from((u, v) for u, v, _ in self.edges(RelationKind.BIND))
            self._flow = flow
        return self._flow

    def usage_order(self) -> list[list[str]]:
        """Constraint usages and analyses in dependency generations.

        Raises :class:`ModelError` naming the usages of a cycle.
        """
        usages = set(self.ids("usage")) | set(self.ids("analysis"))
        flow = self.dataflow()
        depends = nx.DiGraph()
        depends.add_nodes_from(usages)
        for usage in usages:
            if usage not in flow:
                continue
            for value in flow.successors(usage):
                for consumer in flow.successors(value):
                    depends.add_edge(usage, consumer)
        try:
            return [sorted(generation) for generation in nx.topological_generations(depends)]
        except nx.NetworkXUnfeasible:
            cycle = nx.find_cycle(depends)
            names = " -> ".join([u for u, _ in cycle] + [cycle[0][0]])
            raise ModelError(f"constraints form a cycle: {names}", element=cycle[0][0]) from None

    def producer(self, value_id: str) -> str | None:
        """The usage or analysis that writes a value, if any."""
        writers = [u for u, _, k in self.graph.in_edges(value_id, data="kind") if k == RelationKind.BIND.value]
        return writers[0] if writers else None

    def influences(self, node_id: str) -> set[str]:
        """Every value, usage and analysis downstream of a node in the dataflow."""
        flow = self.dataflow()
        return nx.descendants(flow, node_id) if node_id in flow else set()

    def upstream(self, node_id: str) -> set[str]:
        """Every value, usage and analysis a node depends on in the dataflow."""
        flow = self.dataflow()
        return nx.ancestors(flow, node_id) if node_id in flow else set()

    def criterion_value(self, requirement_id: str) -> str | None:
        """The value a requirement's criterion reads, None if it has no criterion."""
        targets = self._neighbours(requirement_id, RelationKind.TRACE, False)
        return targets[0] if targets else None

    def requirements_depending_on(self, node_id: str) -> list[str]:
        """Requirements whose verdict depends on a node (value, usage, block, analysis).

        A block counts through its value properties and parts (and its satisfy links); a
        requirement counts through its criterion value and its derived children (so a requirement
        asked about gives itself and the requirements it derives from).
        """
        if node_id not in self.graph:
            raise ModelError("no such element or value", element=node_id)
        seeds = {node_id}
        composition = self._composition()
        if self.kind(node_id) == "block" and node_id in composition:
            seeds |= set(nx.descendants(composition, node_id))
        if self.kind(node_id) == "block":
            seeds |= {v for b in list(seeds) for v in self.values(b)}
        downstream = set(seeds)
        for seed in seeds:
            downstream |= self.influences(seed)
        affected: set[str] = {node_id} if self.kind(node_id) == "requirement" else set()  # its own, and its parents'
        for req in self.ids("requirement"):
            value = self.criterion_value(req)
            if value in downstream or node_id in self.satisfied_by(req):
                affected.add(req)
        parents: set[str] = set()
        for req in affected:
            parents |= nx.descendants(self._derivation(), req)
        return sorted(affected | parents)

    def _relation(self, kind: RelationKind, nodes: tuple[str, ...] = ()) -> nx.DiGraph:
        """The edges of one relation kind as a graph, kept until the model changes."""
        if kind not in self._views:
            g = nx.DiGraph()
            g.add_nodes_from(nodes)
            g.add_edges_from((u, v) for u, v, _ in self.edges(kind))
            self._views[kind] = g
        return self._views[kind]

    def _composition(self) -> nx.DiGraph:
        return self._relation(RelationKind.COMPOSITION)

    def _derivation(self) -> nx.DiGraph:
        return self._relation(RelationKind.DERIVE, tuple(self.ids("requirement")))

    def resolve(self, path: str) -> str:
        """An element id from an id or a part path from a root (``damper.geometry.gap``).

        Part names are followed from every root block; the last segment may name a
        value property or port. Matching ignores case. :class:`ModelError` if nothing
        or more than one element matches.
        """
        if path in self.graph:
            return path
        folded = {n.lower(): n for n in self.graph}
        if path.lower() in folded:
            return folded[path.lower()]
        found: set[str] = set()
        for root in self.roots():
            current: str | None = root
            segments = path.split(".")
            if segments and segments[0].lower() == root.lower():
                segments = segments[1:]
            for i, segment in enumerate(segments):
                parts = {name.lower(): block for name, block in self.parts(current)} if current else {}
                if segment.lower() in parts:
                    current = parts[segment.lower()]
                    continue
                feature = folded.get(f"{current}.{segment}".lower()) if current else None
                current = feature if feature and i == len(segments) - 1 else None
                break
            if current is not None and current != root:
                found.add(current)
        if len(found) == 1:
            return found.pop()
        if found:
            raise ModelError(f"ambiguous path; matches {', '.join(sorted(found))}", element=path)
        raise ModelError("no element or part path of that name" + did_you_mean(path, self.graph, fold=True),
                         element=path)

    def roots(self) -> list[str]:
        """Blocks that are nobody's part."""
        typed = {v for _, v, _ in self.edges(RelationKind.COMPOSITION)}
        return [b for b in self.ids("block") if b not in typed]


def port_of(model: SystemModel, port_id: str) -> Port | None:
    """The port with id ``port_id``, None if the model has no such port."""
    element = model.element(port_id) if port_id in model else None
    return element if isinstance(element, Port) else None


def parameter_of(model: SystemModel, usage_id: str, name: str) -> Parameter | None:
    """The parameter ``name`` of the constraint block a usage is typed by, None if there is none."""
    usage = model.element(usage_id)
    if not isinstance(usage, ConstraintUsage) or usage.type not in model:
        return None
    block = model.element(usage.type)
    return block.parameter(name) if isinstance(block, ConstraintBlock) else None
