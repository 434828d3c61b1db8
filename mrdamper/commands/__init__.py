"""CLI commands: one module per command, each exposing ``COMMAND``, and the registry.

:data:`REGISTRY` names every command, its module and its one-line help, so that
``mrdamper --help`` lists the commands without importing any of them (a command module
imports its solvers, and the solver stack takes a second or more to import).
:mod:`mrdamper.cli` imports a command's module only when that command runs or its
``--help`` is asked. A new command is its module plus one line here; the tests check that
the two agree.
"""

from __future__ import annotations

import argparse
import importlib
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path


@dataclass(frozen=True)
class Command:
    """A CLI command: its name, one-line help, argument setup and runner.

    ``run`` returns the process exit code (0 ok, 1 requirement failed, 2 bad input);
    ``exit_codes`` is the text ``--help`` shows for them.
    """

    name: str
    help: str
    add_arguments: Callable[[argparse.ArgumentParser], None]
    run: Callable[[argparse.Namespace], int]
    description: str = ""
    exit_codes: str = ("  0  success\n"
                       "  2  bad input (unknown name, impossible parameter, malformed file) or internal error\n")


def add_project_arguments(parser: argparse.ArgumentParser) -> None:
    """``--project`` and ``--variant``, as every command that loads a project takes them."""
    parser.add_argument("--project", type=Path, default=None,
                        help="project folder with model/, requirements/, analyses/ (default: the built-in MR damper)")
    parser.add_argument("--variant", default=None,
                        help="design variant of the model (built-in: optimized, the default; robust; thesis)")


@dataclass(frozen=True)
class Entry:
    """A registered command: its name, the module (in this package) defining its ``COMMAND``,
    and the one-line help ``mrdamper --help`` shows (the same as ``COMMAND.help``)."""

    name: str
    module: str
    help: str

    def load(self) -> Command:
        """Import the command's module and return its ``COMMAND``."""
        module = importlib.import_module(f"{__name__}.{self.module}")
        command = getattr(module, "COMMAND", None)
        if not isinstance(command, Command) or command.name != self.name:
            raise ImportError(f"{module.__name__} does not define the command {self.name!r}")
        return command


REGISTRY: tuple[Entry, ...] = (
    Entry("check", "check", "load a project and run its rules without evaluating"),
    Entry("control", "control", "thesis plant (5.11), PID design and the closed-loop controller study (chapters 5-6)"),
    Entry("design", "design", "MR damper design: forces, magnetic circuit, calibration, optimization (chapter 4)"),
    Entry("export", "export",
          "export diagrams and interchange files (DOT, SVG, PNG, Mermaid, SysML v2, JSON, GraphML, ReqIF)"),
    Entry("impact", "impact", "list the requirements whose verdicts depend on an element or value"),
    Entry("import", "import_", "turn a ReqIF file's requirements and relations into requirement YAML documents"),
    Entry("reproduce", "reproduce", "regenerate a thesis reproduction report (docs/reproduction-STUDY.md)"),
    Entry("robust", "robust", "estimate P(PASS) of every requirement under stated tolerances (Dask)"),
    Entry("simulate", "simulate", "simulate the quarter car with one damper model on one road and print its metrics"),
    Entry("verify", "verify", "evaluate every requirement and write the traceability matrix"),
)


def entry(name: str) -> Entry | None:
    """The registered command called ``name``, if any."""
    return next((e for e in REGISTRY if e.name == name), None)
