"""``mrdamper design``: size, analyse, optimize the MR damper (thesis chapter 4)."""

from __future__ import annotations

import argparse
import json
import time
from pathlib import Path
from typing import TYPE_CHECKING

from mrdamper import atomic
from mrdamper.commands import Command
from mrdamper.errors import LoadError, ParameterError, UnitError
from mrdamper.solvers import design_limits, design_report, optimization, sensitivity, spring, valve
from mrdamper.solvers.calibration import (
    calibrated_fluid,
    default_calibration,
    thesis_geometry,
)
from mrdamper.solvers.geometry import MM, SYMBOLS, THESIS_DESIGN_M, DamperGeometry, length_fields
from mrdamper.sysml.units import convert, parse_quantity
from mrdamper.verify.yamlio import load_yaml

if TYPE_CHECKING:
    from mrdamper.solvers.fem import FemResult

MAGNETICS = ("reluctance", "fem")
_LENGTH_KEYS = length_fields()  # piston_radius -> piston_radius_m, ... (the geometry declares them)


def load_geometry_file(path: Path) -> DamperGeometry:
    """A YAML mapping of geometry values with units (``gap: 1.3 mm``, ``coil_turns: 300``);
    missing keys take the thesis/calibrated value. Unknown keys and bad units raise an
    error naming the file and line."""
    data, lines = load_yaml(path)
    if not isinstance(data, dict):
        raise LoadError("must be a mapping of geometry values", file=path, line=1)
    values: dict[str, float] = {}
    for key, raw in data.items():
        line = lines.line_of((key,))
        if key == "coil_turns":
            if isinstance(raw, bool) or not isinstance(raw, int | float):
                raise LoadError(f"coil_turns must be a number, got {raw!r}", file=path, line=line)
            values["coil_turns"] = float(raw)
            continue
        if key not in _LENGTH_KEYS:
            known = ", ".join([*_LENGTH_KEYS, "coil_turns"])
            raise LoadError(f"unknown key {key!r}; known keys: {known}", file=path, line=line)
        try:
            q = parse_quantity(str(raw))
            if q.dimensionless:
                raise UnitError(f"{key}: {raw!r} has no unit (write e.g. '{raw} mm')")
            values[_LENGTH_KEYS[key]] = convert(q.magnitude, f"{q.units}", "m")
        except UnitError as exc:
            raise UnitError(f"{key}: {raw!r} is not a length with a unit (e.g. '1.3 mm')",
                            file=path, line=line) from exc
    thesis = thesis_geometry()
    try:
        return thesis.replace(**values)
    except ParameterError as exc:  # named by the key and line it is written on, when one is
        key = {field: key for key, field in _LENGTH_KEYS.items()}.get(exc.element or "", exc.element or "")
        written = key in data
        raise ParameterError(f"{key}: {exc.message}" if written else exc.message, file=path,
                             line=lines.line_of((key,)) if written else None,
                             element=None if written else exc.element) from exc


def _geometry(choice: str) -> DamperGeometry:
    if choice == "thesis":
        return thesis_geometry()
    if choice == "optimized":
        return optimization.optimized_geometry()  # saturation-aware, over the envelope
    return load_geometry_file(Path(choice))


def design_summary(geometry: DamperGeometry, current_a: float, velocity_m_per_s: float) -> dict:
    """The JSON document of ``mrdamper design --json``: the issue's keys (linear circuit, as
    the thesis) plus ``saturation``: the nonlinear circuit at the same current and the
    margins of the saturation-aware problem at 2 A / 0.5 m/s."""
    sp = spring.thesis_sizing()
    on = valve.damper_force(geometry, current_a, velocity_m_per_s, fluid=calibrated_fluid())
    on_nl = valve.damper_force(geometry, current_a, velocity_m_per_s, magnetic_model="nonlinear",
                               fluid=calibrated_fluid())
    off = valve.damper_force(geometry, 0.0, velocity_m_per_s, fluid=calibrated_fluid())
    report = design_report.design_report(geometry)
    cal = default_calibration()
    return {
        "spring": {"stiffness_N_per_m": sp["stiffness_N_per_m"], "max_force_N": sp["max_force_N"]},
        "force_range_N": sp["force_range_N"],
        "piston_velocity_m_per_s": velocity_m_per_s,
        "geometry_mm": geometry.as_mm(),
        "magnetic": {
            "turns": geometry.coil_turns,
            "reluctance_A_per_Wb": on.magnetic.reluctance_a_per_wb,
            "flux_Wb": on.magnetic.flux_wb,
            "gap_flux_density_T": on.gap_flux_density_t,
            "steel_max_flux_density_T": on.magnetic.steel_max_flux_density_t,
            "saturated_links": list(on.magnetic.saturated_links),
        },
        "force_N": {"at_0A": off.total_n, "at_max_current": on.total_n},
        "dynamic_range": on.total_n / off.total_n if off.total_n else None,  # undefined at 0 m/s
        "calibration": {
            k: v for k, v in cal.as_dict().items() if k != "residuals"
        } | {"max_abs_relative_residual_fitted": max(abs(r.relative_residual) for r in cal.rows if r.fitted)},
        "saturation": {
            "nonlinear_force_at_max_current_N": on_nl.total_n,
            "nonlinear_gap_flux_density_T": on_nl.gap_flux_density_t,
            "nonlinear_steel_max_flux_density_T": on_nl.magnetic.steel_max_flux_density_t,
            "nonlinear_saturated_links": list(on_nl.magnetic.saturated_links),
            "steel_limit_T": design_limits.MAX_STEEL_FLUX_DENSITY_T,
            "coil_current_density_A_per_mm2": report["coil_current_density_A_per_mm2"],
            "outer_diameter_mm": report["outer_diameter_mm"],
            "saturation_aware_margins_at": "2 A, 0.5 m/s (the design point, whatever --current/--velocity)",
            "saturation_aware_margins": report["margins"],
            "meets_saturation_aware_constraints": report["feasible"],
        },
    }


def fem_summary(result: FemResult) -> dict:
    """The ``fem`` block of ``mrdamper design --magnetics fem``: the axisymmetric field solution
    at the same current and velocity as the reluctance results beside it."""
    return {
        "current_A": result.current_a,
        "gap_flux_density_T": result.gap_flux_density_t,
        "gap_peak_flux_density_T": result.gap_peak_flux_density_t,
        "steel_max_T": result.steel_max_t,
        "steel_section_max_T": result.steel_section_max_t,
        "steel_section_mean_T": dict(result.steel_mean_flux_density_t),
        "leakage_fraction": result.leakage_fraction,
        "force_on_N": result.force_on_n,
        "mesh": {"elements": result.elements, "dofs": result.dofs},
        "newton": {"iterations": result.newton_iterations, "relative_residual": result.relative_residual},
        "convergence": {"relative_change_on_refinement": result.relative_change_on_refinement,
                        "by_quantity": dict(result.refinement_changes or {})},
    }


def optimization_summary() -> dict:
    """``design --optimize``: the saturation-aware optimum over the envelope (the
    ``optimized`` variant), the thesis problem's optimum (linear, thesis box), the thesis
    geometry under both problems, the bound that rules out the thesis box, the Pareto front
    (thesis problem)."""
    t0 = time.perf_counter()
    optimization.optimized_design.cache_clear()  # time the search itself
    result = optimization.optimized_design()
    seconds = time.perf_counter() - t0
    thesis_box = optimization.optimize()
    thesis = optimization.evaluate(thesis_geometry())
    aware = optimization.saturation_aware_problem()
    thesis_aware = optimization.evaluate(thesis_geometry(), aware)
    bound = design_report.thesis_box_bound()

    def ev_dict(ev: optimization.Evaluation) -> dict:
        return {
            "geometry_mm": _lengths_mm(ev.geometry),
            "off_state_force_N": ev.off_state_force_n,
            "on_state_force_N": ev.on_state_force_n,
            "dynamic_range": ev.dynamic_range,
            "gap_flux_density_T": ev.gap_flux_density_t,
            "steel_max_flux_density_T": ev.steel_max_flux_density_t,
            "saturated_links": list(ev.saturated_links),
            "objective": ev.objective,
            "feasible": ev.feasible,
            "margins": ev.margins,
            "magnetic_model": ev.magnetic_model,
            "coil_current_density_A_per_mm2": ev.coil_current_density_a_per_m2 / 1e6,
        }

    return {
        "optimum": ev_dict(result.best),
        "optimum_report": design_report.design_report(result.geometry, aware),
        "envelope_mm": {**{SYMBOLS[n]: [v / MM for v in aware.bounds[n]] for n in THESIS_DESIGN_M},
                        "z": [v / MM for v in optimization.COIL_WIDTH_ENVELOPE_M]},
        "thesis_geometry": ev_dict(thesis),
        "thesis_geometry_saturation_aware": ev_dict(thesis_aware),
        "thesis_box_optimum_linear": ev_dict(thesis_box.best),
        "thesis_box_bound": {
            "max_unsaturated_field_force_N": bound.max_field_force_n,
            "needed_field_force_N": bound.needed_field_force_n,
            "infeasible": bound.infeasible,
            "grid_points": bound.grid_points,
        },
        "history": [ev_dict(ev) for ev in result.history],
        "evaluations": result.evaluations,
        "seconds": seconds,
        "pareto_front": [
            {"off_state_force_N": p.off_state_force_n, "on_state_force_N": p.on_state_force_n,
             "dynamic_range": p.dynamic_range,
             "geometry_mm": _lengths_mm(p.geometry)}
            for p in optimization.pareto_front()
        ],
    }


def _lengths_mm(geometry: DamperGeometry) -> dict[str, float]:
    """The design variables and the coil width z in mm, keyed by their thesis symbols."""
    return {SYMBOLS[n]: getattr(geometry, n) / MM for n in (*THESIS_DESIGN_M, "coil_width_m")}


def sensitivity_summary() -> dict:
    """The sensitivity study as JSON data: one-at-a-time slopes (N/mm) and swings (N) and Morris
    indices (N) of every design variable at 0 A and at the maximum current, plus the thesis's
    gap slope (4.1) in N/mm."""
    sweeps = sensitivity.one_at_a_time()
    out: dict = {"one_at_a_time": {}, "morris": {}, "thesis_gap_slope_N_per_mm": sensitivity.thesis_gap_slope()}
    for current in (0.0, valve.MAX_CURRENT_A):
        label = f"{current:g}A"
        out["one_at_a_time"][label] = [
            {"variable": n, "slope_N_per_mm": s, "swing_N": w} for n, s, w in sensitivity.ranking(sweeps, current)
        ]
        out["morris"][label] = [
            {"variable": m.variable, "mu_star_N": m.mu_star_n, "sigma_N": m.sigma_n}
            for m in sensitivity.morris(current_a=current)
        ]
    return out


def write_plots(directory: Path, geometry: DamperGeometry, velocity_m_per_s: float) -> list[str]:
    """Figures 4.2, 4.3 (sensitivity at 0 A / 2 A, at the thesis geometry over the thesis box, as
    in the thesis) and 4.4 (force vs current of ``geometry``) as PNG."""
    from matplotlib.figure import Figure  # noqa: PLC0415

    written = []
    sweeps = sensitivity.one_at_a_time(thesis_geometry(), velocity_m_per_s=velocity_m_per_s)
    for current, name in ((0.0, "fig4_2_sensitivity_0A.png"), (valve.MAX_CURRENT_A, "fig4_3_sensitivity_2A.png")):
        fig = Figure(figsize=(6, 4))
        ax = fig.add_subplot()
        for s in sweeps:
            if s.current_a == current:
                lo, hi = s.values_m[0], s.values_m[-1]
                frac = [(v - lo) / (hi - lo) for v in s.values_m]
                ax.plot(frac, s.forces_n, label=f"{SYMBOLS[s.variable]} ({s.slope_n_per_mm:.0f} N/mm)")
        ax.set_xlabel("position within bounds (0 = lower, 1 = upper)")
        ax.set_ylabel("damping force (N)")
        ax.set_title(f"Sensitivity at the thesis geometry, {current:g} A, {velocity_m_per_s:g} m/s")
        ax.legend()
        with atomic.atomic_path(directory / name) as tmp:
            fig.savefig(tmp, dpi=120)
        written.append(str(directory / name))
    curve = valve.force_current_curve(geometry, velocity_m_per_s, fluid=calibrated_fluid())
    fig = Figure(figsize=(6, 4))
    ax = fig.add_subplot()
    ax.plot([f.current_a for f in curve], [f.total_n for f in curve], label="total")
    ax.plot([f.current_a for f in curve], [f.viscous_n for f in curve], "--", label="viscous")
    ax.axhline(826.0, color="grey", lw=0.8)
    ax.axhline(2150.0, color="grey", lw=0.8)
    ax.set_xlabel("current (A)")
    ax.set_ylabel("damping force (N)")
    ax.set_title("Force vs current (thesis figure 4.4)")
    ax.legend()
    with atomic.atomic_path(directory / "fig4_4_force_current.png") as tmp:
        fig.savefig(tmp, dpi=120)
    written.append(str(directory / "fig4_4_force_current.png"))
    return written


def _add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--geometry", default="optimized",
                        help="optimized (default, the saturation-aware design), thesis (Table 4.3), or FILE.yaml "
                        "(lengths with units, e.g. 'gap: 1.3 mm'; missing keys keep the thesis values)")
    parser.add_argument("--current", type=float, default=valve.MAX_CURRENT_A, help="coil current in A (default 2)")
    parser.add_argument("--velocity", type=float, default=valve.DESIGN_VELOCITY_M_PER_S,
                        help="piston velocity in m/s (default 0.5)")
    parser.add_argument("--magnetics", choices=MAGNETICS, default="reluctance",
                        help="reluctance (default: the linear and B-H reluctance networks) or fem (adds the "
                        "axisymmetric nonlinear field solution, with its refinement check, beside them)")
    parser.add_argument("--json", action="store_true", help="print JSON")
    parser.add_argument("--plot", type=Path, metavar="DIR",
                        help="write figures 4.2-4.4 as PNG into DIR (and fem_field.png with --magnetics fem)")
    study = parser.add_mutually_exclusive_group()
    study.add_argument("--optimize", action="store_true",
                       help="run the saturation-aware pattern-search optimization (ignores --geometry)")
    study.add_argument("--sensitivity", action="store_true",
                       help="run the sensitivity study at the thesis geometry (ignores --geometry)")


def _print(doc: dict, as_json: bool) -> None:
    if as_json:
        print(json.dumps(doc, indent=2))
        return
    for line in _lines(doc):
        print(line)


def _lines(value: object, indent: str = "") -> list[str]:
    """An indented, readable rendering of nested results (numbers to 6 significant digits)."""
    if isinstance(value, dict):
        out = []
        for key, item in value.items():
            if isinstance(item, dict) or (isinstance(item, list) and item and isinstance(item[0], dict)):
                out += [f"{indent}{key}:", *_lines(item, indent + "  ")]
            else:
                out.append(f"{indent}{key}: {_scalar(item)}")
        return out
    if isinstance(value, list):
        return [line for item in value for line in (_lines(item, indent + "  ") + [""])]
    return [f"{indent}{_scalar(value)}"]


def _scalar(value: object) -> str:
    if isinstance(value, float):
        return f"{value:.6g}"
    if isinstance(value, list):
        return ", ".join(_scalar(v) for v in value) or "-"
    return "-" if value is None else str(value)


def _run(args: argparse.Namespace) -> int:
    if not 0.0 <= args.current <= valve.MAX_CURRENT_A:
        raise ParameterError("must be between 0 and 2 A", element="--current")
    if args.optimize:
        _print(optimization_summary(), args.json)
        return 0
    if args.sensitivity:
        _print(sensitivity_summary(), args.json)
        return 0
    geometry = _geometry(args.geometry)
    doc = design_summary(geometry, args.current, args.velocity)
    field = None
    if args.magnetics == "fem":
        from mrdamper.solvers.fem import solve_axisymmetric  # noqa: PLC0415 - scikit-fem only when asked

        field = solve_axisymmetric(geometry, args.current, velocity_m_per_s=args.velocity)
        doc["fem"] = fem_summary(field)
    if args.plot is not None:
        plots = write_plots(args.plot, geometry, args.velocity)
        if field is not None:
            from mrdamper.export.fem_plot import plot_field  # noqa: PLC0415

            plots.append(str(plot_field(field, args.plot / "fem_field.png")))
        if not args.json:
            doc["plots"] = plots
    _print(doc, args.json)
    return 0


COMMAND = Command(
    name="design",
    help="MR damper design: forces, magnetic circuit, calibration, optimization (chapter 4)",
    add_arguments=_add_arguments,
    run=_run,
)
