"""Control (thesis chapters 5-6): the PID design and closed-loop cases as constraint blocks.

The plant is the nonlinear Bouc-Wen quarter car; the PID is designed on its analytic
linearization and then simulated on the nonlinear model, as an ideal force actuator (the
thesis's setting). The realizable controllers (``SemiActiveBenefit``: current 0-2 A,
dissipative only) drive the damper designed in chapter 4, not the identified Bouc-Wen damper
of Table 2.4: its force law comes from the design (PAR-DESIGNED-DAMPER, model/realised.py), so
their verdicts answer for the geometry, the fluid and the coil. The band-limited skyhook's
low-pass corner is designed on the car (PAR-SKYHOOK-BAND: the transmissibility crossover).
"""

from __future__ import annotations

import dataclasses
import math
from collections import defaultdict
from collections.abc import Callable, Mapping, Sequence
from typing import Any

from mrdamper.solvers import control_study, dampers, linearize, metrics, pid, semi_active
from mrdamper.solvers.car import transmissibility_crossover_hz
from mrdamper.solvers.quarter_car import QuarterCarParams, Response
from mrdamper.sysml.elements import ConstraintBlock, ConstraintUsage, Outcome

from .blocks import block_input, constraint, positive_input, text_input, use
from .damper_models import MR_DAMPER, make_damper
from .scenario import make_road

CAR_INPUTS = {"sprung_mass": "kg", "unsprung_mass": "kg", "spring_stiffness": "N/m", "tire_stiffness": "N/m",
              "tire_damping": "N*s/m", "suspension_damping": "N*s/m"}
CAR_BINDINGS = {"sprung_mass": "QuarterCar.SprungMass.mass", "unsprung_mass": "QuarterCar.UnsprungMass.mass",
                "spring_stiffness": "QuarterCar.Spring.stiffness", "tire_stiffness": "QuarterCar.Tire.stiffness",
                "tire_damping": "QuarterCar.Tire.damping", "suspension_damping": "QuarterCar.suspension_damping"}


SIMULATION = {"duration": positive_input("duration", "s"), "dt": positive_input("dt", "s")}
# the band a step response is counted settled within (a fraction of the step height): the model's
SETTLING_INPUT = {"settling_band": ""}
SETTLING_BINDING = {"settling_band": "QuarterCar.settling_band"}


def without_band(calls: Sequence[Mapping[str, Any]]) -> list[dict[str, Any]]:
    """The calls without their settling band: what the runs take (the band only judges them)."""
    return [{k: v for k, v in call.items() if k not in SETTLING_INPUT} for call in calls]
# the controller's settings (values of the Controller block): model name -> (unit, solver keyword)
SETTINGS = {"lag": ("s", "lag_s"), "skyhook_damping": ("N*s/m", "skyhook_ns_per_m"),
            "groundhook_damping": ("N*s/m", "groundhook_ns_per_m"), "max_current": ("A", "max_current_a"),
            "volts_per_amp": ("V/A", "volts_per_amp")}
SETTING_INPUTS = {name: unit for name, (unit, _) in SETTINGS.items()}
SETTING_BINDINGS = {name: f"Controller.{name}" for name in SETTINGS}


def _split_settings(values: dict[str, float]) -> dict[str, float]:
    """Take the controller settings out of ``values`` (SI), as the solver's keyword arguments."""
    return {keyword: values.pop(name) for name, (_, keyword) in SETTINGS.items()}

CLOSED_LOOP_INPUTS = {"road": block_input("road"), "damper": block_input("damper"),
                      "controller": text_input("controller", semi_active.CONTROLLER_NAMES), **SIMULATION,
                      "kp": "N/m", "ki": "N/(m*s)", "kd": "N*s/m", "max_force": "N", **SETTING_INPUTS,
                      **CAR_INPUTS}
# the designed PID and the designed damper's on-state force, promoted into every closed-loop case
CLOSED_LOOP_DEFAULTS = {**CAR_BINDINGS, **SETTING_BINDINGS, "damper": MR_DAMPER, "kp": "PAR-PID-DESIGN.kp",
                        "ki": "PAR-PID-DESIGN.ki", "kd": "PAR-PID-DESIGN.kd", "max_force": "PAR-FORCE-SAT-ON.force"}


CLOSED_LOOP_OUTPUTS = {"overshoot_pct": "percent", "peak_ratio_pct": "percent", "rms_accel": "m/s^2",
                       "weighted_rms_accel": "m/s^2", "peak_force": "N", "peak_current": "A",
                       "force_within_range": "", "bounded": ""}


def quarter_car(sprung_mass: float, unsprung_mass: float, spring_stiffness: float, tire_stiffness: float,
                tire_damping: float, suspension_damping: float) -> QuarterCarParams:
    """The solver's quarter-car parameters from the model's values (SI)."""
    return QuarterCarParams(sprung_mass_kg=sprung_mass, unsprung_mass_kg=unsprung_mass,
                            spring_stiffness_n_per_m=spring_stiffness, tire_stiffness_n_per_m=tire_stiffness,
                            tire_damping_ns_per_m=tire_damping, suspension_damping_ns_per_m=suspension_damping)


def _design_plant(damper: dict[str, float | str], car: dict[str, float]) -> linearize.LinearPlant:
    """The reduced linearization of the Bouc-Wen quarter car the PID is designed on (SI)."""
    numbers = quarter_car(**car)
    return linearize.reduced(linearize.linearize_bouc_wen(numbers, semi_active.bouc_wen_numbers(make_damper(damper))))


def _pid_design(force_limit: float, settling_limit: float, step_height: float, damper: dict[str, float | str],
                **car: float) -> dict[str, float]:
    design = pid.design_pid(_design_plant(damper, car), step_m=step_height, force_limit_n=force_limit,
                            settling_limit_s=settling_limit, spring_stiffness_n_per_m=car["spring_stiffness"])
    return {"kp": design.gains.kp, "ki": design.gains.ki, "kd": design.gains.kd,
            "max_real_pole": max(p.real for p in design.closed_loop_poles),
            "phase_margin": design.phase_margin_deg}


def _pid_stability(kp: float, ki: float, kd: float, lag: float, damper: dict[str, float | str],
                   **car: float) -> dict[str, float]:
    poles = pid.lagged_loop_poles(_design_plant(damper, car), pid.PidGains(kp, ki, kd), lag)
    return {"max_real_pole": float(poles.real.max())}


def _closed_loop_case(damper: dict[str, float | str], kp: float, ki: float, kd: float, max_force: float,
                      **car: float) -> dict[str, Any]:
    """The keyword arguments of one closed-loop run (control_study.run_one) but its road and grid."""
    settings = _split_settings(car)
    return {"car": quarter_car(**car), "damper": make_damper(damper), "gains": pid.PidGains(kp, ki, kd),
            "max_force_n": max_force, **settings}


def _closed_loop_outcome(row: control_study.StudyRow, response: Response) -> Outcome:
    values = {"overshoot_pct": row.overshoot_pct, "peak_ratio_pct": metrics.peak_ratio_pct(response.zs, response.road),
              "settling_time": math.inf if row.settling_time_s is None else row.settling_time_s,
              "rms_accel": row.rms_accel_ms2, "weighted_rms_accel": row.weighted_rms_accel_ms2,
              "peak_force": row.peak_force_N, "peak_current": row.peak_current_A,
              "force_within_range": float(row.force_within_range), "bounded": float(row.bounded)}
    series = {"t": response.t, "sprung_displacement_m": response.zs, "road_m": response.road,
              "actuator_force_N": response.actuator_force, "damper_force_N": response.damper_force}
    return Outcome(values=values, series=series, measures={"peak_force": "actuator_force_N"})


def _closed_loop(road: dict[str, float | str], controller: str, duration: float, dt: float, **case: Any) -> Outcome:
    run = _closed_loop_case(**case)  # the keywords, the road, the run: the order the batch function meets errors in
    made = make_road(road)
    row, response = control_study.run_one(str(road["kind"]), controller, road=made, duration_s=duration, dt_s=dt,
                                          **run)
    return _closed_loop_outcome(row, response)


def _settled_within(outcome: Outcome, band: float) -> Outcome:
    """``outcome`` of a step run with its settling time (s, inf: never) within ``band`` of the
    step's height (a fraction), from its own series."""
    series = outcome.series
    final = float(series["road_m"][-1])
    settled = metrics.settling_time_s(series["t"], series["sprung_displacement_m"], final, band=band)
    return dataclasses.replace(outcome, values={**outcome.values, "settling_time": settled})


def _closed_loop_step(settling_band: float, **call: Any) -> Outcome:
    """:func:`_closed_loop` on a step road, settled within ``settling_band`` (a fraction)."""
    return _settled_within(_closed_loop(**call), settling_band)


def _closed_loop_step_batch(calls: Sequence[Mapping[str, Any]]) -> list[Outcome | Exception]:
    """:func:`_closed_loop_step` of each call (a call whose inputs fail is returned as its exception)."""
    return [found if isinstance(found, Exception) else _settled_within(found, call["settling_band"])
            for call, found in zip(calls, _closed_loop_batch(without_band(calls)), strict=True)]


RUN_INPUTS = ("road", "controller", "duration", "dt")  # what the calls of one kernel call share
Runs = tuple[dict[str, Any], list[tuple[control_study.StudyRow, Response]]]  # a call's run keywords and its runs


def _runs(calls: Sequence[Mapping[str, Any]], case: Callable[..., dict[str, Any]],
          controllers: Callable[[str], tuple[str, ...]]) -> list[Runs | Exception]:
    """The closed-loop runs of a batch of calls: per call, the run's keywords (``case`` of its
    inputs but :data:`RUN_INPUTS`) and a (row, response) for each controller name
    ``controllers(call's controller)`` gives, or the exception the call meets. The calls that
    share a road, a controller, a grid and a damper model run in one kernel call per controller
    name (control_study.run_many: each run's result depends on its own call alone); when such a
    group fails, its calls run one by one, so a call that fails fails alone, with its own error."""
    found: dict[int, Runs | Exception] = {}
    cases: dict[int, dict[str, Any]] = {}
    groups: dict[tuple, list[int]] = defaultdict(list)
    for i, call in enumerate(calls):
        try:
            cases[i] = case(**{k: v for k, v in call.items() if k not in RUN_INPUTS})
            groups[(*(_exact(call[k]) for k in RUN_INPUTS), type(cases[i]["damper"]))].append(i)
        except Exception as err:  # noqa: BLE001 - the evaluator makes it this sample's ERROR
            found[i] = err
    for members in groups.values():
        try:
            runs: list[Any] = _group_runs([calls[i] for i in members], [cases[i] for i in members], controllers)
        except Exception as err:  # noqa: BLE001 - a call of the group fails: each runs alone and meets its own
            runs = [err] if len(members) == 1 else [_alone(calls[i], cases[i], controllers) for i in members]
        for i, run in zip(members, runs, strict=True):
            found[i] = run if isinstance(run, Exception) else (cases[i], run)
    return [found[i] for i in range(len(calls))]


def _exact(value: object) -> tuple:
    """A grouping key that tells apart what compares equal but is not the same input (1 and True)."""
    if isinstance(value, Mapping):
        return tuple((k, _exact(v)) for k, v in sorted(value.items()))
    return type(value).__name__, repr(value)


def _alone(call: Mapping[str, Any], case: dict[str, Any], controllers: Callable[[str], tuple[str, ...]]
           ) -> list[tuple[control_study.StudyRow, Response]] | Exception:
    """One call's runs, or the exception it meets."""
    try:
        return _group_runs([call], [case], controllers)[0]
    except Exception as err:  # noqa: BLE001 - this sample's ERROR
        return err


def _group_runs(calls: Sequence[Mapping[str, Any]], cases: Sequence[dict[str, Any]],
                controllers: Callable[[str], tuple[str, ...]]) -> list[list[tuple[Any, Response]]]:
    """The runs of calls that share their :data:`RUN_INPUTS`, one kernel call per controller name."""
    first = calls[0]
    road = make_road(first["road"])
    per_name = [control_study.run_many(str(first["road"]["kind"]), name, cases, road=road,
                                       duration_s=first["duration"], dt_s=first["dt"])
                for name in controllers(first["controller"])]
    return [list(runs) for runs in zip(*per_name, strict=True)]


def _closed_loop_batch(calls: Sequence[Mapping[str, Any]]) -> list[Outcome | Exception]:
    """:func:`_closed_loop` of each call (a call whose inputs fail is returned as its exception)."""
    return _outcomes(_runs(calls, _closed_loop_case, lambda controller: (controller,)),
                     lambda case, runs: _closed_loop_outcome(*runs[0]))


def _outcomes(runs: list[Runs | Exception], outcome: Callable[[dict[str, Any], list[Any]], Outcome]
              ) -> list[Outcome | Exception]:
    """``outcome(run keywords, runs)`` of each call that ran, or the exception the call met."""
    found: list[Outcome | Exception] = []
    for run in runs:
        try:
            found.append(run if isinstance(run, Exception) else outcome(*run))
        except Exception as err:  # noqa: BLE001 - the evaluator makes it this sample's ERROR
            found.append(err)
    return found


# the designed damper's force law (PAR-DESIGNED-DAMPER, model/realised.py): what the realizable cases simulate
DESIGNED_DAMPER_INPUTS = {"viscous_damping": "N*s/m", "field_force_half": "N", "field_force_full": "N",
                          "law_current": "A", "pre_yield_velocity": "m/s", "skyhook_corner": "Hz"}
DESIGNED_DAMPER_BINDINGS = {"viscous_damping": "PAR-DESIGNED-DAMPER.viscous_damping",
                            "field_force_half": "PAR-DESIGNED-DAMPER.field_force_half",
                            "field_force_full": "PAR-DESIGNED-DAMPER.field_force_full",
                            "law_current": "MRDamper.Electromagnet.Coil.max_current",
                            "pre_yield_velocity": "MRDamper.pre_yield_velocity",
                            "skyhook_corner": "PAR-SKYHOOK-BAND.corner"}
REALIZABLE = tuple(c for c in semi_active.CONTROLLER_NAMES if c not in ("none", "pid", "lqr"))
BENEFIT_OUTPUTS = {"comfort_gain_pct": "percent", "road_holding_gain_pct": "percent", "peak_current": "A",
                   "weighted_rms_accel": "m/s^2", "rms_tire_load": "N", "resonance_share": ""}


def _rms_tire_load(response: object, tire_stiffness: float) -> float:
    return metrics.rms(tire_stiffness * response.tire_deflection)  # type: ignore[attr-defined]


def _benefit_case(viscous_damping: float, field_force_half: float, field_force_full: float, law_current: float,
                  pre_yield_velocity: float, skyhook_corner: float, max_force: float, **car: float) -> dict[str, Any]:
    """The keyword arguments of one realizable-controller run (control_study.run_one) but its road and grid."""
    settings = _split_settings(car) | {"skyhook_corner_hz": skyhook_corner}
    # the law's forces are the coil's at law_current; the driver commands volts_per_amp V per A of it
    damper = dampers.designed_damper(viscous_damping, field_force_half, field_force_full,
                                     law_current * settings["volts_per_amp"],
                                     pre_yield_velocity_m_per_s=pre_yield_velocity)
    return {"car": quarter_car(**car), "damper": damper, "max_force_n": max_force, **settings}


def _benefit_outcome(controlled: tuple[control_study.StudyRow, Response], uncontrolled: Response,
                     car: QuarterCarParams) -> Outcome:
    row, response = controlled
    comfort = metrics.weighted_rms_accel(uncontrolled.t, uncontrolled.sprung_accel)
    tire_stiffness = car.tire_stiffness_n_per_m
    tire_load = _rms_tire_load(response, tire_stiffness)
    values = {"comfort_gain_pct": metrics.improvement_pct(comfort, row.weighted_rms_accel_ms2),
              "road_holding_gain_pct": metrics.improvement_pct(_rms_tire_load(uncontrolled, tire_stiffness), tire_load),
              "peak_current": row.peak_current_A, "weighted_rms_accel": row.weighted_rms_accel_ms2,
              "rms_tire_load": tire_load,
              # above sqrt(2) f_body more damping transmits more: a dissipative force gains comfort only below
              "resonance_share": metrics.weighted_band_share(uncontrolled.t, uncontrolled.sprung_accel,
                                                             transmissibility_crossover_hz(car))}
    series = {"t": response.t, "sprung_accel_m_s2": response.sprung_accel,
              "uncontrolled_sprung_accel_m_s2": uncontrolled.sprung_accel,
              "tire_load_N": tire_stiffness * response.tire_deflection,
              "damper_force_N": response.damper_force}
    return Outcome(values=values, series=series)


def _semi_active_benefit(road: dict[str, float | str], controller: str, duration: float, dt: float,
                         **case: float) -> Outcome:
    common = {**_benefit_case(**case), "duration_s": duration, "dt_s": dt, "road": make_road(road)}
    controlled = control_study.run_one(str(road["kind"]), controller, **common)
    _, uncontrolled = control_study.run_one(str(road["kind"]), "none", **common)
    return _benefit_outcome(controlled, uncontrolled, common["car"])


def _semi_active_benefit_batch(calls: Sequence[Mapping[str, Any]]) -> list[Outcome | Exception]:
    """:func:`_semi_active_benefit` of each call (a call whose inputs fail is returned as its exception)."""
    return _outcomes(_runs(calls, _benefit_case, lambda controller: (controller, "none")),
                     lambda case, runs: _benefit_outcome(runs[0], runs[1][1], case["car"]))


def _skyhook_band(sprung_mass: float, spring_stiffness: float) -> dict[str, float]:
    car = QuarterCarParams(sprung_mass_kg=sprung_mass, spring_stiffness_n_per_m=spring_stiffness)
    return {"corner": transmissibility_crossover_hz(car)}


def constraints() -> list[ConstraintBlock]:
    """The PID design, the closed-loop cases and the realizable controller against the uncontrolled suspension
    (thesis chapters 5-6)."""
    return [
        constraint("PidDesign", _pid_design, name="PID design on the linearized plant",
                   inputs={"force_limit": "N", "settling_limit": "s", "step_height": "m",
                           "damper": block_input("damper"), **CAR_INPUTS},
                   outputs={"kp": "N/m", "ki": "N/(m*s)", "kd": "N*s/m", "max_real_pole": "1/s",
                            "phase_margin": "deg"},
                   equation="u = Kp e + Ki int e + Kd de/dt (5.1); closed loop (5.13)-(5.15), every pole's "
                            "real part <= -0.1 1/s by construction"),
        constraint("PidStability", _pid_stability, name="PID loop with the damper's response time",
                   inputs={"kp": "N/m", "ki": "N/(m*s)", "kd": "N*s/m", "lag": "s", "damper": block_input("damper"),
                           **CAR_INPUTS},
                   outputs={"max_real_pole": "1/s"},
                   equation="(5.13) with F' = (Uc - F) / lag between the PID and the force: poles of the "
                            "linearized suspension, the gains as designed"),
        constraint("SkyhookBand", _skyhook_band, name="Band of the band-limited skyhook",
                   inputs={"sprung_mass": "kg", "spring_stiffness": "N/m"}, outputs={"corner": "Hz"},
                   equation="f_c = sqrt(2) f_body, f_body = sqrt(ks / ms) / 2 pi: the body transmissibility "
                            "crosses 1 there for every damping ratio (Karnopp, Crosby and Harwood 1974)"),
        constraint("ClosedLoopResponse", _closed_loop, batch=_closed_loop_batch,
                   name="Closed-loop Bouc-Wen quarter car",
                   inputs=CLOSED_LOOP_INPUTS, outputs=CLOSED_LOOP_OUTPUTS, defaults=CLOSED_LOOP_DEFAULTS,
                   requires=("dt < duration",),
                   equation="(2.5)-(2.8) with Uc from the controller, nonlinear Bouc-Wen (2.13)-(2.16)"),
        constraint("SemiActiveBenefit", _semi_active_benefit, batch=_semi_active_benefit_batch,
                   name="Realizable MR controller against the uncontrolled MR suspension",
                   inputs={"road": block_input("road"), "controller": text_input("controller", REALIZABLE),
                           **SIMULATION, "max_force": "N", **DESIGNED_DAMPER_INPUTS, **SETTING_INPUTS,
                           **CAR_INPUTS},
                   outputs=BENEFIT_OUTPUTS,
                   defaults={**CAR_BINDINGS, **SETTING_BINDINGS, **DESIGNED_DAMPER_BINDINGS,
                             "max_force": "PAR-FORCE-SAT-ON.force"},
                   requires=("dt < duration",),
                   equation="gain = 100 (1 - J_controlled / J_uncontrolled), J = ISO 2631-1 Wk RMS of the body "
                            "acceleration or RMS dynamic tire load kt (zu - r); resonance share: the uncontrolled "
                            "Wk-weighted body acceleration's power below sqrt(2) f_body, "
                            "f_body = sqrt(ks / ms) / 2 pi"),
        constraint("ClosedLoopStepResponse", _closed_loop_step, batch=_closed_loop_step_batch,
                   name="Closed-loop step response",
                   inputs={**CLOSED_LOOP_INPUTS, **SETTLING_INPUT},
                   outputs={**CLOSED_LOOP_OUTPUTS, "settling_time": "s"},
                   defaults={**CLOSED_LOOP_DEFAULTS, **SETTLING_BINDING, "road": "Road.Step"},
                   requires=("dt < duration",),
                   equation="(2.5)-(2.8) with Uc from the controller on the 75 mm step"),
    ]


def usages() -> list[ConstraintUsage]:
    """The PID design in the Controller's parametric diagram, bound to the quarter car and the damper."""
    return [
        use("PAR-PID-DESIGN", "PidDesign", "Controller", name="PID gains",
            constants={"settling_limit": "5 s"}, force_limit="PAR-FORCE-SAT-ON.force",
            step_height="Road.Step.height", damper=MR_DAMPER, **CAR_BINDINGS),
        use("PAR-PID-STABILITY", "PidStability", "Controller", name="PID loop stability",
            doc="the designed gains on the linearized suspension with the damper's response time between "
                "the PID and the force, which the design leaves out",
            kp="PAR-PID-DESIGN.kp", ki="PAR-PID-DESIGN.ki", kd="PAR-PID-DESIGN.kd", lag="Controller.lag",
            damper=MR_DAMPER, **CAR_BINDINGS),
        use("PAR-SKYHOOK-BAND", "SkyhookBand", "Controller", name="Skyhook band",
            doc="the low-pass corner of the band-limited skyhook: it damps the body where damping lowers "
                "its transmissibility and asks for little above",
            sprung_mass="QuarterCar.SprungMass.mass", spring_stiffness="QuarterCar.Spring.stiffness"),
    ]
