"""The house rules the code keeps: no import circle, layers point one way, modules stay small, lines
stay within 120 characters."""

from __future__ import annotations

import ast
import re
from pathlib import Path

import networkx as nx
import pytest

ROOT = Path(__file__).resolve().parents[1]
PACKAGES = ("mrdamper", "model")
MAX_LINES = 500
#: who may import whom: a module of the key's layer may not import the listed layers
FORBIDDEN = {
    "mrdamper.solvers": ("mrdamper.sysml", "mrdamper.verify", "mrdamper.export", "mrdamper.commands", "model"),
    "mrdamper.sysml": ("mrdamper.solvers", "mrdamper.verify", "mrdamper.export", "mrdamper.commands", "model"),
    "model": ("mrdamper.verify", "mrdamper.export", "mrdamper.commands"),
    "mrdamper.verify": ("mrdamper.export", "mrdamper.commands"),
    "mrdamper.export": ("mrdamper.commands",),
}


def _modules() -> dict[str, Path]:
    found = {}
    for package in PACKAGES:
        for path in (ROOT / package).rglob("*.py"):
            name = ".".join(path.relative_to(ROOT).with_suffix("").parts)
            found[name.removesuffix(".__init__")] = path
    return found


def _imported(name: str, path: Path, known: dict[str, Path]) -> set[str]:
    """Project modules ``name`` imports anywhere in its body (function-level imports count)."""
    package = name if path.name == "__init__.py" else name.rpartition(".")[0]
    targets: set[str] = set()
    for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
        if isinstance(node, ast.ImportFrom):
            base = node.module or ""
            if node.level:
                parts = package.split(".")[: len(package.split(".")) - node.level + 1]
                base = ".".join([*parts, *([node.module] if node.module else [])])
            candidates = [base, *(f"{base}.{alias.name}" for alias in node.names)]
        elif isinstance(node, ast.Import):
            candidates = [alias.name for alias in node.names]
        else:
            continue
        targets |= {c for c in candidates if c in known and c != name}
    return targets


@pytest.fixture(scope="module")
def imports() -> nx.DiGraph:
    known = _modules()
    graph = nx.DiGraph()
    for name, path in known.items():
        for target in _imported(name, path, known):
            # a package re-exporting its own submodules (lazily, in __init__) is not a circle
            if not (path.name == "__init__.py" and target.startswith(f"{name}.")):
                graph.add_edge(name, target)
    return graph


def test_no_module_imports_itself_through_others(imports):
    cycles = list(nx.simple_cycles(imports))
    assert cycles == [], " | ".join(" -> ".join([*c, c[0]]) for c in cycles[:5])


def test_layers_point_one_way(imports):
    wrong = [(a, b) for a, b in imports.edges
             for layer, banned in FORBIDDEN.items()
             if (a == layer or a.startswith(f"{layer}.")) and any(b == x or b.startswith(f"{x}.") for x in banned)]
    # the solvers may name the errors module, nothing else of the project outside solvers
    wrong += [(a, b) for a, b in imports.edges
              if a.startswith("mrdamper.solvers") and not b.startswith(("mrdamper.solvers", "mrdamper.errors"))]
    assert sorted(set(wrong)) == []


def test_no_module_is_over_500_lines_without_saying_why():
    long = []
    for name, path in _modules().items():
        text = path.read_text(encoding="utf-8")
        if text.count("\n") > MAX_LINES and "longer than 500 lines because" not in text[:2000]:
            long.append(f"{name}: {text.count(chr(10))} lines")
    assert long == []


MAX_COLUMNS = 120
#: a trailing pragma comment, which ruff's E501 does not count either
_PRAGMA = re.compile(r"\s+# (noqa|type: ignore)\b.*$")


def test_no_line_of_python_is_over_120_characters():
    python = [p for folder in (*PACKAGES, "tests", "benchmarks") for p in (ROOT / folder).rglob("*.py")]
    python += [ROOT / "setup.py"]
    long = [f"{path.relative_to(ROOT)}:{number}: {len(line)} characters"
            for path in python
            for number, line in enumerate(path.read_text(encoding="utf-8").splitlines(), start=1)
            if len(_PRAGMA.sub("", line)) > MAX_COLUMNS]
    assert long == []
