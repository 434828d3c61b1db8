"""``mrdamper simulate``: JSON keys, plot, bad input exits 2 naming the parameter."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from mrdamper.cli import main

KEYS = {
    "overshoot_pct", "settling_time_s", "rise_time_s", "peak_force_N", "peak_force_time_s", "min_force_N",
    "min_force_time_s", "force_p2p_N", "force_mean_N", "force_median_N", "force_rms_N", "rms_accel_ms2",
    "weighted_rms_accel_ms2", "max_suspension_travel_m", "max_tire_deflection_m",
}


def test_simulate_json_prints_exactly_the_documented_keys(capsys: pytest.CaptureFixture[str]) -> None:
    code = main(["simulate", "--damper", "bouc-wen", "--road", "step", "--duration", "5", "--json"])
    out = json.loads(capsys.readouterr().out)
    assert code == 0
    assert set(out) == {"damper", "road", "duration_s", "metrics"}
    assert set(out["metrics"]) == KEYS
    assert out["damper"] == "bouc-wen" and out["duration_s"] == pytest.approx(5.0)
    assert 60.0 < out["metrics"]["overshoot_pct"] < 80.0


def test_simulate_sets_parameters_by_name_and_draws_a_plot(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    plot = tmp_path / "fig.png"
    code = main([
        "simulate", "--damper", "passive", "--road", "uniform", "--duration", "2", "--seed", "3",
        "--param", "suspension_damping_ns_per_m=320", "--param", "extra_damping_ns_per_m=100", "--plot", str(plot),
    ])
    assert code == 0
    assert plot.stat().st_size > 1000
    assert "overshoot_pct" in capsys.readouterr().out


@pytest.mark.parametrize(
    ("extra", "named"),
    [
        (["--param", "wheelbase=2"], "wheelbase"),
        (["--param", "sprung_mass_kg=nan"], "sprung_mass_kg"),
        (["--param", "sprung_mass_kg=-5"], "sprung_mass_kg"),
        (["--param", "unsprung_mass_kg=0"], "unsprung_mass_kg"),
        (["--dt", "0"], "dt_s"),
        (["--dt", "-0.001"], "dt_s"),
        (["--param", "c0a_ns_per_m"], "c0a_ns_per_m"),
    ],
)
def test_bad_input_prints_error_naming_the_parameter_and_exits_2(
    extra: list[str], named: str, capsys: pytest.CaptureFixture[str]
) -> None:
    code = main(["simulate", "--damper", "bouc-wen", "--road", "sine", "--duration", "1", *extra])
    err = capsys.readouterr().err
    assert code == 2
    assert err.startswith("error: ") and named in err


def test_a_controller_run_names_the_controller_and_improves_the_step(capsys: pytest.CaptureFixture[str]) -> None:
    runs = {}
    for controller in ("none", "pid"):
        assert main(["simulate", "--damper", "bouc-wen", "--road", "step", "--duration", "5",
                     "--controller", controller, "--json"]) == 0
        runs[controller] = json.loads(capsys.readouterr().out)
    assert "controller" not in runs["none"] and runs["pid"]["controller"] == "pid"
    assert runs["pid"]["metrics"]["overshoot_pct"] < 0.6 * runs["none"]["metrics"]["overshoot_pct"]


def test_an_mr_controller_on_a_damper_without_a_command_input_is_refused(capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["simulate", "--damper", "passive", "--road", "step", "--controller", "skyhook"]) == 2
    assert "use --damper bouc-wen" in capsys.readouterr().err


def test_the_damper_alone_on_a_sine_drive_prints_its_loop_as_json(capsys):
    assert main(["simulate", "--damper", "spencer", "--piston", "sine", "--amplitude", "15mm",
                 "--frequency", "2.5Hz", "--voltage", "2.25", "--json"]) == 0
    doc = json.loads(capsys.readouterr().out)
    assert doc["amplitude_m"] == pytest.approx(0.015) and doc["frequency_hz"] == pytest.approx(2.5)
    assert 1300 < doc["metrics"]["max_force_N"] < 1900  # Spencer et al. (1997): about 1.5 kN at 2.25 V
    assert len(doc["loop"]["force_N"]) == len(doc["loop"]["x_m"]) > 100


@pytest.mark.parametrize(("argv", "words"), [
    (["--piston", "sine", "--amplitude", "15"], "--amplitude: '15' has no unit"),
    (["--piston", "sine", "--frequency", "2 kg"], "--frequency: cannot convert"),
    ([], "give either --road"),
    (["--piston", "sine", "--road", "step"], "give either --road"),
])
def test_bad_piston_input_is_one_error_line_and_exit_2(argv, words, capsys):
    assert main(["simulate", "--damper", "spencer", *argv]) == 2
    assert words in capsys.readouterr().err


def _overshoot(capsys: pytest.CaptureFixture[str], *extra: str) -> float:
    assert main(["simulate", "--damper", "bouc-wen", "--road", "step", "--duration", "2", "--json", *extra]) == 0
    return json.loads(capsys.readouterr().out)["metrics"]["overshoot_pct"]


def test_the_voltage_holds_the_command_on_a_road_too(capsys: pytest.CaptureFixture[str]) -> None:
    # a review found --voltage applied on --piston only: 0, 5 and 1e6 V gave one step response
    assert _overshoot(capsys, "--voltage", "5") > _overshoot(capsys, "--voltage", "0") + 1.0


@pytest.mark.parametrize(("argv", "words"), [
    (["--damper", "passive", "--road", "step", "--voltage", "5"], "takes no command voltage"),
    (["--damper", "bouc-wen", "--road", "step", "--voltage", "-5"], "voltage: must not be negative"),
    (["--damper", "bouc-wen", "--road", "step", "--amplitude", "5 mm"], "give --piston, not --road"),
    (["--damper", "bouc-wen", "--piston", "sine", "--controller", "skyhook"], "give --road, not --piston"),
    (["--damper", "bouc-wen", "--road", "step", "--controller", "skyhook", "--voltage", "2"], "a --controller"),
    (["--damper", "bouc-wen", "--road", "step", "--plot", "fig.tmp"], "give a file ending .png"),
    (["--damper", "bouc-wen", "--road", "step", "--plot", f"{Path(__file__).resolve()}/fig.png"],
     f"{Path(__file__).resolve()} is not a folder"),
    (["--damper", "bouc-wen", "--piston", "sine", "--plot", "fig.png", "--seed", "3"],
     "--seed, --plot drive a quarter car: give --road, not --piston"),
    (["--damper", "bouc-wen", "--piston", "sine", "--duration", "2"], "--duration drives a quarter car"),
])
def test_an_option_the_run_would_ignore_or_cannot_write_is_refused_first(argv, words, capsys) -> None:
    assert main(["simulate", *argv]) == 2
    err = capsys.readouterr().err
    assert words in err and err.count("\n") == 1


def test_the_dahl_damper_takes_the_voltage_too(capsys: pytest.CaptureFixture[str]) -> None:
    # a review found the Dahl damper refused: it has a command voltage and no command filter
    forces = []
    for volts in ("0", "2"):
        assert main(["simulate", "--damper", "dahl", "--piston", "sine", "--voltage", volts, "--json"]) == 0
        forces.append(json.loads(capsys.readouterr().out)["metrics"]["max_force_N"])
    assert forces[1] > forces[0] + 50.0
