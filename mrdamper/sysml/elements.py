"""The metamodel: SysML-style element types as strict pydantic models.

Every element has a stable string ``id`` (frozen). References to other elements are
kept as ids, never as objects, so the graph (:mod:`mrdamper.sysml.graph`) owns the
structure. Owned features (ports, value properties, constraint parameters) have a
``name``; their id in the graph is ``<owner id>.<name>``.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping
from dataclasses import dataclass, field
from enum import StrEnum
from typing import Annotated, Any, ClassVar, Literal

import numpy as np
from pydantic import Field, field_validator, model_validator

from mrdamper.sysml import domains
from mrdamper.sysml.criteria import Criterion
from mrdamper.sysml.domains import Domain
from mrdamper.sysml.strict import Strict, check_unit

ID_PATTERN = r"^[A-Za-z][A-Za-z0-9_\-]*(\.[A-Za-z0-9_][A-Za-z0-9_\-]*)*$"
NAME_PATTERN = r"^[A-Za-z_][A-Za-z0-9_]*$"

ElementId = Annotated[str, Field(pattern=ID_PATTERN, min_length=1)]
FeatureName = Annotated[str, Field(pattern=NAME_PATTERN, min_length=1)]


class RelationKind(StrEnum):
    """Kinds of graph edges."""

    COMPOSITION = "composition"
    CONNECT = "connect"
    FLOW = "flow"
    BIND = "bind"
    SATISFY = "satisfy"
    VERIFY = "verify"
    DERIVE = "derive"
    REFINE = "refine"
    TRACE = "trace"
    ALLOCATE = "allocate"
    OWNS = "owns"  # a block owns its ports and value properties


class Element(Strict):
    """Anything with an id, a human name and documentation."""

    kind: ClassVar[str] = "element"
    id: ElementId = Field(frozen=True)
    name: str = ""
    doc: str = ""

    @property
    def label(self) -> str:
        """The name, else the last dotted segment of the id."""
        return self.name or self.id.rsplit(".", 1)[-1]


class Feature(Strict):
    """A named feature owned by an element (port, value property, parameter)."""

    kind: ClassVar[str] = "feature"
    name: FeatureName = Field(frozen=True)
    doc: str = ""


class ValueProperty(Feature):
    """A value of a block: a number with a unit (and domain, bounds) or a text with choices."""

    kind: ClassVar[str] = "value"
    unit: str = ""
    default: float | str | None = None
    bounds: tuple[float, float] | None = None
    domain: Domain = "real"
    choices: tuple[str, ...] | None = None
    source: str = ""

    _unit = field_validator("unit")(check_unit)

    @property
    def is_text(self) -> bool:
        """True for a text value: it has ``choices`` or a text default."""
        return self.choices is not None or isinstance(self.default, str)

    @model_validator(mode="after")
    def _default_within_domain(self) -> ValueProperty:
        if self.bounds is not None and self.bounds[0] > self.bounds[1]:
            raise ValueError(f"bounds of {self.name} are reversed: {self.bounds}")
        if self.default is not None:
            why = domains.problem(self.default, domain=self.domain, choices=self.choices, bounds=self.bounds,
                                  unit=self.unit)
            if why:
                raise ValueError(f"{self.name}: {why}")
        return self


class Port(Feature):
    """A port: the quantity it carries, its unit and direction (``in``/``out``/``inout``)."""

    kind: ClassVar[str] = "port"
    direction: Literal["in", "out", "inout"] = "inout"
    quantity: str = ""
    unit: str = ""

    _unit = field_validator("unit")(check_unit)


class Part(Feature):
    """A part property: a named usage of a block inside another block."""

    kind: ClassVar[str] = "part"
    type: ElementId


class Connector(Strict):
    """Connects two ends ``part.port`` (or a bare ``port`` of the owner) inside a block."""

    kind: ClassVar[str] = "connector"
    name: FeatureName = Field(frozen=True)
    source: str
    target: str
    doc: str = ""


class Block(Element):
    """A block: parts typed by blocks, ports, value properties and connectors."""

    kind: ClassVar[str] = "block"
    parts: list[Part] = Field(default_factory=list)
    ports: list[Port] = Field(default_factory=list)
    values: list[ValueProperty] = Field(default_factory=list)
    connectors: list[Connector] = Field(default_factory=list)


class External(Element):
    """Something outside the system boundary (road, tire, mount) with its own ports."""

    kind: ClassVar[str] = "external"
    ports: list[Port] = Field(default_factory=list)


class ItemFlow(Element):
    """An item (data or physical quantity) flowing from one element or port to another."""

    kind: ClassVar[str] = "flow"
    item: str
    source: ElementId
    target: ElementId
    unit: str = ""
    view: Literal["boundary", "value_stream", "ibd"] = "ibd"

    _unit = field_validator("unit")(check_unit)


class Parameter(Feature):
    """A constraint parameter: a quantity in ``unit``, a text (``unit=None``, optionally limited
    to ``choices``), or, with ``block=True``, the values of a block (a road, a damper
    parameter set) passed as a mapping ``{value name: value in its declared unit}``."""

    kind: ClassVar[str] = "parameter"
    direction: Literal["in", "out"] = "in"
    unit: str | None = ""
    domain: Domain = "real"
    choices: tuple[str, ...] | None = None
    block: bool = False

    @field_validator("unit")
    @classmethod
    def _unit_known(cls, unit: str | None) -> str | None:
        return None if unit is None else check_unit(unit)

    @property
    def is_text(self) -> bool:
        """True for a text parameter: no unit and not a block parameter."""
        return self.unit is None and not self.block


@dataclass(frozen=True)
class Outcome:
    """What a constraint callable may return instead of a plain mapping.

    ``values`` holds the output parameters (floats in their declared units);
    ``series`` holds evidence arrays (time histories) the reports may plot; ``measures``
    names, for an output read off one series (a peak force off the force history), that
    series, so a plot can draw the requirement's threshold on it.
    """

    values: Mapping[str, float]
    series: Mapping[str, np.ndarray] = field(default_factory=dict)
    measures: Mapping[str, str] = field(default_factory=dict)  # output name -> series it is read from


ConstraintFunction = Callable[..., Mapping[str, float] | Outcome]
#: A constraint function over a batch: the keyword arguments of each sample in, one result per
#: sample out (the outputs :data:`ConstraintFunction` would return, or the exception it would raise).
#: One that takes a keyword ``reference`` is also given the node's call in a reference evaluation
#: (a study's nominal design), e.g. to start an iterative solver there: {} when the node did not
#: succeed there, None without a reference evaluation.
BatchFunction = Callable[..., list[Any]]


class ConstraintBlock(Element):
    """A parametric constraint: typed parameters and the callable that evaluates it.

    The callable receives every ``in`` parameter as a keyword argument (a float in the
    parameter's unit, a string for a text parameter, a mapping for a block parameter) and
    returns the ``out`` parameters as floats in their units (a mapping or an :class:`Outcome`).
    ``defaults`` binds parameters by name unless a usage binds or sets them itself (promoted
    inputs, as OpenMDAO promotes them); ``requires`` holds relations between inputs that a
    usage's constants must meet (``"dt < duration"``), checked when the project loads.
    """

    kind: ClassVar[str] = "constraint"
    equation: str = ""
    parameters: list[Parameter]
    function: ConstraintFunction = Field(exclude=True)
    batch_function: BatchFunction | None = Field(default=None, exclude=True)
    defaults: dict[str, str] = Field(default_factory=dict)
    requires: list[str] = Field(default_factory=list)

    def parameter(self, name: str) -> Parameter | None:
        """The parameter called ``name``, None if there is none."""
        return next((p for p in self.parameters if p.name == name), None)

    @property
    def inputs(self) -> list[Parameter]:
        """The ``in`` parameters, in declaration order."""
        return [p for p in self.parameters if p.direction == "in"]

    @property
    def outputs(self) -> list[Parameter]:
        """The ``out`` parameters, in declaration order."""
        return [p for p in self.parameters if p.direction == "out"]


class Binding(Strict):
    """Binds a constraint parameter to a value path (``Block.value``)."""

    parameter: FeatureName
    value: ElementId


class ConstraintUsage(Element):
    """A use of a constraint block inside a block's parametric diagram.

    ``bindings`` tie parameters to value properties; ``constants`` fix inputs (a
    quantity string such as ``'10 s'`` or a text). Unbound outputs become values
    ``<usage id>.<parameter>``.
    """

    kind: ClassVar[str] = "usage"
    type: ElementId
    owner: ElementId | None = None
    bindings: list[Binding] = Field(default_factory=list)
    constants: dict[str, str | float] = Field(default_factory=dict)

    def binding(self, parameter: str) -> Binding | None:
        """The binding of ``parameter``, None if the usage does not bind it."""
        return next((b for b in self.bindings if b.parameter == parameter), None)


class AnalysisCase(ConstraintUsage):
    """An analysis or verification case: a scenario that yields values for requirements."""

    kind: ClassVar[str] = "analysis"
    verifies: list[ElementId] = Field(default_factory=list)


Level = Literal["stakeholder", "system", "subsystem", "component"]


class Requirement(Element):
    """A requirement: a 'shall' text, its level, relations and an optional criterion."""

    kind: ClassVar[str] = "requirement"
    text: str = Field(min_length=1)
    level: Level
    source: str = ""
    rationale: str = ""
    derived_from: list[ElementId] = Field(default_factory=list)
    satisfied_by: list[ElementId] = Field(default_factory=list)
    verified_by: list[ElementId] = Field(default_factory=list)
    criterion: Criterion | None = None


class Function(Element):
    """A FAST function (verb-noun): ``how`` children, leaves allocated to blocks."""

    kind: ClassVar[str] = "function"
    how: list[ElementId] = Field(default_factory=list)
    allocated_to: list[ElementId] = Field(default_factory=list)


ELEMENT_TYPES: tuple[type[Element], ...] = (
    Block,
    External,
    ItemFlow,
    ConstraintBlock,
    ConstraintUsage,
    AnalysisCase,
    Requirement,
    Function,
)


def text_or_number(value: Any) -> str | float:
    """Normalise a constant to ``str`` or ``float`` (YAML may give ints)."""
    if isinstance(value, bool):
        return str(value).lower()
    if isinstance(value, int | float):
        return float(value)
    return str(value)
