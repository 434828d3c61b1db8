"""Requirement and analysis documents (YAML) as pydantic specs, with line-aware errors.

A requirement document::

    document: damper
    level: subsystem            # default level of its requirements
    requirements:
      - id: REQ-DMP-001
        text: The damper shall ...
        source: thesis 4.3, (4.6)
        derived_from: [REQ-SYS-004]
        satisfied_by: [MRDamper]
        verified_by: [PAR-VALVE-OFF]
        criterion: "PAR-VALVE-OFF.force >= 826 N"

An analysis document lists ``analyses:`` with id, type (a constraint block of the
model), constants, bindings (parameter: value path) and the requirements it verifies.
"""

from __future__ import annotations

import functools
import typing
from pathlib import Path
from typing import Any, TypeVar

from pydantic import BaseModel, Field, ValidationError, field_validator

from mrdamper.errors import LoadError, MrdamperError, raise_all
from mrdamper.sysml import criteria
from mrdamper.sysml.names import did_you_mean
from mrdamper.sysml.elements import (
    AnalysisCase,
    Binding,
    ElementId,
    Level,
    Requirement,
    Strict,
    text_or_number,
)
from mrdamper.verify.yamlio import LineIndex, load_yaml

S = TypeVar("S", bound=Strict)

class RequirementSpec(Requirement):
    """A requirement as written in YAML: the level may come from the document, the criterion
    may be a string (``'PAR-X.force >= 826 N'``)."""

    level: Level | None = None  # type: ignore[assignment]

    @field_validator("criterion", mode="before")
    @classmethod
    def _criterion_text(cls, value: Any) -> Any:
        return criteria.parse(value) if isinstance(value, str) else value


class RequirementDocument(Strict):
    """A ``requirements/*.yaml`` document: its name, a level for requirements without one, the
    requirements."""
    document: str = ""
    level: Level | None = None
    requirements: list[RequirementSpec]


class AnalysisSpec(Strict):
    """An analysis case as written: what it does not say comes from the document's ``defaults``."""

    id: ElementId
    type: ElementId | None = None
    name: str = ""
    doc: str = ""
    constants: dict[str, str | float | int | bool] = Field(default_factory=dict)
    bindings: dict[str, ElementId] = Field(default_factory=dict)
    verifies: list[ElementId] = Field(default_factory=list)


class AnalysisDefaults(Strict):
    """What every case of a document starts from; a case's own keys extend or replace these."""

    type: ElementId | None = None
    constants: dict[str, str | float | int | bool] = Field(default_factory=dict)
    bindings: dict[str, ElementId] = Field(default_factory=dict)


class AnalysisDocument(Strict):
    """An ``analyses/*.yaml`` document: the defaults every case starts from and the cases."""
    defaults: AnalysisDefaults = Field(default_factory=AnalysisDefaults)
    analyses: list[AnalysisSpec]


#: pydantic's error types whose message states a bound the value broke, not the value itself
_BOUND_ERRORS = frozenset({"greater_than", "greater_than_equal", "less_than", "less_than_equal", "multiple_of",
                           "too_short", "too_long", "string_too_short", "string_too_long"})


@functools.cache
def _known_keys(schema: type[BaseModel]) -> tuple[str, ...]:
    """Every key (field name and alias) of ``schema`` and of the models its fields hold, at any
    depth: the words an unknown key is compared with for a "did you mean"."""
    found: set[str] = set()
    pending: list[Any] = [schema]
    seen: set[Any] = set()
    while pending:
        kind = pending.pop()
        if kind in seen:
            continue
        seen.add(kind)
        if isinstance(kind, type) and issubclass(kind, BaseModel):
            for name, info in kind.model_fields.items():
                found.update(k for k in (name, info.alias) if k)
                pending.append(info.annotation)
        else:
            pending.extend(typing.get_args(kind))
    return tuple(sorted(found))


def _key_hint(key: str, schema: type[BaseModel] | None) -> str:
    """' (did you mean ...?)' for an unknown key close to one the schema knows at some level, or
    ' here (...)' for one it knows at another level (the keys are not told apart by level)."""
    known = _known_keys(schema) if schema is not None else ()
    if key in known:
        return " here (it is a key at another level of the document)"
    return did_you_mean(key, known)


def _where(loc: tuple[str | int, ...]) -> str:
    """A schema location as the messages write it: keys joined by dots (``plan.samples``,
    ``correlations.0.rho``), but a key that holds dots itself, a model value's path, set off by
    colons (``inputs: MRDamper.Fluid.viscosity: sigma``), as the loaders' own messages write it."""
    text = ""
    for part in map(str, loc):
        if "." in part:
            text += f": {part}:" if text else f"{part}:"
        elif text.endswith(":"):
            text += f" {part}"
        else:
            text += f".{part}" if text else part
    return text.rstrip(":") or "document"


def _validation_errors(err: ValidationError, path: Path, lines: LineIndex,
                       schema: type[BaseModel] | None = None) -> list[MrdamperError]:
    found: list[MrdamperError] = []
    for error in err.errors():
        loc = tuple(error["loc"])
        where = _where(loc)
        message = error["msg"].removeprefix("Value error, ")
        if error["type"] == "extra_forbidden":
            message = f"unknown key {loc[-1]!r}{_key_hint(str(loc[-1]), schema)}"
        elif error["type"] == "missing":
            message = f"missing key {loc[-1]!r}"
        elif error["type"] in _BOUND_ERRORS and isinstance(error.get("input"), int | float | str):
            message = f"{message}, got {error['input']!r}"
        found.append(LoadError(f"{where}: {message}", file=path, line=lines.line_of(loc)))
    return found


def load_document(path: Path, schema: type[S]) -> tuple[S, LineIndex]:
    """One YAML document validated against ``schema``; every schema problem is reported."""
    data, lines = load_yaml(path)
    if not isinstance(data, dict):
        raise LoadError("expected a mapping at the top of the document", file=path, line=1)
    try:
        return schema.model_validate(data), lines
    except ValidationError as err:
        raise_all(_validation_errors(err, path, lines, schema))
        raise  # unreachable: a ValidationError holds at least one error


Located = dict[str, tuple[str, int | None]]  # element id or "<id>.<field>" -> (file, line)

REQUIREMENT_FIELDS = ("criterion", "derived_from", "satisfied_by", "verified_by")


def load_requirements(path: Path) -> tuple[list[Requirement], Located]:
    """Requirements of one document, and where each (and each of its relation fields) is written."""
    doc, lines = load_document(path, RequirementDocument)
    found: list[Requirement] = []
    where: Located = {}
    problems: list[MrdamperError] = []
    for index, spec in enumerate(doc.requirements):
        level = spec.level or doc.level
        line = lines.line_of(("requirements", index))
        where[spec.id] = (str(path), line)
        for name in REQUIREMENT_FIELDS:
            where[f"{spec.id}.{name}"] = (str(path), lines.line_of(("requirements", index, name)))
        if level is None:
            problems.append(LoadError(f"requirement {spec.id} has no level (set it or the document's level)",
                                      file=path, line=line))
            continue
        found.append(Requirement.model_validate({**spec.model_dump(), "level": level}))
    raise_all(problems)
    return found, where


def load_analyses(path: Path) -> tuple[list[AnalysisCase], Located]:
    """Analysis cases of one document (each extending the document's ``defaults``), and where
    each case, its type and each of its constants and bindings is written."""
    doc, lines = load_document(path, AnalysisDocument)
    base = doc.defaults
    found: list[AnalysisCase] = []
    where: Located = {}
    problems: list[MrdamperError] = []
    for index, spec in enumerate(doc.analyses):
        loc = ("analyses", index)
        where[spec.id] = (str(path), lines.line_of(loc))
        for key in ("type", "verifies"):
            own = key in spec.model_fields_set
            where[f"{spec.id}.{key}"] = (str(path), lines.line_of((*loc, key) if own else ("defaults", key)))
        for field in ("constants", "bindings"):
            for name in {**getattr(base, field), **getattr(spec, field)}:
                written = (*loc, field, name) if name in getattr(spec, field) else ("defaults", field, name)
                where[f"{spec.id}.{field}.{name}"] = (str(path), lines.line_of(written))
        kind = spec.type or base.type
        if kind is None:
            problems.append(LoadError(f"analysis {spec.id} has no type (set it or the document's defaults.type)",
                                      file=path, line=lines.line_of(loc)))
            continue
        constants = {**base.constants, **spec.constants}
        bindings = {name: value for name, value in {**base.bindings, **spec.bindings}.items()
                    if name not in spec.constants}
        found.append(AnalysisCase(
            id=spec.id, name=spec.name, doc=spec.doc, type=kind,
            constants={k: text_or_number(v) for k, v in constants.items() if k not in spec.bindings},
            bindings=[Binding(parameter=k, value=v) for k, v in bindings.items()],
            verifies=spec.verifies,
        ))
    raise_all(problems)
    return found, where
