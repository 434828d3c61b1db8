"""``mrdamper robust``: the probability that each requirement holds under the study's tolerances."""

from __future__ import annotations

import argparse
import sys
from pathlib import Path
from typing import Any

from mrdamper.commands import Command, add_project_arguments


def _add_arguments(parser: argparse.ArgumentParser) -> None:
    add_project_arguments(parser)
    parser.add_argument("--study", type=Path, default=None,
                        help="robustness study YAML (default: <project>/robustness/default.yaml)")
    parser.add_argument("--samples", type=int, default=None,
                        help="model evaluations (default: the study's plan); a sobol plan uses N (d + 2) of "
                        "them for d inputs, N the largest power of two that fits and at least the N its inputs "
                        "need (64 for the default study's 9: 704 evaluations)")
    parser.add_argument("--seed", type=int, default=None, help="seed of the sampling plan (default: the study's)")
    parser.add_argument("--plan", default=None, choices=("monte-carlo", "latin-hypercube", "sobol"),
                        help="sampling method (default: the study's; sobol gives Sobol' indices, and needs at least "
                        "704 samples for the default study's 9 inputs)")
    parser.add_argument("--scheduler", default=None,
                        help="'serial' (this process, no Dask cluster), or a Dask scheduler address such as "
                        "tcp://host:8786 (default: a local Dask cluster of worker processes)")
    parser.add_argument("--workers", type=int, default=None,
                        help="worker processes of the local cluster (default: one per core; not with --scheduler)")
    parser.add_argument("--out", type=Path, default=Path("build/robust"),
                        help="folder for robustness.json/.csv/.html and histograms/ (default: build/robust)")
    parser.add_argument("--json", action="store_true", help="print robustness.json on stdout")


SPREAD_HEAD = "value: median [5 %, 95 %]"


def _line(r: dict[str, Any], spread_width: int) -> str:
    lo, hi = r["interval"]
    target = "" if r["target"] is None else f"{r['target']:.4g} {r['target_status']}"
    from mrdamper.export.robust_report import describe_driver  # noqa: PLC0415 - after the study

    drives = describe_driver(r["sensitivity"])
    own = r["own_criterion"]  # a parent can fail through a child while its own criterion holds
    apart = (f"; own criterion alone P {own['p_pass']:.4f}" if own is not None and own["passes"] != r["passes"]
             else "")
    return (f"{r['id']:<16} {r['nominal']['status']:<12} {r['p_pass']:8.4f} [{lo:.4f}, {hi:.4f}]  "
            f"{target:<16} {_spread(r):<{spread_width}} {drives}{apart}")


def _spread(r: dict[str, Any]) -> str:
    """The value's median and 5-95 % range with its unit ('—' for a requirement without one)."""
    q = r["value_quantiles"]
    if not q:
        return "—"
    unit = f" {r['unit']}" if r["unit"] else ""
    return f"{q['p50']:.4g} [{q['p05']:.4g}, {q['p95']:.4g}]{unit}"


def _plural(count: int, word: str) -> str:
    return f"{count} {word}" if count == 1 else f"{count} {word}s"


def _plan_words(plan: dict[str, Any]) -> str:
    """'400 samples (latin-hypercube, seed 7)', or for a Sobol' design its evaluations and the
    samples P(PASS) counts."""
    evaluations, counted = plan["evaluations"], plan["independent"]
    what = _plural(evaluations, "sample") if counted == evaluations else (
        f"{_plural(evaluations, 'evaluation')}, {_plural(counted, 'counted sample')}")
    return f"{what} ({plan['method']}, seed {plan['seed']})"


def _warn(data: dict[str, Any]) -> None:
    """On stderr (with --json too): the samples with an ERROR verdict, and the batch functions that failed."""
    s = data["summary"]
    if s["samples_with_errors"]:
        first = s["first_error"]
        of = _plural(data["plan"]["evaluations"], "evaluation")
        print(f"warning: {s['samples_with_errors']} of {of} have an ERROR verdict, which never passes; the first, "
              f"sample {first['sample']} ({first['requirement']}): {first['text']}", file=sys.stderr)
    for fallback in data["batch_fallbacks"]:
        print(f"warning: the batch function of {fallback['node']} failed on samples that succeed alone (first in "
              f"the batch of sample {fallback['sample']}: {fallback['reason']}); those batches ran one by one",
              file=sys.stderr)


def _run(args: argparse.Namespace) -> int:
    from mrdamper.errors import LoadError  # noqa: PLC0415 - keep `mrdamper --help` light
    from mrdamper.atomic import check_replaceable  # noqa: PLC0415
    from mrdamper.export.robust_report import REPORT_FOLDER, render_json, write_report  # noqa: PLC0415
    from mrdamper.robust import summary  # noqa: PLC0415
    from mrdamper.robust.executors import SERIAL  # noqa: PLC0415
    from mrdamper.robust.study import run_study  # noqa: PLC0415
    from mrdamper.sysml.disk_cache import project_cache_folder  # noqa: PLC0415
    from mrdamper.verify.run import judged_run  # noqa: PLC0415

    if args.workers is not None and args.workers < 1:
        raise LoadError(f"--workers must be at least 1, got {args.workers}")
    if args.workers is not None and args.scheduler is not None:
        where = ("--scheduler serial runs every batch in this process" if args.scheduler == SERIAL else
                 "with --scheduler the cluster's own workers run the study (start them with dask worker --nworkers N)")
        raise LoadError(f"--workers sizes the local cluster; {where}")
    check_replaceable(args.out, REPORT_FOLDER)  # before the study, not after it

    def progress(done: int, total: int) -> None:
        if not args.json and sys.stderr.isatty():
            print(f"\r{done}/{total} batches", end="" if done < total else "\n", file=sys.stderr, flush=True)

    result = run_study(args.project, args.variant, study_file=args.study, samples=args.samples, seed=args.seed,
                       method=args.plan, scheduler=args.scheduler, workers=args.workers, progress=progress)
    data = summary.build(result)
    base = result.nominal  # the variant's nominal design, verified: its report set goes beside
    evaluated_s = sum(node.seconds for node in base.evaluation.nodes.values())
    renders = project_cache_folder(base.project.root)  # renders kept where verify keeps them
    write_report(data, args.out, judged_run(base.project, base.evaluation, evaluated_s, renders))
    failed = summary.failed_targets(data)
    _warn(data)
    if args.json:
        print(render_json(data), end="")
        return 1 if failed else 0
    width = max(len(SPREAD_HEAD), *(len(_spread(row)) for row in data["requirements"]))  # the drivers aligned
    print(f"{'requirement':<16} {'nominal':<12} {'P(PASS)':>8} {'95 % Wilson':<17} {'target':<16} "
          f"{SPREAD_HEAD:<{width}} driver")
    for row in data["requirements"]:
        print(_line(row, width))
    print(f"{_plan_words(data['plan'])} of {len(data['requirements'])} requirements on {result.where} in "
          f"{result.seconds:.1f} s; reports in {args.out}")
    for row in failed:
        short = (f"; even all {row['samples']} samples passing could not show it: that takes at least "
                 f"{row['samples_needed']}" if row["samples"] < row["samples_needed"] else "")
        print(f"target: {row['id']} P(PASS) {row['p_pass']:.4f}, 95 % lower bound {row['interval'][0]:.4f} "
              f"< {row['target']:g} ({row['target_status']}{short})")
    return 1 if failed else 0


COMMAND = Command(
    name="robust",
    help="estimate P(PASS) of every requirement under stated tolerances (Dask)",
    description="Sample the model values a robustness study names (robustness/default.yaml: distributions "
    "with units and sources, a Monte Carlo, Latin hypercube or Sobol' plan, probability targets), evaluate "
    "every requirement on every sample in batches that are Dask tasks, and report per requirement P(PASS) "
    "with a 95 % Wilson interval, quantiles of value and margin and the input that drives it (Sobol' "
    "indices on a sobol plan, else Spearman rank correlation), into robustness.json/.csv/.html in --out, "
    "beside the report set of the nominal design's verification (traceability.*, evidence, diagrams, site).",
    add_arguments=_add_arguments,
    run=_run,
    exit_codes="  0  every probability target is met (its 95 % Wilson lower bound reaches it)\n"
    "  1  some requirement misses its target, or its interval does not reach it yet (more samples)\n"
    "  2  bad input (unknown value path, negative sigma, a spread without a unit, malformed YAML), an "
    "unreachable scheduler, or an internal error; no report is written\n",
)
