"""A wheel carries the built-in project: built, it loads with no checkout beside it."""

from __future__ import annotations

import json
import os
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

from mrdamper.verify.project import builtin_project, load_project

ROOT = Path(__file__).resolve().parents[1]
# what the build reads; the rest of the checkout (tests, docs, caches) is left behind
BUILD_INPUTS = ("pyproject.toml", "setup.py", "README.md", "mrdamper", "model", "requirements", "analyses",
                "variants", "robustness", "reports")
IGNORED = shutil.ignore_patterns("__pycache__", "*.pyc", ".*")

PROBE = """
import json
from mrdamper.sysml.disk_cache import project_cache_folder
from mrdamper.verify.project import builtin_project, is_shipped, load_project
root = builtin_project()
project = load_project(generate=False)
print(json.dumps({"root": str(root), "shipped": is_shipped(root), "cache": str(project_cache_folder(root)),
                  "requirements": sorted(r.id for r in project.requirements)}))
"""


@pytest.fixture(scope="module")
def built(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """The package folder a wheel is made of (setup.py's build_py), from a copy of the build inputs."""
    pytest.importorskip("setuptools")
    source, lib = tmp_path_factory.mktemp("source"), tmp_path_factory.mktemp("lib")
    for name in BUILD_INPUTS:
        if (ROOT / name).is_dir():
            shutil.copytree(ROOT / name, source / name, ignore=IGNORED)
        else:
            shutil.copy2(ROOT / name, source / name)
    subprocess.run([sys.executable, "setup.py", "-q", "build_py", "--build-lib", str(lib)], cwd=source, check=True,
                   capture_output=True, timeout=300)
    return lib


def test_the_build_puts_the_project_in_the_package_and_nothing_else(built: Path) -> None:
    shipped = built / "mrdamper" / "_project"
    expected = {p.relative_to(ROOT) for name in BUILD_INPUTS[4:] for p in (ROOT / name).rglob("*")
                if p.is_file() and not any(part.startswith(".") or part == "__pycache__"
                                           for part in p.relative_to(ROOT).parts)}
    assert {p.relative_to(shipped) for p in shipped.rglob("*") if p.is_file()} == expected


def test_an_installed_wheel_finds_its_project_and_caches_outside_the_package(built: Path, tmp_path: Path) -> None:
    env = {k: v for k, v in os.environ.items() if k not in ("MRDAMPER_CACHE_DIR", "PYTHONPATH")}
    env |= {"PYTHONPATH": str(built), "XDG_CACHE_HOME": str(tmp_path / "xdg")}
    done = subprocess.run([sys.executable, "-c", PROBE], cwd=tmp_path, env=env, capture_output=True, text=True,
                          timeout=300, check=True)
    found = json.loads(done.stdout)
    assert Path(found["root"]) == (built / "mrdamper" / "_project").resolve() and found["shipped"]
    assert Path(found["cache"]).parent == tmp_path / "xdg" / "mrdamper"
    assert found["requirements"] == sorted(r.id for r in load_project(generate=False).requirements)


def test_a_checkout_reads_its_own_folders() -> None:
    assert builtin_project() == ROOT
