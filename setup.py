"""The wheel carries the built-in project: pyproject.toml holds the metadata, this file one step.

A checkout keeps the built-in MR damper project beside the package (model/, requirements/,
analyses/, ...), which an editable install reads in place. A wheel holds packages only, so the
build copies those folders into the package as ``mrdamper/_project``, where
:func:`mrdamper.verify.project.builtin_project` looks first (a checkout has no such folder).
"""

from __future__ import annotations

import shutil
from pathlib import Path

from setuptools import setup
from setuptools.command.build_py import build_py

#: The folders of the built-in project, as they lie beside the package in a checkout (and in an
#: sdist: MANIFEST.in grafts them).
PROJECT_FOLDERS = ("model", "requirements", "analyses", "variants", "robustness", "reports")
#: Where a wheel holds them, inside the package (mrdamper.sysml.disk_cache.SHIPPED_FOLDER).
SHIPPED = Path("mrdamper") / "_project"


class BuildWithProject(build_py):
    """build_py that also copies the built-in project into the package it builds, afresh (a
    file removed from the checkout is not left behind in a reused build folder)."""

    def run(self) -> None:
        super().run()
        if getattr(self, "editable_mode", False):  # an editable install reads the checkout itself
            return
        missing = [folder for folder in PROJECT_FOLDERS if not Path(folder).is_dir()]
        if missing:
            raise SystemExit(f"error: cannot build mrdamper without its built-in project: no {', '.join(missing)} "
                             f"in {Path.cwd()} (an sdist made without MANIFEST.in?)")
        shutil.rmtree(Path(self.build_lib) / SHIPPED, ignore_errors=True)
        for folder in PROJECT_FOLDERS:
            for source in sorted(Path(folder).rglob("*")):
                if source.is_file() and not any(p.startswith(".") or p == "__pycache__" for p in source.parts):
                    target = Path(self.build_lib) / SHIPPED / source
                    self.mkpath(str(target.parent))
                    self.copy_file(str(source), str(target))


setup(cmdclass={"build_py": BuildWithProject})
