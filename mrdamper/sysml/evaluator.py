"""The parametric evaluator.

Evaluates constraint usages and analysis cases in dependency order
(``networkx.topological_generations``), converting every bound value to the
parameter's unit with pint, caching each node's result by a hash of everything it depends
on (:meth:`Evaluator._key`; the store is :class:`~mrdamper.sysml.disk_cache.EvaluationCache`,
in memory or on disk), and recording provenance (the inputs that produced each value) and
the time per node. A node that raises is an ERROR that reaches every node downstream; an
output that is NaN is an ERROR of the values it feeds (not of its sibling outputs); neither is
cached (it runs again next time, so a failure is never hidden by an old entry). An infinite
output (a response that never settles) is a value, and the verdicts judge it.
"""

from __future__ import annotations

import functools
import hashlib
import inspect
import json
import math
import time
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, field
from enum import StrEnum
from typing import Any

import numpy as np

from mrdamper.errors import ModelError, MrdamperError, UnitError
from mrdamper.sysml.disk_cache import EvaluationCache, ResultCache
from mrdamper.sysml.elements import ConstraintBlock, Outcome, ValueProperty
from mrdamper.sysml.graph import SystemModel
from mrdamper.sysml.node_plan import InputRecord, NodePlan, node_plan
from mrdamper.sysml.units import convert

__all__ = ["Evaluation", "Evaluator", "InputRecord", "NodeResult", "NodeStatus", "ValueRecord", "function_digest"]


class NodeStatus(StrEnum):
    """The status of a node or value: computed, failed, or missing an input."""
    OK = "ok"
    ERROR = "error"
    UNAVAILABLE = "unavailable"  # an input has no value (nothing computes it)


@dataclass
class NodeResult:
    """The evaluation of one usage or analysis case."""

    id: str
    status: NodeStatus
    inputs: list[InputRecord] = field(default_factory=list)
    outputs: dict[str, float] = field(default_factory=dict)
    series: dict[str, np.ndarray] = field(default_factory=dict)
    seconds: float = 0.0  # charged to this evaluation: samples of a batch that share one computation split it
    cached: bool = False  # served by the cache
    computed: bool = False  # its function ran in this evaluation
    message: str = ""
    cause: str | None = None  # the upstream node whose failure reached this one
    measures: dict[str, str] = field(default_factory=dict)  # output -> the series it is measured on
    batch_fallback: str = ""  # why the block's batch function did not give this result (it was tried and failed)


@dataclass(frozen=True)
class ValueRecord:
    """A value in the store: magnitude in ``unit``, its producer and status."""

    path: str
    value: float | str | None
    unit: str
    source: str  # producing node id, or "default"
    status: NodeStatus = NodeStatus.OK
    message: str = ""


@dataclass
class Evaluation:
    """All node results and the resulting value store."""

    nodes: dict[str, NodeResult]
    values: dict[str, ValueRecord]
    order: list[list[str]]

    def value(self, path: str) -> ValueRecord | None:
        """The value record at ``path``, None if the evaluation has none."""
        return self.values.get(path)

    @property
    def computed(self) -> list[str]:
        """The nodes whose function ran in this evaluation (not served by the cache), sorted."""
        return sorted(n for n, r in self.nodes.items() if r.computed)


Progress = Callable[[str, int, int], None]  # (node id, nodes done before it, nodes in all)


class Evaluator:
    """Evaluates a :class:`SystemModel`, reusing the results in ``cache``.

    ``code_version`` (a digest of the code the functions run, see
    :func:`~mrdamper.sysml.disk_cache.source_digest`) enters every cache key, so changed code
    never meets an old result. Pass one cache (an :class:`EvaluationCache`, or any
    :class:`ResultCache`) to several evaluators to share results (keys hold every input);
    without one each evaluator keeps its own, in memory. ``progress`` is told each node
    before it is evaluated. ``keep_series`` False drops the time histories a node computes (and
    the measures that point into them) as soon as it returns: what a study of many samples,
    which needs the values only, keeps in memory.
    """

    def __init__(self, code_version: str = "", cache: ResultCache | None = None,
                 progress: Progress | None = None, *, keep_series: bool = True) -> None:
        self.code_version = code_version
        self._cache: ResultCache = EvaluationCache() if cache is None else cache
        self._progress = progress
        self._keep_series = keep_series

    def evaluate(self, model: SystemModel, overrides: Mapping[str, float | str] | None = None) -> Evaluation:
        """Evaluate every node. ``overrides`` replace value defaults (in the value's unit)."""
        return self.evaluate_batch(model, [overrides or {}])[0]

    def evaluate_batch(self, model: SystemModel, samples: Sequence[Mapping[str, float | str]], *,
                       reference: Evaluation | None = None) -> list[Evaluation]:
        """Evaluate every node once for each set of overrides in ``samples``, node by node: the
        samples a node has to compute go to its block's ``batch_function`` in one call when it has
        one (to ``function`` one by one otherwise), and samples whose inputs agree are computed once.
        Each evaluation is what :meth:`evaluate` of its overrides gives, to the solvers' tolerance;
        what a batch function computed is not cached (it may depend on the batch's other samples).
        When the batch function fails as a whole (raises, or gives a result count other than the
        call count) the samples run one by one; when none of them then fails, the batch function
        failed on good samples (a bug in it) and their ``NodeResult.batch_fallback`` says why.
        A batch function that takes ``reference`` is given the node's call in ``reference`` (an
        evaluation of the same model, e.g. the nominal design): a mapping, empty when the node
        did not succeed there, or None without a reference evaluation; given one, it computes
        even a single sample, so that what a sample gets need not depend on the rest of its
        batch."""
        stores = [self._defaults(model, overrides) for overrides in samples]
        nodes: list[dict[str, NodeResult]] = [{} for _ in stores]
        order = model.usage_order()
        total = sum(len(generation) for generation in order)
        done = 0
        for generation in order:
            for node_id in generation:
                if self._progress is not None:
                    self._progress(node_id, done, total)
                plan = node_plan(model, node_id)  # read once for every sample
                for k, result in enumerate(self._evaluate_node(plan, stores, _call_in(reference, node_id))):
                    nodes[k][node_id] = result
                    _store_outputs(plan, result, stores[k])
                done += 1
        return [Evaluation(nodes=n, values=v, order=order) for n, v in zip(nodes, stores, strict=True)]

    def inputs(self, model: SystemModel, node_id: str, values: Mapping[str, ValueRecord]) -> list[InputRecord]:
        """What the constraint function of ``node_id`` would be called with, given ``values`` (an
        evaluation's values, perhaps changed): the converted inputs, without running it.
        ModelError when an input has no usable value or the node is not a constraint usage of a block."""
        plan = node_plan(model, node_id)
        if plan.error:
            raise ModelError(plan.error, element=node_id)
        inputs, failed = _gather(plan, values)
        if failed is not None:
            raise ModelError(failed.message, element=node_id)
        return inputs

    # -- internals ------------------------------------------------------------------
    @staticmethod
    def _defaults(model: SystemModel, overrides: Mapping[str, float | str]) -> dict[str, ValueRecord]:
        values: dict[str, ValueRecord] = {}
        for vid in model.ids("value"):
            prop = model.element(vid)
            if not isinstance(prop, ValueProperty):
                continue
            if vid in overrides:
                raw = overrides[vid]
                number = isinstance(raw, int | float) and not isinstance(raw, bool) and math.isfinite(raw)
                ok = isinstance(raw, str) if prop.is_text else number
                kept = raw if isinstance(raw, str) else (float(raw) if ok else None)
                values[vid] = ValueRecord(vid, kept if ok else None, prop.unit, "override",
                                          NodeStatus.OK if ok else NodeStatus.ERROR,
                                          "" if ok else f"override of {vid} is not a valid value: {raw!r}")
            elif prop.default is not None:
                values[vid] = ValueRecord(vid, prop.default, prop.unit, "default")
        return values

    def _evaluate_node(self, plan: NodePlan, stores: list[dict[str, ValueRecord]],
                       reference: dict[str, Any] | None = None) -> list[NodeResult]:
        """The node's result in each store: cached, failed on its inputs, or computed
        (``reference``: the node's call in a reference evaluation, for its batch function)."""
        node_id, usage, block = plan.node_id, plan.usage, plan.block
        if plan.error or usage is None or block is None:
            return [NodeResult(node_id, NodeStatus.ERROR, message=plan.error) for _ in stores]
        results: list[NodeResult | None] = []
        pending: dict[str, list[tuple[int, list[InputRecord], float]]] = {}  # key -> (sample, inputs, seconds)
        for k, values in enumerate(stores):
            started = time.perf_counter()
            result, inputs, key = self._prepare(plan, values, started)
            results.append(result)
            if result is None:
                pending.setdefault(key, []).append((k, inputs, time.perf_counter() - started))
        computed, fallback = self._compute(block, [(key, group[0][1]) for key, group in pending.items()], reference)
        for key, raw, seconds, batched in computed:
            share = seconds / len(pending[key])  # equal inputs: computed once, its time split among them
            for k, inputs, prepared in pending[key]:
                # a batch function's result may depend on the batch (a solver started from its first
                # sample, without a reference), so a shared cache never serves it to another evaluation
                results[k] = self._finish(node_id, block, key, inputs, raw, share + prepared, cache=not batched)
                results[k].batch_fallback = fallback  # type: ignore[union-attr]
        return results  # type: ignore[return-value]

    def _prepare(self, plan: NodePlan, values: dict[str, ValueRecord],
                 started: float) -> tuple[NodeResult | None, list[InputRecord], str]:
        """The result of a node that needs no computing (an input failed, the cache has it) or
        None, with the node's inputs and cache key."""
        try:
            inputs, failed = _gather(plan, values)
        except MrdamperError as err:
            return NodeResult(plan.node_id, NodeStatus.ERROR, message=str(err)), [], ""
        if failed is not None:
            failed.inputs = inputs
            return failed, inputs, ""
        key = self._key(plan.node_id, plan.block, inputs)  # type: ignore[arg-type] # a plan without error has one
        hit = self._cache.get(key)
        if hit is None:
            return None, inputs, key
        outputs, series, measures = hit
        return NodeResult(plan.node_id, NodeStatus.OK, inputs, dict(outputs), dict(series),
                          time.perf_counter() - started, cached=True, measures=dict(measures)), inputs, key

    @staticmethod
    def _compute(block: ConstraintBlock, work: list[tuple[str, list[InputRecord]]],
                 reference: dict[str, Any] | None = None) -> tuple[list[tuple[str, Any, float, bool]], str]:
        """Run the block on each (key, inputs): (key, what the function returned or raised, seconds
        spent apart from the preparation, whether the batch function gave it), and why the batch
        function did not ("" when it did, was not tried, or failed because a sample fails alone
        too). A batch that fails as a whole runs sample by sample, so that an error is charged to
        the sample that causes it."""
        calls = [_call(inputs) for _, inputs in work]
        fallback = ""
        batch = block.batch_function
        takes_reference = batch is not None and bool(work) and _takes_reference(batch)  # read once
        if batch is not None and (len(work) > 1 or (takes_reference and reference is not None and len(work) == 1)):
            started = time.perf_counter()
            raws, fallback = _batch_call(batch, calls, reference if takes_reference else _NO_REFERENCE)
            if raws is not None:
                share = (time.perf_counter() - started) / len(calls)
                return [(key, raw, share, True) for (key, _), raw in zip(work, raws, strict=True)], ""
        done = []
        for (key, _), call in zip(work, calls, strict=True):
            started = time.perf_counter()
            try:
                raw = block.function(**call)
            except Exception as err:  # noqa: BLE001 - any solver failure becomes an ERROR verdict
                raw = err
            done.append((key, raw, time.perf_counter() - started, False))
        if any(isinstance(raw, Exception) for _, raw, _, _ in done):
            fallback = ""  # a sample that fails alone explains the batch's failure; its ERROR says so
        return done, fallback

    def _finish(self, node_id: str, block: ConstraintBlock, key: str, inputs: list[InputRecord], raw: Any,
                seconds: float, *, cache: bool = True) -> NodeResult:
        """The computed result of a node from what its function returned (kept in the cache when
        ``cache``) or raised (an ERROR, never cached)."""
        try:
            if isinstance(raw, Exception):
                raise raw
            outputs, series, measures = _outputs(block, raw)
        except Exception as err:  # noqa: BLE001 - any solver failure becomes an ERROR verdict
            return NodeResult(node_id, NodeStatus.ERROR, inputs, seconds=seconds,
                              message=f"{type(err).__name__}: {err}", computed=True)
        if not self._keep_series:
            series, measures = {}, {}
        if cache and not any(math.isnan(v) for v in outputs.values()):  # a NaN is an ERROR downstream: not kept
            self._cache.put(key, (outputs, series, measures))
        return NodeResult(node_id, NodeStatus.OK, inputs, outputs, series, seconds, measures=measures,
                          computed=True)

    def _key(self, node_id: str, block: ConstraintBlock, inputs: list[InputRecord]) -> str:
        """The content address of a node's result: the node, its constraint block, the
        function (qualified name, source text, defaults and closure), ``code_version`` and
        every input in canonical form (``repr`` of each float, mappings sorted)."""
        payload = {
            "node": node_id,
            "block": block.id,
            "function": f"{block.function.__module__}.{getattr(block.function, '__qualname__', '')}",
            "source": function_digest(block.function),
            "code": self.code_version,
            "inputs": [[i.parameter, _canonical(i.value), i.unit] for i in inputs],
        }
        return hashlib.sha256(json.dumps(payload, sort_keys=True).encode()).hexdigest()


def _call_in(evaluation: Evaluation | None, node_id: str) -> dict[str, Any] | None:
    """The keyword arguments the node's function had in ``evaluation``: None without an
    evaluation, {} when the evaluation has no successful result of the node."""
    if evaluation is None:
        return None
    result = evaluation.nodes.get(node_id)
    if result is None or result.status is not NodeStatus.OK:
        return {}
    return _call(result.inputs)


def _call(inputs: list[InputRecord]) -> dict[str, Any]:
    """The keyword arguments of a constraint function given these inputs."""
    return {i.parameter: i.value for i in inputs}


def _takes_reference(function: Callable[..., object]) -> bool:
    try:
        return "reference" in inspect.signature(function).parameters
    except (TypeError, ValueError):  # no signature to read
        return False


_NO_REFERENCE = object()  # for a batch function that takes no reference (None is a reference's "no evaluation")


def _batch_call(function: Callable[..., Any], calls: list[dict[str, Any]],
                reference: Any = _NO_REFERENCE,  # noqa: ANN401 - a call mapping, None, or the marker
                ) -> tuple[list[Any] | None, str]:
    """What a batch function returns for ``calls`` (and ``reference``, the node's reference call,
    unless :data:`_NO_REFERENCE`: for a function that takes none), or None and why not (it
    raised, or returned something other than a list of one result per call)."""
    try:
        raws = function(calls) if reference is _NO_REFERENCE else function(calls, reference=reference)
    except Exception as err:  # noqa: BLE001 - the caller runs the samples one by one
        return None, f"{type(err).__name__}: {err}"
    if not isinstance(raws, list) or len(raws) != len(calls):
        got = f"{len(raws)} result{'' if len(raws) == 1 else 's'}" if isinstance(raws, list) else \
            f"a {type(raws).__name__}"
        return None, f"returned {got} for {len(calls)} calls"
    return raws, ""


@functools.cache
def function_digest(function: Callable[..., object]) -> str:
    """A hash of a function's source text, default arguments and closure values (``repr``);
    a function without retrievable source is known by its defaults and closure only."""
    try:
        source = inspect.getsource(function)
    except (OSError, TypeError):
        source = ""
    cells = [_contents(cell) for cell in getattr(function, "__closure__", None) or ()]
    extra = repr((getattr(function, "__defaults__", None), getattr(function, "__kwdefaults__", None), cells))
    return hashlib.sha256((source + "\0" + extra).encode()).hexdigest()


def _contents(cell: object) -> object:
    try:
        return cell.cell_contents  # type: ignore[attr-defined]
    except ValueError:  # a cell not yet bound
        return None


def _canonical(value: float | str | Mapping[str, float | str]) -> str:
    """A stable text of an input for the cache key (``repr`` keeps every float digit)."""
    if isinstance(value, Mapping):
        return "{" + ", ".join(f"{k}: {_canonical(v)}" for k, v in sorted(value.items())) + "}"
    return repr(value)


def _outputs(block: ConstraintBlock, raw: Any) -> tuple[dict[str, float], dict[str, np.ndarray], dict[str, str]]:
    if isinstance(raw, Outcome):
        mapping, series, measures = raw.values, dict(raw.series), dict(raw.measures)
    elif isinstance(raw, Mapping):
        mapping, series, measures = raw, {}, {}
    else:
        raise TypeError(f"{block.id} returned {type(raw).__name__}, expected a mapping of outputs")
    outputs: dict[str, float] = {}
    for param in block.outputs:
        if param.name not in mapping:
            raise KeyError(f"{block.id} did not return output {param.name!r}")
        outputs[param.name] = float(mapping[param.name])
    return outputs, series, measures


def _gather(plan: NodePlan, values: Mapping[str, ValueRecord]) -> tuple[list[InputRecord], NodeResult | None]:
    """The node's inputs from ``values`` (a sample's store) by its plan, or, with the inputs read
    so far, the result of a node an input of which has no usable value. A constant whose unit does
    not fit raises its UnitError."""
    inputs: list[InputRecord] = []
    for item in plan.inputs:
        param = item.param
        if item.source is None:
            if isinstance(item.constant, UnitError):
                raise item.constant.with_traceback(None)
            inputs.append(item.constant)  # type: ignore[arg-type] # an unbound parameter's plan holds it
            continue
        for path in item.paths:
            record = values.get(path)
            if record is None:
                return inputs, NodeResult(plan.node_id, NodeStatus.UNAVAILABLE,
                                          message=f"input {param.name} <- {path} has no value")
            if record.status is not NodeStatus.OK or record.value is None:
                return inputs, NodeResult(plan.node_id, record.status, message=f"input {param.name} <- "
                                          f"{path}: {record.message}",
                                          cause=record.source if record.source not in ("default", "override")
                                          else None)
        if param.block:
            record_values = {p.rpartition(".")[2]: values[p].value for p in item.paths}
            inputs.append(InputRecord(param.name, record_values, None, item.source))  # type: ignore[arg-type]
            continue
        record = values[item.source]
        if param.unit is None or isinstance(record.value, str):
            inputs.append(InputRecord(param.name, record.value, None, item.source))  # type: ignore[arg-type]
        else:
            value = convert(record.value, record.unit, param.unit or "")  # type: ignore[arg-type] # a number here
            inputs.append(InputRecord(param.name, value, param.unit, item.source))
    return inputs, None


def _store_outputs(plan: NodePlan, result: NodeResult, values: dict[str, ValueRecord]) -> None:
    """Put the node's outputs (or its failure) into the values they are bound to in ``values``."""
    for target in plan.targets:
        path = target.path
        if path in values and values[path].source == "override":
            continue  # an override of a computed value replaces what its producer computes
        if result.status is NodeStatus.OK and math.isnan(result.outputs[target.output]):
            # one undefined output is an ERROR of the values it feeds, not of its siblings
            values[path] = ValueRecord(path, None, target.unit, result.id, NodeStatus.ERROR,
                                       f"output {target.output} is not a number")
        elif result.status is NodeStatus.OK:
            values[path] = ValueRecord(path, convert(result.outputs[target.output], target.declared, target.unit),
                                       target.unit, result.id)
        else:
            values[path] = ValueRecord(path, None, target.unit, result.cause or result.id, result.status,
                                       result.message)
