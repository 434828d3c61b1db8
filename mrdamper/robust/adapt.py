"""The model a study evaluates: the project's model with two adaptations, both by re-assembly
of its own elements (:func:`mrdamper.sysml.assembly.assemble`), never by editing the graph.

- *sampled computed values*: a value a usage computes (the calibrated viscosity) is cut from its
  producer, so that in the study's model a sample's override is its only source (the evaluator
  would keep an override over a producer's output anyway); the producer still runs for its
  other outputs.
- *held usages* (``hold:`` of a study): decisions taken once at design time, such as the PID
  gains tuned on the nominal car, keep their nominal outputs in every sample. The usage is
  replaced by one of the same id, owner, outputs and (for a case) verified requirements, typed
  by a constant block that returns the nominal outputs; its inputs are dropped.
"""

from __future__ import annotations

from collections.abc import Iterable

from mrdamper.errors import ModelError
from mrdamper.sysml.assembly import assemble
from mrdamper.sysml.elements import ConstraintBlock, ConstraintUsage, Element
from mrdamper.sysml.evaluator import Evaluation, NodeStatus
from mrdamper.sysml.graph import SystemModel

HELD_PREFIX = "Held"


def held_block_id(usage_id: str) -> str:
    """The id of the constant block that replaces a held usage."""
    return f"{HELD_PREFIX}.{usage_id}"


def _constant_block(usage: ConstraintUsage, model: SystemModel, evaluation: Evaluation) -> ConstraintBlock:
    result = evaluation.nodes.get(usage.id)
    if result is None or result.status is not NodeStatus.OK:
        why = ("it was not evaluated" if result is None
               else f"its nominal evaluation is {result.status}: {result.message}")
        raise ModelError(f"cannot hold it at its nominal outputs: {why}", element=usage.id)
    block = model.element(usage.type)
    if not isinstance(block, ConstraintBlock):
        raise ModelError(f"{usage.type} is not a constraint block", element=usage.id)
    outputs = dict(result.outputs)

    def nominal_outputs() -> dict[str, float]:
        return dict(outputs)

    return ConstraintBlock(id=held_block_id(usage.id), name=f"{usage.id} held", function=nominal_outputs,
                           equation=f"the nominal outputs of {usage.id}", parameters=list(block.outputs))


def _held(usage: ConstraintUsage, model: SystemModel, evaluation: Evaluation) -> list[Element]:
    block = _constant_block(usage, model, evaluation)
    names = {p.name for p in block.outputs}
    kept = [b for b in usage.bindings if b.parameter in names]
    return [block, usage.model_copy(update={"type": block.id, "bindings": kept, "constants": {}})]


def study_model(model: SystemModel, evaluation: Evaluation, *, sampled: Iterable[str] = (),
                held: Iterable[str] = ()) -> SystemModel:
    """The model with the computed ones of ``sampled`` cut free and the ``held`` usages at their
    nominal outputs (``evaluation``, the nominal one); ``model`` itself when there is nothing to do."""
    held = set(held)
    cut: dict[str, set[str]] = {}
    for path in sampled:
        producer = model.producer(path)
        if producer in held:
            raise ModelError(f"cannot sample {path}: the held usage {producer} computes it", element=path)
        if producer is not None:
            cut.setdefault(producer, set()).add(path)
    if not cut and not held:
        return model
    elements: list[Element] = []
    for element in model.elements(Element):
        if isinstance(element, ConstraintUsage) and element.id in held:
            elements += _held(element, model, evaluation)
            continue
        if isinstance(element, ConstraintUsage) and element.id in cut:
            kept = [b for b in element.bindings if b.value not in cut[element.id]]
            element = element.model_copy(update={"bindings": kept})
        elements.append(element)
    adapted, issues = assemble(model.name, elements)
    if issues:
        raise ModelError(f"adapting the model for the study broke it: {issues[0].message}", element=issues[0].element)
    return adapted


__all__ = ["HELD_PREFIX", "held_block_id", "study_model"]
