"""``mrdamper export``: diagrams (DOT, SVG, PNG, Mermaid) and interchange files (SysML v2, JSON, GraphML, ReqIF).

The command runs verification first (so the requirements view is coloured by verdict
and the parametric view shows evaluated values) and hands the results to the exporters,
which only read them.
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

from mrdamper.commands import Command, add_project_arguments
from mrdamper.errors import ParameterError
from mrdamper.export import formats
from mrdamper.export.views import Results
from mrdamper.verify.run import verify


def _add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--view", required=True, choices=formats.VIEW_CHOICES,
                        help="which view; 'all' writes one file per view into the folder -o")
    parser.add_argument("--format", required=True, choices=formats.FORMATS, dest="fmt",
                        help="dot, svg, png, mermaid (any view); sysml, json, graphml (--view all); "
                        "reqif (--view req or all)")
    parser.add_argument("-o", "--output", type=Path, default=None,
                        help="output file, or folder with --view all; '-' prints a text format "
                        "(default: build/diagrams/<view>.<ext>, or build/diagrams)")
    add_project_arguments(parser)
    parser.add_argument("--json", action="store_true", help="print the written files as JSON")


def _run(args: argparse.Namespace) -> int:
    formats.check_pair(args.view, args.fmt)  # refuse before any evaluation
    run = verify(args.project, args.variant)
    results = Results.of(run.verdicts, run.evaluation)
    model = run.project.model
    if args.output is not None and str(args.output) == "-":
        if (args.view == "all" and args.fmt in formats.DIAGRAM_FORMATS) or args.fmt in ("png", "svg"):
            raise ParameterError("-o - prints one text file; give a single view and a text format")
        data = (formats.render_model(model, args.fmt, results) if args.fmt not in formats.DIAGRAM_FORMATS
                else formats.render_view(model, args.view, args.fmt, results))
        sys.stdout.write(data.decode("utf-8"))
        return 0
    path = args.output or formats.default_path(args.view, args.fmt)
    if args.view != "all" and args.fmt not in formats.DIAGRAM_FORMATS:
        path = args.output or Path("build/diagrams") / f"{formats.MODEL_FILE[args.fmt]}.{formats.EXTENSION[args.fmt]}"
    written = formats.export(model, args.view, args.fmt, path, results)
    if args.json:
        print(json.dumps({"view": args.view, "format": args.fmt, "written": [str(f) for f in written]}, indent=2))
    else:
        for file in written:
            print(file)
    return 0


COMMAND = Command(
    name="export",
    help="export diagrams and interchange files (DOT, SVG, PNG, Mermaid, SysML v2, JSON, GraphML, ReqIF)",
    description="Verify the project, then write one view (fast, boundary, vsm, req, bdd, ibd, par, trace) or "
    "all of them in one format. Unsupported view/format pairs are refused (exit 2). Output is "
    "byte-identical for the same model.",
    add_arguments=_add_arguments,
    run=_run,
)
