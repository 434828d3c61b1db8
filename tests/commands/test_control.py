"""``mrdamper control --json`` prints the shape of issue 5."""

from __future__ import annotations

import json

import pytest

from mrdamper.cli import main
from mrdamper.reproduce import table_8_4
from mrdamper.solvers import pid


def test_control_json_has_the_documented_keys(monkeypatch, capsys) -> None:
    real = table_8_4.run_study
    monkeypatch.setattr(
        table_8_4, "run_study", lambda **kw: real(road_names=("step",), controllers=("none", "pid"), **kw)
    )
    assert main(["control", "--json", "--duration", "1"]) == 0
    report = json.loads(capsys.readouterr().out)
    assert set(report) == {
        "state_space", "transfer_function", "poles", "pid", "closed_loop_poles", "stable", "table",
    }
    assert set(report["state_space"]) == {"A", "B", "C", "D"}
    gains = pid.design_pid().gains
    assert report["pid"] == {"kp": gains.kp, "ki": gains.ki, "kd": gains.kd}
    assert report["transfer_function"]["den"][:3] == pytest.approx([1.0, 49.93, 1941.0], rel=1e-3)  # (5.11)
    assert report["stable"] is True
    assert all(len(p) == 2 for p in report["poles"] + report["closed_loop_poles"])
    assert set(report["table"][0]) == {
        "road", "controller", "overshoot_pct", "settling_time_s", "rms_accel_ms2",
        "weighted_rms_accel_ms2", "peak_force_N", "peak_current_A", "force_within_range",
    }


def test_control_rejects_a_non_positive_duration(capsys) -> None:
    assert main(["control", "--duration", "0"]) == 2
    assert "duration" in capsys.readouterr().err
