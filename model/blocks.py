"""Small declaration helpers shared by the model modules (no physics here)."""

from __future__ import annotations

from collections.abc import Callable, Mapping

from mrdamper.sysml.domains import Domain
from mrdamper.sysml.elements import (
    BatchFunction,
    Binding,
    ConstraintBlock,
    ConstraintUsage,
    Parameter,
    ValueProperty,
)


def value(name: str, unit: str, default: float | None = None, doc: str = "",
          bounds: tuple[float, float] | None = None, domain: Domain = "real") -> ValueProperty:
    """A value property with its unit (and default, bounds, domain)."""
    return ValueProperty(name=name, unit=unit, default=default, doc=doc, bounds=bounds, domain=domain)


def block_input(name: str) -> Parameter:
    """An input that receives the values of a bound block (a road) as a mapping."""
    return Parameter(name=name, unit=None, block=True)


def text_input(name: str, choices: tuple[str, ...]) -> Parameter:
    """A text input limited to ``choices`` (a registered damper model, a controller)."""
    return Parameter(name=name, unit=None, choices=tuple(choices))


def positive_input(name: str, unit: str) -> Parameter:
    """A quantity input that must be positive (a duration, a time step)."""
    return Parameter(name=name, unit=unit, domain="positive")


def constraint(
    id: str,
    function: Callable[..., Mapping[str, float]],
    *,
    inputs: Mapping[str, str | None | Parameter],
    outputs: Mapping[str, str],
    equation: str,
    doc: str = "",
    name: str = "",
    defaults: Mapping[str, str] | None = None,
    requires: tuple[str, ...] = (),
    batch: BatchFunction | None = None,
) -> ConstraintBlock:
    """A constraint block: ``inputs``/``outputs`` map parameter names to units (None = text) or to
    a declared :class:`Parameter`; ``defaults`` are its promoted bindings (parameter: value path);
    ``batch`` computes many samples in one call (see :data:`~mrdamper.sysml.elements.BatchFunction`)."""
    params = [u if isinstance(u, Parameter) else Parameter(name=n, direction="in", unit=u) for n, u in inputs.items()]
    params += [Parameter(name=n, direction="out", unit=u) for n, u in outputs.items()]
    return ConstraintBlock(id=id, name=name, doc=doc, equation=equation, parameters=params, function=function,
                           defaults=dict(defaults or {}), requires=list(requires), batch_function=batch)


def use(id: str, type: str, owner: str, doc: str = "", name: str = "",
        constants: Mapping[str, str | float] | None = None, **bindings: str) -> ConstraintUsage:
    """A constraint usage in ``owner``'s parametric diagram; ``bindings`` as parameter=value path."""
    return ConstraintUsage(id=id, type=type, owner=owner, doc=doc, name=name, constants=dict(constants or {}),
                           bindings=[Binding(parameter=p, value=v) for p, v in bindings.items()])
