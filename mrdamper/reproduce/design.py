"""Reproduction of thesis chapter 4 (MR damper design): ``docs/reproduction-design.md``."""

from __future__ import annotations

from scipy.optimize import brentq

from mrdamper.solvers import (
    dampers,
    design_report,
    linearize,
    magnetic,
    optimization,
    quarter_car,
    roads,
    sensitivity,
    spring,
    valve,
)
from mrdamper.solvers.calibration import (
    calibrate,
    calibrated_fluid,
    default_calibration,
    thesis_geometry,
)
from mrdamper.solvers.fem import FemResult, solve_axisymmetric
from mrdamper.solvers.geometry import MM, SYMBOLS, THESIS_DESIGN_M, DamperGeometry
from mrdamper.sysml.units import convert
from mrdamper.verify.documents import load_requirements
from mrdamper.verify.project import builtin_project

NAME = "design"


def _dev(thesis: float, ours: float) -> str:
    return f"{100 * (ours - thesis) / thesis:+.2f} %"


def _row(what: str, thesis: float, ours: float, reading: str, fmt: str = ".4g") -> str:
    return f"| {what} | {thesis:{fmt}} | {ours:{fmt}} | {_dev(thesis, ours)} | {reading} |"


FEM_CURRENTS_A = (0.5, 1.0, 2.0)


def _cross_check_bound_pct() -> float:
    """The bound of REQ-CMP-020 (requirements/magnetics.yaml): the network's gap B from the FEM, %."""
    found, _ = load_requirements(builtin_project() / "requirements" / "magnetics.yaml")
    criterion = next(r.criterion for r in found if r.id == "REQ-CMP-020")
    return float(convert(criterion.threshold, criterion.unit, "percent"))


def _fem_row(name: str, current: float, lin: valve.ForceBreakdown, bh: valve.ForceBreakdown, fem: FemResult) -> str:
    """One network-vs-FEM row: gap B, steel max and force of the linear network, the B-H network
    and the FEM, with the B-H network's deviation from the FEM."""
    return (f"| {name} | {current:g} | {lin.gap_flux_density_t:.3f} / {bh.gap_flux_density_t:.3f} / "
            f"{fem.gap_flux_density_t:.3f} | {_dev(fem.gap_flux_density_t, bh.gap_flux_density_t)} | "
            f"{lin.magnetic.steel_max_flux_density_t:.2f} / {bh.magnetic.steel_max_flux_density_t:.2f} / "
            f"{fem.steel_section_max_t:.2f} ({fem.steel_max_t:.2f}) | "
            f"{lin.total_n:.0f} / {bh.total_n:.0f} / {fem.force_on_n:.0f} | {_dev(fem.force_on_n, bh.total_n)} |")


_FEM_FIGURES = (
    ("gap flux density, phi / A2 (T)", lambda r: f"{r.gap_flux_density_t:.4f}"),
    ("gap peak on the mid-gap line (T)", lambda r: f"{r.gap_peak_flux_density_t:.3f}"),
    ("steel section means core / pole / wall (T)",
     lambda r: " / ".join(f"{v:.2f}" for v in r.steel_mean_flux_density_t.values())),
    ("steel peak at a pole corner (T; grows under refinement)", lambda r: f"{r.steel_max_t:.2f}"),
    ("leakage fraction (coil flux not crossing the gap)", lambda r: f"{r.leakage_fraction:.3f}"),
    ("fringing (gap entry flux leaving through the gap's ends)",
     lambda r: f"{1 - r.gap_exit_flux_wb / r.gap_entry_flux_wb:.3f}"),
    ("on-state force (N)", lambda r: f"{r.force_on_n:.1f}"),
    ("elements / dofs / Newton steps", lambda r: f"{r.elements} / {r.dofs} / {r.newton_iterations}"),
    ("relative change on refinement: gap B / force",
     lambda r: f"{r.relative_change_on_refinement:.1e} / {r.refinement_changes['force_on']:.1e}"),
)


def _fem_section(geometries: dict[str, DamperGeometry]) -> list[str]:
    """The axisymmetric FEM of the magnetic circuit against the reluctance networks (issue 14)."""
    at_2a = {name: solve_axisymmetric(g, 2.0) for name, g in geometries.items()}  # with the refinement check
    solved = {(name, i): (valve.damper_force(g, i, 0.5, fluid=calibrated_fluid()),
                          valve.damper_force(g, i, 0.5, magnetic_model="nonlinear", fluid=calibrated_fluid()),
                          solve_axisymmetric(g, i, check_convergence=False))
              for name, g in geometries.items() for i in FEM_CURRENTS_A}
    worst = {name: max(100 * abs(bh.gap_flux_density_t / fem.gap_flux_density_t - 1)
                       for (n, _), (_, bh, fem) in solved.items() if n == name) for name in geometries}
    bound = _cross_check_bound_pct()
    lines = [
        "## Field solution: the reluctance networks against axisymmetric FEM",
        "",
        "`mrdamper.solvers.fem` solves the piston's magnetic circuit as a nonlinear axisymmetric",
        "magnetostatic field (A_phi, quadratic quadrilaterals on scikit-fem, Newton to a relative",
        "residual of 1e-8; mesh lines on every material boundary, 4 cells across the gap; the upper",
        "half of the piston, the mid-plane a symmetry plane). Same steel (Frohlich-Kennelly) and fluid",
        "(Carlson's MRF-132DG) curves, same N I, same force equations (4.28)-(4.31) with tau_y averaged",
        "along the pole. Model, validation and figures: docs/fem.md; `mrdamper design --magnetics fem`.",
        "",
        "| At 2 A, 0.5 m/s | " + " | ".join(geometries) + " |",
        "|---|" + "---|" * len(geometries),
        *(f"| {label} | " + " | ".join(show(r) for r in at_2a.values()) + " |" for label, show in _FEM_FIGURES),
        "",
        "Each cell: linear network (the thesis) / B-H network (the verdicts) / FEM; the steel FEM",
        "figure is the largest section mean (the network's link densities are section means), the",
        "corner peak in brackets; deviations are of the B-H network from the FEM.",
        "",
        "| Geometry | I (A) | gap B (T) | B-H network vs FEM | steel max (T) | force (N) | B-H network vs FEM |",
        "|---|---|---|---|---|---|---|",
        *(_fem_row(name, i, *results) for (name, i), results in solved.items()),
    ]
    opt, bh = at_2a["optimized"], solved["optimized", 2.0][1]
    need = optimization.saturation_aware_problem().min_on_state_force_n  # REQ-DMP-002, (4.7) as c / c_crit
    steel = opt.steel_section_max_t
    failing = [name for name, w in worst.items() if w > bound]
    lines += [
        "",
        "What it means for the margins. The network has the gap's fringe, the coil window's leakage and",
        "the steel drops at each part's own flux (docs/fem.md); over 0.5-2 A its",
        "gap flux density sits up to " + ", ".join(f"{w:.1f} %" for w in worst.values()) + " (" + ", ".join(worst)
        + f") from the field solution, against the {bound:g} % the design's forces are held to",
        f"(REQ-CMP-020 {'fails on ' + ' and '.join(failing) if failing else 'passes on every geometry'}). "
        f"For the optimized design the on-state force is {opt.force_on_n:.0f} N",
        f"in the field solution against the network's {bh.total_n:.0f} N, a margin of {opt.force_on_n - need:+.0f} N "
        f"instead of {bh.total_n - need:+.0f} N over {need:.0f} N (REQ-DMP-002"
        + ("; it would fail in the field solution)." if opt.force_on_n < need else ")."),
        f"Its steel carries up to {steel:.2f} T over a section (core {opt.steel_mean_flux_density_t['core']:.2f} T, "
        f"wall {opt.steel_mean_flux_density_t['cylinder']:.2f} T: they also carry",
        f"the leakage flux) where the B-H network says {bh.magnetic.steel_max_flux_density_t:.2f} T, so REQ-CMP-003 "
        f"({magnetic.STEEL_SATURATION_LIMIT_T:g} T) "
        + ("would fail in the field solution:\nthe network's verdict on it is optimistic."
           if steel > magnetic.STEEL_SATURATION_LIMIT_T else "holds in the field solution too."),
        "The thesis geometry, which fails REQ-DMP-002 and REQ-CMP-003 with the network, fails them by more",
        f"in the field solution ({at_2a['thesis'].force_on_n:.0f} N, core "
        f"{at_2a['thesis'].steel_mean_flux_density_t['core']:.2f} T).",
        "",
    ]
    return lines


def _active_limits(margins: dict[str, float]) -> dict[str, bool]:
    """Which limits the optimum sits on: name -> whether its margin is within a small band
    (1 N of a force, 0.02 A/mm^2 of the current density, 0.2 mm of the package diameter)."""
    bands = {"off_state_force_N": ("the off-state minimum", 1.0), "off_state_force_cap_N": ("the off-state cap", 1.0),
             "coil_current_density_A_per_mm2": ("the coil current density", 0.02),
             "outer_diameter_m": ("the package diameter", 0.2 * MM),
             "steel_flux_density_T": ("the steel's knee", 0.005)}
    return {name: abs(margins[key]) <= band for key, (name, band) in bands.items() if key in margins}


def generate() -> str:
    """The Markdown of docs/reproduction-design.md (thesis chapter 4; deterministic)."""
    sp = spring.thesis_sizing()
    cal = default_calibration()
    cal_all = calibrate(rows="all")
    cal_z = calibrate(free_viscous="coil_width")
    geo = thesis_geometry()
    off = valve.damper_force(geo, 0.0, 0.5, fluid=calibrated_fluid())
    on = valve.damper_force(geo, 2.0, 0.5, fluid=calibrated_fluid())
    on_nl = valve.damper_force(geo, 2.0, 0.5, magnetic_model="nonlinear", fluid=calibrated_fluid())
    opt = optimization.optimize()
    thesis_ev = optimization.evaluate(geo)
    aware = optimization.saturation_aware_problem()
    thesis_targets = (optimization.MIN_OFF_STATE_FORCE_N, optimization.MIN_ON_STATE_FORCE_N)
    box_problem = optimization.saturation_aware_problem(optimization.DEFAULT_BOUNDS_M, force_range_n=thesis_targets)
    box_aware = optimization.optimize(problem=box_problem, min_step=1e-4)
    bound = design_report.thesis_box_bound()
    best = optimization.optimized_design()
    rep = design_report.design_report(best.geometry, aware)
    thesis_rep = design_report.design_report(geo, aware)
    areas = magnetic.link_areas(*geo.design_vector())
    sweeps = sensitivity.one_at_a_time()
    ours_rows = [r.model for r in cal.rows if r.source.startswith("Table 4.2")]
    off_rows = [r.model for r in cal.rows if r.source.startswith("Table 4.1")]
    our_table_slope = sensitivity.thesis_gap_slope(forces_n=tuple(ours_rows))
    oat_gap = next(s for s in sweeps if s.variable == "gap_m" and s.current_a == 2.0)
    i_1955 = brentq(lambda i: valve.damper_force(geo, i, 0.5, fluid=calibrated_fluid()).total_n - 1955.52, 0.0, 2.0)
    linear_demand, _ = linearize.linear_step_force(duration_s=60.0)
    step = quarter_car.simulate(quarter_car.QuarterCarParams(), dampers.BOUC_WEN_THESIS, roads.StepRoad(),
                                duration_s=60.0, dt_s=1e-3)
    simulated_demand = float(step.damper_force.max())

    lines = [
        "# Reproduction: MR damper design (thesis chapter 4)",
        "",
        "Generated by `mrdamper reproduce design` from `mrdamper/solvers/` (geometry, magnetic,",
        "fluid, valve, calibration, sensitivity, optimization). Do not edit by hand.",
        "",
        "Readings of slips: (4.6) 826 N (0.25 x 3306 N), not 726 N; (4.18) A4 is the cylinder-wall",
        "annulus; (4.25) B = phi / A_gap; (4.26) Ap = pi (R^2 - r_rod^2) with r_rod = Rc/2 (the",
        "printed plus read as a minus); (4.30) 2.07 + 12 Q eta / (12 Q eta + 0.4 w g^2 tau_y);",
        "(4.28) replaced by Carlson's MRF-132DG yield-stress fit in H (C1..C4 unprinted).",
        "",
        "## Headline figures",
        "",
        "| Quantity | Thesis | Ours | Deviation | Reading |",
        "|---|---|---|---|---|",
        _row("spring force (N)", 3306, sp["max_force_N"],
             "Ms MR^2 = 508.8 kg back-solved from 3306 N (calibration, see spring.py)"),
        _row("min damping force (N)", 826, sp["force_range_N"][0], "0.25 x spring force; the thesis's 726 N is a slip"),
        _row("max damping force (N)", 2150, sp["force_range_N"][1], "0.65 x spring force"),
        _row("min damping force as c / c_crit (N)", 826, aware.min_off_state_force_n,
             "(4.6) read as 0.25 x 2 sqrt(K_s M_s) x 0.5 m/s: the `optimized` design's target "
             "(826 N gives zeta 0.215)"),
        _row("max damping force as c / c_crit (N)", 2150, aware.min_on_state_force_n,
             "(4.7) read as 0.65 x 2 sqrt(K_s M_s) x 0.5 m/s: the `optimized` design's target "
             "(2150 N gives zeta 0.56)"),
        _row("max piston velocity (m/s)", 0.528, sp["velocity_m_per_s"],
             "7 cm at 1.2 Hz; the thesis rounds to 0.5 m/s, which we use for forces"),
        _row("gap flux density at 2 A (T)", 1.3039, on.gap_flux_density_t,
             "fitted exactly: it fixes N (calibration datum)"),
        _row("force at 0 A, text / fig. 4.4 (N)", 821.9, off.total_n,
             "we fit Table 4.1's 829.1 N; the text's 821.9 N is 0.9 % lower"),
        _row("force at 0 A, Table 4.1 (N)", 829.1039, off.total_n, "calibration datum (design point)"),
        _row("force at 2 A, text / fig. 4.4 (N)", 2183.6, on.total_n, "we fit Table 4.2's 2187.4 N"),
        _row("force at 2 A, Table 4.2 (N)", 2187.4, on.total_n, "calibration datum (design point)"),
        _row("gap slope (N/mm), (4.1)", 3500, sensitivity.thesis_gap_slope(),
             "thesis arithmetic redone: (1585.1 - 1374.8)/(1.18 - 1.12) = 3505"),
        _row("gap slope the thesis's way, our forces (N/mm)", 3500, our_table_slope,
             "rows 3-4 of Table 4.2 with our model; all five variables change between the rows"),
        _row("gap slope one-at-a-time at 2 A (N/mm)", 3500, abs(oat_gap.slope_n_per_mm),
             "true OAT slope at the thesis geometry (negative: force falls with gap)"),
        _row("Table 8.3 analytical damping force (N)", 1955.52, linear_demand,
             "our reading: Max of the linearized Bouc-Wen quarter car's damper force on the 75 mm step"),
        _row("Table 8.3 simulated damping force (N)", 2003, simulated_demand,
             "Max of the nonlinear simulation (Table 3.1); see docs/reproduction-dynamics.md"),
        _row("Table 8.3 agreement (%)", 97.63, 100 * min(linear_demand, simulated_demand)
             / max(linear_demand, simulated_demand), "min/max of the two demands (REQ-DMP-004)"),
        "",
        "**Table 8.3, 1955.52 N.** The thesis does not say how it computed the analytical demand.",
        "We read it as the exact response of the linearized model (python-control; "
        "`linearize.linear_step_force`), the analytical counterpart of the simulated Max of Table 3.1.",
        "Other candidates tried and rejected: our force at 2 A / 0.5 m/s "
        f"({on.total_n:.1f} N), at 0.4 m/s and 0.528 m/s, the force range limits; our damper model "
        f"gives 1955.52 N at {i_1955:.3f} A and 0.5 m/s, which is a coincidence of calibration, "
        "not a derivation.",
        "",
        "## Calibration (unprinted constants)",
        "",
        "Default (used everywhere): coil width z fixed at 10 mm, effective viscosity fitted to the",
        "thesis-geometry row of Table 4.1, N solved from 1.3039 T at 2 A (linear circuit, thesis",
        "geometry), yield scale fitted to the thesis-geometry row of Table 4.2. " + cal.identifiability + ".",
        "",
        "| Variant | z (mm) | N | eta (Pa s) | yield scale | RMS rel. residual, 12 rows |",
        "|---|---|---|---|---|---|",
    ]
    for label, c in (("design point, fit eta, z = 10 mm (default)", cal), ("all rows, fit eta, z = 10 mm", cal_all),
                     ("design point, fit z, eta = 0.112 Pa s", cal_z)):
        lines.append(
            f"| {label} | {c.coil_width_m / MM:.1f} | {c.coil_turns:.0f} | {c.viscosity_pa_s:.3f} | "
            f"{c.yield_scale:.3f} | {100 * c.rms_relative_residual:.1f} % |"
        )
    lines += [
        "",
        "Reading and choice of the default: only eta (2L + z) is identified by Table 4.1. With the",
        "datasheet eta = 0.112 Pa s the thesis's 829 N at 0 A and 0.5 m/s needs a flow length 2L + z",
        f"of {(2 * geo.pole_length_m + cal_z.coil_width_m) / MM:.0f} mm, a coil width of "
        f"{cal_z.coil_width_m / MM:.0f} mm and",
        f"{cal_z.coil_turns:.0f} turns: no monotube piston is 20 cm long, and links 4 and 8 of the",
        "magnetic circuit would be that long too. With a buildable z = 10 mm (piston 39 mm long, the",
        f"{cal.coil_turns:.0f} turns fit the 12 x 10 mm window at about 10 A/mm^2) the viscosity must be",
        f"{cal.viscosity_pa_s:.2f} Pa s, {cal.viscosity_pa_s / 0.112:.1f} x the datasheet. We take that as the",
        "default: the viscosity of (4.29) is an effective one (a Newtonian parallel-plate formula",
        "without the off-state yield stress, shear thinning, entry/exit losses or temperature; the",
        "datasheet value is at 40 C), the geometry is not negotiable, and the default also fits the",
        f"twelve rows better ({100 * cal.rms_relative_residual:.0f} % against "
        f"{100 * cal_z.rms_relative_residual:.0f} % RMS). Read it as a",
        "statement about Table 4.1, not about MRF-132DG: with the datasheet viscosity and a buildable",
        "piston the off-state force of the thesis geometry would be about a fifth of 829 N. Both",
        "variants stay runnable (`calibrate(free_viscous=\"coil_width\")`). Carlson's yield-stress",
        f"fit needs a scale of {cal.yield_scale:.3f} to meet Table 4.2 at the design point, so the field",
        "force is consistent with MRF-132DG. The tables' growth from row 1 to row 6 (x2.98 at 0 A) is much",
        f"steeper than (4.29) gives with constant z (x{off_rows[5] / off_rows[0]:.2f}): the rows away from the",
        "design point keep large residuals whatever is fitted.",
        "",
        "### Residual of every row (default calibration)",
        "",
        "| Datum | Thesis | Ours | Deviation | Fitted |",
        "|---|---|---|---|---|",
    ]
    for r in cal.rows:
        lines.append(f"| {r.source} | {r.thesis:.4g} | {r.model:.4g} | {_dev(r.thesis, r.model)} | "
                     f"{'yes' if r.fitted else 'no'} |")
    lines += [
        "",
        "## Table 4.3 and the constraints (4.34) at the thesis geometry",
        "",
        "| Constraint | Value | Limit | Margin | Met |",
        "|---|---|---|---|---|",
        f"| off-state force (N) | {thesis_ev.off_state_force_n:.1f} | >= 826 | "
        f"{thesis_ev.margins['off_state_force_N']:+.1f} | {thesis_ev.margins['off_state_force_N'] >= 0} |",
        f"| on-state force (N) | {thesis_ev.on_state_force_n:.1f} | >= 2150 | "
        f"{thesis_ev.margins['on_state_force_N']:+.1f} | {thesis_ev.margins['on_state_force_N'] >= 0} |",
        f"| gap flux density (T) | {thesis_ev.gap_flux_density_t:.4f} | < 1.5 | "
        f"{thesis_ev.margins['gap_flux_density_T']:+.4f} | {thesis_ev.margins['gap_flux_density_T'] >= 0} |",
        f"| steel max flux density (T) | {thesis_ev.steel_max_flux_density_t:.2f} | "
        f"{magnetic.STEEL_SATURATION_LIMIT_T:g} (knee) | "
        f"{magnetic.STEEL_SATURATION_LIMIT_T - thesis_ev.steel_max_flux_density_t:+.2f} | "
        f"{thesis_ev.steel_max_flux_density_t <= magnetic.STEEL_SATURATION_LIMIT_T}"
        f"{': saturated ' + ', '.join(thesis_ev.saturated_links) if thesis_ev.saturated_links else ''} |",
        "",
        f"With the text's 821.9 N the off-state constraint would fail by "
        f"{optimization.MIN_OFF_STATE_FORCE_N - 821.9:.1f} N.",
        "",
        "## Saturation: thesis vs linear vs nonlinear",
        "",
        "The thesis's reluctance network is a series circuit: one flux through every link, so",
        "B_i = B_gap A2 / A_i. The core (link 8, A8 = pi Rc^2) carries the whole flux; at the thesis",
        "geometry A2 / A8 = 2 L (R + g/2) / Rc^2 = " + f"{areas[1] / areas[7]:.2f}" + ", so 1.3039 T in the gap is",
        f"{on.magnetic.link_flux_density_t[7]:.1f} T in the core, which no steel carries (low-carbon steel",
        "saturates at about 2 T and is past its knee at 1.5 T). The nonlinear option solves the same",
        "network with B-H curves (Frohlich-Kennelly steel, mu_r 1600 initial, 2.0 T saturation;",
        "Carlson's MRF-132DG curve) at the same N I.",
        "",
        "| Thesis geometry, 2 A, 0.5 m/s | Thesis | Linear circuit | Nonlinear circuit |",
        "|---|---|---|---|",
        f"| gap flux density (T) | 1.3039 | {on.gap_flux_density_t:.4f} | {on_nl.gap_flux_density_t:.4f} |",
        f"| core, link 8 (T) | not printed | {on.magnetic.link_flux_density_t[7]:.2f} | "
        f"{on_nl.magnetic.link_flux_density_t[7]:.2f} |",
        f"| flanges, links 1/7 (T) | not printed | {on.magnetic.link_flux_density_t[0]:.2f} | "
        f"{on_nl.magnetic.link_flux_density_t[0]:.2f} |",
        f"| cylinder wall, link 4 (T) | not printed | {on.magnetic.link_flux_density_t[3]:.2f} | "
        f"{on_nl.magnetic.link_flux_density_t[3]:.2f} |",
        f"| yield stress in the gap (kPa) | not printed | {on.yield_stress_pa / 1e3:.1f} | "
        f"{on_nl.yield_stress_pa / 1e3:.1f} |",
        f"| force at 2 A (N) | 2187.4 (Table 4.2), 2183.6 (text) | {on.total_n:.1f} | {on_nl.total_n:.1f} |",
        f"| force at 0 A (N) | 829.1 | {off.total_n:.1f} | {off.total_n:.1f} |",
        f"| steel links above 1.5 T | - | {', '.join(on.magnetic.saturated_links) or 'none'} | "
        f"{', '.join(on_nl.magnetic.saturated_links) or 'none'} |",
        "",
        "Once saturation is modelled the thesis geometry cannot reach 2150 N. The rough bound: an",
        "unsaturated core needs pi Rc^2 x 1.5 T >= B_gap 2 pi L (R + g/2).",
        "",
        "**The thesis box admits no design.** With no steel link above 1.5 T,",
        "B_gap <= 1.5 T x min_steel(A_i) / A2 whatever the coil or steel curve; the fluid's B-H curve",
        "and yield stress are monotone and c <= 3.07 in (4.30), so the field force is at most",
        "3.07 tau_y(B_gap,max) L Ap / g. The viscous force does not depend on the current, so a",
        "design with the off-state force in 826-867 N (the 5 % tolerance of section 4.2) needs a",
        f"field force of {bound.needed_field_force_n:.0f} N. Over a {bound.grid_points}-point grid of the thesis box",
        "(Tables 4.1/4.2: R 15-21, Rc 6-9, L 12-14.5, g 1.0-1.3, t 7-10 mm) the bound is at most "
        f"{bound.max_field_force_n:.0f} N",
        "(at R/Rc/L/g/t = " + "/".join(f"{v / MM:g}" for v in bound.max_field_force_at) + " mm), a third of what is",
        "needed. The saturation-aware search over the box, with these targets, ends infeasible (on-state margin",
        f"{box_aware.best.margins['on_state_force_N']:+.0f} N, steel margin "
        f"{box_aware.best.margins['steel_flux_density_T']:+.2f} T). If the off-state cap is dropped",
        f"the bound (largest viscous plus field force, {bound.max_on_state_force_n:.0f} N) no longer excludes "
        "the box by",
        "itself: a small gap buys 2150 N from viscous force alone, i.e. a near-passive damper.",
        "",
        "## Optimization (Hooke-Jeeves, (4.33) subject to (4.34))",
        "",
        "Weights a1 = a2 = a3 = 1/3, F_t = 2150 N, D_t = 2150/826, tau term = gap yield stress /",
        "saturation yield stress; off-state force kept within 826-867 N (5 % tolerance of 4.2).",
        f"{opt.evaluations} evaluations (timing: `benchmarks/design.py`).",
        "",
        "| Iteration | R | Rc | L | g | t (mm) | F 0 A (N) | F 2 A (N) | objective |",
        "|---|---|---|---|---|---|---|---|---|",
    ]
    step = max(1, len(opt.history) // 8)
    shown = list(opt.history[::step])
    if shown[-1] is not opt.history[-1]:
        shown.append(opt.history[-1])
    for i, ev in enumerate(shown):
        x = [getattr(ev.geometry, n) / MM for n in THESIS_DESIGN_M]
        lines.append(f"| {i} | " + " | ".join(f"{v:.3f}" for v in x)
                     + f" | {ev.off_state_force_n:.1f} | {ev.on_state_force_n:.1f} | {ev.objective:.4f} |")
    b = opt.best
    lines += [
        "",
        "Optimum: " + ", ".join(f"{SYMBOLS[n]} {getattr(b.geometry, n) / MM:.3f} mm" for n in THESIS_DESIGN_M)
        + f"; F(0 A) {b.off_state_force_n:.1f} N, F(2 A) {b.on_state_force_n:.1f} N, D {b.dynamic_range:.3f},"
        f" B {b.gap_flux_density_t:.4f} T; thesis geometry objective {thesis_ev.objective:.4f}, "
        f"optimum {b.objective:.4f}.",
        "",
        "## Saturation-aware optimization (the `optimized` variant)",
        "",
        "Problem: (4.33) as above subject to (4.34), with (4.6)-(4.7) read as damping ratios c / c_crit of the",
        f"corner: the off-state force in {aware.min_off_state_force_n:.0f}-{aware.max_off_state_force_n:.0f} N "
        "(zeta 0.25 and the 5 % tolerance) and the",
        f"on-state force >= {aware.min_on_state_force_n:.0f} N (zeta 0.65), F_t = {aware.target_force_n:.0f} N, "
        f"D_t = {aware.target_dynamic_range:.3f}; plus no steel",
        "link above 1.5 T at 2 A, the on-state force, B_gap and steel densities from the nonlinear",
        "circuit, the calibrated coil (N turns, z 10 mm) fitting its window (R - Rc) z at <= 12 A/mm^2",
        "(fill 0.6), and an outer diameter 2 (R + g + t) <= 80 mm. Searched over the design envelope",
        "(`optimization.DESIGN_ENVELOPE_M`, justified in its docstring): a monotube piston of up to",
        "64 mm (the large-bore end of passenger-car/SUV units), pole length up to 25 mm, gap",
        "0.8-2.0 mm (the usual range of MR valves), a 5-15 mm cylinder wall (the flux return):",
        "",
        "| Variable | Thesis box (mm) | Envelope (mm) | Optimum (mm) |",
        "|---|---|---|---|",
    ]
    for n in THESIS_DESIGN_M:
        lo, hi = optimization.DEFAULT_BOUNDS_M[n]
        elo, ehi = aware.bounds[n]
        lines.append(f"| {SYMBOLS[n]} | {lo / MM:g}-{hi / MM:g} | {elo / MM:g}-{ehi / MM:g} | "
                     f"{getattr(best.geometry, n) / MM:.3f} |")
    zlo, zhi = optimization.COIL_WIDTH_ENVELOPE_M
    lines.append(f"| z (coil width) | {thesis_geometry().coil_width_m / MM:g} (calibration) | "
                 f"{zlo / MM:g}-{zhi / MM:g} | {best.geometry.coil_width_m / MM:.3f} |")
    m = rep["margins"]
    r_room = aware.bounds["piston_radius_m"][1] - best.geometry.piston_radius_m
    lines += [
        "",
        f"{best.evaluations} evaluations (`optimization.optimized_design()`, cached; timing: `benchmarks/design.py`).",
        "",
        "| Quantity | Optimum | Limit | Margin | Thesis geometry |",
        "|---|---|---|---|---|",
        f"| off-state force, 0 A (N) | {rep['off_state_force_N']:.1f} | >= {aware.min_off_state_force_n:.0f} "
        f"(and <= {aware.max_off_state_force_n:.0f}) | {m['off_state_force_N']:+.1f} "
        f"({m['off_state_force_cap_N']:+.2f} to the cap) | {thesis_rep['off_state_force_N']:.1f} |",
        f"| on-state force, 2 A, nonlinear (N) | {rep['nonlinear']['on_state_force_N']:.1f} | "
        f">= {aware.min_on_state_force_n:.0f} | {m['on_state_force_N']:+.1f} | "
        f"{thesis_rep['nonlinear']['on_state_force_N']:.1f} |",
        f"| on-state force, 2 A, linear (N) | {rep['linear']['on_state_force_N']:.1f} | (thesis model) | "
        f"{rep['linear']['on_state_force_N'] - aware.min_on_state_force_n:+.1f} | "
        f"{thesis_rep['linear']['on_state_force_N']:.1f} |",
        f"| gap flux density, nonlinear (T) | {rep['nonlinear']['gap_flux_density_T']:.3f} | (0, 1.5] | "
        f"{m['gap_flux_density_T']:+.3f} | {thesis_rep['nonlinear']['gap_flux_density_T']:.3f} |",
        f"| steel max flux density, nonlinear (T) | {rep['nonlinear']['steel_max_flux_density_T']:.3f} | "
        f"<= 1.5 | {m['steel_flux_density_T']:+.3f} | {thesis_rep['nonlinear']['steel_max_flux_density_T']:.3f} |",
        f"| steel max flux density, linear (T) | {rep['linear']['steel_max_flux_density_T']:.3f} | "
        f"(not the constraint) | - | {thesis_rep['linear']['steel_max_flux_density_T']:.3f} |",
        f"| coil current density (A/mm^2) | {rep['coil_current_density_A_per_mm2']:.2f} | <= 12 | "
        f"{m['coil_current_density_A_per_mm2']:+.3f} | {thesis_rep['coil_current_density_A_per_mm2']:.2f} |",
        f"| outer diameter (mm) | {rep['outer_diameter_mm']:.2f} | <= 80 | {m['outer_diameter_m'] / MM:+.3f} | "
        f"{thesis_rep['outer_diameter_mm']:.2f} |",
        f"| dynamic range, nonlinear | {rep['nonlinear']['dynamic_range']:.3f} | - | - | "
        f"{thesis_rep['nonlinear']['dynamic_range']:.3f} |",
        "",
        "Reading: the active limits of the optimum are "
        + ", ".join(name for name, margin in _active_limits(m).items() if margin)
        + (", with R at the envelope's top" if r_room < 1e-5 else f", R {r_room / MM:.2f} mm below the envelope's top")
        + ("; the steel is at or below its knee in the nonlinear circuit"
           if m["steel_flux_density_T"] >= 0.0 else
           f"; the steel is {-m['steel_flux_density_T']:.2f} T above its knee in the nonlinear circuit: no geometry "
           "of the envelope with the calibrated coil (its width z and turns N fixed) reaches the on-state force "
           "with the steel at 1.5 T, and the search returns the least violation"),
        "(the linear circuit, which ignores saturation, gives more force, so the linear",
        "force is the optimistic one)."
        + (" The objective only rewards force, so the package limit is what stops the search; a smaller body "
           "may meet every constraint too, with less force margin (a minimum-diameter search is not part of "
           "this study)." if m["steel_flux_density_T"] >= 0.0 else ""),
        "",
        *_fem_section({"thesis": geo, "optimized": best.geometry}),
        "## Sensitivity (figures 4.2, 4.3)",
        "",
        "| Current | Variable | Slope (N/mm) | Swing over bounds (N) |",
        "|---|---|---|---|",
    ]
    for current in (0.0, 2.0):
        for name, slope, swing in sensitivity.ranking(sweeps, current):
            lines.append(f"| {current:g} A | {SYMBOLS[name]} | {slope:.1f} | {swing:.1f} |")
    lines += ["", "Morris elementary effects over the whole box (20 seeded trajectories):", "",
              "| Current | Variable | mu* (N) | sigma (N) |", "|---|---|---|---|"]
    for current in (0.0, 2.0):
        for m in sensitivity.morris(current_a=current):
            lines.append(f"| {current:g} A | {SYMBOLS[m.variable]} | {m.mu_star_n:.1f} | {m.sigma_n:.1f} |")
    lines += [
        "",
        "Reading: one-at-a-time at the thesis geometry the gap is steepest, as in the thesis; over",
        "the whole box the piston radius has the larger mean effect, so the thesis's ranking holds",
        "locally but rests on its path.",
        "",
    ]
    return "\n".join(lines)
