"""``mrdamper simulate``: one quarter-car run with a damper model on a road, or the damper alone
driven by a prescribed piston motion (``--piston sine``)."""

from __future__ import annotations

import argparse
import json
import math
import re
from dataclasses import fields

import numpy as np
from pathlib import Path

from mrdamper import atomic
from mrdamper.commands import Command
from mrdamper.errors import ParameterError, UnitError, UsageError
from mrdamper.solvers import dampers, metrics, piston, roads
from mrdamper.solvers.checks import non_negative
from mrdamper.solvers.quarter_car import QuarterCarParams, Response, simulate
from mrdamper.solvers.semi_active import CONTROLLER_NAMES, MR_DAMPERS, build_controller
from mrdamper.sysml.units import convert, parse_quantity

CAR_FIELDS = tuple(f.name for f in fields(QuarterCarParams))
PISTON_DRIVES = ("sine",)


def _param_help() -> str:
    lines = ["parameter names for --param NAME=VALUE (SI units):", f"  quarter car: {', '.join(CAR_FIELDS)}"]
    for cli_name, set_name in dampers.DAMPER_NAMES.items():
        names = [f.name for f in fields(dampers.PARAMETER_SETS[set_name])]  # type: ignore[arg-type]
        lines.append(f"  {cli_name}: {', '.join(names) or '(none)'}")
    return "\n".join(lines)


def add_arguments(parser: argparse.ArgumentParser) -> None:
    """Argument setup of ``simulate`` (kept in one function so options can be added)."""
    parser.add_argument("--damper", required=True, choices=sorted(dampers.DAMPER_NAMES), help="damper model")
    parser.add_argument("--road", choices=sorted(roads.REGISTRY), help="road profile (or --piston)")
    parser.add_argument("--piston", choices=PISTON_DRIVES,
                        help="drive the damper alone with x = A sin(2 pi f t) instead of a quarter car on a road")
    parser.add_argument("--amplitude", default=None, help="piston amplitude with a unit (default 10 mm; --piston only)")
    parser.add_argument("--frequency", default=None, help="piston frequency with a unit (default 2 Hz; --piston only)")
    parser.add_argument("--cycles", type=float, default=None,
                        help="periods to drive; the last one is the loop (default 3; --piston only)")
    parser.add_argument("--voltage", type=float, default=None, help="constant command v in V (default: the damper's)")
    parser.add_argument("--duration", type=float, default=None, help="simulated time in s (default 10; --road only)")
    parser.add_argument("--dt", type=float, default=None, help="fixed time step in s (default: the damper's)")
    parser.add_argument(
        "--param", action="append", default=[], metavar="NAME=VALUE", help="set a damper or quarter-car parameter"
    )
    parser.add_argument("--seed", type=int, default=None, help="seed of the random roads (default 0; --road only)")
    parser.add_argument(
        "--jump-treatment", choices=roads.JUMP_TREATMENTS, default=None,
        help="how a road jump's ct*dr/dt impulse is treated (default impulse; --road only)",
    )
    parser.add_argument(
        "--controller", choices=CONTROLLER_NAMES, default="none",
        help="closed-loop controller (default none); pid is the thesis's ideal force actuator, the others "
        "act through the MR damper (Bouc-Wen or Spencer, current 0-2 A, dissipative only)",
    )
    parser.add_argument("--json", action="store_true", help="print the metrics as JSON")
    parser.add_argument("--plot", type=Path, default=None, metavar="FILE.png",
                        help=f"draw response, force, road (a file ending .{', .'.join(PLOT_FORMATS)}; --road only)")
    parser.epilog = (parser.epilog or "") + "\n" + _param_help() + "\n"


def _parse_params(items: list[str], damper: dampers.Damper) -> tuple[dict[str, float], dict[str, float]]:
    damper_names = {f.name for f in fields(damper)}  # type: ignore[arg-type]
    car_values: dict[str, float] = {}
    damper_values: dict[str, float] = {}
    for item in items:
        name, sep, text = item.partition("=")
        name = name.strip()
        if not sep:
            raise ParameterError("expected NAME=VALUE", element=item)
        try:
            value = float(text)
        except ValueError:
            raise ParameterError(f"not a number: {text!r}", element=name) from None
        if not math.isfinite(value):
            raise ParameterError(f"must be finite, got {text!r}", element=name)
        if name in CAR_FIELDS:
            car_values[name] = value
        elif name in damper_names:
            damper_values[name] = value
        else:
            raise ParameterError(
                f"unknown parameter for damper {type(damper).__name__}; known: "
                f"{', '.join(sorted(damper_names | set(CAR_FIELDS)))}",
                element=name,
            )
    return car_values, damper_values


def compute_metrics(res: Response, road: roads.Road) -> dict[str, float | None]:
    """The JSON metrics of one response (step metrics are None on roads without a final level)."""
    step = isinstance(road, roads.StepRoad)
    height = road.height_m if step else None
    force = metrics.force_statistics(res.t, res.damper_force)
    fs_ok = 1.0 / (res.t[1] - res.t[0]) > 222.0
    return {
        "overshoot_pct": metrics.overshoot_pct(res.zs, res.road, step_height_m=height),
        "settling_time_s": metrics.settling_time_s(res.t, res.zs, height) if step else None,
        "rise_time_s": metrics.rise_time_s(res.t, res.zs, height) if step else None,
        "peak_force_N": force["max_N"],
        "peak_force_time_s": force["max_time_s"],
        "min_force_N": force["min_N"],
        "min_force_time_s": force["min_time_s"],
        "force_p2p_N": force["peak_to_peak_N"],
        "force_mean_N": force["mean_N"],
        "force_median_N": force["median_N"],
        "force_rms_N": force["rms_N"],
        "rms_accel_ms2": metrics.rms(res.sprung_accel),
        "weighted_rms_accel_ms2": metrics.weighted_rms_accel(res.t, res.sprung_accel) if fs_ok else None,
        "max_suspension_travel_m": metrics.max_abs(res.suspension_travel),
        "max_tire_deflection_m": metrics.max_abs(res.tire_deflection),
    }


def plot_response(res: Response, title: str, path: Path) -> None:
    """Sprung-mass displacement with the road, the damper force (as thesis figs 3.7-3.18)."""
    from matplotlib.figure import Figure

    fig = Figure(figsize=(8, 7), constrained_layout=True)
    ax1, ax2, ax3 = fig.subplots(3, 1, sharex=True)
    ax1.plot(res.t, res.zs, label="sprung mass zs")
    ax1.plot(res.t, res.zu, label="unsprung mass zu", lw=0.8)
    ax1.set_ylabel("displacement [m]")
    ax1.set_title(title)
    ax1.legend(loc="upper right")
    ax2.plot(res.t, res.damper_force, color="C3")
    ax2.set_ylabel("damper force [N]")
    ax3.plot(res.t, res.road, color="C2")
    ax3.set_ylabel("road r [m]")
    ax3.set_xlabel("time [s]")
    for ax in (ax1, ax2, ax3):
        ax.grid(True, alpha=0.3)
    with atomic.atomic_path(path) as tmp:
        fig.savefig(tmp, dpi=100)


def run(args: argparse.Namespace) -> int:
    """Run ``mrdamper simulate``: the quarter car on ``--road`` (its metrics printed or as JSON,
    plotted on request) or the damper alone on a ``--piston`` drive; exit code 0."""
    if (args.road is None) == (args.piston is None):
        raise UsageError("give either --road (a quarter car on a road) or --piston (the damper alone)")
    _check_options(args)
    base = dampers.parameter_set(args.damper)
    car_values, damper_values = _parse_params(args.param, base)
    car = QuarterCarParams().with_values(**car_values)
    damper = _with_voltage(base.with_values(**damper_values), args)
    if args.piston is not None:
        return _run_piston(args, damper)
    seed = 0 if args.seed is None else args.seed
    if seed < 0:
        raise ParameterError("must be a non-negative integer", element="seed")
    road = roads.make_road(args.road, **roads.select_parameters(args.road, seed=seed,
                                                            jump_treatment=args.jump_treatment or "impulse"))
    duration = 10.0 if args.duration is None else args.duration
    if args.controller == "none":
        res = simulate(car, damper, road, duration_s=duration, dt_s=args.dt)
    else:
        if args.controller != "pid" and not isinstance(damper, MR_DAMPERS):
            raise ParameterError("the MR controllers act through a damper with a command; use --damper bouc-wen "
                                 "or spencer", element=args.controller)
        controller = build_controller(args.controller, car, damper, road=road)
        res = simulate(car, controller.damper, road, duration_s=duration, dt_s=args.dt, controller=controller)
    # a metric that could not be determined (a response that never settles) is null, not Infinity
    values = {k: (v if v is None or math.isfinite(v) else None) for k, v in compute_metrics(res, road).items()}
    if args.plot is not None:
        plot_response(res, f"{args.damper} damper, {args.road} road, controller {args.controller}", args.plot)
    if args.json:
        payload: dict[str, object] = {"damper": args.damper, "road": args.road}
        if args.controller != "none":
            payload["controller"] = args.controller
        payload |= {"duration_s": float(res.t[-1]), "metrics": values}
        print(json.dumps(payload, indent=2))
    else:
        print(f"{args.damper} damper on the {args.road} road, {res.t[-1]:g} s")
        for key, value in values.items():
            print(f"  {key:26s} {'-' if value is None else f'{value:.6g}'}")
        if args.plot is not None:
            print(f"wrote {args.plot}")
    return 0


def _quantity(text: str, unit: str, name: str) -> float:
    """A command-line quantity (``10mm``, ``2 Hz``) in ``unit``."""
    spaced = re.sub(r"^\s*([-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?)\s*(?=[^\d\s.eE+-])", r"\1 ", str(text))
    try:
        q = parse_quantity(spaced)
        if q.dimensionless:
            raise UnitError(f"{text!r} has no unit (write e.g. '10 mm' or '2 Hz')")
        return convert(q.magnitude, f"{q.units:~}", unit)
    except UnitError as err:
        raise UnitError(f"--{name}: {err.message}") from None


#: what matplotlib writes a figure as, by the file's ending
PLOT_FORMATS = ("png", "pdf", "svg", "jpg", "jpeg", "tif", "tiff", "webp", "eps", "ps")
PISTON_ONLY = ("amplitude", "frequency", "cycles")
ROAD_ONLY = ("duration", "seed", "jump_treatment", "plot")


def _check_options(args: argparse.Namespace) -> None:
    """UsageError for an option the chosen run would ignore, or a plot file matplotlib cannot
    write, before anything is simulated."""
    if args.road is not None:
        given = [f"--{name}" for name in PISTON_ONLY if getattr(args, name) is not None]
        if given:
            raise UsageError(f"{', '.join(given)} drive{'s' if len(given) == 1 else ''} the damper alone: give "
                             "--piston, not --road")
    else:
        given = [f"--{name.replace('_', '-')}" for name in ROAD_ONLY if getattr(args, name) is not None]
        if args.controller != "none":
            given.insert(0, "--controller")
        if given:
            raise UsageError(f"{', '.join(given)} drive{'s' if len(given) == 1 else ''} a quarter car: give --road, "
                             "not --piston")
    if args.voltage is not None and args.controller != "none":
        raise UsageError("--voltage holds the command constant; a --controller commands it")
    if args.plot is not None:
        ending = args.plot.suffix.lower().removeprefix(".")
        if args.plot.is_dir() or ending not in PLOT_FORMATS:
            raise UsageError(f"--plot {args.plot}: give a file ending .{', .'.join(PLOT_FORMATS)}")
        folder = next(p for p in args.plot.absolute().parents if p.exists())
        if not folder.is_dir():
            raise UsageError(f"--plot {args.plot}: {folder} is not a folder")


def _with_voltage(damper: dampers.Damper, args: argparse.Namespace) -> dampers.Damper:
    """The damper with its command held at ``--voltage`` (V) from the start, if given."""
    if args.voltage is None:
        return damper
    if not hasattr(damper, "voltage_v"):
        raise UsageError(f"--voltage: the {args.damper} damper takes no command voltage")
    voltage = non_negative("voltage", args.voltage)
    held = {"initial_filter_v": voltage} if hasattr(damper, "initial_filter_v") else {}  # a filter starts there
    return damper.with_values(voltage_v=voltage, **held)


def _run_piston(args: argparse.Namespace, damper: dampers.Damper) -> int:
    """The damper alone on a sine drive: the last cycle's force-velocity loop, printed or as JSON."""
    amplitude = _quantity(args.amplitude or "10 mm", "m", "amplitude")
    frequency = _quantity(args.frequency or "2 Hz", "Hz", "frequency")
    cycles = 3.0 if args.cycles is None else args.cycles
    response = piston.sine_drive(damper, amplitude, frequency, cycles=cycles, dt_s=args.dt,
                                 command_v=args.voltage)
    loop = piston.last_cycle(response, frequency)
    values = {"max_force_N": float(loop.force.max()), "min_force_N": float(loop.force.min()),
              "max_velocity_m_per_s": float(loop.velocity.max()),
              "dissipated_per_cycle_J": float(np.trapezoid(loop.force, loop.x))}
    if args.json:
        print(json.dumps({"damper": args.damper, "piston": args.piston, "amplitude_m": amplitude,
                          "frequency_hz": frequency, "metrics": values,
                          "loop": {"t_s": loop.t[:: max(1, loop.t.size // 400)].tolist(),
                                   "x_m": loop.x[:: max(1, loop.t.size // 400)].tolist(),
                                   "velocity_m_per_s": loop.velocity[:: max(1, loop.t.size // 400)].tolist(),
                                   "force_N": loop.force[:: max(1, loop.t.size // 400)].tolist()}}, indent=2))
    else:
        print(f"{args.damper} damper, x = {amplitude * 1000:g} mm sin(2 pi {frequency:g} Hz t), last cycle")
        for key, value in values.items():
            print(f"  {key:26s} {value:.6g}")
    return 0


COMMAND = Command(
    name="simulate",
    help="simulate the quarter car with one damper model on one road and print its metrics",
    add_arguments=add_arguments,
    run=run,
    description=(
        "Simulate the thesis quarter car (2.1)-(2.8) from rest with a damper model on a road profile "
        "and print overshoot, settling and rise time, damper force statistics (Table 3.1), RMS and "
        "ISO 2631-1 Wk-weighted acceleration, maximum travel and tire deflection. With --piston sine the "
        "damper alone is driven by x = A sin(2 pi f t) and the last cycle's force-velocity loop is reported."
    ),
)
