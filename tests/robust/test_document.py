"""Bad robustness studies: exit 2 with one ``error: <file>:<line>: ...`` line per problem."""

from __future__ import annotations

from pathlib import Path

import pytest
from hypothesis import HealthCheck, example, given, settings
from hypothesis import strategies as st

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
    ("  Part.x:\n    distribution: uniform\n    low: 100 mm\n    high: 200 mm\n    source: s\n", 6,
     "Part.x: low: the band [100, 200] must contain the centre 10 (in mm)"),
    ("  Part.x:\n    distribution: truncated-normal\n    sigma: 1 mm\n    within: .inf\n    source: s\n", 7,
     "inputs: Part.x: within: Input should be a finite number"),
    ("  Part.x:\n    distribution: normal\n    mean: 0 mm\n    relative_sigma: 5 %\n    source: s\n", 7,
     "sigma: must be positive"),
    ("  Part.y:\n    distribution: coil-heating\n    coefficient: 0.004 1/K\n    temperature_rise: [60 K, 0 K]\n"
     "    source: s\n", 7, "temperature_rise: must be [low, high] with low <= high, got [60, 0]"),
    ("  Part.teeth: {distribution: normal, sigma: 0.3, source: s}\n", 4, "Part.teeth is a count (a whole number)"),
    ("  Part.y:\n    distribution: coil-heating\n    coefficient: 0.004 1/K\n    temperature_rise: [0 degC, 60 degC]\n"
     "    source: s\n", 7, "°C is a temperature scale with an offset, and this is a difference"),
    ("  Part.x:\n    distribution: normal\n    tolerance: [7.5 um]\n    source: s\n", 6,
     "inputs: Part.x: tolerance: must be a number or a quantity such as '7.5 um', got ['7.5 um']"),
    ("  Part.x:\n    distribution: normal\n    sigma: 7.5 um +\n    source: s\n", 6, "unknown unit 'um +'\n"),
    ("  Part.x:\n    distribution: uniform\n    relative_halfwidth: 5 %\n    source: s\n", 6,
     "unknown key 'relative_halfwidth' (did you mean 'relative_half_width'?)\n"),
    ("  Part.x:\n    distribution: truncated-normal\n    sigma: 1 mm\n    within: -2\n    source: s\n", 7,
     "inputs: Part.x: within: Input should be greater than 0, got -2\n"),
    # a review found these sampled (masses down to 0, or an ERROR in 6 of 16 samples): Part.y is positive
    ("  Part.y:\n    distribution: uniform\n    low: -1 kg\n    high: 3 kg\n    source: s\n", 6,
     "Part.y: low: the distribution reaches -1 (its 1e-09 quantile), but the value must be positive (in kg)\n"),
    ("  Part.y:\n    distribution: normal\n    relative_sigma: 50 %\n    source: s\n", 6,
     "Part.y: sigma: the distribution reaches -3.99781 (its 1e-09 quantile), but the value must be positive"),
])
def test_a_bad_input_exits_2_naming_its_file_and_line(linear_project: Path, tmp_path: Path, write_study,
                                                      capsys: pytest.CaptureFixture, inputs: str, line: int,
                                                      message: str) -> None:
    _assert_refused(linear_project, tmp_path, write_study, capsys, f"{PLAN}inputs:\n{inputs}", line, message)


def _assert_refused(project: Path, tmp_path: Path, write_study, capsys: pytest.CaptureFixture,  # noqa: ANN001
                    text: str, line: int, message: str) -> None:
    """The study ``study: bad`` + ``text`` exits 2 with ``message`` at ``line`` (a message ending in
    a line break: at the end of the error line) and one error line, and writes nothing."""
    path = write_study(project, f"study: bad\n{text}")
    code, errors = _run(project, tmp_path / "out", capsys)
    assert code == 2
    assert any(f"{e}\n".startswith(f"error: {path}:{line}: ") and message in f"{e}\n" for e in errors), errors
    assert len(errors) == 1, errors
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


#: The head of a study of Part.x and Part.y, indented as the tests' texts (write_study dedents them).
X_AND_Y = f"""
        study: bad
        {PLAN.strip()}
        inputs:
          Part.x: {{distribution: normal, sigma: 1 mm, source: s}}
          Part.y: {{distribution: normal, sigma: 0.1 kg, source: s}}"""


def test_correlations_that_are_not_positive_definite_are_refused(linear_project: Path, tmp_path: Path,
                                                                  write_study, capsys: pytest.CaptureFixture) -> None:
    path = write_study(linear_project, f"""{X_AND_Y}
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
    for named, words in ((tmp_path / "nope.yaml", "no such study file"), (tmp_path, "is a folder, not a study file")):
        code = main(["robust", "--project", str(linear_project), "--study", str(named), "--scheduler", "serial",
                     "--out", str(tmp_path / "out")])
        assert code == 2 and capsys.readouterr().err == f"error: {named}: {words}\n"  # --study named it
    path = write_study(linear_project, "study: bad\nplan: [unclosed\n")
    code, errors = _run(linear_project, tmp_path / "out", capsys)
    assert code == 2 and errors[0].startswith(f"error: {path}:") and "malformed YAML" in errors[0]


def test_a_sobol_plan_too_small_for_its_inputs_is_refused_where_its_sample_count_comes_from(
        linear_project: Path, write_study, tmp_path: Path, capsys: pytest.CaptureFixture) -> None:
    # two inputs need N >= 16 base rows: 64 evaluations
    path = write_study(linear_project, "study: s\nplan:\n  method: sobol\n  samples: 40\n  seed: 1\ninputs:\n"
                                       "  Part.x: {distribution: normal, sigma: 1 mm, source: s}\n"
                                       "  Part.k: {distribution: normal, relative_sigma: 10 %, source: s}\n")
    code, errors = _run(linear_project, tmp_path / "a", capsys)
    assert code == 2 and errors == [f"error: {path}:4: plan.samples: a Sobol' plan over 2 inputs needs 64 samples "
                                    "(N (d + 2) with N a power of two from 16 at which no two dimensions of its Sobol' "
                                    "sequence move together; with fewer points some pairs are nearly collinear and the "
                                    "indices come out wrong), got 40"], errors
    base = ["robust", "--project", str(linear_project), "--scheduler", "serial"]
    assert main([*base, "--samples", "50", "--out", str(tmp_path / "b")]) == 2
    assert capsys.readouterr().err.startswith("error: --samples 50: a Sobol' plan over 2 inputs needs 64 samples")
    assert main([*base, "--samples", "64", "--out", str(tmp_path / "c")]) in (0, 1)  # the file's 40 overridden
    assert (tmp_path / "c" / "robustness.json").is_file()
    capsys.readouterr()
    write_study(linear_project, PLAN.join(["study: s\n", "inputs:\n  Part.x: {distribution: normal, sigma: 1 mm, "
                                                         "source: s}\n"]))
    assert main([*base, "--plan", "sobol", "--out", str(tmp_path / "d")]) == 2
    assert capsys.readouterr().err.startswith("error: --plan sobol: a Sobol' plan over 1 input needs 48 samples")
    assert not (tmp_path / "a").exists() and not (tmp_path / "b").exists() and not (tmp_path / "d").exists()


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
    (f"{PLAN}inputs:\n  Part.x:\n    distribution: truncated-normal\n    sigma: 1 mm\n    within: true\n"
     "    source: s\n", 7, "inputs: Part.x: within: Input should be a valid number"),
    (f"{PLAN}inputs:\n  Part.x:\n    distribution: truncated-normal\n    sigma: 1 mm\n    within: '3'\n"
     "    source: s\n", 7, "inputs: Part.x: within: Input should be a valid number"),
    (f"{PLAN}inputs:\n  Part.x:\n    distribution: truncated-normal\n    sigma: 1 mm\n    within: .nan\n"
     "    source: s\n", 7, "inputs: Part.x: within: Input should be a finite number"),
    (f"{PLAN}inputs:\n  Part.y: {{distribution: uniform, relative_half_width: true, source: s}}\n", 4,
     "inputs: Part.y: relative_half_width: must be a number or a quantity such as '7.5 um', got True"),
    (f"{PLAN}inputs:\n  Part.x:\n    distribution: normal\n    mean: true\n    sigma: 1 mm\n    source: s\n", 6,
     "inputs: Part.x: mean: must be a number or a quantity"),
    (f"{PLAN}{X_INPUT}correlations:\n  - {{inputs: [Part.x, Part.y], rho: .nan, source: s}}\n", 6,
     "correlations.0.rho: Input should be a finite number"),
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


def test_a_usage_held_twice_and_a_pair_correlated_twice_are_refused(linear_project: Path, tmp_path: Path,
                                                                    write_study, capsys: pytest.CaptureFixture) -> None:
    path = write_study(linear_project, f"""{X_AND_Y}
        correlations:
          - {{inputs: [Part.x, Part.y], rho: 0, source: a}}
          - {{inputs: [Part.y, Part.x], rho: 0.5, source: b}}
        hold: [PAR-CAL, PAR-CAL]
    """)
    code, errors = _run(linear_project, tmp_path / "out", capsys)
    assert code == 2
    assert sorted(errors) == [f"error: {path}:8: correlations: Part.y and Part.x are correlated twice",
                              f"error: {path}:9: hold: PAR-CAL is listed twice"]


def test_impossible_bands_are_reported_with_the_other_problems_before_any_evaluation(
        linear_project: Path, tmp_path: Path, write_study, capsys: pytest.CaptureFixture,
        monkeypatch: pytest.MonkeyPatch) -> None:
    from mrdamper.robust import study  # noqa: PLC0415

    def no_evaluation(*args: object) -> None:
        raise AssertionError("the nominal design was evaluated")

    monkeypatch.setattr(study, "nominal", no_evaluation)
    path = write_study(linear_project, f"""
        study: bad
        {PLAN.strip()}
        inputs:
          Part.x: {{distribution: truncated-normal, sigma: 1 mm, low: 12 mm, high: 11 mm, source: s}}
          Part.y: {{distribution: uniform, low: 4 kg, high: 3 kg, source: s}}
          Part.delay: {{distribution: normal, mean: 0 s, relative_sigma: 5 %, source: s}}
        targets: {{REQ-L-01: 0.9}}
    """)
    code, errors = _run(linear_project, tmp_path / "out", capsys)
    assert code == 2
    assert [e.split(": ", 2)[1] for e in errors] == [f"{path}:{n}" for n in (4, 5, 6, 7)], errors  # file order
    assert "Part.x: low: must be below high, got low 12 and high 11 (in mm)" in errors[0]
    assert "Part.y: high: must exceed low (4), got 3 (in kg)" in errors[1]
    assert "Part.delay: sigma: must be positive" in errors[2]


def test_a_file_of_control_characters_is_one_error_line(linear_project: Path, tmp_path: Path,
                                                        capsys: pytest.CaptureFixture) -> None:
    path = linear_project / "robustness" / "default.yaml"
    path.write_bytes(b"\x00\x01\x02")
    code = main(["robust", "--project", str(linear_project), "--scheduler", "serial", "--out", str(tmp_path / "out")])
    err = capsys.readouterr().err
    assert code == 2
    assert err.startswith(f"error: {path}: malformed YAML: unacceptable character #x0000") and err.count("\n") == 1, err


@pytest.mark.parametrize(("scheduler", "advice"), [("serial", "--scheduler serial runs every batch in this process"),
                                                   ("tcp://127.0.0.1:9", "with --scheduler the cluster's own workers")])
def test_workers_with_a_scheduler_is_refused_not_ignored(linear_project: Path, tmp_path: Path, scheduler: str,
                                                         advice: str, capsys: pytest.CaptureFixture) -> None:
    code = main(["robust", "--project", str(linear_project), "--scheduler", scheduler, "--workers", "3",
                 "--out", str(tmp_path / "out")])
    assert code == 2
    assert capsys.readouterr().err.startswith(f"error: --workers sizes the local cluster; {advice}")
    assert not (tmp_path / "out").exists()


def test_a_spread_of_a_temperature_in_degc_is_a_difference() -> None:
    from mrdamper.errors import UnitError  # noqa: PLC0415
    from mrdamper.robust.document import _number  # noqa: PLC0415

    assert _number("sigma", "2 K", "degC") == _number("sigma", "2 delta_degC", "degC") == 2.0
    assert _number("half_width", "5 K", "degC") == 5.0
    assert _number("mean", "30 degC", "K") == pytest.approx(303.15)
    with pytest.raises(UnitError, match="a temperature scale with an offset"):
        _number("sigma", "2 degC", "degC")


_QUANTITIES = st.sampled_from(["1 mm", "0.5 mm", "-1 mm", "0 mm", "12 mm", "nan mm", "inf mm", "2 kg", "5 %", "-5 %",
                               "2 K", "2 degC", "2 delta_degC", "0.004 1/K", "1 furlong", "mm", "", "1e400 mm", "3 s"])
_VALUES = st.one_of(st.none(), st.booleans(), st.integers(-3, 3), st.floats(allow_nan=True), _QUANTITIES,
                    st.text(max_size=6), st.lists(_QUANTITIES, max_size=3))


@st.composite
def _input_specs(draw: st.DrawFn) -> dict:
    """An input as a study might write it: a complete shape of its distribution (the keys one of
    its ways takes) with quantities, some impossible, sometimes a mean, sometimes one key of
    anything at all."""
    from mrdamper.robust.document import SHAPES, SPREADS  # noqa: PLC0415

    kind = draw(st.sampled_from([*SHAPES, "truncated-normal", "beta"]))
    if kind == "truncated-normal":
        keys = [draw(st.sampled_from(SPREADS)), *draw(st.sampled_from([("within",), ("low", "high")]))]
    else:
        keys = list(draw(st.sampled_from(SHAPES.get(kind, (("sigma",),)))))
    if draw(st.booleans()):
        keys.append("mean")
    spec = {"distribution": kind, "source": "s", **{key: draw(_QUANTITIES) for key in keys}}
    if "within" in spec:
        spec["within"] = draw(st.one_of(st.floats(), st.integers(-1, 4)))
    if "temperature_rise" in spec:
        spec["temperature_rise"] = draw(st.lists(_QUANTITIES, min_size=2, max_size=2))
    if draw(st.integers(0, 3)) == 0:
        spec[draw(st.sampled_from(["mean", "sigma", "low", "within", "source", "extra"]))] = draw(_VALUES)
    return spec


@settings(max_examples=300, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])
@example(path="Part.temp", spec={"distribution": "normal", "source": "s", "sigma": "2 K", "mean": "2 delta_degC"},
         rho=0.0, centre=10.0)  # pint's own DimensionalityError used to escape as an internal error
@example(path="Part.temp", spec={"distribution": "uniform", "source": "s", "half_width": "5 delta_degC"}, rho=0.1,
         centre=-2.0)
@example(path="Part.x", spec={"distribution": "truncated-normal", "source": "s", "sigma": "1 mm", "low": "0.5 mm",
                              "high": "1 mm"}, rho=0.0, centre=10.0)  # a band that misses the centre
@given(path=st.sampled_from(["Part.x", "Part.y", "Part.delay", "Part.temp", "Part.teeth", "Part.label", "Part.nope"]),
       spec=_input_specs(), rho=st.one_of(st.floats(-1.0, 1.0), _VALUES), centre=st.sampled_from([10.0, 0.0, -2.0]))
def test_random_study_inputs_load_or_are_refused_by_line_never_crash(linear_project: Path, path: str, spec: dict,
                                                                      rho: object, centre: float) -> None:
    """Whatever an input says, the study loads and its distributions build around any nominal
    centre, or every problem is one line naming the file; nothing else is raised."""
    import yaml  # noqa: PLC0415

    from mrdamper.errors import MrdamperError  # noqa: PLC0415
    from mrdamper.robust.document import load_study  # noqa: PLC0415
    from mrdamper.verify.project import load_project  # noqa: PLC0415

    document = {"study": "fuzz", "plan": {"samples": 4, "seed": 1},
                "inputs": {"Part.x": {"distribution": "normal", "sigma": "1 mm", "source": "s"}, path: spec},
                "correlations": [{"inputs": ["Part.x", path], "rho": rho, "source": "s"}]}
    file = linear_project / "robustness" / "fuzz.yaml"
    file.write_text(yaml.safe_dump(document))
    model = _LINEAR_MODELS.setdefault(str(linear_project), load_project(linear_project, generate=False).model)
    try:
        study = load_study(file, model)
        study.marginals({p: centre for p in study.paths})  # the nominal centres
    except MrdamperError as err:
        for line in str(err).splitlines():
            assert str(file) in line, str(err)


_LINEAR_MODELS: dict[str, object] = {}
