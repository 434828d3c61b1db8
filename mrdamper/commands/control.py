"""``mrdamper control``: thesis plant (5.11), PID design, and the closed-loop study table."""

from __future__ import annotations

import argparse
import json
import math
from pathlib import Path

from mrdamper import atomic
from mrdamper.commands import Command
from mrdamper.errors import ParameterError


def _pairs(values: tuple[complex, ...]) -> list[list[float]]:
    return [[float(v.real), float(v.imag)] for v in values]


def control_report(*, duration_s: float | None = None) -> dict[str, object]:
    """The JSON of ``mrdamper control --json`` (shape fixed by issue 5); ``duration_s`` (s) per
    road, default the study's ``STUDY_DURATION_S``."""
    from mrdamper.reproduce import table_8_4  # noqa: PLC0415 - light --help
    from mrdamper.solvers import control_study, pid, thesis_plant  # noqa: PLC0415

    duration_s = control_study.STUDY_DURATION_S if duration_s is None else duration_s
    summary = thesis_plant.thesis_transfer_function()
    design = pid.design_pid()
    rows = table_8_4.run_study(duration_s=duration_s)
    keys = (
        "road", "controller", "overshoot_pct", "settling_time_s", "rms_accel_ms2",
        "weighted_rms_accel_ms2", "peak_force_N", "peak_current_A", "force_within_range",
    )
    return {
        "state_space": {
            "A": thesis_plant.THESIS_A.tolist(),
            "B": thesis_plant.THESIS_B.tolist(),
            "C": thesis_plant.THESIS_C.tolist(),
            "D": thesis_plant.THESIS_D.tolist(),
        },
        "transfer_function": {"num": list(summary.num), "den": list(summary.den)},
        "poles": _pairs(summary.poles),
        "pid": {"kp": design.gains.kp, "ki": design.gains.ki, "kd": design.gains.kd},
        "closed_loop_poles": _pairs(design.closed_loop_poles),
        "stable": design.stable,
        "table": [{k: row.as_dict()[k] for k in keys} for row in rows],
    }


def _plot(directory: Path, duration_s: float) -> list[Path]:
    import matplotlib  # noqa: PLC0415
    import numpy as np  # noqa: PLC0415

    from mrdamper.solvers import control_study, pid, thesis_plant  # noqa: PLC0415

    matplotlib.use("Agg")
    from matplotlib.figure import Figure  # noqa: PLC0415

    written = []
    design = pid.design_pid()
    gains = np.logspace(-3, 1, 200)
    loci = pid.thesis_root_locus(gains)
    fig = Figure(figsize=(6, 4.5))
    ax = fig.add_subplot()
    ax.plot(loci.real, loci.imag, ".", ms=2)
    ax.plot(np.real(thesis_plant.thesis_transfer_function().poles),
            np.imag(thesis_plant.thesis_transfer_function().poles), "kx")
    ax.set_xlabel("real (1/s)")
    ax.set_ylabel("imaginary (rad/s)")
    ax.set_title("Root locus of 1 + K G(s), G = (5.11) (thesis figure 5.2)")
    path = directory / "root-locus.png"
    with atomic.atomic_path(path) as tmp:
        fig.savefig(tmp, dpi=120)
    written.append(path)
    fig = Figure(figsize=(7, 4.5))
    ax = fig.add_subplot()
    for name in ("none", "pid", "pid-mr", "skyhook-onoff"):
        _row, response = control_study.run_one("step", name, duration_s=duration_s)
        ax.plot(response.t, response.zs * 1000.0, label=name)
    ax.axhline(75.0, color="k", lw=0.5)
    ax.set_xlabel("time (s)")
    ax.set_ylabel("sprung displacement (mm)")
    ax.set_title(f"75 mm step, Bouc-Wen quarter car; PID Kp={design.gains.kp:g} Ki={design.gains.ki:g} "
                 f"Kd={design.gains.kd:g}")
    ax.legend()
    path = directory / "step-controlled.png"
    with atomic.atomic_path(path) as tmp:
        fig.savefig(tmp, dpi=120)
    written.append(path)
    return written


def _add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--json", action="store_true", help="print the results as JSON")
    parser.add_argument("--plot", type=Path, metavar="DIR", help="write root-locus and step plots to DIR")
    parser.add_argument(
        "--duration", type=float, default=None,
        help="simulated time per road in s (default 10)",
    )


def _run(args: argparse.Namespace) -> int:
    from mrdamper.solvers.control_study import STUDY_DURATION_S  # noqa: PLC0415 - light --help

    duration = STUDY_DURATION_S if args.duration is None else args.duration
    if not math.isfinite(duration) or duration <= 0.0:
        raise ParameterError(f"must be positive, got {duration!r}", element="--duration")
    report = control_report(duration_s=duration)
    written = _plot(args.plot, duration) if args.plot is not None else []
    if args.json:
        print(json.dumps(report, indent=2))
        return 0
    tf = report["transfer_function"]
    print("G(s) (5.11) num:", " ".join(f"{c:.4g}" for c in tf["num"]))
    print("             den:", " ".join(f"{c:.4g}" for c in tf["den"]))
    g = report["pid"]
    print(f"PID: Kp={g['kp']:g} N/m  Ki={g['ki']:g} N/(m s)  Kd={g['kd']:g} N s/m  stable={report['stable']}")
    print(f"{'road':12s} {'controller':17s} {'overshoot%':>10s} {'settle s':>8s} {'rms a':>7s} {'Wk rms':>7s} "
          f"{'peak F':>8s} {'peak I':>6s} in-range")
    for row in report["table"]:
        settle = "-" if row["settling_time_s"] is None else f"{row['settling_time_s']:.2f}"
        print(
            f"{row['road']:12s} {row['controller']:17s} {row['overshoot_pct']:10.2f} {settle:>8s} "
            f"{row['rms_accel_ms2']:7.3f} {row['weighted_rms_accel_ms2']:7.3f} {row['peak_force_N']:8.1f} "
            f"{row['peak_current_A']:6.2f} {row['force_within_range']}"
        )
    for path in written:
        print(f"wrote {path}")
    return 0


COMMAND = Command(
    name="control",
    help="thesis plant (5.11), PID design and the closed-loop controller study (chapters 5-6)",
    add_arguments=_add_arguments,
    run=_run,
)
