"""Verdicts: each requirement's criterion judged against the evaluated values.

PASS / FAIL / ERROR / NOT-VERIFIED with value, threshold, margin (absolute, in the
criterion's unit, and relative to the threshold), evidence and the derivation chain.
A requirement with derived children also takes the worst status of its children.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass, field
from enum import StrEnum

import networkx as nx

from mrdamper.errors import UnitError
from mrdamper.sysml import criteria
from mrdamper.sysml.elements import RelationKind, Requirement
from mrdamper.sysml.evaluator import Evaluation, NodeStatus
from mrdamper.sysml.graph import SystemModel
from mrdamper.sysml.units import convert


class Status(StrEnum):
    """The verdict of a requirement, from best to worst: PASS, NOT-VERIFIED, FAIL, ERROR."""
    PASS = "PASS"
    FAIL = "FAIL"
    ERROR = "ERROR"
    NOT_VERIFIED = "NOT-VERIFIED"


_SEVERITY = {Status.PASS: 0, Status.NOT_VERIFIED: 1, Status.FAIL: 2, Status.ERROR: 3}


def worst(statuses: list[Status]) -> Status:
    """The most severe of ``statuses`` (ERROR > FAIL > NOT-VERIFIED > PASS); NOT-VERIFIED for none."""
    return max(statuses, key=_SEVERITY.__getitem__) if statuses else Status.NOT_VERIFIED


@dataclass
class Verdict:
    """The verdict of one requirement."""

    id: str
    name: str
    text: str
    level: str
    status: Status
    value: float | None = None
    unit: str = ""
    comparator: str | None = None
    threshold: float | list[float] | None = None
    margin: float | None = None
    relative_margin: float | None = None
    derived_from: list[str] = field(default_factory=list)
    children: list[str] = field(default_factory=list)
    satisfied_by: list[str] = field(default_factory=list)
    verified_by: list[str] = field(default_factory=list)
    evidence: list[str] = field(default_factory=list)
    chain: list[str] = field(default_factory=list)
    message: str = ""
    source: str = ""
    criterion: str = ""
    rationale: str = ""


def _chain(model: SystemModel, evaluation: Evaluation, value_path: str) -> list[str]:
    """The nodes that produce a value, in evaluation order, each with its inputs."""
    upstream = model.upstream(value_path)
    chain = []
    for generation in evaluation.order:
        for node in generation:
            if node in upstream and node in evaluation.nodes:
                result = evaluation.nodes[node]
                args = ", ".join(f"{i.parameter}={_fmt(i.value)}" for i in result.inputs)
                chain.append(f"{node}({args})")
    return chain


def _fmt(value: float | str | Mapping[str, float | str]) -> str:
    if isinstance(value, Mapping):
        return "{" + ", ".join(f"{k}={_fmt(v)}" for k, v in value.items()) + "}"
    return value if isinstance(value, str) else f"{value:.6g}"


def _judge_leaf(model: SystemModel, evaluation: Evaluation, req: Requirement, verdict: Verdict, chain: bool) -> None:
    criterion = req.criterion
    if criterion is None:
        verdict.message = "no measurable criterion"
        return
    verdict.comparator = criterion.comparator
    verdict.threshold = list(criterion.threshold) if isinstance(criterion.threshold, tuple) else criterion.threshold
    verdict.unit = criterion.unit
    verdict.criterion = criterion.describe()
    if chain:
        verdict.chain = _chain(model, evaluation, criterion.value)
    record = evaluation.value(criterion.value)
    if record is None or record.status is NodeStatus.UNAVAILABLE:
        verdict.status = Status.NOT_VERIFIED
        verdict.message = record.message if record else f"nothing computes {criterion.value}"
        return
    if record.status is NodeStatus.ERROR or record.value is None:
        verdict.status = Status.ERROR
        verdict.message = f"{record.source}: {record.message}"
        return
    try:
        value = convert(record.value, record.unit, criterion.unit)
    except UnitError as err:
        verdict.status = Status.ERROR
        verdict.message = err.message
        return
    if math.isnan(value):
        verdict.status = Status.ERROR
        verdict.message = f"{criterion.value} is not a number"
        return
    if math.isinf(value):  # e.g. a response that never settles: judged, but no finite margin
        verdict.status = Status.PASS if criteria.meets(criterion, value) else Status.FAIL
        verdict.message = f"{criterion.value} is {'+' if value > 0 else '-'}inf (not reached within the run)"
        return
    verdict.value = value
    verdict.margin, verdict.relative_margin = criteria.margin(criterion, value)
    verdict.status = Status.PASS if criteria.meets(criterion, value) else Status.FAIL
    if not req.verified_by and not model.verified_by(req.id):
        verdict.status = Status.NOT_VERIFIED
        verdict.message = "no verification case is linked"


def judge(model: SystemModel, evaluation: Evaluation, where: dict[str, tuple[str, int | None]] | None = None,
          *, chains: bool = True) -> list[Verdict]:
    """Verdicts of every requirement, children before parents, sorted by id; without
    ``chains`` the verdicts leave out the evidence chain of the nodes behind each value (the
    text a report shows, which a study of many samples does not keep)."""
    where = where or {}
    requirements = {r.id: r for r in model.elements(Requirement)}
    derivation = nx.DiGraph()
    derivation.add_nodes_from(requirements)
    derivation.add_edges_from((u, v) for u, v, _ in model.edges(RelationKind.DERIVE))
    verdicts: dict[str, Verdict] = {}
    for rid in nx.topological_sort(derivation):  # child -> parent edges: children first
        req = requirements[rid]
        file, line = where.get(rid, ("", None))
        verdict = Verdict(
            id=rid, name=req.name, text=req.text, level=req.level, status=Status.NOT_VERIFIED,
            derived_from=model.derived_from(rid), children=model.derived_children(rid),
            satisfied_by=model.satisfied_by(rid), verified_by=model.verified_by(rid),
            source=req.source or (f"{file}:{line}" if file else ""), rationale=req.rationale,
        )
        _judge_leaf(model, evaluation, req, verdict, chains)
        if verdict.children:
            if req.criterion is None:
                verdict.message = ""
            own = [verdict.status] if req.criterion is not None else []
            kids = [verdicts[c].status for c in verdict.children]
            verdict.status = worst(own + kids)
            failing = [c for c in verdict.children if verdicts[c].status is not Status.PASS]
            if failing and not verdict.message:
                verdict.message = "derived requirements not passing: " + ", ".join(failing)
        verdicts[rid] = verdict
    return [verdicts[r] for r in sorted(verdicts)]


def summary(verdicts: list[Verdict]) -> dict[str, int]:
    """How many verdicts there are in all and with each status."""
    counts = {"total": len(verdicts), "pass": 0, "fail": 0, "error": 0, "not_verified": 0}
    key = {Status.PASS: "pass", Status.FAIL: "fail", Status.ERROR: "error", Status.NOT_VERIFIED: "not_verified"}
    for v in verdicts:
        counts[key[v.status]] += 1
    return counts
