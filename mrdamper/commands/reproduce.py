"""``mrdamper reproduce STUDY``: regenerate docs/reproduction-STUDY.md."""

from __future__ import annotations

import argparse
import importlib
import json
import pkgutil
from collections.abc import Callable
from pathlib import Path

from mrdamper import atomic, reproduce
from mrdamper.commands import Command
from mrdamper.errors import ParameterError


FIGURES_FOLDER = "figures"  # beside the reports: the figures they show


def studies() -> dict[str, Callable[[], str]]:
    """Every reproduction study module, by its ``NAME`` (the figures module is not a study)."""
    found: dict[str, Callable[[], str]] = {}
    for info in sorted(pkgutil.iter_modules(reproduce.__path__), key=lambda i: i.name):
        module = importlib.import_module(f"{reproduce.__name__}.{info.name}")
        name = getattr(module, "NAME", None)
        generate = getattr(module, "generate", None)
        if isinstance(name, str) and callable(generate):
            found[name] = generate
    return found


def _add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("study", help="which study: dynamics, design, control, or all")
    parser.add_argument(
        "--out",
        type=Path,
        default=None,
        help="folder for reproduction-STUDY.md and its figures/ (default: the checkout's docs/, whatever the "
        "current folder; ./docs where mrdamper is installed from a wheel)",
    )
    parser.add_argument("--json", action="store_true", help="print the written paths as JSON")


def _run(args: argparse.Namespace) -> int:
    from mrdamper.sysml.disk_cache import is_shipped  # noqa: PLC0415 - light --help
    from mrdamper.verify.project import builtin_project  # noqa: PLC0415

    root = builtin_project()
    out: Path = args.out if args.out is not None else Path("docs") if is_shipped(root) else root / "docs"
    available = studies()
    names = sorted(available) if args.study == "all" else [args.study]
    for name in names:
        if name not in available:
            raise ParameterError(
                f"unknown study; choose one of {', '.join(sorted(available)) or '(none)'} or all",
                element=name,
            )
    from mrdamper.reproduce import figures  # noqa: PLC0415 - matplotlib only when drawing

    written = []
    for name in names:
        text = available[name]() + figures.section(name, out / FIGURES_FOLDER, FIGURES_FOLDER)
        path = atomic.write_text(out / f"reproduction-{name}.md", text)
        written.append(str(path))
    if args.json:
        print(json.dumps({"written": written}, indent=2))
    else:
        for path in written:
            print(f"wrote {path}")
    return 0


COMMAND = Command(
    name="reproduce",
    help="regenerate a thesis reproduction report (docs/reproduction-STUDY.md)",
    add_arguments=_add_arguments,
    run=_run,
)
