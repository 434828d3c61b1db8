"""The thesis reproduction figures, drawn where a reader would rather look than read tables:
time responses and force-velocity loops (chapter 2-3), magnitude/phase and root locus (chapter
5), sensitivity bars (chapter 4). PNG files into a folder, byte-identical for the same inputs
(no software stamp in the metadata); ``mrdamper reproduce`` writes them to docs/figures/ and
links them from the reports, and the traceability site shows them.
"""

from __future__ import annotations

from collections.abc import Callable
from pathlib import Path

import control
import numpy as np

from mrdamper import atomic
from mrdamper.solvers import dampers, piston, pid, quarter_car, roads, sensitivity, thesis_plant

DPI = 100
Figure = tuple[str, str]  # (file name, caption)


def _save(fig, folder: Path, name: str) -> str:  # noqa: ANN001 - a matplotlib Figure
    with atomic.atomic_path(folder / name) as tmp:
        fig.savefig(tmp, dpi=DPI, format="png", metadata={"Software": None})
    return name


def _finish(fig, folder: Path, name: str, legend: str | None = None) -> str:  # noqa: ANN001 - a Figure
    """Grid (and legend) on every axis, tight layout, saved as ``name`` in ``folder``."""
    for ax in fig.axes:
        ax.grid(True, which="both", alpha=0.3)
        if legend is not None:
            ax.legend(loc=legend)
    fig.tight_layout()
    return _save(fig, folder, name)


def _figure(rows: int = 1, cols: int = 1, size: tuple[float, float] = (8.0, 4.5)):  # noqa: ANN202
    from matplotlib.figure import Figure as MplFigure

    fig = MplFigure(figsize=size)
    axes = fig.subplots(rows, cols, squeeze=False)
    return fig, axes


def step_responses(folder: Path) -> Figure:
    """Sprung-mass response to the 75 mm step for the four damper models (thesis figs 3.7-3.10)."""
    fig, axes = _figure()
    ax = axes[0][0]
    road = roads.make_road("step")
    for label, name in (("passive", "passive"), ("Bingham", "bingham"), ("Dahl", "dahl"), ("Bouc-Wen", "bouc-wen")):
        response = quarter_car.simulate(quarter_car.QuarterCarParams(), dampers.parameter_set(name), road,
                                        duration_s=6.0, dt_s=1e-3)
        ax.plot(response.t, 1000 * response.zs, label=label, lw=1.0)
    ax.axhline(75.0, color="0.5", lw=0.6, ls="--")
    ax.set(xlabel="time [s]", ylabel="sprung mass zs [mm]", title="75 mm step, thesis quarter car (Table 2.1)")
    return (_finish(fig, folder, "dynamics-step-responses.png", "upper right"),
            "Step responses of the four damper models (figs 3.7-3.10)")


def force_velocity_loops(folder: Path) -> Figure:
    """Force-velocity loops of the thesis Bouc-Wen set and of Spencer et al. (1997), 0 and full command."""
    fig, axes = _figure(1, 2, (10.0, 4.2))
    cases = ((axes[0][0], "Bouc-Wen (thesis Table 2.4), 20 mm at 1.5 Hz", dampers.BOUC_WEN_THESIS, 0.02, 1.5,
              (0.0, 5.0)),
             (axes[0][1], "Spencer et al. (1997), 15 mm at 2.5 Hz", dampers.SPENCER_1997, 0.015, 2.5, (0.0, 2.25)))
    for ax, title, damper, amplitude, frequency, volts in cases:
        for v in volts:
            driven = damper.with_values(voltage_v=v, initial_filter_v=v)
            loop = piston.last_cycle(piston.sine_drive(driven, amplitude, frequency,
                                                       dt_s=min(1e-4, driven.recommended_dt_s * 50),
                                                       record_every=1), frequency)
            ax.plot(loop.velocity, loop.force, label=f"{v:g} V", lw=1.0)
        ax.set(xlabel="piston velocity [m/s]", ylabel="damper force [N]", title=title)
    return (_finish(fig, folder, "dynamics-force-velocity-loops.png", "upper left"),
            "Force-velocity loops (figs 2.4-2.9; Spencer 1997)")


def bode(folder: Path) -> Figure:
    """Magnitude and phase of the thesis plant (5.11), road to sprung mass."""
    summary = thesis_plant.thesis_transfer_function()
    plant = control.tf(summary.minimal_num, summary.minimal_den)
    omega = np.logspace(-1, 3, 600)
    response = control.frequency_response(plant, omega)
    fig, axes = _figure(2, 1, (8.0, 6.0))
    axes[0][0].semilogx(omega, 20 * np.log10(np.abs(response.complex)))
    axes[0][0].set(ylabel="magnitude [dB]", title="thesis plant (5.11)")
    axes[1][0].semilogx(omega, np.degrees(np.unwrap(np.angle(response.complex))))
    axes[1][0].set(xlabel="frequency [rad/s]", ylabel="phase [deg]")
    return _finish(fig, folder, "control-bode.png"), "Magnitude and phase of the thesis plant (5.11)"


def root_locus(folder: Path) -> Figure:
    """Figure 5.2: closed-loop poles of 1 + K G(s), G the minimal thesis plant (5.11), for K
    from 1 % to 3x the Ziegler-Nichols ultimate gain (marked)."""
    ultimate = pid.ziegler_nichols_thesis().ultimate_gain
    branches = pid.thesis_root_locus(np.logspace(-2, np.log10(3.0), 500) * ultimate)
    at_ultimate = pid.thesis_root_locus(np.array([ultimate]))[0]
    fig, axes = _figure(1, 1, (7.0, 5.5))
    ax = axes[0][0]
    ax.plot(branches.real, branches.imag, ".", color="C0", markersize=1.5)
    ax.plot(at_ultimate.real, at_ultimate.imag, "x", color="C3", label=f"ultimate gain {ultimate:.4g}")
    ax.axvline(0.0, color="0.4", lw=0.6)
    ax.set(xlabel="real [1/s]", ylabel="imaginary [rad/s]", title="root locus of 1 + K G(s), thesis plant (5.11)")
    return _finish(fig, folder, "control-root-locus.png", "upper left"), "Root locus of the thesis plant (fig 5.2)"


def sensitivity_bars(folder: Path) -> Figure:
    """Off-state force swing of each design variable over its range (thesis 4.2, one at a time)."""
    sweeps = [s for s in sensitivity.one_at_a_time() if s.current_a == 0.0]
    fig, axes = _figure(1, 1, (7.0, 4.0))
    ax = axes[0][0]
    ax.barh([s.variable.removesuffix("_m") for s in sweeps], [s.swing_n for s in sweeps], color="C1")
    ax.set(xlabel="off-state force swing over the range [N]", title="one-at-a-time sensitivity (thesis 4.2)")
    return _finish(fig, folder, "design-sensitivity.png"), "Sensitivity of the off-state force to each design variable"


FIGURES: dict[str, tuple[Callable[[Path], Figure], ...]] = {
    "dynamics": (step_responses, force_velocity_loops),
    "control": (bode, root_locus),
    "design": (sensitivity_bars,),
}


def section(study: str, folder: Path, prefix: str = "figures") -> str:
    """Draw ``study``'s figures into ``folder`` and return the Markdown that shows them."""
    drawn = [draw(folder) for draw in FIGURES.get(study, ())]
    if not drawn:
        return ""
    lines = ["", "## Figures", ""]
    lines += [f"![{caption}]({prefix}/{name})" + "\n" for name, caption in drawn]
    return "\n".join(lines)
