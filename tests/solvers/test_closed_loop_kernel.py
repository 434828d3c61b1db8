"""The compiled closed loop: every controller inside the numba kernel against its Python
per-step reference (``method="rk4-python"``), and a batch against its single runs."""

from __future__ import annotations

import numpy as np
import pytest

from mrdamper.errors import ParameterError, SolverError
from mrdamper.solvers import control_study, dampers, quarter_car, roads
from mrdamper.solvers.closed_loop_kernel import compiled_law
from mrdamper.solvers.semi_active import CONTROLLER_NAMES, build_controller

CAR = quarter_car.QuarterCarParams()
DURATION_S, DT_S = 2.0, 1e-3
RECORD = ("demand_n", "current_a", "increment_n", "relative_velocity_m_per_s", "total_force_n")


def _road(name: str) -> roads.Road:
    return roads.make_road(name, **roads.select_parameters(name, seed=3))


def _pair(name: str, road: roads.Road, **kwargs: float):  # noqa: ANN202 - (compiled, python) controller and run
    compiled = build_controller(name, CAR, dampers.BOUC_WEN_THESIS, road=road, **kwargs)
    python = build_controller(name, CAR, dampers.BOUC_WEN_THESIS, road=road, **kwargs)
    fast = quarter_car.simulate(CAR, compiled.damper, road, duration_s=DURATION_S, dt_s=DT_S, controller=compiled)
    slow = quarter_car.simulate(CAR, python.damper, road, duration_s=DURATION_S, dt_s=DT_S, controller=python,
                                method="rk4-python")
    return (compiled, fast), (python, slow)


@pytest.mark.parametrize("road_name", ["step", "iso-8608", "uniform"])
@pytest.mark.parametrize("name", CONTROLLER_NAMES)
def test_the_compiled_controller_follows_its_python_reference(name: str, road_name: str) -> None:
    road = _road(road_name)
    (compiled, fast), (python, slow) = _pair(name, road)
    assert compiled_law(compiled, road) is not None
    for field in ("zs", "zu", "vs", "vu", "damper_force", "sprung_accel", "actuator_force", "damper_command"):
        scale = max(1.0, float(np.max(np.abs(getattr(slow, field)))))
        np.testing.assert_allclose(getattr(fast, field), getattr(slow, field), rtol=0, atol=1e-9 * scale)
    ours, reference = compiled.record.arrays(), python.record.arrays()
    for field in RECORD:
        assert ours[field].shape == reference[field].shape
        scale = max(1.0, float(np.nanmax(np.abs(reference[field]), initial=0.0)))
        np.testing.assert_allclose(ours[field], reference[field], rtol=0, atol=1e-9 * scale, equal_nan=True)


@pytest.mark.parametrize("name", [n for n in CONTROLLER_NAMES if n != "none"])
def test_a_compiled_controller_is_never_called_from_python(name: str, monkeypatch: pytest.MonkeyPatch) -> None:
    road = roads.StepRoad()
    controller = build_controller(name, CAR, dampers.BOUC_WEN_THESIS, road=road)

    def refuse(self: object, t: float, state: np.ndarray) -> tuple[float, float]:
        raise AssertionError("called from Python")

    monkeypatch.setattr(type(controller), "__call__", refuse)
    response = quarter_car.simulate(CAR, controller.damper, road, duration_s=0.5, dt_s=DT_S, controller=controller)
    assert controller.record.arrays()["t"].size == response.t.size


@pytest.mark.parametrize("name", ["pid", "pid-mr", "lqr"])
def test_a_reference_law_on_another_road_runs_from_python_with_its_own_reference(name: str) -> None:
    reference, driven = roads.StepRoad(), roads.StepRoad(height_m=0.05)
    compiled = build_controller(name, CAR, dampers.BOUC_WEN_THESIS, road=reference)
    assert compiled_law(compiled, driven) is None
    python = build_controller(name, CAR, dampers.BOUC_WEN_THESIS, road=reference)
    a = quarter_car.simulate(CAR, compiled.damper, driven, duration_s=1.0, dt_s=DT_S, controller=compiled)
    b = quarter_car.simulate(CAR, python.damper, driven, duration_s=1.0, dt_s=DT_S, controller=python,
                             method="rk4-python")
    np.testing.assert_array_equal(a.zs, b.zs)


@pytest.mark.parametrize("name", ["skyhook", "pid", "lqr", "groundhook-onoff"])
def test_a_closed_loop_batch_gives_each_variant_its_single_run(name: str) -> None:
    cars = [CAR, quarter_car.QuarterCarParams(sprung_mass_kg=2000.0), CAR]
    road_list = [roads.StepRoad(), _road("uniform"), _road("iso-8608")]
    controllers = [build_controller(name, car, dampers.BOUC_WEN_THESIS, road=road, max_force_n=force)
                   for car, road, force in zip(cars, road_list, (2184.0, 1500.0, 3000.0), strict=True)]
    record = ("zs", "damper_force", "current", "demand")
    batch = quarter_car.simulate_batch(cars, [c.damper for c in controllers], road_list, duration_s=DURATION_S,
                                       dt_s=DT_S, record=record, controllers=controllers)
    for i, (car, road, controller) in enumerate(zip(cars, road_list, controllers, strict=True)):
        single = quarter_car.simulate(car, controller.damper, road, duration_s=DURATION_S, dt_s=DT_S,
                                      controller=controller)
        rec = controller.record.arrays()
        np.testing.assert_allclose(batch["zs"][i], single.zs, rtol=0, atol=1e-12)
        np.testing.assert_allclose(batch["damper_force"][i], single.damper_force, rtol=0, atol=1e-9)
        np.testing.assert_allclose(batch["current"][i], rec["current_a"], rtol=0, atol=1e-12)
        np.testing.assert_allclose(batch["demand"][i], rec["demand_n"], rtol=0, atol=1e-9, equal_nan=True)


def test_a_batch_refuses_mixed_laws_and_laws_without_a_compiled_form() -> None:
    road = roads.StepRoad()
    sky = build_controller("skyhook", CAR, dampers.BOUC_WEN_THESIS, road=road)
    ground = build_controller("groundhook", CAR, dampers.BOUC_WEN_THESIS, road=road)
    with pytest.raises(ParameterError) as caught:
        quarter_car.simulate_batch(CAR, sky.damper, road, duration_s=0.1, controllers=[sky, ground])
    assert caught.value.element == "controllers"
    other = build_controller("pid", CAR, dampers.BOUC_WEN_THESIS, road=roads.StepRoad(height_m=0.01))
    with pytest.raises(ParameterError) as caught:
        quarter_car.simulate_batch(CAR, other.damper, road, duration_s=0.1, controllers=other)
    assert caught.value.element == "IdealPid"


@pytest.mark.parametrize("name", ["none", "pid", "skyhook-lowpass", "lqr", "groundhook-onoff"])
def test_controlled_runs_on_one_road_give_each_its_single_run_and_record_bit_for_bit(name: str) -> None:
    road = control_study.GridRoad(_road("iso-8608"), DURATION_S, DT_S)
    cars = [CAR, quarter_car.QuarterCarParams(sprung_mass_kg=2000.0), CAR]
    forces = (2184.0, 1500.0, 3000.0)
    together = [build_controller(name, car, dampers.BOUC_WEN_THESIS, road=road, max_force_n=force)
                for car, force in zip(cars, forces, strict=True)]
    responses = quarter_car.simulate_controlled(cars, together, road, duration_s=DURATION_S, dt_s=DT_S)
    for car, force, controller, response in zip(cars, forces, together, responses, strict=True):
        alone = build_controller(name, car, dampers.BOUC_WEN_THESIS, road=road, max_force_n=force)
        single = quarter_car.simulate(car, alone.damper, road, duration_s=DURATION_S, dt_s=DT_S, controller=alone)
        for field in ("zs", "zu", "vs", "vu", "damper_force", "sprung_accel", "actuator_force", "damper_command"):
            np.testing.assert_array_equal(getattr(response, field), getattr(single, field), err_msg=field)
        ours, reference = controller.record.arrays(), alone.record.arrays()
        assert ours.keys() == reference.keys()
        for field, values in reference.items():
            np.testing.assert_array_equal(ours[field], values, err_msg=field)
    assert responses[0].zs.max() != responses[1].zs.max()


def test_run_many_gives_the_rows_and_responses_of_run_one() -> None:
    road = _road("sine")
    cases = [{"car": CAR, "max_force_n": 2000.0, "skyhook_ns_per_m": 3000.0},
             {"car": quarter_car.QuarterCarParams(sprung_mass_kg=2300.0), "lag_s": 0.02}, {}]
    runs = control_study.run_many("sine", "skyhook", cases, road=road, duration_s=DURATION_S, dt_s=DT_S)
    for case, (row, response) in zip(cases, runs, strict=True):
        single_row, single = control_study.run_one("sine", "skyhook", road=road, duration_s=DURATION_S, dt_s=DT_S,
                                                   **case)
        assert row == single_row
        for field in ("zs", "zu", "damper_force", "actuator_force", "damper_command"):
            np.testing.assert_array_equal(getattr(response, field), getattr(single, field), err_msg=field)
    with pytest.raises(ParameterError) as caught:
        control_study.run_many("sine", "skyhook", [{"skyhook_gain": 1.0}], road=road)
    assert caught.value.element == "skyhook_gain"
    with pytest.raises(ParameterError) as caught:  # an unknown setting is named before an unknown road
        control_study.run_one("washboard", "skyhook", duration_s=0.1, skyhook_gain=1.0)
    assert caught.value.element == "skyhook_gain"


def test_controlled_runs_refuse_mismatched_counts_mixed_laws_and_laws_without_a_compiled_form() -> None:
    road = roads.StepRoad()
    sky = build_controller("skyhook", CAR, dampers.BOUC_WEN_THESIS, road=road)
    ground = build_controller("groundhook", CAR, dampers.BOUC_WEN_THESIS, road=road)
    for cars, controllers, element in (([CAR], [sky, sky], "cars"), ([], [], "cars"),
                                       ([CAR, CAR], [sky, ground], "controllers")):
        with pytest.raises(ParameterError) as caught:
            quarter_car.simulate_controlled(cars, controllers, road, duration_s=0.1)
        assert caught.value.element == element
    elsewhere = build_controller("pid", CAR, dampers.BOUC_WEN_THESIS, road=roads.StepRoad(height_m=0.01))
    with pytest.raises(ParameterError) as caught:
        quarter_car.simulate_controlled([CAR], [elsewhere], road, duration_s=0.1)
    assert caught.value.element == "IdealPid"


@pytest.mark.parametrize("record", [("damper_command", "current", "actuator_status"), ("zs",)])
def test_a_run_that_diverges_is_a_solver_error_whatever_channels_are_recorded(record: tuple[str, ...]) -> None:
    """The kernel's final states are checked, not only the recorded channels: a controller's
    command stays finite (0 V) while the car's state has gone to NaN."""
    road = _road("sine")
    cars = [CAR, quarter_car.QuarterCarParams(tire_stiffness_n_per_m=1e12)]
    controllers = [build_controller("skyhook", car, dampers.BOUC_WEN_THESIS, road=road) for car in cars]
    with pytest.raises(SolverError) as caught:
        quarter_car.simulate_batch(cars, [c.damper for c in controllers], road, duration_s=1.0, dt_s=DT_S,
                                   record=record, controllers=controllers)
    assert caught.value.element == "dt_s"


@pytest.mark.parametrize("setting", ["volts_per_amp", "max_current_a"])
@pytest.mark.parametrize("value", [0.0, -1.0, float("nan")])
def test_an_mr_actuator_needs_a_positive_command_range(setting: str, value: float) -> None:
    with pytest.raises(ParameterError) as caught:
        build_controller("skyhook", CAR, dampers.BOUC_WEN_THESIS, road=roads.StepRoad(), **{setting: value})
    assert caught.value.element == setting
