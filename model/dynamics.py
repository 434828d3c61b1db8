"""Quarter-car dynamics (thesis chapters 2-3): open-loop response cases as constraint blocks.

An analysis case (analyses/*.yaml) names the road block it drives over (``Road.Step``; the
block's values are the road's kind and parameters), the damper model, the duration and time
step; the quarter-car values of the BDD are bound by default (promoted by name). The block
simulates and returns the metrics of chapter 3 and the time histories as evidence.
"""

from __future__ import annotations

from collections import defaultdict
from collections.abc import Mapping, Sequence
from typing import Any

from mrdamper.errors import ParameterError
from mrdamper.solvers import linearize, metrics, quarter_car, roads
from mrdamper.solvers.car import QuarterCarParams
from mrdamper.solvers.dampers import Damper
from mrdamper.solvers.semi_active import bouc_wen_numbers
from mrdamper.sysml.elements import ConstraintBlock, Outcome

from .blocks import block_input, constraint
from .control import CAR_BINDINGS, CAR_INPUTS, SETTLING_BINDING, SETTLING_INPUT, SIMULATION, without_band
from .control import quarter_car as car_params
from .damper_models import MR_DAMPER, make_damper
from .scenario import make_road

STANDARD_GRAVITY = 9.80665  # m/s^2
IMPROVEMENT_UNITS = {"Percent": "percent", "Time": "s", "Accel": "m/s^2", "Length": "m"}
SCENARIO = {"road": block_input("road"), "damper": block_input("damper"), **SIMULATION}
RESPONSE_OUTPUTS = {
    "overshoot_pct": "percent", "peak_ratio_pct": "percent", "peak_displacement": "m",
    "peak_force": "N", "peak_force_time": "s", "min_force": "N", "force_rms": "N",
    "rms_accel": "m/s^2", "weighted_rms_accel": "m/s^2", "max_travel": "m", "max_tire_deflection": "m",
}


def _simulate(road: dict[str, float | str], damper: dict[str, float | str], duration: float, dt: float,
              **car: float) -> quarter_car.Response:
    return quarter_car.simulate(car_params(**car), make_damper(damper), make_road(road),
                                duration_s=duration, dt_s=dt)


def _metrics(response: quarter_car.Response) -> dict[str, float]:
    r = response
    force = metrics.force_statistics(r.t, r.damper_force)
    return {
        "overshoot_pct": metrics.overshoot_pct(r.zs, r.road),
        "peak_ratio_pct": metrics.peak_ratio_pct(r.zs, r.road),
        "peak_displacement": metrics.max_abs(r.zs),
        "peak_force": force["max_N"], "peak_force_time": force["max_time_s"], "min_force": force["min_N"],
        "force_rms": force["rms_N"],
        "rms_accel": metrics.rms(r.sprung_accel), "weighted_rms_accel": metrics.weighted_rms_accel(r.t, r.sprung_accel),
        "max_travel": metrics.max_abs(r.suspension_travel), "max_tire_deflection": metrics.max_abs(r.tire_deflection),
    }


MEASURES = {"peak_displacement": "sprung_displacement_m", "peak_force": "damper_force_N",
            "min_force": "damper_force_N", "rms_accel": "sprung_accel_m_s2"}


def _series(response: quarter_car.Response) -> dict:
    return {"t": response.t, "sprung_displacement_m": response.zs, "road_m": response.road,
            "damper_force_N": response.damper_force, "sprung_accel_m_s2": response.sprung_accel}


def _simulate_batch(calls: Sequence[Mapping[str, Any]]) -> list[quarter_car.Response]:
    """:func:`_simulate` of each call; the calls on one road, duration and step whose dampers are
    of one model run in one compiled kernel call (the same responses, bit for bit). Raises as the
    first failing call would; the evaluator then evaluates the calls one by one."""
    responses: list[quarter_car.Response | None] = [None] * len(calls)
    groups: dict[tuple, list[tuple[int, QuarterCarParams, Damper]]] = defaultdict(list)
    for i, call in enumerate(calls):
        scenario = dict(call)
        road, damper = scenario.pop("road"), make_damper(scenario.pop("damper"))
        duration, dt = scenario.pop("duration"), scenario.pop("dt")
        groups[(repr(sorted(road.items())), type(damper), duration, dt)].append((i, car_params(**scenario), damper))
    for (_, _, duration, dt), members in groups.items():
        road = make_road(calls[members[0][0]]["road"])
        each = quarter_car.simulate_each([car for _, car, _ in members], [damper for *_, damper in members], road,
                                         duration_s=duration, dt_s=dt)
        for (i, _, _), response in zip(members, each, strict=True):
            responses[i] = response
    return responses  # type: ignore[return-value]


def _response_outcome(response: quarter_car.Response) -> Outcome:
    return Outcome(values=_metrics(response), series=_series(response), measures=MEASURES)


def _step_outcome(road: Mapping[str, float | str], response: quarter_car.Response, settling_band: float) -> Outcome:
    """Overshoot and settling (within ``settling_band``, a fraction of the height) of a step response,
    measured against the road's own step height."""
    height = float(road["height"])
    values = _metrics(response)
    values["overshoot_pct"] = metrics.overshoot_pct(response.zs, response.road, step_height_m=height)
    values["settling_time"] = metrics.settling_time_s(response.t, response.zs, height,  # inf: never settles
                                                      band=settling_band)
    return Outcome(values=values, series=_series(response), measures=MEASURES)


def _response(**scenario: float | str) -> Outcome:
    return _response_outcome(_simulate(**scenario))  # type: ignore[arg-type]


def _response_batch(calls: Sequence[Mapping[str, Any]]) -> list[Outcome]:
    return [_response_outcome(response) for response in _simulate_batch(calls)]


def _step_response(road: dict[str, float | str], settling_band: float, **scenario: float | str) -> Outcome:
    """The response to the road's step; overshoot and settling are measured against its own height."""
    return _step_outcome(road, _simulate(road, **scenario), settling_band)  # type: ignore[arg-type]


def _step_response_batch(calls: Sequence[Mapping[str, Any]]) -> list[Outcome]:
    runs = _simulate_batch(without_band(calls))
    return [_step_outcome(call["road"], response, call["settling_band"]) for call, response in
            zip(calls, runs, strict=True)]


def _improvement(baseline: float, candidate: float) -> dict[str, float]:
    return {"improvement_pct": metrics.improvement_pct(baseline, candidate)}


def _relative_difference(reference: float, value: float) -> dict[str, float]:
    return {"difference_pct": 100.0 * abs(value - reference) / abs(reference),
            "agreement_pct": 100.0 * min(abs(value), abs(reference)) / max(abs(value), abs(reference))}


def _analytical_demand(road: dict[str, float | str], damper: dict[str, float | str], duration: float, dt: float,
                       **car: float) -> dict[str, float]:
    step = make_road(road)  # the road the simulated demand drives over: its height, jump and time
    if not isinstance(step, roads.StepRoad):
        raise ParameterError(f"the analytical demand is the response to a step road, not {road['kind']!r}",
                             element="road")
    if step.jump_treatment == "none":
        raise ParameterError("the analytical demand takes the step's tire-damping impulse (impulse) or a ramp; "
                             "'none' drops the impulse, which the closed form does not", element="jump_treatment")
    rise = step.ramp_rise_time_s if step.jump_treatment == "ramp" else 0.0
    if not step.step_time_s < duration:
        raise ParameterError(f"the step at {step.step_time_s:g} s must come before the end of the run "
                             f"({duration:g} s)", element="step_time")
    force, time = linearize.linear_step_force(car_params(**car), bouc_wen_numbers(make_damper(damper)),
                                              step_m=float(step.height_m), rise_time_s=rise,
                                              duration_s=duration - step.step_time_s, dt_s=dt)
    return {"peak_force": force, "peak_force_time": time + step.step_time_s}


def _tire_contact(sprung_mass: float, unsprung_mass: float, tire_stiffness: float,
                  max_tire_deflection: float) -> dict[str, float]:
    static = (sprung_mass + unsprung_mass) * STANDARD_GRAVITY / tire_stiffness
    return {"static_deflection": static, "margin": static - max_tire_deflection}


def constraints() -> list[ConstraintBlock]:
    """The open-loop response cases, the improvements over a baseline, the analytical demand, the tire contact
    and the force agreement (thesis chapter 3, Tables 8.1-8.3)."""
    return [
        constraint("QuarterCarResponse", _response, batch=_response_batch, name="Open-loop quarter-car response",
                   inputs={**SCENARIO, **CAR_INPUTS}, outputs=RESPONSE_OUTPUTS,
                   defaults={**CAR_BINDINGS, "damper": MR_DAMPER},
                   requires=("dt < duration",),
                   equation="(2.1)-(2.8), (2.6) corrected; damper (2.10)-(2.16); metrics of chapter 3"),
        constraint("QuarterCarStepResponse", _step_response, batch=_step_response_batch, name="Open-loop step response",
                   inputs={**SCENARIO, **CAR_INPUTS, **SETTLING_INPUT},
                   outputs={**RESPONSE_OUTPUTS, "settling_time": "s"},
                   defaults={**CAR_BINDINGS, **SETTLING_BINDING, "road": "Road.Step", "damper": MR_DAMPER},
                   requires=("dt < duration",),
                   equation="(2.1)-(2.8) on the step road; overshoot and settling time (within the band) against "
                            "its height"),
        *(constraint(f"Improvement{suffix}", _improvement, name=f"Improvement over a baseline ({unit or '1'})",
                     inputs={"baseline": unit, "candidate": unit}, outputs={"improvement_pct": "percent"},
                     equation="100 (baseline - candidate) / |baseline|  (Tables 8.1, 8.4)")
          for suffix, unit in IMPROVEMENT_UNITS.items()),
        constraint("AnalyticalDemand", _analytical_demand, name="Linear (analytical) damper force demand",
                   inputs={"road": block_input("road"), "damper": block_input("damper"), **SIMULATION,
                           **CAR_INPUTS},
                   outputs={"peak_force": "N", "peak_force_time": "s"},
                   defaults={**CAR_BINDINGS, "road": "Road.Step", "damper": MR_DAMPER},
                   requires=("dt < duration",),
                   equation="exact response of the linearized Bouc-Wen quarter car to the step (Table 8.3)"),
        constraint("TireContact", _tire_contact, name="Tire contact margin",
                   inputs={"sprung_mass": "kg", "unsprung_mass": "kg", "tire_stiffness": "N/m",
                           "max_tire_deflection": "m"},
                   outputs={"static_deflection": "m", "margin": "m"},
                   defaults={n: CAR_BINDINGS[n] for n in ("sprung_mass", "unsprung_mass", "tire_stiffness")},
                   equation="static = (ms + mu) g / kt; margin = static - max |zu - r|"),
        constraint("ForceAgreement", _relative_difference, name="Agreement of two forces",
                   inputs={"reference": "N", "value": "N"},
                   outputs={"difference_pct": "percent", "agreement_pct": "percent"},
                   equation="|value - reference| / |reference|; min/max  (Table 8.3)"),
    ]
