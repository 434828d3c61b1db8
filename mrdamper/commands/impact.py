"""``mrdamper impact ELEMENT``: the requirements whose verdicts depend on an element."""

from __future__ import annotations

import argparse
import json

from mrdamper.commands import Command, add_project_arguments


def _add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("element", help="an element id (MRDamper.Geometry.Gap.thickness) or a part path "
                        "from the root block (damper.geometry.gap)")
    add_project_arguments(parser)
    parser.add_argument("--json", action="store_true", help="print the result as JSON")


def _run(args: argparse.Namespace) -> int:
    from mrdamper.verify.project import load_project  # noqa: PLC0415 - light --help

    project = load_project(args.project, args.variant)
    model = project.model
    element = model.resolve(args.element)
    affected = model.requirements_depending_on(element)
    downstream = sorted(n for n in model.influences(element) if model.kind(n) in ("usage", "analysis"))
    if args.json:
        print(json.dumps({"element": element, "requirements": affected, "constraints_and_analyses": downstream},
                         indent=2))
    else:
        print(f"{element}: {len(affected)} requirements depend on it")
        for rid in affected:
            print(f"  {rid}  {model.element(rid).text}")
        if downstream:
            print("through: " + ", ".join(downstream))
    return 0


COMMAND = Command(
    name="impact",
    help="list the requirements whose verdicts depend on an element or value",
    add_arguments=_add_arguments,
    run=_run,
)
