"""Bad robustness studies: exit 2 with one ``error: <file>:<line>: ...`` line per problem."""

from __future__ import annotations

from pathlib import Path

import pytest

from mrdamper.cli import main
from mrdamper.robust import executors

PLAN = "plan: {method: monte-carlo, samples: 10, seed: 1}\n"


def _run(project: Path, out: Path, capsys: pytest.CaptureFixture) -> tuple[int, list[str]]:
    code = main(["robust", "--project", str(project), "--scheduler", "serial", "--out", str(out)])
    errors = [line for line in capsys.readouterr().err.splitlines() if line.startswith("error: ")]
    return code, errors


@pytest.mark.parametrize(("inputs", "line", "message"), [
    ("  Part.z: {distribution: normal, sigma: 1 mm, source: s}\n", 4, "no model value 'Part.z'"),
    ("  Part.x: {distribution: normal, sigma: 1 mm, source: s}\n  Part.xx:\n    distribution: normal\n"
     "    sigma: 1 mm\n    source: s\n", 5, "did you mean 'Part.x'"),
    ("  Part.x:\n    distribution: normal\n    sigma: -0.5 mm\n    source: s\n", 6, "sigma: must be positive"),
    ("  Part.x:\n    distribution: normal\n    sigma: 0.5\n    source: s\n", 6, "0.5 has no unit"),
    ("  Part.x:\n    distribution: normal\n    sigma: 0.5 kg\n    source: s\n", 6, "cannot convert"),
    ("  Part.x:\n    distribution: normal\n    source: s\n", 4, "needs exactly one of"),
    ("  Part.x:\n    distribution: normal\n    sigma: 1 mm\n", 4, "missing key 'source'"),
    ("  Part.x:\n    distribution: weibull\n    sigma: 1 mm\n    source: s\n", 5, "distribution"),
    ("  Part.x:\n    distribution: normal\n    sigma: 1 mm\n    low: 2 mm\n    source: s\n", 7,
     "does not take low"),
    ("  Part.label: {distribution: normal, sigma: 1 mm, source: s}\n", 4, "is a text value"),
    ("  Part.x:\n    distribution: truncated-normal\n    sigma: 1 mm\n    low: 1.8 mm\n    high: 1.7 mm\n"
     "    source: s\n", 7, "Part.x: low: must be below high, got low 1.8 and high 1.7 (in mm)"),
    ("  Part.x:\n    distribution: truncated-normal\n    sigma: 1 mm\n    low: 11 mm\n    high: 12 mm\n"
     "    source: s\n", 7, "the truncation [11, 12] must contain the centre 10 (in mm)"),
    ("  Part.x:\n    distribution: truncated-normal\n    sigma: 1 mm\n    within: .inf\n    source: s\n", 7,
     "within: must be a finite, positive number of sigmas"),
    ("  Part.x:\n    distribution: normal\n    mean: 0 mm\n    relative_sigma: 5 %\n    source: s\n", 7,
     "sigma: must be positive"),
    ("  Part.y:\n    distribution: coil-heating\n    coefficient: 0.004 1/K\n    temperature_rise: [60 K, 0 K]\n"
     "    source: s\n", 7, "temperature_rise: must be [low, high] with low <= high, got [60, 0]"),
])
def test_a_bad_input_exits_2_naming_its_file_and_line(linear_project: Path, tmp_path: Path, write_study,
                                                      capsys: pytest.CaptureFixture, inputs: str, line: int,
                                                      message: str) -> None:
    _assert_refused(linear_project, tmp_path, write_study, capsys, f"{PLAN}inputs:\n{inputs}", line, message)


def _assert_refused(project: Path, tmp_path: Path, write_study, capsys: pytest.CaptureFixture,  # noqa: ANN001
                    text: str, line: int, message: str) -> None:
    """The study ``study: bad`` + ``text`` exits 2 with ``message`` at ``line`` and writes nothing."""
    path = write_study(project, f"study: bad\n{text}")
    code, errors = _run(project, tmp_path / "out", capsys)
    assert code == 2
    assert any(e.startswith(f"error: {path}:{line}: ") and message in e for e in errors), errors
    assert not (tmp_path / "out").exists()


def test_every_problem_of_a_study_is_reported_at_once(linear_project: Path, tmp_path: Path, write_study,
                                                      capsys: pytest.CaptureFixture) -> None:
    path = write_study(linear_project, f"""
        study: bad
        {PLAN.strip()}
        inputs:
          Part.x: {{distribution: normal, sigma: 1 mm, source: s}}
          Part.y: {{distribution: uniform, relative_half_width: 10 %, source: s}}
        correlations:
          - {{inputs: [Part.x, Part.q], rho: 0.5, source: s}}
        targets:
          REQ-L-01: 0.9
          REQ-L-002: 1.5
          REQ-L-000: 1
    """)
    code, errors = _run(linear_project, tmp_path / "out", capsys)
    assert code == 2
    assert any(f"{path}:7: " in e and "'Part.q' is not one of the study's inputs" in e for e in errors), errors
    assert any(f"{path}:9: " in e and "did you mean 'REQ-L-001'" in e for e in errors), errors
    assert any(f"{path}:10: " in e and "a probability in (0, 1), got 1.5" in e for e in errors), errors
    assert any(f"{path}:11: " in e and "got 1.0 (no number of samples shows P = 1" in e for e in errors), errors


def test_correlations_that_are_not_positive_definite_are_refused(linear_project: Path, tmp_path: Path,
                                                                  write_study, capsys: pytest.CaptureFixture) -> None:
    path = write_study(linear_project, f"""
        study: bad
        {PLAN.strip()}
        inputs:
          Part.x: {{distribution: normal, sigma: 1 mm, source: s}}
          Part.y: {{distribution: normal, sigma: 0.1 kg, source: s}}
          Part.delay: {{distribution: uniform, low: 0 s, high: 1 ms, source: s}}
        correlations:
          - {{inputs: [Part.x, Part.y], rho: 0.9, source: s}}
          - {{inputs: [Part.y, Part.delay], rho: 0.9, source: s}}
          - {{inputs: [Part.x, Part.delay], rho: -0.9, source: s}}
    """)
    code, errors = _run(linear_project, tmp_path / "out", capsys)
    assert code == 2
    assert any(f"{path}:7: " in e and "positive-definite" in e for e in errors), errors


def test_a_missing_study_and_a_malformed_one_exit_2(linear_project: Path, tmp_path: Path, write_study,
                                                   capsys: pytest.CaptureFixture) -> None:
    (linear_project / "robustness" / "default.yaml").unlink()
    code, errors = _run(linear_project, tmp_path / "out", capsys)
    assert code == 2 and "no robustness study here" in errors[0]
    path = write_study(linear_project, "study: bad\nplan: [unclosed\n")
    code, errors = _run(linear_project, tmp_path / "out", capsys)
    assert code == 2 and errors[0].startswith(f"error: {path}:") and "malformed YAML" in errors[0]


def test_an_unreachable_scheduler_exits_2(linear_project: Path, tmp_path: Path, monkeypatch: pytest.MonkeyPatch,
                                          capsys: pytest.CaptureFixture) -> None:
    monkeypatch.setattr(executors, "CONNECT_TIMEOUT_S", 2)
    code = main(["robust", "--project", str(linear_project), "--scheduler", "tcp://127.0.0.1:9",
                 "--samples", "10", "--out", str(tmp_path / "out")])
    assert code == 2
    assert "cannot reach the Dask scheduler at tcp://127.0.0.1:9" in capsys.readouterr().err


X_INPUT = "inputs:\n  Part.x: {distribution: normal, sigma: 1 mm, source: s}\n"


@pytest.mark.parametrize(("text", "line", "message"), [
    (f"plan: {{method: monte-carlo, samples: '10', seed: 1}}\n{X_INPUT}", 2, "plan.samples"),
    (f"plan: {{method: monte-carlo, samples: 10, seed: true}}\n{X_INPUT}", 2, "plan.seed"),
    (f"{PLAN}{X_INPUT}targets: {{REQ-L-001: true}}\n", 5, "targets.REQ-L-001"),
])
def test_a_number_written_as_text_or_bool_is_refused(linear_project: Path, tmp_path: Path, write_study,
                                                      capsys: pytest.CaptureFixture, text: str, line: int,
                                                      message: str) -> None:
    _assert_refused(linear_project, tmp_path, write_study, capsys, text, line, message)


def test_a_bad_sample_count_or_seed_on_the_command_line_names_its_option(linear_project: Path, tmp_path: Path,
                                                                          capsys: pytest.CaptureFixture) -> None:
    for option, value, message in (("--samples", "-5", "--samples must be positive, got -5"),
                                   ("--seed", "-1", "--seed must be non-negative, got -1")):
        code = main(["robust", "--project", str(linear_project), "--scheduler", "serial", option, value,
                     "--out", str(tmp_path / "out")])
        assert code == 2
        assert capsys.readouterr().err == f"error: {message}\n"
