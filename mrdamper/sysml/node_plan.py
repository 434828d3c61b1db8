"""What the evaluator reads from the model for one node, read once per evaluation or batch.

A node's usage and block, how each of its inputs is found (a constant, converted once, or the
value paths it is bound to) and where each of its outputs goes (value path, unit, the block's
declared unit). The evaluator applies a plan to every sample of a batch: the graph lookups and
the unit parsing of constants (pint) are done once, not once per sample.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass

from mrdamper.errors import UnitError
from mrdamper.sysml.elements import ConstraintBlock, ConstraintUsage, Parameter, ValueProperty
from mrdamper.sysml.graph import SystemModel
from mrdamper.sysml.units import constant_value


@dataclass(frozen=True)
class InputRecord:
    """One input of a node: the value passed, its unit, and where it came from."""

    parameter: str
    value: float | str | Mapping[str, float | str]
    unit: str | None
    source: str  # value path (a block id for a block parameter), or "constant"


@dataclass(frozen=True)
class InputPlan:
    """How one input of a node is found: ``source`` the bound value path (a block id for a block
    parameter) and ``paths`` the value paths read, or, for an unbound parameter, ``constant``: the
    usage's constant in the parameter's unit, or the UnitError converting it gives."""

    param: Parameter
    source: str | None = None
    paths: tuple[str, ...] = ()
    constant: InputRecord | UnitError | None = None


@dataclass(frozen=True)
class OutputTarget:
    """A value an output of the node is bound to: its path and unit, and the output's declared unit."""

    path: str
    output: str
    unit: str
    declared: str


@dataclass(frozen=True)
class NodePlan:
    """What evaluating ``node_id`` reads from the model; ``error`` says why it cannot be evaluated
    (not a constraint usage of a known block), and then ``usage`` or ``block`` is None."""

    node_id: str
    usage: ConstraintUsage | None
    block: ConstraintBlock | None
    error: str
    inputs: tuple[InputPlan, ...]
    targets: tuple[OutputTarget, ...]


def node_plan(model: SystemModel, node_id: str) -> NodePlan:
    """The plan of ``node_id`` in ``model``."""
    usage = model.element(node_id)
    if not isinstance(usage, ConstraintUsage):
        return NodePlan(node_id, None, None, "not a constraint usage", (), _targets(model, node_id, None))
    if usage.type not in model:
        return NodePlan(node_id, None, None, f"its block {usage.type} is not in the model", (),
                        _targets(model, node_id, None))
    block = model.element(usage.type)
    if not isinstance(block, ConstraintBlock):
        return NodePlan(node_id, usage, None, f"{usage.type} is not a constraint block", (),
                        _targets(model, node_id, None))
    return NodePlan(node_id, usage, block, "", tuple(_input(model, usage, p) for p in block.inputs),
                    _targets(model, node_id, block))


def _input(model: SystemModel, usage: ConstraintUsage, param: Parameter) -> InputPlan:
    binding = usage.binding(param.name)
    if binding is None:
        try:
            return InputPlan(param, constant=constant_input(usage, param))
        except UnitError as err:
            return InputPlan(param, constant=err)
    paths = tuple(model.values(binding.value)) if param.block else (binding.value,)
    return InputPlan(param, binding.value, paths)


def constant_input(usage: ConstraintUsage, param: Parameter) -> InputRecord:
    """The usage's constant for an unbound parameter, in the parameter's unit; UnitError naming
    the usage when its unit does not fit."""
    raw = usage.constants[param.name]
    try:
        value = constant_value(raw, param.unit)
    except UnitError as err:  # its message quotes the constant
        raise UnitError(f"constant {param.name}: {err.message}", element=usage.id) from None
    return InputRecord(param.name, value, param.unit, "constant")


def _declared_unit(block: ConstraintBlock | None, name: str) -> str:
    param = block.parameter(name) if block is not None else None
    return (param.unit or "") if param else ""


def _targets(model: SystemModel, node_id: str, block: ConstraintBlock | None) -> tuple[OutputTarget, ...]:
    """The values the node's outputs are bound to, sorted by path, with the units ``block`` declares
    for them ("" without a block: a node that fails has no outputs to convert)."""
    edges = sorted(((v, d) for _, v, d in model.graph.out_edges(node_id, data=True) if d["kind"] == "bind"),
                   key=lambda e: e[0])
    out = []
    for path, attrs in edges:
        prop = model.element(path)
        unit = prop.unit if isinstance(prop, ValueProperty) else ""
        out.append(OutputTarget(path, attrs["name"], unit, _declared_unit(block, attrs["name"])))
    return tuple(out)
