"""Design variants as data: named parameter sets in ``variants/*.yaml``.

A variant document (one per source, as PyBaMM keeps one parameter set per paper)::

    variant: thesis
    doc: the geometry of thesis Table 4.3 as printed
    default: false          # exactly one variant of a project is the default
    extends: base-car       # optional: start from another variant's values
    generate: [optimized-geometry]   # optional: values computed by the model package
    values:
      MRDamper.Geometry.Piston.radius: {value: 20 mm, source: thesis Table 4.3}
      Road.Step.kind: step

A value is a quantity string (converted to the value property's unit), a bare number (only
for a dimensionless value, or 0) or a text; the long form adds its ``source``. Generators are functions of the model
package (``GENERATORS``: name -> callable taking a reader of the model's values,
``read(path, unit) -> magnitude``, and returning ``{value path: (magnitude, unit, source)}``),
for values that are computed, never typed in (the optimizer's design, from the model's own
targets: the reader sees the defaults and what earlier variants of the chain set). The reader
also reads a requirement's threshold by the requirement's id (``read("REQ-CMP-005", "mm")``:
the one threshold of a ``<``, ``<=``, ``>`` or ``>=`` criterion), so a design is made to the
limits the requirements state, not to a copy of them. A project without ``variants/`` has one
variant, ``base``: the model's own defaults.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping
from dataclasses import dataclass, field
from pathlib import Path

from pydantic import Field, ValidationError

from mrdamper.errors import LoadError, MrdamperError, UnitError, raise_all
from mrdamper.sysml.names import did_you_mean
from mrdamper.sysml.elements import Block, Element, Requirement, Strict, ValueProperty
from mrdamper.sysml.units import constant_value, convert
from mrdamper.verify.documents import load_document

BASE_VARIANT = "base"

Generated = Mapping[str, tuple[float | str, str, str]]  # path -> (magnitude or text, unit, source)
ModelValue = Callable[[str, str], float]  # (value path, unit) -> the value's magnitude in that unit
Generator = Callable[[ModelValue], Generated]


class ValueSpec(Strict):
    """A variant value written with its source: ``{value: 12 mm, source: ...}``."""
    value: str | float | int
    source: str = ""


class VariantDocument(Strict):
    """A ``variants/*.yaml`` document as written: name, doc, default flag, the variant it extends,
    generate hooks and values by path."""
    variant: str = Field(pattern=r"^[A-Za-z0-9][A-Za-z0-9_\-]*$")
    doc: str = ""
    default: bool = False
    extends: str | None = None
    generate: list[str] = Field(default_factory=list)
    values: dict[str, ValueSpec | str | float | int] = Field(default_factory=dict)


@dataclass(frozen=True)
class Assignment:
    """One value a variant sets: where it was written and what it says."""

    path: str
    raw: str | float
    source: str
    file: str
    line: int | None


@dataclass
class Variant:
    """A variant's own document and the values it sets (its ``extends`` chain not resolved)."""

    name: str
    doc: str
    default: bool
    extends: str | None
    generate: list[tuple[str, str, int | None]] = field(default_factory=list)  # (name, file, line)
    values: list[Assignment] = field(default_factory=list)
    file: str = ""
    extends_line: int | None = None  # where ``extends:`` is written


def load_variants(folder: Path) -> dict[str, Variant]:
    """Every variant document of a project (none: the single ``base`` variant)."""
    paths = sorted(folder.glob("*.yaml")) + sorted(folder.glob("*.yml")) if folder.is_dir() else []
    if not paths:
        return {BASE_VARIANT: Variant(BASE_VARIANT, "the model's own values", True, None)}
    found: dict[str, Variant] = {}
    problems: list[MrdamperError] = []
    for path in paths:
        try:
            doc, lines = load_document(path, VariantDocument)
        except MrdamperError as err:
            problems.extend(getattr(err, "problems", [err]))
            continue
        if doc.variant in found:
            problems.append(LoadError(f"variant {doc.variant!r} is declared twice (also in {found[doc.variant].file})",
                                      file=path, line=lines.line_of(("variant",))))
            continue
        values = [Assignment(p, v.value if isinstance(v, ValueSpec) else v,
                             v.source if isinstance(v, ValueSpec) else "", str(path), lines.line_of(("values", p)))
                  for p, v in doc.values.items()]
        generate = [(g, str(path), lines.line_of(("generate", i))) for i, g in enumerate(doc.generate)]
        found[doc.variant] = Variant(doc.variant, doc.doc, doc.default, doc.extends, generate, values, str(path),
                                     lines.line_of(("extends",)) if doc.extends is not None else None)
    defaults = [v for v in found.values() if v.default]
    if found and len(defaults) != 1:
        problems.append(LoadError(f"exactly one variant must say 'default: true', found {len(defaults)}",
                                  file=folder))
    raise_all(problems)
    return found


def default_variant(variants: Mapping[str, Variant]) -> str:
    """The name of the variant that says ``default: true``."""
    return next(name for name, v in variants.items() if v.default)


def resolve(variants: Mapping[str, Variant], name: str, *, where: Path) -> list[Variant]:
    """The chain of variants ``name`` extends, base first; LoadError for an unknown name or a loop."""
    chain: list[Variant] = []
    current: str | None = name
    while current is not None:
        if current not in variants:
            also = did_you_mean(current, variants)
            origin, line = (chain[-1].file, chain[-1].extends_line) if chain else (where, None)
            raise LoadError(f"unknown variant {current!r}{also}; choose one of {', '.join(sorted(variants))}",
                            file=origin, line=line)
        if any(v.name == current for v in chain):
            raise LoadError(f"variant {name!r} extends itself through {current!r}", file=variants[current].file)
        chain.append(variants[current])
        current = variants[current].extends
    return chain[::-1]


def thresholds(requirements: list[Element]) -> dict[str, tuple[float, str]]:
    """{requirement id: (threshold, unit)} of every requirement whose criterion has one threshold
    (``<``, ``<=``, ``>``, ``>=``): what a generator may read by the requirement's id."""
    found = {}
    for req in requirements:
        criterion = req.criterion if isinstance(req, Requirement) else None
        if criterion is not None and criterion.comparator in ("<", "<=", ">", ">=") and isinstance(
                criterion.threshold, float | int):
            found[req.id] = (float(criterion.threshold), criterion.unit)
    return found


def _reader(index: Mapping[str, ValueProperty], limits: Mapping[str, tuple[float, str]]) -> ModelValue:
    """``read(path, unit)``: the numeric value at ``path`` as it stands, or the threshold of the
    requirement ``path`` names (``limits``), converted to ``unit``."""
    def read(path: str, unit: str) -> float:
        if path in limits:
            threshold, given = limits[path]
            try:
                return convert(threshold, given, unit)
            except UnitError as err:
                raise LoadError(f"reads the threshold of {path} ({threshold:g} {given}), which is no quantity in "
                                f"{unit}: {err.message}") from None
        prop = index.get(path)
        if prop is None or prop.is_text or prop.default is None:
            also = did_you_mean(path, index)
            raise LoadError(f"reads {path!r}, which is no numeric value with a value nor a requirement with one "
                            f"threshold{also}")
        return convert(float(prop.default), prop.unit, unit)
    return read


def apply(elements: list[Element], chain: list[Variant], generators: Mapping[str, Generator],
          limits: Mapping[str, tuple[float, str]] | None = None, *, generate: bool = True) -> None:
    """Set the value properties a variant chain names (in place); every problem is reported.
    ``limits`` are the requirement thresholds a generator may read (:func:`thresholds`); with
    ``generate`` false the generators are only looked up, not run (a check that computes nothing).

    The stated values of the whole chain are set first, so a generator reads the values the
    variant finally has (a variant that extends ``optimized`` and changes the corner mass gets a
    damper designed for that mass); a generated value then gives way to a value stated by the
    generator's own variant or one later in the chain.
    """
    index = {f"{e.id}.{v.name}": v for e in elements if isinstance(e, Block) for v in e.values}
    problems: list[MrdamperError] = []
    for variant in chain:
        for assignment in variant.values:
            _assign(index, assignment, problems)
    for position, variant in enumerate(chain):
        stated_later = {a.path for later in chain[position:] for a in later.values}
        for name, file, line in variant.generate:
            if name not in generators:
                also = did_you_mean(name, generators)
                problems.append(LoadError(f"unknown generator {name!r}{also}", file=file, line=line))
                continue
            if not generate:
                continue
            try:
                generated = generators[name](_reader(index, limits or {}))
            except MrdamperError as err:
                detail = err.message if err.element is None else f"{err.element}: {err.message}"
                problems.append(LoadError(f"generator {name!r}: {detail}", file=file, line=line))
                continue
            for path, (raw, unit, source) in generated.items():
                if path not in stated_later:
                    _assign(index, Assignment(path, raw if unit == "" or isinstance(raw, str) else f"{raw!r} {unit}",
                                              source, file, line), problems)
    raise_all(problems)


def _assign(index: Mapping[str, ValueProperty], a: Assignment, problems: list[MrdamperError]) -> None:
    prop = index.get(a.path)
    if prop is None:
        also = did_you_mean(a.path, index)
        problems.append(LoadError(f"no value property {a.path!r}{also}", file=a.file, line=a.line))
        return
    try:
        value = a.raw if prop.is_text else constant_value(a.raw, prop.unit)
        if prop.is_text and not isinstance(value, str):
            raise UnitError(f"expects a text, got {a.raw!r}")
        prop.default = value
        if a.source:
            prop.source = a.source
    except MrdamperError as err:
        problems.append(LoadError(f"{a.path}: {err.message}", file=a.file, line=a.line))
    except ValidationError as err:
        message = err.errors()[0]["msg"].removeprefix("Value error, ")
        problems.append(LoadError(f"{a.path}: {message}", file=a.file, line=a.line))


__all__ = ["BASE_VARIANT", "Generator", "ModelValue", "Variant", "apply", "default_variant", "load_variants", "resolve",
           "thresholds"]
