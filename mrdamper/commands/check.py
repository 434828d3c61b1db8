"""``mrdamper check``: load a project and run every rule, without evaluating anything."""

from __future__ import annotations

import argparse
import json

from mrdamper.commands import Command, add_project_arguments


def _add_arguments(parser: argparse.ArgumentParser) -> None:
    add_project_arguments(parser)
    parser.add_argument("--strict", action="store_true",
                        help="coverage findings (vacuous or unverified requirements, idle blocks) fail the check")
    parser.add_argument("--json", action="store_true", help="print the findings as JSON")


def _run(args: argparse.Namespace) -> int:
    from mrdamper.verify.project import (
        load_project,  # the loader pulls in the model and its solvers
    )

    project = load_project(args.project, args.variant, generate=False)  # runs no optimizer
    coverage = project.coverage
    if args.json:
        print(json.dumps({"project": project.name, "variant": project.variant,
                          "requirements": len(project.requirements), "analyses": len(project.analyses),
                          "findings": [{"rule": f.rule, "element": f.element, "message": f.message,
                                        "severity": f.severity} for f in coverage]}, indent=2))
    else:
        for finding in coverage:
            print(f"coverage: {finding.render()}")
        print(f"{project.name} ({project.variant}): {len(project.requirements)} requirements, "
              f"{len(project.analyses)} analyses; {len(coverage)} coverage findings")
    return 1 if args.strict and coverage else 0


COMMAND = Command(
    name="check",
    help="load a project and run its rules without evaluating",
    description="Load the project (model, requirements, analyses, variant), assemble the graph and run "
    "every rule, evaluating nothing and computing no variant value (the optimizer's design is left to "
    "verify): the fast check for an editor or a pre-commit hook. Errors are "
    "printed as file:line and exit 2; coverage findings are listed (and fail with --strict).",
    add_arguments=_add_arguments,
    run=_run,
    exit_codes="  0  the project loads (coverage findings are listed)\n  1  coverage findings with --strict\n"
    "  2  bad input: malformed YAML, unknown unit, dangling reference, rule violation\n",
)
