"""The benchmark scripts still load: they print the speed targets' figures and are run by hand,
never by the suite, so a renamed function they import would otherwise go unnoticed until the
next measurement. Each is loaded in a fresh interpreter (they set thread limits at import), its
``main`` not run, and every import it makes, inside its functions too, is resolved."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pytest

BENCHMARKS = sorted((Path(__file__).resolve().parents[1] / "benchmarks").glob("*.py"))
LOAD = """
import ast, importlib, importlib.util, sys
spec = importlib.util.spec_from_file_location("benchmark", sys.argv[1])
module = importlib.util.module_from_spec(spec)
spec.loader.exec_module(module)
assert callable(module.main), "no main()"
for node in ast.walk(ast.parse(open(sys.argv[1]).read())):
    if isinstance(node, ast.Import):
        for alias in node.names:
            importlib.import_module(alias.name)
    elif isinstance(node, ast.ImportFrom):
        source = importlib.import_module(node.module)
        for alias in node.names:
            if not hasattr(source, alias.name):
                importlib.import_module(f"{node.module}.{alias.name}")  # a submodule, or ImportError
"""


def test_the_benchmarks_are_found() -> None:
    assert {p.stem for p in BENCHMARKS} >= {"robust", "verify", "simulation", "design", "roads"}


@pytest.mark.parametrize("path", BENCHMARKS, ids=lambda p: p.stem)
def test_a_benchmark_loads(path: Path) -> None:
    done = subprocess.run([sys.executable, "-c", LOAD, str(path)], capture_output=True, text=True, timeout=300,
                          check=False)
    assert done.returncode == 0, done.stderr[-2000:]
