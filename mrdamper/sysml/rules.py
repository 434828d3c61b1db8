"""Validation rules as data: a registry with a default and a full set.

Each rule has an id, a name, a severity and a check that yields findings naming
element ids. Results are keyed by (rule id, element id).
"""

from __future__ import annotations

import inspect
from collections.abc import Callable, Iterable, Iterator
from dataclasses import dataclass
from typing import Literal

import networkx as nx

from mrdamper.errors import ModelError, MrdamperError
from mrdamper.sysml import domains
from mrdamper.sysml.assembly import AssemblyIssue
from mrdamper.sysml.names import did_you_mean
from mrdamper.sysml.elements import (
    AnalysisCase,
    Block,
    ConstraintBlock,
    ConstraintUsage,
    Function,
    RelationKind,
    Requirement,
    ValueProperty,
)
from mrdamper.sysml.graph import SystemModel, parameter_of, port_of
from mrdamper.sysml.units import compatible, constant_value

Severity = Literal["error", "warning"]


@dataclass(frozen=True)
class Finding:
    """One rule violation."""

    rule: str
    element: str
    message: str
    severity: Severity = "error"
    field: str = ""  # the element's field that is wrong (``constants.duration``), when known

    def render(self) -> str:
        """One line: ``rule element: message``."""
        return f"{self.rule} {self.element}: {self.message}"


@dataclass(frozen=True)
class Rule:
    """A named model check."""

    id: str
    name: str
    rationale: str
    severity: Severity
    in_default_set: bool
    check: Callable[[SystemModel], Iterable[tuple[str, str]]]


class RuleRegistry:
    """Rules by id; refuses a second rule with the same id."""

    def __init__(self) -> None:
        self._rules: dict[str, Rule] = {}

    def register(self, rule: Rule) -> Rule:
        """Add a rule and return it; ModelError if its id is taken."""
        if rule.id in self._rules:
            raise ModelError("a rule with this id is already registered", element=rule.id)
        self._rules[rule.id] = rule
        return rule

    def rule(self, rule_id: str) -> Rule:
        """The rule with id ``rule_id`` (KeyError if unknown)."""
        return self._rules[rule_id]

    def select(self, full: bool) -> list[Rule]:
        """The rules of a run in registration order: all of them when ``full``, else the default set."""
        return [r for r in self._rules.values() if full or r.in_default_set]

    def __iter__(self) -> Iterator[Rule]:
        return iter(self._rules.values())


RULES = RuleRegistry()


def rule(rule_id: str, name: str, rationale: str, *, severity: Severity = "error", default: bool = True):
    """Decorator registering a check ``model -> iterable of (element id, message)``."""

    def wrap(check: Callable[[SystemModel], Iterable[tuple[str, str]]]):
        RULES.register(Rule(rule_id, name, rationale, severity, default, check))
        return check

    return wrap


# MR-001 (duplicate ids) and MR-002 (dangling references) are found while assembling.
RULES.register(Rule("MR-001", "duplicate ids", "ids must be unique to be traceable", "error", True, lambda m: ()))
RULES.register(Rule("MR-002", "dangling references", "every reference must name an element", "error", True,
                    lambda m: ()))


@rule("MR-003", "connector direction", "a connector carries a quantity from a provider to a consumer")
def _connector_direction(model: SystemModel) -> Iterator[tuple[str, str]]:
    # Seen from inside the owner, its own (boundary) in port provides and its out port consumes:
    # that is SysML delegation.
    for source, target, attrs in model.edges(RelationKind.CONNECT):
        a, b = port_of(model, source), port_of(model, target)
        name = f"{attrs['owner']}.{attrs['name']}"
        if a is None or b is None:
            yield name, f"connector ends must be ports, got {source!r} and {target!r}"
            continue
        provides = a.direction == "inout" or (a.direction == "in") == (model.owner(source) == attrs["owner"])
        accepts = b.direction == "inout" or (b.direction == "out") == (model.owner(target) == attrs["owner"])
        if not provides:
            yield name, f"source {source} ({a.direction}) cannot provide {a.quantity or 'its quantity'}"
        if not accepts:
            yield name, f"target {target} ({b.direction}) cannot accept {b.quantity or 'its quantity'}"


@rule("MR-004", "connector units", "connected ports must carry compatible units")
def _connector_units(model: SystemModel) -> Iterator[tuple[str, str]]:
    for source, target, attrs in model.edges(RelationKind.CONNECT):
        a, b = port_of(model, source), port_of(model, target)
        if a is not None and b is not None and not compatible(a.unit, b.unit):
            yield (f"{attrs['owner']}.{attrs['name']}",
                   f"unit {a.unit or '1'} of {source} is incompatible with {b.unit or '1'} of {target}")


@rule("MR-005", "unbound constraint parameters", "every input of a constraint needs a value")
def _unbound_parameters(model: SystemModel) -> Iterator[tuple[str, str]]:
    for usage in model.elements(ConstraintUsage):
        block = model.element(usage.type) if usage.type in model else None
        if not isinstance(block, ConstraintBlock):
            hint = did_you_mean(usage.type, model.ids("constraint"))
            yield usage.id, f"type {usage.type!r} is not a constraint block{hint}", "type"
            continue
        names = {p.name for p in block.parameters}
        for binding in usage.bindings:
            if binding.parameter not in names:
                yield (usage.id, f"binds unknown parameter {binding.parameter!r} of {block.id}"
                       f"{did_you_mean(binding.parameter, names)}", f"bindings.{binding.parameter}")
        for name in usage.constants:
            if name not in names:
                yield (usage.id, f"sets unknown parameter {name!r} of {block.id}{did_you_mean(name, names)}",
                       f"constants.{name}")
        for param in block.inputs:
            if usage.binding(param.name) is None and param.name not in usage.constants:
                yield usage.id, f"input {param.name!r} of {block.id} is neither bound nor set"


@rule("MR-006", "constraint cycles", "parametric evaluation needs an acyclic dependency order")
def _cycles(model: SystemModel) -> Iterator[tuple[str, str]]:
    try:
        model.usage_order()
    except ModelError as err:
        yield err.element or model.name, err.message


@rule("MR-007", "binding units", "a binding must join quantities of the same dimension")
def _binding_units(model: SystemModel) -> Iterator[tuple[str, str]]:
    for source, target, attrs in model.edges(RelationKind.BIND):
        usage, value = (target, source) if attrs["direction"] == "in" else (source, target)
        param = parameter_of(model, usage, attrs["name"])
        if param is not None and param.block:
            if model.kind(attrs.get("block", value)) != "block":
                yield usage, f"block parameter {param.name!r} is bound to {value}, which is not a block"
            continue
        element = model.element(value)
        if param is None or not isinstance(element, ValueProperty):
            continue
        if param.unit is None and not element.is_text:
            yield usage, f"text parameter {param.name!r} cannot be bound to the number {value}"
        elif param.unit is not None and element.is_text:
            yield usage, f"parameter {param.name!r} in {param.unit or '1'} is bound to the text {value}"
        elif param.unit is not None and not compatible(param.unit, element.unit):
            yield usage, (f"parameter {param.name!r} in {param.unit or '1'} is bound to {value} "
                          f"in {element.unit or '1'}")


@rule("MR-008", "criterion values", "a criterion must name a value whose unit matches")
def _criterion_values(model: SystemModel) -> Iterator[tuple[str, str]]:
    for req in model.elements(Requirement):
        if req.criterion is None or req.criterion.value not in model:
            continue
        value = model.element(req.criterion.value)
        if not isinstance(value, ValueProperty):
            yield req.id, f"criterion names {req.criterion.value}, which is not a value", "criterion"
        elif not compatible(value.unit, req.criterion.unit):
            yield req.id, (f"criterion unit {req.criterion.unit or '1'} is incompatible with "
                           f"{value.unit or '1'} of {req.criterion.value}"), "criterion"


@rule("MR-013", "constraint signatures", "a constraint's function must take exactly its declared inputs")
def _signatures(model: SystemModel) -> Iterator[tuple[str, str]]:
    for block in model.elements(ConstraintBlock):
        try:
            signature = inspect.signature(block.function)
        except (TypeError, ValueError):
            continue
        params = signature.parameters.values()
        accepts_any = any(p.kind is inspect.Parameter.VAR_KEYWORD for p in params)
        named = {p.name for p in params if p.kind in (inspect.Parameter.POSITIONAL_OR_KEYWORD,
                                                      inspect.Parameter.KEYWORD_ONLY)}
        required = {p.name for p in params if p.name in named and p.default is inspect.Parameter.empty}
        declared = {p.name for p in block.inputs}
        function = f"{block.function.__module__}.{block.function.__qualname__}"
        if missing := sorted(required - declared):
            yield block.id, f"{function} needs {', '.join(missing)}, which {block.id} does not declare"
        if not accepts_any and (extra := sorted(declared - named)):
            yield block.id, f"{block.id} declares {', '.join(extra)}, which {function} does not take"


@rule("MR-014", "input domains", "a scenario value must lie in its declared domain before anything runs")
def _input_domains(model: SystemModel) -> Iterator[tuple[str, str]]:
    for usage in model.elements(ConstraintUsage):
        block = model.element(usage.type) if usage.type in model else None
        if not isinstance(block, ConstraintBlock):
            continue
        known: dict[str, float | str] = {}
        for name, raw in usage.constants.items():
            param = block.parameter(name)
            if param is None or param.direction != "in":
                continue
            try:
                value = constant_value(raw, param.unit) if not param.block else raw
            except MrdamperError as err:
                yield usage.id, f"{name}: {err.message}", f"constants.{name}"
                continue
            why = domains.problem(value, domain=param.domain, choices=param.choices, unit=param.unit or "")
            if why:
                yield usage.id, f"{name}: {why}", f"constants.{name}"
                continue
            known[name] = value  # a relation is judged between values in their domains only
        for relation in block.requires:
            left, comparator, right = relation.split()
            if left in known and right in known and not _holds(known[left], comparator, known[right]):
                yield (usage.id, f"needs {relation}, got {left} = {known[left]:g} and {right} = {known[right]:g}",
                       f"constants.{left}")


def _holds(left: float | str, comparator: str, right: float | str) -> bool:
    if isinstance(left, str) or isinstance(right, str):
        return True
    return {"<": left < right, "<=": left <= right, ">": left > right, ">=": left >= right}[comparator]


@rule("MR-009", "unverified requirements", "every leaf requirement needs a verification", default=False)
def _unverified(model: SystemModel) -> Iterator[tuple[str, str]]:
    for req in model.elements(Requirement):
        if not model.derived_children(req.id) and not model.verified_by(req.id):
            yield req.id, "leaf requirement that nothing verifies"
        elif not model.derived_children(req.id) and req.criterion is None:
            yield req.id, "leaf requirement without a measurable criterion"


@rule("MR-010", "criterion producer", "a criterion's value should come from a verifying case", default=False)
def _criterion_producer(model: SystemModel) -> Iterator[tuple[str, str]]:
    for req in model.elements(Requirement):
        if req.criterion is None or req.criterion.value not in model:
            continue
        producer = model.producer(req.criterion.value)
        verifiers = set(model.verified_by(req.id))
        consumers = (set(model.dataflow().successors(req.criterion.value)) if req.criterion.value in model.dataflow()
                     else set())
        if producer is None and not consumers & verifiers:
            yield req.id, (f"criterion value {req.criterion.value} is neither computed nor used by a verifying "
                           "constraint or analysis")
        elif (producer is not None and verifiers and producer not in verifiers
              and not (model.upstream(req.criterion.value) & verifiers)):
            yield req.id, f"criterion value {req.criterion.value} is computed by {producer}, not by its verifiers"


@rule("MR-011", "idle blocks and analyses", "blocks satisfy something; analyses verify something",
      severity="warning", default=False)
def _idle(model: SystemModel) -> Iterator[tuple[str, str]]:
    satisfying = {u for u, _, _ in model.edges(RelationKind.SATISFY)}
    composed = nx.DiGraph()
    composed.add_edges_from((u, v) for u, v, _ in model.edges(RelationKind.COMPOSITION))
    judged = {r.criterion.value for r in model.elements(Requirement) if r.criterion is not None}
    for block in model.elements(Block):
        below = nx.descendants(composed, block.id) if block.id in composed else set()
        if block.id in satisfying or below & satisfying:
            continue
        values = {v for b in below | {block.id} for v in model.values(b)}
        # a scenario block (a road, a damper model) is not idle when a verdict reads its values
        if not any(judged & (model.influences(v) | {v}) for v in values):
            yield block.id, "block satisfies no requirement (nor do its parts) and no verdict reads its values"
    for case in model.elements(AnalysisCase):
        if not model.graph.out_degree(case.id) or not any(
            k == "verify" for _, _, k in model.graph.out_edges(case.id, data="kind")
        ):
            yield case.id, "analysis verifies no requirement"


@rule("MR-012", "unallocated functions", "every leaf FAST function is performed by a block", default=False)
def _unallocated(model: SystemModel) -> Iterator[tuple[str, str]]:
    for function in model.elements(Function):
        if not function.how and not function.allocated_to:
            yield function.id, "leaf function allocated to no block"


@rule("MR-015", "vacuous requirements", "a requirement that cannot fail is a defect, however green it looks",
      default=False)
def _vacuous(model: SystemModel) -> Iterator[tuple[str, str, str]]:
    for req in model.elements(Requirement):
        if req.criterion is None or req.criterion.value not in model:
            continue
        value = req.criterion.value
        if model.kind(value) == "value" and model.producer(value) is None:
            yield req.id, (f"cannot fail: its criterion reads the declared input {value} directly, so the verdict "
                           "restates the model instead of measuring the design"), "criterion"
        elif not any(model.kind(n) == "value" and model.producer(n) is None for n in model.upstream(value)):
            yield req.id, (f"cannot fail: {value} depends on no design or scenario value, only on constants "
                           "of the constraint that computes it"), "criterion"


def validate(model: SystemModel, assembly: Iterable[AssemblyIssue] = (), *, full: bool = False) -> list[Finding]:
    """Run the default (or full) rule set; assembly issues come first.

    A check yields ``(element, message)`` or ``(element, message, field)``.
    """
    findings = [Finding(i.rule, i.element, i.message, field=i.field) for i in assembly]
    for r in RULES.select(full):
        for element, message, *field in r.check(model):
            findings.append(Finding(r.id, element, message, r.severity, field[0] if field else ""))
    return sorted(set(findings), key=lambda f: (f.rule, f.element, f.message))


ROOT_RULES = ("MR-001", "MR-005", "MR-013", "MR-014")


def order_by_cause(findings: list[Finding], model: SystemModel) -> list[Finding]:
    """Root causes first (duplicates, unknown types, bad signatures and domains), then the rest;
    a dangling reference into a usage whose type is unknown says so."""
    broken = {f.element for f in findings if f.rule == "MR-005" and "is not a constraint block" in f.message}
    ranked: list[tuple[int, Finding]] = []
    for f in findings:
        cause = next((b for b in broken if f.rule == "MR-002" and f"'{b}." in f.message), None)
        if cause:
            f = Finding(f.rule, f.element, f"{f.message} (a consequence: {cause} has an unknown type)", f.severity,
                        f.field)
        ranked.append((0 if f.rule in ROOT_RULES else 2 if cause else 1, f))
    return [f for _, f in sorted(ranked, key=lambda rf: rf[0])]
