"""Reproduction of thesis chapters 5-6 and Table 8.4: docs/reproduction-control.md."""

from __future__ import annotations

from mrdamper.reproduce import table_8_4
from mrdamper.solvers import pid, semi_active, thesis_plant, valve
from mrdamper.solvers.calibration import calibrated_fluid, thesis_geometry

NAME = "control"


def _poly(coefficients: tuple[float, ...]) -> str:
    order = len(coefficients) - 1
    terms = []
    for i, c in enumerate(coefficients):
        p = order - i
        s = "" if p == 0 else ("s" if p == 1 else f"s^{p}")
        terms.append(f"{c:.4g} {s}".strip())
    return " + ".join(terms).replace("+ -", "- ")


#: the realizable cases of the built-in project (analyses/closed_loop.yaml) and the laws compared on them:
#: label, controller, skyhook gain (N s/m; None: the model's Controller.skyhook_damping)
SKY_CASES = ("AN-SKY-STEP", "AN-SKY-SINE", "AN-SKY-WHITE", "AN-SKY-UNIFORM", "AN-SKY-MIXED", "AN-SKY-ISO")
LAWS = (("skyhook 2000", "skyhook", 2000.0), ("skyhook 4000", "skyhook", 4000.0),
        ("skyhook K_d", "skyhook", None), ("band-limited skyhook K_d (the model's)", "skyhook-lowpass", None),
        ("on-off skyhook", "skyhook-onoff", None), ("groundhook", "groundhook", None))


def _realizable_section() -> list[str]:
    """The realizable laws on the designed damper of the ``optimized`` variant: the model's own
    SemiActiveBenefit function on each realizable case's evaluated inputs, with the controller
    (and the skyhook gain) changed."""
    from mrdamper.verify.run import verify  # noqa: PLC0415 - the whole project, only for this section

    run = verify(None, "optimized")
    function = run.project.model.element("SemiActiveBenefit").function
    head = " | ".join(label for label, _, _ in LAWS)
    out = [
        "## The realizable controllers on the designed damper (optimized variant)",
        "",
        "The cases AN-SKY-* of `analyses/closed_loop.yaml` simulate the damper designed in chapter 4",
        "(PAR-DESIGNED-DAMPER) under a realizable law, against the same suspension at 0 A. Here each case's",
        "evaluated inputs are run again with other laws (the model's `SemiActiveBenefit` function). The",
        "resonance share is the uncontrolled Wk-weighted body acceleration's power below sqrt(2) f_body: the",
        "requirements ask a comfort gain of 5 % where it is above 0.5 and no loss beyond 5 % elsewhere,",
        "and no road-holding loss beyond 5 % on every road (REQ-CMP-010..015, REQ-CMP-030..035).",
        "",
        f"| road | resonance share | comfort gain %: {head} | road-holding gain %: {head} |",
        "|---|---|" + "---|" * (2 * len(LAWS)),
    ]
    for case in SKY_CASES:
        inputs = {record.parameter: record.value for record in run.evaluation.nodes[case].inputs}
        results = []
        for _, controller, gain in LAWS:
            changes = {"controller": controller} | ({"skyhook_damping": gain} if gain is not None else {})
            results.append(function(**{**inputs, **changes}).values)
        share = results[2]["resonance_share"]
        comfort = " | ".join(f"{r['comfort_gain_pct']:+.1f}" for r in results)
        holding = " | ".join(f"{r['road_holding_gain_pct']:+.1f}" for r in results)
        out.append(f"| {inputs['road']['kind']} | {share:.3f} | {comfort} | {holding} |")
    step = {r.parameter: r.value for r in run.evaluation.nodes["AN-SKY-STEP"].inputs}
    out += [
        "",
        f"The model's skyhook gain is the PID's K_d ({step['skyhook_damping']:.0f} N s/m). Every law but the",
        "band-limited skyhook loses road holding on the 3.3 Hz sine; on the raw body velocity a smaller gain",
        "loses less of it and gains less comfort where the body resonance is excited. The model's law",
        "(AN-SKY-*) is the band-limited skyhook: the same",
        f"gain on the body velocity through a first-order low-pass at {step['skyhook_corner']:.3f} Hz, the car's",
        "transmissibility crossover sqrt(2) f_body (PAR-SKYHOOK-BAND), so that it asks for damping where damping",
        "lowers the body's transmissibility and for little above it.",
        "",
    ]
    return out


def generate() -> str:
    """The Markdown report (deterministic: seeded roads, fixed design)."""
    summary = thesis_plant.thesis_transfer_function()
    design = pid.design_pid()
    rows = table_8_4.run_study()
    ideal = table_8_4.table_8_4(rows, "pid")
    real = {r.road: r for r in table_8_4.table_8_4(rows, "pid-mr")}
    g = design.gains
    zn = design.ziegler_nichols
    geometry, fluid = thesis_geometry(), calibrated_fluid()
    thesis_off = valve.damper_force(geometry, 0.0, 0.5, fluid=fluid).total_n
    thesis_on = valve.damper_force(geometry, 2.0, 0.5, fluid=fluid).total_n
    thesis_sat = valve.damper_force(geometry, 2.0, 0.5, fluid=fluid, magnetic_model="nonlinear").total_n
    pid_peak = {r.road: r.peak_force_N for r in rows if r.controller == "pid"}
    active = [r.active_fraction for r in rows if r.controller == "pid"]
    out = [
        "# Reproduction: identification and control (thesis chapters 5, 6 and Table 8.4)",
        "",
        "Generated by `mrdamper reproduce control`; do not edit by hand.",
        "",
        "## Transfer function (5.11) from the identified state space (5.2)-(5.5)",
        "",
        "| | thesis (5.11) | ours (python-control `ss2tf`) |",
        "|---|---|---|",
        f"| numerator | {_poly(thesis_plant.THESIS_TF_NUM)} | {_poly(summary.num)} |",
        f"| denominator | {_poly(thesis_plant.THESIS_TF_DEN)} | {_poly(summary.den)} |",
        "",
        "Equal to 3 significant digits (the ~1e-10 constants are round-off). Poles: "
        + ", ".join(f"{p.real:.4g}{p.imag:+.4g}j" for p in summary.poles)
        + ". The pole at the origin is the Bouc-Wen state y (ydot = 1.5 zdot_s): it is "
        "uncontrollable from the road and cancelled by the zero at the origin. The output "
        "C = [1 0 0 -1 0] is the suspension travel z_s - z_u, not the sprung displacement the "
        "text names; row 3 of (5.2) does not follow from (2.7)-(2.8) (2.031 and 12.66 where "
        "(k_s+K_0)/m_u = 250.9 and (c_s+C_0a)/m_u = 14.84), so the controllers below are "
        "designed on our analytic linearization (checked against a finite-difference Jacobian "
        "of the simulated model).",
        "",
        "## PID design",
        "",
        f"- Ziegler-Nichols on the thesis loop 1 + K G(s): K_u = {zn.ultimate_gain:.4g}, "
        f"T_u = {zn.ultimate_period_s:.4g} s; classic gains K_p = {zn.gains.kp:.4g}, "
        f"K_i = {zn.gains.ki:.4g}, K_d = {zn.gains.kd:.4g}. With these, (5.15) has roots "
        + ", ".join(f"{p.real:.3g}{p.imag:+.3g}j" for p in pid.thesis_closed_loop_poles(zn.gains))
        + " (unstable: the thesis's loop feeds the PID into the road input, which is not a control input).",
        "- Force loop (ours): U_c = K_p (r - z_s) + K_i integral(r - z_s) - K_d zdot_s as an ideal "
        "actuator force; start from the ZN time ratios, then Nelder-Mead minimising the 75 mm step "
        "overshoot with every pole at Re <= -0.1 1/s, settling <= 5 s and peak force <= 2184 N.",
        f"- Gains: **K_p = {g.kp:g} N/m, K_i = {g.ki:g} N/(m s), K_d = {g.kd:g} N s/m**.",
        "- Closed-loop poles: " + ", ".join(f"{p.real:.4g}{p.imag:+.4g}j" for p in design.closed_loop_poles)
        + f"; stable: {design.stable}. Gain margin: {design.gain_margin:g}; phase margin "
        f"{design.phase_margin_deg:.1f} deg at {design.gain_crossover_rad_s:.3g} rad/s.",
        f"- Linear 75 mm step: overshoot {design.uncontrolled.overshoot_pct:.2f} % -> "
        f"{design.controlled.overshoot_pct:.2f} %, settling {design.controlled.settling_time_s:.2f} s, "
        f"peak force {design.controlled.peak_force_n:.0f} N.",
        "",
        "## Table 8.4: overshoot, uncontrolled against PID (nonlinear Bouc-Wen quarter car)",
        "",
        "Overshoot: classic on the step; peak |z_s| / peak |r| in % on the other roads (the thesis "
        "does not define its non-step figures, so only the step row is comparable). "
        "Improvement = (uncontrolled - controlled) / uncontrolled.",
        "",
        "| road | thesis unc. | thesis PID | thesis impr. % | ours unc. | ours PID (ideal) | impr. % "
        "| ours PID through MR damper | impr. % |",
        "|---|---|---|---|---|---|---|---|---|",
    ]
    for t in ideal:
        m = real[t.road]
        out.append(
            f"| {t.road} | {t.thesis_uncontrolled:g} | {t.thesis_controlled:g} | {t.thesis_improvement:g} | "
            f"{t.uncontrolled:.2f} | {t.controlled:.2f} | {t.improvement:.1f} | "
            f"{m.controlled:.2f} | {m.improvement:.1f} |"
        )
    out += [
        "",
        "The passive baseline is almost undamped (body mode 0.84 Hz, zeta about 0.02), so any "
        "damper shows large percentage gains over it; here the baseline is the Bouc-Wen damper at u = 0.",
        "",
        "## Every controller on every road",
        "",
        "| road | controller | overshoot % | settling s | RMS a m/s^2 | W_k RMS a | RMS travel mm | "
        "RMS tire defl. mm | peak F N | RMS F N | peak I A | in range | active demand % |",
        "|---|---|---|---|---|---|---|---|---|---|---|---|---|",
    ]
    for r in rows:
        settle = "-" if r.settling_time_s is None else f"{r.settling_time_s:.2f}"
        out.append(
            f"| {r.road} | {r.controller} | {r.overshoot_pct:.2f} | {settle} | {r.rms_accel_ms2:.3f} | "
            f"{r.weighted_rms_accel_ms2:.3f} | {1000 * r.rms_suspension_travel_m:.2f} | "
            f"{1000 * r.rms_tire_deflection_m:.2f} | {r.peak_force_N:.0f} | {r.rms_force_N:.0f} | "
            f"{r.peak_current_A:.2f} | {r.force_within_range} | {100 * r.active_fraction:.1f} |"
        )
    out += [
        "",
        "Peak/RMS force: the ideal PID's actuator force; for the MR controllers the force the "
        "current adds over the 0 A force. Active demand: share of time the demanded force would "
        "push energy into the suspension, which no MR damper can do.",
        "",
        "## What the chapter-4 MR damper can and cannot deliver",
        "",
        f"The damper designed in chapter 4 gives {thesis_off:.1f} N at 0 A (the text: 821.9 N) and "
        f"{thesis_on:.1f} N at 2 A at 0.5 m/s in the thesis's linear circuit, {thesis_sat:.1f} N once its "
        f"steel saturates: a controllable band of {thesis_on - thesis_off:.0f} N at best, and it can only "
        f"resist the relative motion. The ideal PID of chapter 6 needs up to {pid_peak['step']:.0f} N on the "
        f"step (by its design constraint) and up to {max(pid_peak.values()):.0f} N on the "
        f"{max(pid_peak, key=pid_peak.get)} road, and "
        f"{100 * min(active):.0f}-{100 * max(active):.0f} % of the time it asks for a force that would inject "
        "energy; the same PID through the MR damper (inverse Bouc-Wen model, 0-2 A, 5 ms lag, force capped at "
        f"{semi_active.MAX_FORCE_N:g} N) keeps only a fraction of the ideal improvement, because the thesis "
        f"Bouc-Wen damper at 0 A already exceeds {semi_active.MAX_FORCE_N:g} N whenever the relative velocity is "
        "large, leaving no headroom. The thesis's Table 8.4 improvements are therefore those of "
        "an active suspension, not of the MR damper it designs.",
        "",
        *_realizable_section(),
    ]
    return "\n".join(out)
