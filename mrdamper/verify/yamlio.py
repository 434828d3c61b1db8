"""YAML loading that remembers line numbers and refuses duplicate keys.

``load_yaml`` returns plain Python data plus a :class:`LineIndex` that maps a pydantic
error location (``('requirements', 3, 'criterion')``) back to a line of the file.
"""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path
from typing import Any

import yaml

from mrdamper.errors import LoadError


class _LineLoader(yaml.SafeLoader):
    """SafeLoader recording the line of every mapping key and sequence item."""

    def __init__(self, stream: str) -> None:
        super().__init__(stream)
        self.lines: dict[int, tuple[int, dict[Any, int] | list[int]]] = {}


def _construct_map(loader: _LineLoader, node: yaml.MappingNode):
    data: dict[Any, Any] = {}
    yield data
    loader.flatten_mapping(node)
    key_lines: dict[Any, int] = {}
    for key_node, value_node in node.value:
        key = loader.construct_object(key_node, deep=True)
        try:
            hash(key)
        except TypeError:
            raise LoadError("mapping key is not a scalar", line=key_node.start_mark.line + 1) from None
        if key in data:
            raise LoadError(f"duplicate key {key!r}", line=key_node.start_mark.line + 1)
        data[key] = loader.construct_object(value_node, deep=True)
        key_lines[key] = key_node.start_mark.line + 1
    loader.lines[id(data)] = (node.start_mark.line + 1, key_lines)


def _construct_seq(loader: _LineLoader, node: yaml.SequenceNode):
    data: list[Any] = []
    yield data
    data.extend(loader.construct_object(item, deep=True) for item in node.value)
    loader.lines[id(data)] = (node.start_mark.line + 1, [item.start_mark.line + 1 for item in node.value])


_LineLoader.add_constructor("tag:yaml.org,2002:map", _construct_map)
_LineLoader.add_constructor("tag:yaml.org,2002:seq", _construct_seq)


class LineIndex:
    """Maps a location path inside loaded data to its line in the source file."""

    def __init__(self, data: Any, lines: dict[int, tuple[int, dict[Any, int] | list[int]]]) -> None:
        self._data = data  # keeps the containers alive so their ids stay valid
        self._lines = lines

    def line_of(self, loc: Sequence[Any]) -> int | None:
        """The line of the deepest part of ``loc`` that exists in the data."""
        node = self._data
        best = self._lines.get(id(node), (None, {}))[0]
        for part in loc:
            entry = self._lines.get(id(node))
            if entry is None:
                break
            _, children = entry
            if isinstance(node, dict) and part in node:
                best = children.get(part, best)  # type: ignore[union-attr]
                node = node[part]
            elif isinstance(node, list) and isinstance(part, int) and 0 <= part < len(node):
                best = children[part]  # type: ignore[index]
                node = node[part]
            else:
                break
        return best


def _one_line(text: str) -> str:
    """``text`` with its line breaks and runs of blanks as single spaces."""
    return " ".join(text.split())


def _context(err: yaml.MarkedYAMLError) -> str:
    """Where the construct PyYAML was reading began, when that is on another line than the problem
    (an unclosed ``[`` is found where the next key starts): " (while parsing a flow sequence
    started at line 2, column 4)", else ""."""
    start, found = err.context_mark, err.problem_mark
    if not err.problem or not err.context or start is None or (found is not None and found.line == start.line):
        return ""
    return f" ({_one_line(err.context)} started at line {start.line + 1}, column {start.column + 1})"


def load_yaml(path: Path) -> tuple[Any, LineIndex]:
    """Parse a YAML file; :class:`LoadError` with file and line on any syntax problem."""
    try:
        text = path.read_text(encoding="utf-8")
    except (OSError, UnicodeDecodeError) as err:
        raise LoadError(f"cannot read: {err}", file=path) from None
    loader: _LineLoader | None = None
    try:
        loader = _LineLoader(text)
        data = loader.get_single_data()
    except LoadError as err:
        raise LoadError(err.message, file=path, line=err.line) from None
    except yaml.MarkedYAMLError as err:
        mark = err.problem_mark or err.context_mark
        line = mark.line + 1 if mark is not None else None
        problem = _one_line(err.problem or err.context or "invalid YAML") + _context(err)
        raise LoadError(f"malformed YAML: {problem}", file=path, line=line) from None
    except yaml.YAMLError as err:  # a ReaderError (a control character) says where on a second line
        raise LoadError(f"malformed YAML: {_one_line(str(err))}", file=path) from None
    except (ValueError, TypeError, OverflowError, RecursionError) as err:
        raise LoadError(f"malformed YAML: {_one_line(str(err))}", file=path) from None
    finally:
        if loader is not None:
            loader.dispose()
    return data, LineIndex(data, loader.lines)
