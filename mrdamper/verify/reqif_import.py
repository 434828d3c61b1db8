"""A ReqIF file (ours, StrictDoc's, DOORS', Polarion's) as requirement documents in the project format.

Reading is namespace-agnostic and needs only the standard library. Each ``SPEC-OBJECT``
whose text attribute (``ReqIF.Text``, ``Text``, ``Statement``, ``Description``, ``Object
Text``) is not empty becomes a requirement: its id is ``ReqIF.ForeignID`` (or the object's
IDENTIFIER), its name ``ReqIF.Name``; ``Source``, ``Rationale``, ``Criterion`` and
``Requirement level`` are kept when present. A ``SPEC-RELATION`` between two requirements
is a derivation (source derived from target, whatever the relation type is called:
derive, parent, trace, refine...); one whose type names satisfy or verify links a model
element (an object without text) to the requirement it satisfies or verifies.

Every requirement goes into the document of the first ``SPECIFICATION`` that lists it
(objects in no specification into one named after the file). A requirement with no level
gets one from its derivation depth (a root is a stakeholder requirement, its children
system requirements, then subsystem and component), and the document says so.

A malformed file, a relation or hierarchy entry that points at no object, a duplicate id
or a requirement the project format refuses raises :class:`LoadError` naming the file and
the element; nothing is written until every document validated.
"""

from __future__ import annotations

import re
import xml.etree.ElementTree as ET
from collections.abc import Iterator
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, get_args

import networkx as nx
import yaml
from pydantic import ValidationError

from mrdamper import atomic
from mrdamper.errors import LoadError
from mrdamper.sysml.elements import Level
from mrdamper.verify.documents import RequirementDocument, RequirementSpec

LEVELS: tuple[str, ...] = get_args(Level)

# normalised attribute long names (lower case, letters and digits only) -> requirement field
FIELD_NAMES: dict[str, str] = {
    "reqifforeignid": "id", "foreignid": "id", "uid": "id",
    "reqifname": "name", "name": "name", "title": "name",
    "reqiftext": "text", "text": "text", "statement": "text", "description": "text", "objecttext": "text",
    "requirementlevel": "level", "level": "level",
    "source": "source", "rationale": "rationale", "criterion": "criterion",
}
RELATION_FIELDS = ("derived_from", "satisfied_by", "verified_by")


@dataclass(frozen=True)
class SpecObject:
    """One ``SPEC-OBJECT``: its IDENTIFIER and its attribute values by field (see FIELD_NAMES)."""

    identifier: str
    fields: dict[str, str]

    @property
    def id(self) -> str:
        """The requirement id: its foreign-id attribute (``ReqIF.ForeignID``, ``ForeignID``,
        ``UID``), else its IDENTIFIER."""
        return self.fields.get("id") or self.identifier

    @property
    def is_requirement(self) -> bool:
        """True when the object has a text: objects without one are model elements."""
        return bool(self.fields.get("text"))


@dataclass(frozen=True)
class SpecRelation:
    """One ``SPEC-RELATION``: IDENTIFIER, the relation type's name, source and target objects."""

    identifier: str
    kind: str
    source: str
    target: str


@dataclass
class ReqIFContent:
    """What a ReqIF file holds that requirement documents need."""

    path: Path
    objects: dict[str, SpecObject] = field(default_factory=dict)
    relations: list[SpecRelation] = field(default_factory=list)
    specifications: list[tuple[str, list[str]]] = field(default_factory=list)  # (title, object identifiers)


@dataclass(frozen=True)
class ImportedDocument:
    """A requirement document ready to write: its file name and its YAML data."""

    file_name: str
    data: dict[str, Any]
    note: str = ""


def _local(tag: str) -> str:
    return tag.rsplit("}", 1)[-1]


def _children(element: ET.Element, name: str) -> Iterator[ET.Element]:
    return (child for child in element if _local(child.tag) == name)


def _first(element: ET.Element, *path: str) -> ET.Element | None:
    for name in path:
        found = next(_children(element, name), None)
        if found is None:
            return None
        element = found
    return element


def _all(element: ET.Element, name: str) -> Iterator[ET.Element]:
    return (e for e in element.iter() if _local(e.tag) == name)


def _ref(element: ET.Element, wrapper: str) -> str | None:
    holder = _first(element, wrapper)
    if holder is None or len(holder) == 0:
        return None
    return (holder[0].text or "").strip() or None


def _normalise(name: str) -> str:
    return re.sub(r"[^a-z0-9]", "", name.lower())


def _parse(path: Path) -> ET.Element:
    try:
        root = ET.parse(path).getroot()
    except ET.ParseError as err:
        raise LoadError(f"malformed XML: {err.msg}", file=path, line=err.position[0]) from None
    except OSError as err:
        raise LoadError(f"cannot read: {err.strerror}", file=path) from None
    if _local(root.tag) != "REQ-IF":
        raise LoadError(f"not a ReqIF file: the root element is <{_local(root.tag)}>, not <REQ-IF>", file=path)
    return root


def _definitions(content: ET.Element) -> tuple[dict[str, str], dict[str, str]]:
    """Attribute definition id -> long name, enum value id -> long name."""
    attributes = {d.get("IDENTIFIER", ""): d.get("LONG-NAME") or d.get("IDENTIFIER", "")
                  for holder in _all(content, "SPEC-ATTRIBUTES") for d in holder}
    enums = {v.get("IDENTIFIER", ""): v.get("LONG-NAME") or v.get("IDENTIFIER", "")
             for v in _all(content, "ENUM-VALUE")}
    return attributes, enums


def _value_text(value: ET.Element, enums: dict[str, str]) -> str:
    kind = _local(value.tag).removeprefix("ATTRIBUTE-VALUE-")
    if kind == "XHTML":
        holder = _first(value, "THE-VALUE")
        return " ".join("".join(holder.itertext()).split()) if holder is not None else ""
    if kind == "ENUMERATION":
        holder = _first(value, "VALUES")
        refs = [(r.text or "").strip() for r in holder] if holder is not None else []
        return ", ".join(enums.get(r, r) for r in refs)
    return value.get("THE-VALUE", "")


def _object(obj: ET.Element, attributes: dict[str, str], enums: dict[str, str], path: Path) -> SpecObject:
    identifier = obj.get("IDENTIFIER", "")
    if not identifier:
        raise LoadError("a SPEC-OBJECT has no IDENTIFIER", file=path)
    fields: dict[str, str] = {}
    holder = _first(obj, "VALUES")
    for value in holder if holder is not None else ():
        definition = _ref(value, "DEFINITION")
        if definition not in attributes:
            raise LoadError(f"attribute value refers to unknown attribute definition {definition!r}",
                            file=path, element=identifier)
        key = FIELD_NAMES.get(_normalise(attributes[definition]))
        text = _value_text(value, enums).strip()
        if key is not None and text and key not in fields:
            fields[key] = text
    return SpecObject(identifier, fields)


def _relations(content: ET.Element, objects: dict[str, SpecObject], path: Path) -> list[SpecRelation]:
    types = {t.get("IDENTIFIER", ""): t.get("LONG-NAME") or t.get("IDENTIFIER", "")
             for t in _all(content, "SPEC-RELATION-TYPE")}
    found = []
    for relation in _all(content, "SPEC-RELATION"):
        identifier = relation.get("IDENTIFIER", "")
        ends = {wrapper: _ref(relation, wrapper) for wrapper in ("SOURCE", "TARGET", "TYPE")}
        for wrapper in ("SOURCE", "TARGET"):
            if ends[wrapper] not in objects:
                raise LoadError(f"{wrapper} refers to no SPEC-OBJECT (dangling reference {ends[wrapper]!r})",
                                file=path, element=f"SPEC-RELATION {identifier}")
        if ends["TYPE"] not in types:
            raise LoadError(f"TYPE refers to no SPEC-RELATION-TYPE ({ends['TYPE']!r})",
                            file=path, element=f"SPEC-RELATION {identifier}")
        found.append(SpecRelation(identifier, types[ends["TYPE"]], ends["SOURCE"], ends["TARGET"]))  # type: ignore[arg-type]
    return found


def _specifications(content: ET.Element, objects: dict[str, SpecObject], path: Path) -> list[tuple[str, list[str]]]:
    found = []
    for spec in _all(content, "SPECIFICATION"):
        listed = []
        for entry in _all(spec, "SPEC-HIERARCHY"):
            target = _ref(entry, "OBJECT")
            if target not in objects:
                raise LoadError(f"OBJECT refers to no SPEC-OBJECT (dangling reference {target!r})",
                                file=path, element=f"SPEC-HIERARCHY {entry.get('IDENTIFIER', '')}")
            listed.append(target)
        found.append((spec.get("LONG-NAME") or spec.get("IDENTIFIER", ""), listed))
    return found


def read_reqif(path: Path) -> ReqIFContent:
    """The objects, relations and specifications of a ReqIF file; :class:`LoadError` if malformed."""
    path = Path(path)
    content = _first(_parse(path), "CORE-CONTENT", "REQ-IF-CONTENT")
    if content is None:
        raise LoadError("no CORE-CONTENT/REQ-IF-CONTENT element", file=path)
    attributes, enums = _definitions(content)
    objects: dict[str, SpecObject] = {}
    for obj in _all(content, "SPEC-OBJECT"):
        parsed = _object(obj, attributes, enums, path)
        objects[parsed.identifier] = parsed
    return ReqIFContent(path, objects, _relations(content, objects, path), _specifications(content, objects, path))


def _relation_field(relation: SpecRelation, source: SpecObject, target: SpecObject,
                    path: Path) -> tuple[str, str, str]:
    """(field, requirement identifier, related identifier) that a relation adds to a requirement."""
    kind = _normalise(relation.kind)
    where = {"file": path, "element": f"SPEC-RELATION {relation.identifier}"}
    if source.is_requirement and target.is_requirement:
        return "derived_from", source.identifier, target.identifier
    requirement, other = (target, source) if target.is_requirement else (source, target)
    if not requirement.is_requirement:
        raise LoadError(f"relation {relation.kind!r} links two objects without requirement text "
                        f"({source.id}, {target.id})", **where)
    if "verif" in kind or "test" in kind:
        return "verified_by", requirement.identifier, other.identifier
    if "satisf" in kind or "realiz" in kind or "implement" in kind:
        return "satisfied_by", requirement.identifier, other.identifier
    raise LoadError(f"relation type {relation.kind!r} links the model element {other.id} to the requirement "
                    f"{requirement.id}; only satisfy and verify relations may link a model element", **where)


def _linked(content: ReqIFContent) -> dict[str, dict[str, list[str]]]:
    """Requirement identifier -> relation field -> related ids (as written, deduplicated)."""
    linked: dict[str, dict[str, list[str]]] = {}
    for relation in content.relations:
        source, target = content.objects[relation.source], content.objects[relation.target]
        key, requirement, other = _relation_field(relation, source, target, content.path)
        ids = linked.setdefault(requirement, {}).setdefault(key, [])
        if content.objects[other].id not in ids:
            ids.append(content.objects[other].id)
    return linked


def _depth_levels(requirements: list[SpecObject], linked: dict[str, dict[str, list[str]]],
                  path: Path) -> dict[str, str]:
    """A level for each requirement from its derivation depth (roots: stakeholder)."""
    tree = nx.DiGraph()
    tree.add_nodes_from(r.id for r in requirements)
    for r in requirements:
        tree.add_edges_from((parent, r.id) for parent in linked.get(r.identifier, {}).get("derived_from", []))
    if not nx.is_directed_acyclic_graph(tree):
        cycle = " -> ".join(u for u, _ in nx.find_cycle(tree))
        raise LoadError(f"the derivation relations form a cycle: {cycle}", file=path)
    depth: dict[str, int] = {}
    for node in nx.topological_sort(tree):
        depth[node] = max((depth[p] + 1 for p in tree.predecessors(node)), default=0)
    return {node: LEVELS[min(d, len(LEVELS) - 1)] for node, d in depth.items()}


def _entry(obj: SpecObject, links: dict[str, list[str]], level: str) -> dict[str, Any]:
    entry: dict[str, Any] = {"id": obj.id}
    for key in ("name", "text", "source", "rationale"):
        if obj.fields.get(key):
            entry[key] = obj.fields[key]
    entry["level"] = level
    for key in RELATION_FIELDS:
        if links.get(key):
            entry[key] = links[key]
    if obj.fields.get("criterion"):
        entry["criterion"] = obj.fields["criterion"]
    return entry


def _slug(title: str) -> str:
    slug = re.sub(r"[^a-z0-9]+", "-", title.lower()).strip("-")
    return slug.removesuffix("-requirements") or slug or "requirements"


def _checked(entry: dict[str, Any], path: Path, identifier: str) -> None:
    try:
        RequirementSpec.model_validate(entry)
    except ValidationError as err:
        first = err.errors()[0]
        where = ".".join(str(p) for p in first["loc"]) or "requirement"
        message = first["msg"].removeprefix("Value error, ")
        raise LoadError(f"{where}: {message}", file=path, element=f"SPEC-OBJECT {identifier}") from None


def _document(title: str, entries: list[dict[str, Any]], guessed: bool) -> ImportedDocument:
    slug = _slug(title)
    levels = {e["level"] for e in entries}
    data: dict[str, Any] = {"document": slug}
    if len(levels) == 1:
        data["level"] = levels.pop()
        entries = [{k: v for k, v in e.items() if k != "level"} for e in entries]
    data["requirements"] = entries
    RequirementDocument.model_validate(data)
    note = "levels from the derivation depth (the ReqIF gives none)" if guessed else ""
    return ImportedDocument(f"{slug}.yaml", data, note)


def requirement_documents(path: Path) -> list[ImportedDocument]:
    """The requirement documents a ReqIF file holds, validated against the project format."""
    content = read_reqif(Path(path))
    requirements = [o for o in content.objects.values() if o.is_requirement]
    if not requirements:
        raise LoadError("no SPEC-OBJECT has a requirement text (ReqIF.Text or Text)", file=content.path)
    seen: dict[str, str] = {}
    for obj in requirements:
        if obj.id in seen:
            raise LoadError(f"requirement id {obj.id!r} is used by SPEC-OBJECTs {seen[obj.id]} and {obj.identifier}",
                            file=content.path, element=obj.id)
        seen[obj.id] = obj.identifier
    linked = _linked(content)
    guessed = _depth_levels(requirements, linked, content.path)
    by_document: dict[str, list[str]] = {}
    placed: set[str] = set()
    for title, listed in content.specifications:
        for identifier in listed:
            if content.objects[identifier].is_requirement and identifier not in placed:
                by_document.setdefault(title, []).append(identifier)
                placed.add(identifier)
    rest = [o.identifier for o in requirements if o.identifier not in placed]
    if rest:
        by_document.setdefault(content.path.stem, []).extend(rest)
    documents = []
    for title, identifiers in by_document.items():
        entries = []
        for identifier in identifiers:
            obj = content.objects[identifier]
            given = obj.fields.get("level")
            entry = _entry(obj, linked.get(identifier, {}), given if given in LEVELS else guessed[obj.id])
            _checked(entry, content.path, identifier)
            entries.append(entry)
        unguessed = all(content.objects[i].fields.get("level") in LEVELS for i in identifiers)
        documents.append(_document(title, entries, not unguessed))
    names = [d.file_name for d in documents]
    if len(set(names)) != len(names):
        raise LoadError(f"two specifications give the same document file name ({', '.join(sorted(names))})",
                        file=content.path)
    return documents


class _Dumper(yaml.SafeDumper):
    """Block style, with the lists of ids in flow style as the project writes them."""


class _Ids(list):  # a list of ids, written ``[A, B]``
    pass


_Dumper.add_representer(_Ids, lambda dumper, data: dumper.represent_sequence(
    "tag:yaml.org,2002:seq", data, flow_style=True))


def to_yaml(document: ImportedDocument, source: Path) -> str:
    """The YAML text of one document, with a comment saying where it came from."""
    data = dict(document.data)
    data["requirements"] = [{k: _Ids(v) if k in RELATION_FIELDS else v for k, v in e.items()}
                            for e in document.data["requirements"]]
    header = f"# imported from {source.name} by `mrdamper import reqif`"
    if document.note:
        header += f"; {document.note}"
    body = yaml.dump(data, Dumper=_Dumper, sort_keys=False, allow_unicode=True, width=1000)
    return header + "\n" + body


def write_documents(documents: list[ImportedDocument], source: Path, folder: Path, *,
                    overwrite: bool = False) -> list[Path]:
    """Write every document into ``folder``, all or none; refuses to replace a file unless ``overwrite``,
    and a folder in any case."""
    targets = [Path(folder) / d.file_name for d in documents]
    folders = [t for t in targets if t.is_dir()]
    if folders:
        raise LoadError("is a folder; the document of that name cannot be written there", file=folders[0])
    existing = [t for t in targets if t.exists()]
    if existing and not overwrite:
        raise LoadError("exists; give --force to replace it", file=existing[0])
    return atomic.write_texts({t: to_yaml(d, Path(source)) for t, d in zip(targets, documents, strict=True)})
