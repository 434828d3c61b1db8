"""``mrdamper verify``: evaluate every requirement into the traceability matrix."""

from __future__ import annotations

import argparse
import sys
from pathlib import Path
from typing import Any

from mrdamper.commands import Command, add_project_arguments
from mrdamper.errors import UsageError


def _add_arguments(parser: argparse.ArgumentParser) -> None:
    add_project_arguments(parser)
    parser.add_argument("--out", type=Path, default=Path("build/verify"),
                        help="folder for the reports (default: build/verify)")
    parser.add_argument("--json", action="store_true", help="print the traceability matrix as JSON on stdout")
    parser.add_argument("--strict", action="store_true",
                        help="coverage findings (unverified leaves, idle blocks and analyses) fail verification")
    parser.add_argument("--baseline", type=Path, default=None,
                        help="a committed traceability.json; requirements whose status or margin got worse fail")
    parser.add_argument("--update-baseline", action="store_true",
                        help="rewrite the project's reports/traceability.json and .md with this run")
    parser.add_argument("--fail-on", choices=("any", "regression"), default="any",
                        help="any (default): exit 1 when a requirement does not pass; regression: exit 1 only "
                        "when a requirement got worse than --baseline (the known failures the baseline records "
                        "are accepted, a ratchet for a project that does not pass yet)")
    parser.add_argument("--no-cache", action="store_true",
                        help="compute every node afresh; neither read nor write .mrdamper-cache/ ($MRDAMPER_CACHE_DIR)")


def _check_variant(args: argparse.Namespace, baseline: dict[str, Any] | None) -> None:
    """UsageError, before anything is evaluated, for a baseline of another variant than this run's
    (its regressions would be the variants' differences) or an update of the baseline from a
    variant that is not the project's default (the one baseline is the default's)."""
    from mrdamper.verify.project import builtin_project  # noqa: PLC0415
    from mrdamper.verify.variants import default_variant, load_variants  # noqa: PLC0415

    if baseline is None and not args.update_baseline:
        return
    root = args.project if args.project is not None else builtin_project()
    default = default_variant(load_variants(root / "variants"))
    variant = args.variant or default
    given = baseline.get("variant") if baseline is not None else None
    if given is not None and given != variant:
        raise UsageError(f"--baseline {args.baseline} is of variant {given!r}, this run of {variant!r}: "
                         f"compare runs of one variant (--variant {given})")
    if args.update_baseline and variant != default:
        raise UsageError(f"--update-baseline writes the baseline of the default variant {default!r}; this run is "
                         f"of {variant!r}")


def _run(args: argparse.Namespace) -> int:
    # the verification and export stack (pint, numpy, the solvers) only when a run is asked for
    from mrdamper.export import terminal, traceability  # noqa: PLC0415
    from mrdamper.atomic import check_replaceable  # noqa: PLC0415
    from mrdamper.export.report_set import REPORT_FOLDER, update_baseline, write_all  # noqa: PLC0415
    from mrdamper.export.site.build import SITE_FOLDER  # noqa: PLC0415
    from mrdamper.verify.baseline import load_baseline, regressions  # noqa: PLC0415
    from mrdamper.verify.run import verify  # noqa: PLC0415

    if args.fail_on == "regression" and args.baseline is None:
        raise UsageError("--fail-on regression needs --baseline: a regression is judged against one")
    if args.update_baseline:
        from mrdamper.sysml.disk_cache import is_shipped  # noqa: PLC0415
        from mrdamper.verify.project import builtin_project  # noqa: PLC0415

        if is_shipped(args.project if args.project is not None else builtin_project()):
            raise UsageError("--update-baseline writes the project's reports/, and the built-in project of this "
                             "installation lies inside the installed package; verify a checkout or your own project "
                             "(--project DIR)")
    baseline = load_baseline(args.baseline) if args.baseline else None
    check_replaceable(args.out, REPORT_FOLDER)  # before the run, not after it
    _check_variant(args, baseline)
    run = verify(args.project, args.variant, cache=not args.no_cache, progress=not args.json)
    out: Path = args.out
    data = write_all(run, out, baseline).data
    if args.update_baseline:
        update_baseline(run, data)
    worse = regressions(baseline, data) if baseline else []
    coverage = run.project.coverage
    if args.json:
        print(traceability.render_json(data), end="")
    else:
        colour = terminal.wants_colour(sys.stdout)
        for line in terminal.requirement_tree(run.project.model, run.verdicts, colour=colour):
            print(line)
        print(terminal.summary_line(data, run.seconds, out))
        print(f"site: {out / SITE_FOLDER / 'index.html'}")
        for finding in coverage:
            print(f"coverage: {finding.render()}")
        for regression in worse:
            print(f"regression: {regression.render()}")
    failed = (not run.passed and args.fail_on == "any") or bool(worse) or (args.strict and bool(coverage))
    return 1 if failed else 0


COMMAND = Command(
    name="verify",
    help="evaluate every requirement and write the traceability matrix",
    description="Load the project, evaluate every constraint block and analysis case, judge every "
    "requirement (PASS/FAIL/ERROR/NOT-VERIFIED) and write traceability.md/.json/.csv/.html and "
    "junit.xml, with an evidence plot per simulation, every SysML view (diagrams/) and the "
    "traceability site (site/index.html), into --out. Prints the requirement tree with values and "
    "margins (verdicts coloured on a terminal unless NO_COLOR is set).",
    add_arguments=_add_arguments,
    run=_run,
    exit_codes="  0  every requirement passes (with --fail-on regression: none got worse than --baseline)\n"
    "  1  some requirement fails, errors or is not verified; a regression "
    "against --baseline; a coverage finding with --strict\n  2  bad input (malformed YAML, unknown unit, dangling "
    "reference, impossible parameter) or internal error; no report is written\n",
)
