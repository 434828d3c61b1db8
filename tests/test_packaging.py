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
BUILD_INPUTS = ("pyproject.toml", "setup.py", "MANIFEST.in", "README.md", "mrdamper", "model", "requirements",
                "analyses", "variants", "robustness", "reports")
PROJECT = BUILD_INPUTS[5:]
IGNORED = shutil.ignore_patterns("__pycache__", "*.pyc", ".*")

PROBE = """
import json
from mrdamper.sysml.disk_cache import is_shipped, project_cache_folder
from mrdamper.verify.project import builtin_project, load_project
root = builtin_project()
project = load_project(generate=False)
print(json.dumps({"root": str(root), "shipped": is_shipped(root), "cache": str(project_cache_folder(root)),
                  "requirements": sorted(r.id for r in project.requirements)}))
"""


def _setup(folder: Path, *args: str) -> subprocess.CompletedProcess[str]:
    return subprocess.run([sys.executable, "setup.py", "-q", *args], cwd=folder, capture_output=True, text=True,
                          timeout=300)


@pytest.fixture(scope="module")
def source(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """An sdist of a copy of the build inputs, unpacked: what pip builds a wheel from."""
    pytest.importorskip("setuptools")
    copy, dist = tmp_path_factory.mktemp("copy"), tmp_path_factory.mktemp("dist")
    for name in BUILD_INPUTS:
        if (ROOT / name).is_dir():
            shutil.copytree(ROOT / name, copy / name, ignore=IGNORED)
        else:
            shutil.copy2(ROOT / name, copy / name)
    assert _setup(copy, "sdist", "--dist-dir", str(dist)).returncode == 0
    (archive,) = dist.glob("*.tar.gz")
    shutil.unpack_archive(archive, dist)
    return next(p for p in dist.iterdir() if p.is_dir())


@pytest.fixture(scope="module")
def built(source: Path, tmp_path_factory: pytest.TempPathFactory) -> Path:
    """The package folder a wheel is made of (setup.py's build_py), from the sdist."""
    lib = tmp_path_factory.mktemp("lib")
    done = _setup(source, "build_py", "--build-lib", str(lib))
    assert done.returncode == 0, done.stderr
    return lib


def _project_files(root: Path) -> set[Path]:
    return {p.relative_to(root) for name in PROJECT for p in (root / name).rglob("*")
            if p.is_file() and not any(part.startswith(".") or part == "__pycache__"
                                       for part in p.relative_to(root).parts)}


def test_the_build_puts_the_project_in_the_package_and_nothing_else(built: Path) -> None:
    shipped = built / "mrdamper" / "_project"
    assert {p.relative_to(shipped) for p in shipped.rglob("*") if p.is_file()} == _project_files(ROOT)


def test_a_rebuild_drops_what_the_checkout_dropped_and_a_missing_folder_stops_it(source: Path, tmp_path: Path
                                                                                 ) -> None:
    source = Path(shutil.copytree(source, tmp_path / "source"))
    lib = tmp_path / "lib"
    assert _setup(source, "build_py", "--build-lib", str(lib)).returncode == 0
    gone = source / "requirements" / "component.yaml"
    gone.unlink()
    assert _setup(source, "build_py", "--build-lib", str(lib)).returncode == 0
    assert not (lib / "mrdamper" / "_project" / "requirements" / "component.yaml").exists()
    shutil.rmtree(source / "reports")
    done = _setup(source, "build_py", "--build-lib", str(tmp_path / "other"))
    assert done.returncode != 0 and "cannot build mrdamper without its built-in project: no reports" in done.stderr


def test_an_installed_wheel_finds_its_project_and_caches_outside_the_package(built: Path, tmp_path: Path) -> None:
    env = {k: v for k, v in os.environ.items() if k not in ("MRDAMPER_CACHE_DIR", "PYTHONPATH")}
    env |= {"PYTHONPATH": str(built), "XDG_CACHE_HOME": str(tmp_path / "xdg")}
    (built / "requirements").mkdir(exist_ok=True)  # a 'requirements' package beside, as requirements-parser installs
    done = subprocess.run([sys.executable, "-c", PROBE], cwd=tmp_path, env=env, capture_output=True, text=True,
                          timeout=300, check=True)
    found = json.loads(done.stdout)
    assert Path(found["root"]) == (built / "mrdamper" / "_project").resolve() and found["shipped"]
    assert Path(found["cache"]).parent == tmp_path / "xdg" / "mrdamper"
    assert found["requirements"] == sorted(r.id for r in load_project(generate=False).requirements)
    refused = subprocess.run([sys.executable, "-m", "mrdamper", "verify", "--update-baseline", "--out",
                              str(tmp_path / "out")], cwd=tmp_path, env=env, capture_output=True, text=True,
                             timeout=300)
    assert refused.returncode == 2 and "lies inside the installed package" in refused.stderr, refused.stderr
    assert not (tmp_path / "out").exists()


def test_a_checkout_reads_its_own_folders() -> None:
    assert builtin_project() == ROOT


def test_the_wheel_installs_one_top_level_package(built: Path) -> None:
    assert sorted(p.name for p in built.iterdir() if p.name != "requirements") == ["mrdamper"]
