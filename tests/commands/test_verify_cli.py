"""``mrdamper verify`` from the command line: exit codes, reports, one-line errors."""

from __future__ import annotations

import io
import json
import os
import subprocess
import sys
from pathlib import Path

import pytest

from mrdamper.cli import main


def _verify(capsys, *args: str) -> tuple[int, str, str]:
    code = main(["verify", *args])
    out, err = capsys.readouterr()
    return code, out, err


def test_the_spring_mass_project_exits_1_and_writes_both_reports(springmass: Path, tmp_path: Path, capsys):
    out_dir = tmp_path / "out"
    code, out, _ = _verify(capsys, "--project", str(springmass), "--out", str(out_dir), "--json")
    assert code == 1
    data = json.loads(out)
    assert data["summary"] == {"total": 4, "pass": 1, "fail": 1, "error": 2, "not_verified": 0}
    row = next(r for r in data["requirements"] if r["id"] == "REQ-T-001")
    for key in ("id", "text", "level", "status", "value", "unit", "comparator", "threshold", "margin",
                "derived_from", "satisfied_by", "verified_by", "evidence"):
        assert key in row
    assert (out_dir / "traceability.md").is_file()
    assert json.loads((out_dir / "traceability.json").read_text()) == data


def test_verify_prints_the_requirement_tree_with_values_and_margins(springmass: Path, tmp_path: Path, capsys):
    out_dir = tmp_path / "out"
    code, out, _ = _verify(capsys, "--project", str(springmass), "--out", str(out_dir))
    lines = out.splitlines()
    assert code == 1 and "\033[" not in out  # not a terminal: no colour
    assert lines[0].split() == ["ERROR", "REQ-T-000", "worst", "of", "derived"]
    assert lines[1].split() == ["PASS", "REQ-T-001", "2.01317", "Hz", ">=", "1.5", "Hz", "margin", "+0.513168", "Hz",
                                "(+34.2", "%)"]
    assert lines[1].index("REQ-T-001") > lines[0].index("REQ-T-000")  # indented under the requirement it derives from
    assert "margin -1.13125 cm (-22.6 %)" in lines[2]
    assert lines[4].strip() == "AN-BROKEN: RuntimeError: this solver always fails"  # why REQ-T-003 errors
    assert lines[5].startswith("4 requirements: 1 pass, 1 fail, 2 error, 0 not verified (")
    assert lines[5].endswith(f"; reports in {out_dir}") and lines[6] == f"site: {out_dir / 'site' / 'index.html'}"


class _Terminal(io.StringIO):
    def isatty(self) -> bool:
        return True


@pytest.mark.parametrize(("no_color", "coloured"), [(None, True), ("1", False)])
def test_verdicts_are_coloured_on_a_terminal_unless_no_color_is_set(springmass: Path, tmp_path: Path, monkeypatch,
                                                                     no_color, coloured):
    if no_color is None:
        monkeypatch.delenv("NO_COLOR", raising=False)
    else:
        monkeypatch.setenv("NO_COLOR", no_color)
    monkeypatch.setenv("TERM", "xterm")
    screen = _Terminal()
    monkeypatch.setattr(sys, "stdout", screen)
    assert main(["verify", "--project", str(springmass), "--out", str(tmp_path / "out")]) == 1
    shown = screen.getvalue()
    assert ("\033[32mPASS\033[0m" in shown and "\033[31mFAIL\033[0m" in shown) is coloured
    assert ("\033[" in shown) is coloured


def test_the_reports_are_byte_identical_run_to_run(springmass: Path, tmp_path: Path, capsys):
    for name in ("a", "b"):
        _verify(capsys, "--project", str(springmass), "--out", str(tmp_path / name))
    for report in ("traceability.md", "traceability.json", "traceability.csv"):
        assert (tmp_path / "a" / report).read_bytes() == (tmp_path / "b" / report).read_bytes()


def _break(project: Path, old: str, new: str, file: str = "requirements/reqs.yaml") -> Path:
    path = project / file
    text = path.read_text()
    assert old in text
    path.write_text(text.replace(old, new, 1))
    return path


@pytest.mark.parametrize(("old", "new", "line", "words"), [
    ("  - id: REQ-T-001\n", "  - id: REQ-T-001\n   bad: [\n", 9, "malformed YAML"),
    ('"PAR-FREQ.frequency >= 1.5 Hz"', '"PAR-FREQ.frequency >= 1.5 furlongz"', 13, "unknown unit"),
    ('"PAR-FREQ.frequency >= 1.5 Hz"', '"PAR-FREQ.frequency >= 1.5 kg"', 13, "incompatible"),
    ('"PAR-SAG.deflection <= 5 cm"', '"PAR-SAG.deflektion <= 5 cm"', 19, "did you mean 'PAR-SAG.deflection'"),
    ("  - id: REQ-T-002\n", "  - id: REQ-T-001\n", 14, "duplicate id"),
])
def test_bad_input_gives_one_error_line_with_file_and_line_exit_2_and_no_report(
        springmass: Path, tmp_path: Path, capsys, old, new, line, words):
    path = _break(springmass, old, new)
    out_dir = tmp_path / "out"
    code, _, err = _verify(capsys, "--project", str(springmass), "--out", str(out_dir))
    first = err.splitlines()[0]
    assert code == 2
    assert first.startswith(f"error: {path}:{line}: ") and words in first
    assert not out_dir.exists() or not any(out_dir.iterdir())


def test_an_unknown_variant_is_a_clear_error(springmass: Path, capsys):
    code, _, err = _verify(capsys, "--project", str(springmass), "--variant", "wobbly")
    assert code == 2 and "unknown variant 'wobbly'" in err


def test_a_missing_project_folder_is_a_clear_error(tmp_path: Path, capsys):
    code, _, err = _verify(capsys, "--project", str(tmp_path / "nowhere"))
    assert code == 2 and err.startswith("error: ") and "nowhere" in err


def test_help_describes_the_exit_codes(capsys):
    assert main(["verify", "--help"]) == 0
    out = capsys.readouterr().out
    assert "exit codes" in out and "2  bad input" in out
    assert main(["--help"]) == 0
    assert "exit codes" in capsys.readouterr().out


def test_debug_shows_the_traceback(springmass: Path, capsys):
    _break(springmass, '"PAR-FREQ.frequency >= 1.5 Hz"', '"PAR-FREQ.frequency >= 1.5 furlongz"')
    code, _, err = _verify(capsys, "--project", str(springmass), "--debug")
    assert code == 2 and "Traceback" in err


def test_fail_on_regression_accepts_the_failures_the_baseline_records(springmass: Path, tmp_path: Path, capsys):
    out = tmp_path / "out"
    assert main(["verify", "--project", str(springmass), "--out", str(out)]) == 1  # it has a FAIL and an ERROR
    baseline = out / "traceability.json"
    ratchet = ["verify", "--project", str(springmass), "--out", str(tmp_path / "again"),
               "--baseline", str(baseline), "--fail-on", "regression"]
    assert main(ratchet) == 0
    reqs = springmass / "requirements" / "reqs.yaml"
    reqs.write_text(reqs.read_text().replace('"PAR-FREQ.frequency >= 1.5 Hz"', '"PAR-FREQ.frequency >= 50 Hz"'))
    capsys.readouterr()
    assert main(ratchet) == 1
    assert "regression: REQ-T-001" in capsys.readouterr().out


def test_fail_on_regression_without_a_baseline_is_a_usage_error(springmass: Path, capsys):
    assert main(["verify", "--project", str(springmass), "--fail-on", "regression"]) == 2
    assert "--fail-on regression needs --baseline" in capsys.readouterr().err


def test_an_output_folder_that_cannot_be_written_is_refused_before_the_run(tmp_path, monkeypatch, capsys):
    import tempfile  # noqa: PLC0415

    from mrdamper import atomic  # noqa: PLC0415

    def refused(*args, **kwargs):
        raise PermissionError(13, "Permission denied", str(tmp_path / ".verify.abcdefgh.probe"))

    monkeypatch.setattr(atomic.tempfile, "mkdtemp", refused)
    evaluated = []
    monkeypatch.setattr("mrdamper.verify.run.verify", lambda *a, **k: evaluated.append(a))
    assert main(["verify", "--out", str(tmp_path / "verify")]) == 2
    assert tempfile.mkdtemp is refused and evaluated == []
    err = capsys.readouterr().err
    assert err == f"error: {tmp_path / 'verify'}: cannot be written: {tmp_path}: Permission denied\n"


def test_a_file_error_names_the_target_not_its_temporary_name(tmp_path, capsys):
    from mrdamper.cli import _os_message  # noqa: PLC0415

    err = PermissionError(13, "Permission denied", str(tmp_path / ".req.dot.cqolnnpe.tmp.dot"))
    assert _os_message(err) == f"{tmp_path / 'req.dot'}: cannot be written or read: Permission denied"
    assert _os_message(IsADirectoryError(21, "Is a directory", "/x/.w.twyh7ema.tmp")) == (
        "/x/w: cannot be written or read: Is a directory")


def test_a_reader_that_stops_reading_ends_the_run_quietly(tmp_path, monkeypatch, capsys):
    def closed(*args, **kwargs):
        raise BrokenPipeError(32, "Broken pipe")  # what print raises once `| head` has exited

    monkeypatch.setattr("mrdamper.verify.run.verify", closed)
    assert main(["verify", "--out", str(tmp_path / "verify")]) == 141
    assert capsys.readouterr().err == ""


def test_a_document_that_does_not_load_is_the_only_error(springmass: Path, capsys):
    # a review found one tab in a requirements document give 14 lines, each a reference to one of its
    # requirements with a wrong "did you mean"
    reqs = springmass / "requirements" / "reqs.yaml"
    reqs.write_text(reqs.read_text() + "\t\n")
    assert main(["check", "--project", str(springmass)]) == 2
    err = capsys.readouterr().err.splitlines()
    assert len(err) == 1 and err[0].startswith(f"error: {reqs}:") and "malformed YAML" in err[0], err
    # a variant's own mistake does not depend on the documents: it is said beside it
    soft = springmass / "variants" / "soft.yaml"
    soft.write_text(soft.read_text().replace("10000 N/m", "10000 N/mmm"))
    assert main(["check", "--project", str(springmass), "--variant", "soft"]) == 2
    err = capsys.readouterr().err.splitlines()
    assert len(err) == 2 and err[1].startswith(f"error: {soft}:4: ") and "unknown unit" in err[1], err


def test_a_project_that_is_a_file_is_named_as_no_folder(tmp_path: Path, capsys):
    given = tmp_path / "project.yaml"
    given.write_text("x: 1\n")
    assert main(["check", "--project", str(given)]) == 2
    assert capsys.readouterr().err == f"error: {given}: is not a folder: a project is a folder\n"


def test_a_baseline_of_another_variant_is_refused_before_anything_is_evaluated(springmass: Path, tmp_path: Path,
                                                                             capsys, monkeypatch):
    baseline = tmp_path / "baseline.json"
    assert main(["verify", "--project", str(springmass), "--variant", "stiff", "--json",
                 "--out", str(tmp_path / "a")]) in (0, 1)
    baseline.write_text(capsys.readouterr().out)
    out = tmp_path / "b"
    monkeypatch.setattr("mrdamper.verify.run.verify", lambda *a, **k: pytest.fail("evaluated before refusing"))
    assert main(["verify", "--project", str(springmass), "--variant", "soft", "--baseline", str(baseline),
                 "--out", str(out)]) == 2
    assert "is of variant 'stiff', this run of 'soft'" in capsys.readouterr().err and not out.exists()
    assert main(["verify", "--project", str(springmass), "--variant", "soft", "--update-baseline",
                 "--out", str(out)]) == 2  # stiff is the default
    assert "writes the baseline of the default variant" in capsys.readouterr().err and not out.exists()


def test_a_verdict_with_no_finite_value_says_why_in_the_tree(springmass: Path):
    # a review found REQ-DMP-005 of the thesis variant shown FAIL with empty value and margin: the reason
    # (+inf, the force never reached) was only in the JSON and CSV, since the requirement has a child
    from mrdamper.export.terminal import requirement_tree  # noqa: PLC0415
    from mrdamper.verify.project import load_project  # noqa: PLC0415
    from mrdamper.verify.verdicts import Status, Verdict  # noqa: PLC0415

    model = load_project(springmass).model
    why = "PAR-FREQ.frequency is +inf (not reached within the run)"
    verdicts = [Verdict("REQ-T-000", "", "", "stakeholder", Status.FAIL, children=["REQ-T-001"]),
                Verdict("REQ-T-001", "", "", "system", Status.FAIL, unit="Hz", comparator=">=", threshold=1.5,
                        criterion="PAR-FREQ.frequency >= 1.5 Hz", message=why, children=["REQ-T-002"]),
                Verdict("REQ-T-002", "", "", "system", Status.PASS, value=4.0, unit="cm", message="unused")]
    lines = requirement_tree(model, verdicts)
    assert [line.strip() for line in lines].count(why) == 1
    assert lines[lines.index(next(line for line in lines if "REQ-T-001" in line)) + 1].strip() == why
    assert not any("unused" in line for line in lines)


def test_a_syntax_error_in_the_model_is_named_at_its_file_and_line(springmass: Path, capsys):
    module = springmass / "model" / "__init__.py"
    lines = module.read_text().count("\n")
    module.write_text(module.read_text() + "def broken(:\n")
    assert main(["check", "--project", str(springmass)]) == 2
    assert capsys.readouterr().err.startswith(f"error: {module}:{lines + 1}: importing the model failed: SyntaxError")


def test_an_unknown_variant_extended_is_named_at_its_extends_line(springmass: Path, capsys):
    path = springmass / "variants" / "heavy.yaml"
    path.write_text("variant: heavy\ndoc: x\nextends: stif\nvalues: {}\n")
    assert main(["check", "--project", str(springmass), "--variant", "heavy"]) == 2
    assert capsys.readouterr().err.startswith(f"error: {path}:3: unknown variant 'stif' (did you mean 'stiff'?)")


def test_a_closed_pipe_ends_the_real_process_quietly_with_141(springmass: Path):
    # a review found exit 120 and "Exception ignored ... BrokenPipeError": the output was only flushed at exit
    env = {k: v for k, v in os.environ.items() if k != "PYTHONUNBUFFERED"}
    with subprocess.Popen([sys.executable, "-m", "mrdamper", "check", "--project", str(springmass)],
                          stdout=subprocess.PIPE, stderr=subprocess.PIPE, env=env) as run:
        run.stdout.close()  # the reader has gone before anything is printed, as `| head -n0`
        err = run.stderr.read().decode()
        code = run.wait(timeout=120)
    assert code == 141 and err == ""


def test_an_os_error_of_no_file_is_an_internal_error_with_its_hint(monkeypatch, capsys, tmp_path):
    def reset(*args, **kwargs):
        raise ConnectionResetError(104, "Connection reset by peer")

    monkeypatch.setattr("mrdamper.verify.run.verify", reset)
    assert main(["verify", "--out", str(tmp_path / "v")]) == 2
    assert capsys.readouterr().err == ("error: internal error: ConnectionResetError: [Errno 104] Connection reset by "
                                       "peer (run again with --debug for the traceback)\n")
