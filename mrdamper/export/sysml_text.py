"""The whole model in SysML v2 textual notation.

This module is longer than 500 lines because it is one writer over one grammar: every
``_write_*`` shares the writer, the path table and the name quoting, and splitting it would
pass that state between modules for no reader's benefit.

Layout (one top package named after the model, nested packages for the views):

- ``Units``: the units the standard library's SI package lacks (``percent``, ``'in'``),
  each declared by its conversion to an SI unit, so every ``[unit]`` literal resolves.
- ``Structure``: a ``port def`` per carried quantity, a ``part def`` per block (attributes
  typed by ISQ value types with SI unit literals, ports, parts, ``connection ... connect``,
  bounds as ``assert constraint``), a ``part def`` per external, and ``part def Context``
  holding the root blocks and externals, the item flows (``flow ... from ... to``) and the
  constraint usages with their parameter bindings (``in p = path;``, ``bind``);
  ``part context : Context`` is the usage every path starts from.
- ``Parametrics``: a ``constraint def`` per constraint block (``in``/``out`` parameters;
  the equation, which is prose, in its ``doc``).
- ``RequirementDefinitions``: a ``requirement def`` per requirement with its text as
  ``doc``, the measured value bound to the criterion's value path and ``require
  constraint { ... }``; ``Requirements``: a usage of each, ``dependency`` for derivation
  and ``satisfy ... by ...``.
- ``Verification``: a ``verification`` per verifying usage or analysis case with
  ``objective { verify ...; }``.
- ``Functions``: the FAST functions as ``action def`` with their ``how`` children as
  actions, and ``allocate ... to ...`` of those actions.

A usage is never named like a definition of its own namespace that types it (``action fn_1_1 :
'FN-1.1'``, ``part ext_road : 'EXT-Road'``): a checker such as longeron resolves the type to the
usage itself and reports a specialization cycle.

Model ids are kept as names: a plain identifier as is, anything else (``MRDamper.Fluid``,
``REQ-SYS-001``) as a quoted name ``'MRDamper.Fluid'``.
"""

from __future__ import annotations

import math
import re
from mrdamper.errors import UnitError
from mrdamper.export.views import Results, composition_parent
from mrdamper.sysml.elements import (
    AnalysisCase,
    Block,
    ConstraintBlock,
    ConstraintUsage,
    Criterion,
    External,
    Function,
    ItemFlow,
    Port,
    RelationKind,
    Requirement,
    ValueProperty,
)
from mrdamper.sysml import criteria
from mrdamper.sysml.graph import SystemModel
from mrdamper.sysml.units import parse_unit

KEYWORDS = frozenset("""
about abstract accept action actor after alias all allocate allocation analysis and as assert assign assoc assume
at attribute behavior bind binding bool by calc case chains class classifier comment composite concern conjugate
conjugates conjugation connect connection connector const constant constraint crosses datatype decide def default
defined dependency derived differences disjoining disjoint do doc else end entry enum event exhibit exit expose expr
false feature featured featuring filter first flow for fork frame from function hastype if implies import in
include individual inout interaction interface intersects inv inverse inverting istype item join language library
locale loop member merge message meta metaclass metadata multiplicity namespace new nonunique not null objective
occurrence of or ordered out package parallel part perform port portion predicate private protected public
redefines redefinition ref references render rendering rep require requirement return satisfy send snapshot
specialization specializes stakeholder standard state step struct subclassifier subject subset subsets subtype
succession terminate then timeslice to transition true type typed typing unions until use var variant variation
verification verify via view viewpoint when while xor
""".split())

_IDENTIFIER = re.compile(r"^[A-Za-z_][A-Za-z0-9_]*$")
_UNIT_LITERAL = re.compile(r"^[A-Za-z0-9_*/^.() -]+$")

# ISQ value types by a unit of their dimension (first match wins)
ISQ_TYPES: tuple[tuple[str, str], ...] = (
    ("m", "LengthValue"), ("kg", "MassValue"), ("s", "DurationValue"), ("A", "ElectricCurrentValue"),
    ("K", "ThermodynamicTemperatureValue"), ("m/s", "SpeedValue"), ("m/s^2", "AccelerationValue"),
    ("N", "ForceValue"), ("Pa", "PressureValue"), ("Hz", "FrequencyValue"), ("Wb", "MagneticFluxValue"),
    ("T", "MagneticFluxDensityValue"), ("m^3/s", "VolumeFlowRateValue"), ("J", "EnergyValue"),
    ("W", "PowerValue"), ("A/Wb", "ReluctanceValue"), ("Pa*s", "DynamicViscosityValue"), ("m^2", "AreaValue"),
    ("m^3", "VolumeValue"), ("V", "ElectricPotentialValue"), ("ohm", "ResistanceValue"),
    ("A/m", "MagneticFieldStrengthValue"),
)

IMPORTS = ("ISQ::*", "SI::*", "ScalarValues::*", "Quantities::*", "MeasurementReferences::*", "Units::*")

# unit symbols the standard library's SI package declares; any other symbol is declared in ``Units``
SI_SYMBOLS = frozenset("""
g m kg s A K mol cd Bq C F Gy H Hz J kat lm lx N Pa rad S sr Sv T V W Wb d eV h min L nm mm cm km mL mN kJ MJ GJ kW
""".split())
# long names of SI units whose symbol is spelt otherwise there (``'°'`` degree, ``'Ω'`` ohm)
SI_NAMES = frozenset(("degree", "ohm", "radian", "steradian", "litre", "minute", "hour", "day"))


def name(element_id: str) -> str:
    """A SysML name for an id: the id itself, quoted when it is not a plain identifier."""
    if _IDENTIFIER.match(element_id) and element_id not in KEYWORDS:
        return element_id
    return "'" + element_id.replace("\\", "\\\\").replace("'", "\\'") + "'"


def doc(text: str) -> str:
    """A ``doc`` comment (a ``*/`` inside the text is broken up)."""
    return "doc /* " + " ".join(text.replace("*/", "* /").split()) + " */"


def number(value: float) -> str:
    """A number literal with 10 significant digits."""
    return f"{value:.10g}"


def value_type(unit: str | None) -> str:
    """The ISQ value type of a unit (``N`` -> ``ForceValue``); ``Real``/``String`` otherwise."""
    if unit is None:
        return "String"
    if unit.strip() in ("", "1", "-"):
        return "Real"
    try:
        dims = parse_unit(unit).dimensionality
    except UnitError:
        return "ScalarQuantityValue"
    for reference, isq in ISQ_TYPES:
        if parse_unit(reference).dimensionality == dims:
            return isq
    return "ScalarQuantityValue"


def quantity(value: float, unit: str) -> str:
    """A literal with its SI unit, ``0.5 [m/s]`` (no brackets for a dimensionless number)."""
    if unit.strip() in ("", "1", "-") or not _UNIT_LITERAL.match(unit):
        return number(value)
    return f"{number(value)} [{unit_expression(unit)}]"


def unit_expression(unit: str) -> str:
    """A unit as a SysML expression: symbols that are keywords (``in`` for inch) are quoted."""
    return re.sub(r"[A-Za-z_]+", lambda m: f"'{m[0]}'" if m[0] in KEYWORDS else m[0], unit)


def _camel(text: str) -> str:
    return "".join(w[:1].upper() + w[1:] for w in re.split(r"[^A-Za-z0-9]+", text) if w)


def port_def_name(port: Port) -> str:
    """The name of a port's ``port def``: its quantity (else its name) in CamelCase + ``Port``."""
    return _camel(port.quantity or port.name) + "Port"


class _Writer:
    """Indented lines."""

    def __init__(self) -> None:
        self.lines: list[str] = []
        self.depth = 0

    def line(self, text: str = "") -> None:
        self.lines.append(("    " * self.depth + text) if text else "")

    def open(self, head: str) -> None:
        self.line(head + " {")
        self.depth += 1

    def close(self) -> None:
        self.depth -= 1
        self.line("}")

    def imports(self, *, leave_out: str = "") -> None:
        for namespace in IMPORTS:
            if namespace != leave_out:
                self.line(f"private import {namespace};")


class Paths:
    """Feature paths from ``Structure::context`` to every block, external and value."""

    def __init__(self, model: SystemModel) -> None:
        self.model = model
        self.parents = composition_parent(model)

    @staticmethod
    def usage_name(block_id: str) -> str:
        """The usage name of a block or external: its id in snake_case (``system`` if nothing is left)."""
        snake = re.sub(r"(?<=[a-z0-9])(?=[A-Z])|[^A-Za-z0-9]+", "_", block_id).lower().strip("_")
        return name(snake or "system")

    def block(self, block_id: str) -> str:
        """The path of a block's usage inside ``Context``."""
        parent = self.parents.get(block_id)
        if parent is None:
            return self.usage_name(block_id)
        part = next(n for n, t in self.model.parts(parent) if t == block_id)
        return f"{self.block(parent)}.{name(part)}"

    def end(self, element_id: str) -> str:
        """A flow end, an allocation target or a bound element: a block, an external, a port or a value."""
        kind = self.model.kind(element_id)
        if kind == "block":
            return self.block(element_id)
        if kind == "external":
            return self.usage_name(element_id)
        return self.value(element_id)

    def value(self, value_id: str) -> str:
        """The path of a value (or port): through its owning block or external, ``usage.output`` for an
        output of a constraint usage or analysis, the quoted id for an unowned one."""
        owner = self.model.owner(value_id)
        feature = name(value_id.rsplit(".", 1)[-1])
        if owner is None:
            return name(value_id)
        if self.model.kind(owner) == "block":
            return f"{self.block(owner)}.{feature}"
        if self.model.kind(owner) == "external":
            return f"{self.usage_name(owner)}.{feature}"
        return f"{name(owner)}.{feature}"  # an output of a constraint usage or analysis case

    def outside(self, path: str) -> str:
        """The same path seen from outside the Structure package."""
        return f"Structure::context.{path}"


def _unit_symbols(model: SystemModel) -> set[str]:
    """Every unit symbol (``in``, ``percent``, ``mm``) in a unit of the model's values, ports, flows and criteria."""
    units = [f.unit for f in model.elements(ItemFlow)]
    units += [r.criterion.unit for r in model.elements(Requirement) if r.criterion is not None]
    for block in model.elements(Block):
        units += [v.unit for v in block.values] + [p.unit for p in block.ports]
    for block in model.elements(ConstraintBlock):
        units += [p.unit for p in block.parameters]
    return {symbol for unit in units if unit and _UNIT_LITERAL.match(unit)
            for symbol in re.findall(r"[A-Za-z_]+", unit)}


def unit_declaration(symbol: str) -> str | None:
    """A SysML unit declaration for a symbol the SI package lacks (``in``: a LengthUnit of 0.0254 m;
    ``deg``: an alias of SI's degree), or None when it needs none or has no ISQ quantity with an SI
    reference unit."""
    if symbol in SI_SYMBOLS or symbol in SI_NAMES:
        return None
    try:
        unit = parse_unit(symbol)
    except UnitError:
        return None
    long_name = f"{unit:D}"
    if long_name in SI_NAMES:
        return f"alias {name(symbol)} for SI::{long_name};"
    if unit.dimensionless:
        unit_type, reference = "DimensionOneUnit", "one"
        factor = (1 * unit).to("dimensionless").magnitude
    else:
        isq = value_type(symbol)
        reference = next((ref for ref, typ in ISQ_TYPES if typ == isq), "")
        if reference not in SI_SYMBOLS:
            return None
        unit_type, factor = isq.removesuffix("Value") + "Unit", (1 * unit).to(reference).magnitude
    short = f"<{name(symbol)}> " if long_name != symbol else ""
    return (f"attribute {short}{name(long_name)} : {unit_type} {{ :>> unitConversion : ConversionByConvention "
            f"{{ :>> referenceUnit = {reference}; :>> conversionFactor = {number(factor)}; }} }}")


def _write_units(w: _Writer, model: SystemModel) -> None:
    w.open("package Units")
    w.line(doc("The units the standard library's SI package does not declare, by their conversion to an SI unit."))
    w.imports(leave_out="Units::*")
    for symbol in sorted(_unit_symbols(model)):
        declaration = unit_declaration(symbol)
        if declaration is not None:
            w.line(declaration)
    w.close()


def _port_defs(model: SystemModel) -> dict[str, Port]:
    found: dict[str, Port] = {}
    for port_id in model.ids("port"):
        port = model.element(port_id)
        if isinstance(port, Port):
            found.setdefault(port_def_name(port), port)
    return found


def _write_structure(w: _Writer, model: SystemModel, paths: Paths) -> None:
    w.open("package Structure")
    w.line(doc("Blocks (BDD), ports and connectors (IBD), the context with item flows and parametrics."))
    w.imports()
    w.line("private import Parametrics::*;")
    for def_name, port in sorted(_port_defs(model).items()):
        w.open(f"port def {def_name}")
        w.line(f"out attribute value : {value_type(port.unit)};")
        w.close()
    for block in model.elements(Block):
        _write_block(w, block)
    for external in model.elements(External):
        w.open(f"part def {name(external.id)}")
        w.line(doc(external.label + (f": {external.doc}" if external.doc else "")))
        for port in external.ports:
            w.line(_port_usage(port))
        w.close()
    _write_context(w, model, paths)
    w.line("part context : Context;")
    w.close()


def _port_usage(port: Port) -> str:
    conjugate = "~" if port.direction == "in" else ""
    return f"port {name(port.name)} : {conjugate}{port_def_name(port)};"


def _write_block(w: _Writer, block: Block) -> None:
    w.open(f"part def {name(block.id)}")
    w.line(doc(block.label + (f": {block.doc}" if block.doc else "")))
    for value in block.values:
        w.line(_attribute(value))
    for port in block.ports:
        w.line(_port_usage(port))
    for part in block.parts:
        w.line(f"part {name(part.name)} : {name(part.type)};")
    features = {f.name for f in (*block.values, *block.ports, *block.parts)}
    for conn in block.connectors:
        ends = [".".join(name(s) for s in end.split(".")) for end in (conn.source, conn.target)]
        label = conn.name + "_connection" if conn.name in features else conn.name  # one name per member
        w.line(f"connection {name(label)} connect {ends[0]} to {ends[1]};")
    for value in block.values:
        if value.bounds is not None:
            terms = [f"{name(value.name)} {op} {quantity(bound, value.unit)}"
                     for op, bound in zip((">=", "<="), value.bounds, strict=True) if math.isfinite(bound)]
            if terms:  # an infinite end bounds nothing
                w.line(f"assert constraint {name(value.name + '_bounds')} {{ {' and '.join(terms)} }}")
    w.close()


def _attribute(value: ValueProperty) -> str:
    note = f" {{ {doc(value.doc)} }}" if value.doc else ";"
    if value.is_text:
        text = f' = "{value.default}"' if value.default is not None else ""
        return f"attribute {name(value.name)} : ScalarValues::String{text}{note}"
    default = f" = {quantity(value.default, value.unit)}" if value.default is not None else ""
    return f"attribute {name(value.name)} : {value_type(value.unit)}{default}{note}"


def _write_context(w: _Writer, model: SystemModel, paths: Paths) -> None:
    w.open("part def Context")
    w.line(doc(f"The context of {model.name}: root blocks, externals, item flows and parametrics."))
    for root in model.roots():
        w.line(f"part {paths.usage_name(root)} : {name(root)};")
    for external in model.ids("external"):
        w.line(f"part {paths.usage_name(external)} : {name(external)};")  # a usage is never named like its def
    for flow in model.elements(ItemFlow):
        unit = f" [{unit_expression(flow.unit)}]" if flow.unit else ""
        w.open(f"flow {name(flow.id)} from {paths.end(flow.source)} to {paths.end(flow.target)}")
        w.line(doc(f"{flow.view}: {flow.item}{unit}"))
        w.close()
    for usage in model.elements(ConstraintUsage):
        _write_usage(w, model, usage, paths)
    w.close()


def _write_usage(w: _Writer, model: SystemModel, usage: ConstraintUsage, paths: Paths) -> None:
    kind = "analysis case" if isinstance(usage, AnalysisCase) else "constraint usage"
    owner = f" in {usage.owner}" if usage.owner else ""
    w.open(f"constraint {name(usage.id)} : {name(usage.type)}")
    w.line(doc(f"{kind}{owner}: {usage.label}" + (f". {usage.doc}" if usage.doc else "")))
    block = model.element(usage.type) if usage.type in model else None
    outputs: list[tuple[str, str]] = []
    for binding in usage.bindings:
        param = block.parameter(binding.parameter) if isinstance(block, ConstraintBlock) else None
        if param is not None and param.direction == "out":
            outputs.append((binding.parameter, binding.value))
        else:
            w.line(f"in {name(binding.parameter)} = {paths.end(binding.value)};")
    for parameter, constant in sorted(usage.constants.items()):
        literal = number(constant) if isinstance(constant, float) else '"' + str(constant).replace('"', "'") + '"'
        w.line(f"in {name(parameter)} = {literal};")
    w.close()
    for parameter, value in outputs:
        w.line(f"bind {paths.value(value)} = {name(usage.id)}.{name(parameter)};")


def _write_parametrics(w: _Writer, model: SystemModel) -> None:
    w.open("package Parametrics")
    w.line(doc("Constraint blocks: parameters with units; the equation (with its thesis number) as doc."))
    w.imports()
    for block in model.elements(ConstraintBlock):
        w.open(f"constraint def {name(block.id)}")
        w.line(doc(" ".join(t for t in (block.label, block.equation, block.doc) if t)))
        for param in block.parameters:
            w.line(f"{param.direction} {name(param.name)} : {value_type(param.unit)};")
        w.close()
    w.close()


def require_expression(criterion: Criterion, measured: str = "measured") -> str:
    """The criterion as a boolean SysML expression over ``measured`` (its accepted interval)."""
    if criterion.comparator in ("<", "<=", ">", ">="):
        return f"{measured} {criterion.comparator} {quantity(criterion.threshold, criterion.unit)}"
    lo, hi = criteria.interval(criterion)
    return f"{measured} >= {quantity(lo, criterion.unit)} and {measured} <= {quantity(hi, criterion.unit)}"


def _write_requirements(w: _Writer, model: SystemModel, paths: Paths, results: Results) -> None:
    requirements = list(model.elements(Requirement))
    w.open("package RequirementDefinitions")
    w.line(doc("One requirement def per requirement: its text, its measured value and criterion."))
    w.imports()
    for req in requirements:
        w.open(f"requirement def {name(req.id)}")
        w.line(doc(req.text))
        if req.criterion is not None:
            measured = paths.outside(paths.value(req.criterion.value)) if req.criterion.value in model else None
            binding = f" = {measured}" if measured else ""
            w.line(f"attribute measured : {value_type(req.criterion.unit)}{binding};")
            w.line(f"require constraint {{ {require_expression(req.criterion)} }}")
        w.close()
    w.close()
    w.open("package Requirements")
    w.line(doc("The requirement usages, their derivation, and which blocks satisfy them."))
    w.imports()
    for req in requirements:
        w.open(f"requirement {name(req.id)} : RequirementDefinitions::{name(req.id)}")
        notes = [f"{req.level} requirement: {req.label}"]
        if req.source:
            notes.append(f"source: {req.source}")
        verdict = results.verdicts.get(req.id)
        if verdict is not None:
            notes.append(f"verdict: {verdict.status.value}")
        w.line(doc("; ".join(notes)))
        w.close()
    for child, parent, _ in model.edges(RelationKind.DERIVE):
        w.line(f"dependency {name(child + ' derives from ' + parent)} from {name(child)} to {name(parent)};")
    for block, req, _ in model.edges(RelationKind.SATISFY):
        w.line(f"satisfy {name(req)} by {paths.outside(paths.end(block))};")
    w.close()


def _write_verification(w: _Writer, model: SystemModel) -> None:
    verifies: dict[str, list[str]] = {}
    for case, req, _ in model.edges(RelationKind.VERIFY):
        verifies.setdefault(case, []).append(req)
    w.open("package Verification")
    w.line(doc("Each constraint usage or analysis case that verifies requirements, as a verification."))
    w.imports()
    for case in sorted(verifies):
        w.open(f"verification {name(case)}")
        w.line(doc(f"evaluates Structure::context.{name(case)}"))
        w.open("objective")
        for req in verifies[case]:
            w.line(f"verify Requirements::{name(req)};")
        w.close()
        w.close()
    w.close()


def _write_functions(w: _Writer, model: SystemModel, paths: Paths) -> None:
    w.open("package Functions")
    w.line(doc("FAST: each function's how-children as actions; leaves allocated to blocks."))
    for function in model.elements(Function):
        if not function.how:
            w.line(f"action def {name(function.id)} {{ {doc(function.label)} }}")
            continue
        w.open(f"action def {name(function.id)}")
        w.line(doc(function.label + (f": {function.doc}" if function.doc else "")))
        for child in function.how:
            w.line(f"action {Paths.usage_name(child)} : {name(child)};")
        w.close()
    for function, block, _ in model.edges(RelationKind.ALLOCATE):
        w.line(f"allocate {_function_usage(model, function)} to {paths.outside(paths.end(block))};")
    w.close()


def _function_usage(model: SystemModel, function_id: str) -> str:
    """The action usage that stands for a function (``'FN-1'::fn_1_1``), or its def when it is a root."""
    parent = next((f.id for f in model.elements(Function) if function_id in f.how), None)
    if parent is None:
        return name(function_id)
    return f"{name(parent)}::{Paths.usage_name(function_id)}"


def render(model: SystemModel, results: Results | None = None) -> str:
    """The SysML v2 text of the whole model (verdicts, when given, appear in the docs)."""
    results = results or Results()
    paths = Paths(model)
    w = _Writer()
    w.open(f"package {name(model.name)}")
    w.line(doc(f"{model.name}, exported by mrdamper from the model graph."))
    w.imports()
    _write_units(w, model)
    _write_structure(w, model, paths)
    _write_parametrics(w, model)
    _write_requirements(w, model, paths, results)
    _write_verification(w, model)
    _write_functions(w, model, paths)
    w.close()
    return "\n".join(w.lines) + "\n"


def exported_names(model: SystemModel) -> dict[str, list[str]]:
    """What :func:`render` declares, by construct, as SysML names (for read-back checks)."""
    paths = Paths(model)
    ports: list[str] = []
    for block in model.elements(Block):
        ports += [f"{block.id}.{p.name}" for p in block.ports]
    return {
        "part_defs": [name(b) for b in model.ids("block")] + [name(e) for e in model.ids("external")],
        "ports": ports,
        "requirements": [name(r) for r in model.ids("requirement")],
        "satisfy": [f"{name(r)} by {paths.outside(paths.end(b))}" for b, r, _ in model.edges(RelationKind.SATISFY)],
        "verify": [f"{name(c)} verifies {name(r)}" for c, r, _ in model.edges(RelationKind.VERIFY)],
    }
