"""Table 8.4 of the thesis: every controller on the six thesis roads (reproduction only).

The study runs :func:`mrdamper.solvers.control_study.run_one` for each (road, controller)
pair and sets the overshoot improvement beside the thesis's printed numbers; the verified
model runs its own cases and needs none of this.
"""

from __future__ import annotations

from dataclasses import dataclass

from mrdamper.solvers import roads
from mrdamper.solvers.control_study import (
    STUDY_CONTROLLERS,
    STUDY_DT_S,
    STUDY_DURATION_S,
    GridRoad,
    StudyRow,
    run_one,
)

# Table 8.4: uncontrolled / controlled overshoot and % improvement, by our road names.
THESIS_TABLE_8_4 = {
    "step": (68.97, 30.85, 55.27),
    "sine": (22.39, 4.039, 81.96),
    "white-noise": (3.271, 1.424, 56.47),
    "uniform": (113.4, 43.55, 61.60),
    "mixed": (112.6, 43.34, 61.50),
    "iso-8608": (5.019, 4.121, 17.89),
}



def run_study(
    *,
    road_names: tuple[str, ...] = roads.THESIS_ROADS,
    controllers: tuple[str, ...] = STUDY_CONTROLLERS,
    duration_s: float = STUDY_DURATION_S,
    dt_s: float = STUDY_DT_S,
) -> list[StudyRow]:
    """Every controller on every road (the random roads sampled once per road)."""
    rows = []
    for road_name in road_names:
        road = GridRoad(roads.make_road(road_name), duration_s, dt_s)
        for name in controllers:
            rows.append(run_one(road_name, name, road=road, duration_s=duration_s, dt_s=dt_s)[0])
    return rows


@dataclass(frozen=True)
class Table84Row:
    """Table 8.4, thesis beside ours: overshoot uncontrolled/controlled (%), improvement (%)."""

    road: str
    thesis_uncontrolled: float
    thesis_controlled: float
    thesis_improvement: float
    uncontrolled: float
    controlled: float
    improvement: float
    controlled_settling_s: float | None


def table_8_4(rows: list[StudyRow], controller: str = "pid") -> list[Table84Row]:
    """Controlled (``controller``) against uncontrolled (``none``) overshoot per road."""
    by = {(r.road, r.controller): r for r in rows}
    out = []
    for road_name, (tu, tc, ti) in THESIS_TABLE_8_4.items():
        if (road_name, "none") not in by or (road_name, controller) not in by:
            continue
        u, c = by[(road_name, "none")], by[(road_name, controller)]
        out.append(
            Table84Row(
                road_name, tu, tc, ti, u.overshoot_pct, c.overshoot_pct,
                100.0 * (u.overshoot_pct - c.overshoot_pct) / u.overshoot_pct, c.settling_time_s,
            )
        )
    return out
