"""One closed-loop run: a controller on a road and the row of metrics that judges it.

Definitions (stated, because the thesis gives none for its non-step roads):

- ``overshoot_pct``: on the step road the classic overshoot 100 (max z_s - r_end) / r_end;
  on the other roads the peak sprung displacement as a percentage of the peak road
  displacement, 100 max|z_s| / max|r| (the thesis's Table 8.4 numbers for those roads
  cannot be re-derived: its definition is not printed).
- ``settling_time_s``: step road only, the last time z_s is outside +/-2 % of the final road
  level (None on the other roads, which never settle).
- ``weighted_rms_accel_ms2``: ISO 2631-1 W_k frequency weighting (vertical, seated) of the
  sprung acceleration, then RMS.

All of them are computed by :mod:`mrdamper.solvers.metrics` (overshoot on the step,
``peak_ratio_pct`` on the other roads).
- ``peak_force_N``/``rms_force_N``: the controller's force on the car. For the ideal PID the
  actuator force U_c; for the MR controllers the commanded MR force increment over the
  0 A force (what the control adds); ``force_within_range``: the demand never exceeds the
  chapter-4 damper's 2184 N (0.1 % tolerance for the discrete loop) and (MR controllers) the current stays in 0-2 A.
- ``active_fraction``: fraction of the time the demanded force would inject energy
  (U_c (zdot_s - zdot_u) > 0): what no MR damper can do.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from dataclasses import asdict, dataclass
from typing import Any

import numpy as np

from mrdamper.errors import ParameterError
from mrdamper.solvers import dampers, metrics, quarter_car, roads
from mrdamper.solvers.pid import PidGains
from mrdamper.solvers.semi_active import (
    CONTROLLER_NAMES,
    MAX_CURRENT_A,
    MAX_FORCE_N,
    build_controller,
)

STUDY_DURATION_S = 10.0
STUDY_DT_S = 1e-3
STUDY_CONTROLLERS = CONTROLLER_NAMES
CONTROLLER_SETTINGS = ("lag_s", "skyhook_ns_per_m", "groundhook_ns_per_m", "skyhook_corner_hz", "max_current_a",
                       "volts_per_amp")

@dataclass(frozen=True)
class StudyRow:
    """One (road, controller) result; units in the field names (see module docstring)."""

    road: str
    controller: str
    overshoot_pct: float
    settling_time_s: float | None
    rms_accel_ms2: float
    weighted_rms_accel_ms2: float
    rms_suspension_travel_m: float
    peak_suspension_travel_m: float
    rms_tire_deflection_m: float
    peak_force_N: float  # noqa: N815 - the CLI's JSON key
    rms_force_N: float  # noqa: N815
    peak_current_A: float  # noqa: N815
    force_within_range: bool
    active_fraction: float
    bounded: bool

    def as_dict(self) -> dict[str, object]:
        """The row as a plain dict (SI values; every key carries its unit)."""
        return asdict(self)


class GridRoad(roads.SteppedRoad):
    """Scalar elevation looked up on the step grid (what PID/LQR ask for every step)."""

    def __init__(self, road: roads.Road, duration_s: float, dt_s: float) -> None:
        super().__init__(road, int(round(duration_s / dt_s)), dt_s)


def run_one(
    road_name: str,
    controller_name: str,
    *,
    car: quarter_car.QuarterCarParams | None = None,
    damper: dampers.BoucWenDamper = dampers.BOUC_WEN_THESIS,
    duration_s: float = STUDY_DURATION_S,
    dt_s: float = STUDY_DT_S,
    road: object | None = None,
    seed: int = 0,
    gains: PidGains | None = None,
    max_force_n: float = MAX_FORCE_N,
    **settings: float,
) -> tuple[StudyRow, quarter_car.Response]:
    """Simulate one controller on one road; returns its :class:`StudyRow` and the response.

    ``gains`` replace the designed PID gains of the pid and pid-mr controllers; ``max_force_n``
    (N) is the MR damper's force range (its on-state force), which caps the MR controllers and
    judges ``force_within_range``. ``settings`` are the controller settings of
    :func:`~mrdamper.solvers.semi_active.build_controller` (``lag_s``, ``skyhook_ns_per_m``,
    ``groundhook_ns_per_m``, ``max_current_a``, ``volts_per_amp``); an unknown one is refused.
    """
    _check_settings(settings)  # before the road: a call wrong in both names its setting, as before run_many
    stepped = _stepped(road_name, road, seed, duration_s, dt_s)
    car, controller, _ = _built(controller_name, stepped, car=car, damper=damper, gains=gains,
                                max_force_n=max_force_n, **settings)
    response = quarter_car.simulate(car, controller.damper, stepped, duration_s=duration_s, dt_s=dt_s,
                                    controller=controller)
    return _row(road_name, controller_name, response, controller, max_force_n), response


def run_many(
    road_name: str, controller_name: str, cases: Sequence[Mapping[str, Any]], *, road: object | None = None,
    seed: int = 0, duration_s: float = STUDY_DURATION_S, dt_s: float = STUDY_DT_S,
) -> list[tuple[StudyRow, quarter_car.Response]]:
    """:func:`run_one` of each case (a mapping of its keyword arguments ``car``, ``damper``,
    ``gains``, ``max_force_n`` and the controller settings) with one controller on one road,
    sampled once and run in one call of the compiled kernel: the same rows and responses, bit for
    bit. The dampers must be of one model and the controller must have a compiled form
    (:func:`~mrdamper.solvers.quarter_car.simulate_controlled`)."""
    stepped = _stepped(road_name, road, seed, duration_s, dt_s)
    built = [_built(controller_name, stepped, **case) for case in cases]
    cars, controllers = [run[0] for run in built], [run[1] for run in built]
    responses = quarter_car.simulate_controlled(cars, controllers, stepped, duration_s=duration_s, dt_s=dt_s)
    return [(_row(road_name, controller_name, response, controller, max_force_n), response)
            for (_, controller, max_force_n), response in zip(built, responses, strict=True)]


def _check_settings(settings: Mapping[str, float]) -> None:
    """ParameterError naming the first setting that is not one of :data:`CONTROLLER_SETTINGS`."""
    unknown = sorted(set(settings) - set(CONTROLLER_SETTINGS))
    if unknown:
        raise ParameterError(f"unknown controller setting; known: {', '.join(CONTROLLER_SETTINGS)}",
                             element=unknown[0])


def _stepped(road_name: str, road: object | None, seed: int, duration_s: float, dt_s: float) -> roads.SteppedRoad:
    """The road (by name and seed when not given) on the shared step grid the controllers read r on."""
    if road is None:
        road = roads.make_road(road_name, **roads.select_parameters(road_name, seed=seed))
    return road if isinstance(road, roads.SteppedRoad) else GridRoad(road, duration_s, dt_s)  # type: ignore[arg-type]


def _built(controller_name: str, road: roads.SteppedRoad, *, car: quarter_car.QuarterCarParams | None = None,
           damper: dampers.Damper = dampers.BOUC_WEN_THESIS, gains: PidGains | None = None,
           max_force_n: float = MAX_FORCE_N, **settings: float) -> tuple[quarter_car.QuarterCarParams, Any, float]:
    """The car (the default one when None), the controller and the force range (N) of one run; an
    unknown setting is refused."""
    _check_settings(settings)
    car = car or quarter_car.QuarterCarParams()
    controller = build_controller(controller_name, car, damper, road=road, gains=gains, max_force_n=max_force_n,
                                  **settings)
    return car, controller, max_force_n


def _row(road_name: str, name: str, r: quarter_car.Response, controller: object, max_force_n: float) -> StudyRow:
    rec = controller.record.arrays()
    if road_name == "step":
        final = float(r.road[-1])
        overshoot = metrics.overshoot_pct(r.zs, r.road, step_height_m=final)
        settled = metrics.settling_time_s(r.t, r.zs, final)
        settling: float | None = settled if math.isfinite(settled) else None  # None: not settled in the run
    else:
        overshoot = metrics.peak_ratio_pct(r.zs, r.road)
        settling = None
    if name == "pid":
        force = r.actuator_force
    elif rec["increment_n"].size:
        force = -rec["increment_n"]  # the increment's effect on the body
    else:
        force = np.zeros(1)
    demand = rec["demand_n"] if rec["demand_n"].size else np.zeros(1)
    xd = rec["relative_velocity_m_per_s"] if rec["relative_velocity_m_per_s"].size else np.zeros(1)
    finite_demand = np.where(np.isfinite(demand), demand, 0.0)
    active = float(np.mean(finite_demand * xd > 0.0))
    peak_current = float(np.max(rec["current_a"])) if rec["current_a"].size else 0.0
    peak_force = float(np.max(np.abs(force)))
    within = bool(np.max(np.abs(finite_demand)) <= max_force_n * 1.001 and 0.0 <= peak_current <= MAX_CURRENT_A + 1e-12)
    bounded = bool(np.all(np.isfinite(r.zs)) and np.max(np.abs(r.zs)) < 1.0)
    return StudyRow(
        road=road_name,
        controller=name,
        overshoot_pct=overshoot,
        settling_time_s=settling,
        rms_accel_ms2=metrics.rms(r.sprung_accel),
        weighted_rms_accel_ms2=metrics.weighted_rms_accel(r.t, r.sprung_accel),
        rms_suspension_travel_m=metrics.rms(r.suspension_travel),
        peak_suspension_travel_m=metrics.max_abs(r.suspension_travel),
        rms_tire_deflection_m=metrics.rms(r.tire_deflection),
        peak_force_N=peak_force,
        rms_force_N=float(np.sqrt(np.mean(force**2))),
        peak_current_A=peak_current,
        force_within_range=within,
        active_fraction=active,
        bounded=bounded,
    )
