"""The CLI imports a command only when it runs: ``mrdamper --help`` needs no solver stack."""

from __future__ import annotations

import importlib
import os
import pkgutil
import subprocess
import sys

import pytest

from mrdamper import commands
from mrdamper.cli import command_name, main
from mrdamper.commands import REGISTRY, Command

HEAVY = ("numpy", "scipy", "numba", "matplotlib")


def _imported(*argv: str) -> tuple[subprocess.CompletedProcess[str], set[str]]:
    """Run ``python -X importtime -m mrdamper ARGV``; the top-level packages it imported."""
    done = subprocess.run([sys.executable, "-X", "importtime", "-m", "mrdamper", *argv],
                          capture_output=True, text=True, timeout=120, check=False)
    names = set()
    for line in done.stderr.splitlines():
        if line.startswith("import time:") and "|" in line:
            names.add(line.rsplit("|", 1)[1].strip().split(".")[0])
    assert "mrdamper" in names  # the parse saw the imports
    return done, names


def test_help_lists_every_command_without_importing_the_solver_stack() -> None:
    done, names = _imported("--help")
    assert done.returncode == 0
    assert not names & set(HEAVY), sorted(names & set(HEAVY))
    assert all(f"    {e.name}" in done.stdout for e in REGISTRY)
    assert not any(n.startswith("mrdamper_project") for n in names)


def test_a_light_commands_help_imports_only_that_command() -> None:
    done, names = _imported("import", "--help")
    assert done.returncode == 0 and "--force" in done.stdout
    assert not names & set(HEAVY), sorted(names & set(HEAVY))


def _command_modules() -> dict[str, Command]:
    found = {}
    for info in pkgutil.iter_modules(commands.__path__):
        command = getattr(importlib.import_module(f"{commands.__name__}.{info.name}"), "COMMAND", None)
        if isinstance(command, Command):
            found[info.name] = command
    return found


def test_every_command_module_is_registered_with_its_name_and_help() -> None:
    registered = {e.module: e for e in REGISTRY}
    modules = _command_modules()
    assert modules
    for module, command in modules.items():
        assert module in registered, f"mrdamper/commands/{module}.py defines COMMAND but is not in REGISTRY"
        assert (registered[module].name, registered[module].help) == (command.name, command.help)


def test_every_registered_command_loads() -> None:
    for registered in REGISTRY:
        assert registered.load().name == registered.name
    assert len({e.name for e in REGISTRY}) == len(REGISTRY)


@pytest.mark.parametrize(("preset", "expected"), [(None, "1"), ("3", "3")])
def test_the_cli_runs_blas_on_one_thread_unless_the_user_says_otherwise(preset: str | None, expected: str) -> None:
    env = {k: v for k, v in os.environ.items() if k != "OPENBLAS_NUM_THREADS"}
    if preset is not None:
        env["OPENBLAS_NUM_THREADS"] = preset
    code = "import os, sys, mrdamper.cli; print(os.environ['OPENBLAS_NUM_THREADS'], 'numpy' in sys.modules)"
    done = subprocess.run([sys.executable, "-c", code], env=env, capture_output=True, text=True, check=True)
    assert done.stdout.split() == [expected, "False"]  # set before numpy could read it


@pytest.mark.parametrize(("argv", "name"), [(["verify", "--json"], "verify"), (["--version"], None),
                                            (["-h", "simulate", "--road", "step"], "simulate"), ([], None)])
def test_the_command_word_is_the_first_word_that_is_not_an_option(argv: list[str], name: str | None) -> None:
    assert command_name(argv) == name


def test_an_unknown_command_is_a_usage_error(capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["verfy"]) == 2
    assert "invalid choice: 'verfy'" in capsys.readouterr().err


@pytest.mark.parametrize(("argv", "says"), [
    (["robust", "--samples", "abc"], "mrdamper robust: argument --samples"),
    (["verify", "--bogus"], "error: mrdamper verify: unrecognized arguments: --bogus (see mrdamper verify --help)"),
    (["--bogus"], "error: mrdamper: unrecognized arguments: --bogus (see mrdamper --help)")])
def test_a_usage_error_is_one_error_line_and_exit_2(capsys: pytest.CaptureFixture[str], argv: list[str],
                                                     says: str) -> None:
    assert main(argv) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and err.startswith("error: ") and says in err and "--help" in err
