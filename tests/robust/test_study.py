"""A whole study on the linear test project: exact probabilities, a computed value sampled,
the same arrays in this process and on a local Dask cluster, and the reports."""

from __future__ import annotations

import csv
import json
import math
import re
import shutil
import sys
from pathlib import Path

import numpy as np
import pytest
from scipy import stats

from mrdamper.cli import main
from mrdamper.commands import robust as robust_command
from mrdamper.errors import ProblemsError
from mrdamper.export import robust_report
from mrdamper.export.robust_report import describe_driver, histogram_bars
from mrdamper.robust import estimators
from mrdamper.robust import summary
from mrdamper.robust.adapt import study_model
from mrdamper.robust.batch import nominal
from mrdamper.robust.study import run_study


def _row(data: dict, rid: str) -> dict:
    return next(r for r in data["requirements"] if r["id"] == rid)


def test_linear_requirement_of_a_normal_input_has_its_exact_probability(linear_project: Path) -> None:
    data = summary.build(run_study(linear_project, scheduler="serial"))
    line, weight, parent = _row(data, "REQ-L-001"), _row(data, "REQ-L-002"), _row(data, "REQ-L-000")
    exact_line = stats.norm.cdf((38.0 - 35.0) / 3.0)  # F = 3 x + 5, x ~ N(10 mm, 1 mm): F ~ N(35, 3) N
    exact_weight = stats.norm.cdf((8.0 - 7.0) / 0.8)  # W = k y, k ~ N(4, 0.4) N/kg, y = 2 kg
    for row, exact in ((line, exact_line), (weight, exact_weight), (parent, exact_line * exact_weight)):
        lower, upper = row["interval"]
        assert lower <= exact <= upper
        assert row["p_pass"] == pytest.approx(exact, abs=3 * math.sqrt(exact * (1 - exact) / row["samples"]))
    assert line["value_quantiles"]["p50"] == pytest.approx(35.0, abs=0.2)
    assert line["value_quantiles"]["p05"] == pytest.approx(35.0 - 1.6449 * 3.0, abs=0.3)
    assert line["margin_quantiles"]["p50"] == pytest.approx(3.0, abs=0.2)
    assert line["sensitivity"]["driver"]["input"] == "Part.x"
    assert weight["sensitivity"]["driver"]["input"] == "Part.k"
    assert (line["target_status"], weight["target_status"]) == ("met", "missed")


def test_a_handful_of_samples_names_no_driver_and_the_reports_say_why(linear_project: Path, tmp_path: Path,
                                                                        capsys: pytest.CaptureFixture) -> None:
    # the margin 38 N - F = 33 N - 3 x falls with x exactly (rho = -1 on any sample), but 4 samples
    # cannot tell that from chance
    few = summary.build(run_study(linear_project, samples=4, scheduler="serial"))
    line = _row(few, "REQ-L-001")["sensitivity"]
    assert line["driver"] is None and line["strongest"]["input"] == "Part.x"
    assert line["strongest"]["index"] == pytest.approx(-1.0) and line["strongest"]["p"] > 0.05
    many = _row(summary.build(run_study(linear_project, samples=60, scheduler="serial")), "REQ-L-001")["sensitivity"]
    assert many["driver"] == many["strongest"] and many["driver"]["p"] == pytest.approx(1 / 1000)
    out = tmp_path / "robust"
    main(["robust", "--project", str(linear_project), "--scheduler", "serial", "--samples", "4", "--out", str(out)])
    printed = next(x for x in capsys.readouterr().out.splitlines() if x.startswith("REQ-L-001"))
    p_text = f"p {line['strongest']['p']:.3g}"
    assert f"none (strongest Part.x, rho -1.00, {p_text} >= 0.05)" in printed
    row = next(r for r in csv.DictReader((out / "robustness.csv").read_text().splitlines()) if r["id"] == "REQ-L-001")
    found = (row["driver"], row["strongest"], row["strongest_measure"], row["strongest_low"])
    assert found == ("", "Part.x", "rho", "")
    assert (float(row["strongest_index"]), float(row["strongest_p"])) == (pytest.approx(-1.0), line["strongest"]["p"])
    html = (out / "robustness.html").read_text()
    assert f"none (strongest Part.x, rho -1.00, {p_text} &gt;= 0.05), on the margin" in html
    assert "<th>input (on the margin)</th>" in html


@pytest.mark.parametrize(("low", "expected"), [
    (0.81, "Part.x (ST +0.93, 95 % interval from +0.81)"),
    (-0.02, "none (strongest Part.x, ST +0.93, its 95 % interval reaches 0)"),
])
def test_a_sobol_driver_is_described_by_its_interval(low: float, expected: str) -> None:
    strongest = {"input": "Part.x", "measure": "ST", "index": 0.93, "low": low}
    sensitivity = {"method": "sobol", "level": None, "strongest": strongest, "driver": strongest if low > 0 else None}
    assert describe_driver(sensitivity) == expected


def test_a_computed_value_is_cut_from_its_producer_so_the_sample_sets_it(linear_project: Path) -> None:
    base = nominal(str(linear_project.resolve()), None)
    model = base.project.model
    freed = study_model(model, base.evaluation, sampled=["Part.k", "Part.x"])
    assert model.producer("Part.k") == "PAR-CAL" and freed.producer("Part.k") is None
    assert study_model(model, base.evaluation, sampled=["Part.x"]) is model


def test_a_held_usage_keeps_its_nominal_outputs_whatever_its_inputs(linear_project: Path, write_study) -> None:
    write_study(linear_project, """
        study: default
        plan: {method: monte-carlo, samples: 50, seed: 3, batch: 10}
        inputs:
          Part.x: {distribution: normal, sigma: 1 mm, source: test}
          Part.y: {distribution: normal, sigma: 0.2 kg, source: test}
        hold: [PAR-WEIGHT]
    """)
    result = run_study(linear_project, scheduler="serial")
    weight = _row(summary.build(result), "REQ-L-002")
    line = result.requirement_ids.index("REQ-L-001")
    assert weight["value_quantiles"] == {"p05": 8.0, "p50": 8.0, "p95": 8.0}  # k y at y = 2 kg, y ignored
    assert np.ptp(result.values[:, line]) > 0.0  # the force still follows x


def test_holding_the_producer_of_a_sampled_value_is_refused(linear_project: Path, write_study) -> None:
    path = write_study(linear_project, """
        study: default
        plan: {method: monte-carlo, samples: 50, seed: 3}
        inputs:
          Part.k: {distribution: normal, sigma: 0.1 N/kg, source: test}
        hold: [PAR-CAL, PAR-WIEGHT]
    """)
    with pytest.raises(ProblemsError) as caught:
        run_study(linear_project, scheduler="serial")
    rendered = [p.render() for p in caught.value.problems]
    assert rendered[0].startswith(f"{path}:5: ") and "PAR-CAL computes the sampled input Part.k" in rendered[0]
    assert "did you mean 'PAR-WEIGHT'" in rendered[1]


def test_an_error_in_a_sample_is_counted_and_never_passes(linear_project: Path, write_erring_study) -> None:
    write_erring_study(linear_project, 200, 3, 50)
    result = run_study(linear_project, scheduler="serial")
    line = _row(summary.build(result), "REQ-L-001")
    negative = int(np.sum(result.inputs[:, 1] < 0.0))
    assert 0 < negative < 200
    assert line["errors"] == negative  # time.sleep of a negative delay raises: an ERROR, never a PASS
    assert line["passes"] + line["fails"] == 200 - negative
    assert "ValueError" in line["message"]["text"]
    assert line["message"]["sample"] == int(np.argmax(result.inputs[:, 1] < 0.0))
    data = summary.build(result)
    assert data["summary"]["samples_with_errors"] == negative  # REQ-L-001 and its parent, the same samples
    assert data["summary"]["first_error"] == {"sample": line["message"]["sample"], "requirement": "REQ-L-001",
                                              "text": line["message"]["text"]}  # the cause, not its parent


def test_an_error_in_an_ab_row_of_a_sobol_plan_is_still_the_first_error(linear_project: Path) -> None:
    result = run_study(linear_project, samples=64, method="sobol", scheduler="serial")
    counted = result.design.independent
    ab_row = int(np.setdiff1d(np.arange(result.statuses.shape[0]), counted)[0])
    column = result.requirement_ids.index("REQ-L-002")
    result.statuses[ab_row, column] = 2  # ERROR in a row that P(PASS) does not count
    result.messages["REQ-L-002"] = result.errors["REQ-L-002"] = (ab_row, "a failure of an AB row")
    data = summary.build(result)
    assert _row(data, "REQ-L-002")["errors"] == 0  # the counted samples had none
    assert data["summary"]["samples_with_errors"] == 1  # every evaluation
    assert data["summary"]["first_error"] == {"sample": ab_row, "requirement": "REQ-L-002",
                                              "text": "a failure of an AB row"}


def test_the_command_warns_of_samples_with_errors(linear_project: Path, write_study, tmp_path: Path,
                                                  capsys: pytest.CaptureFixture) -> None:
    write_study(linear_project, """
        study: default
        plan: {method: monte-carlo, samples: 40, seed: 3}
        inputs:
          Part.delay: {distribution: uniform, low: -1 ms, high: 1 ms, source: test}
    """)
    main(["robust", "--project", str(linear_project), "--scheduler", "serial", "--out", str(tmp_path / "out")])
    err = capsys.readouterr().err
    assert "of 40 evaluations have an ERROR verdict, which never passes; the first, sample" in err
    assert "ValueError" in err
    assert "samples have an ERROR verdict (never a PASS)" in (tmp_path / "out" / "robustness.html").read_text()


def test_same_seed_gives_the_same_arrays_here_and_on_a_local_dask_cluster(linear_project: Path) -> None:
    serial = run_study(linear_project, samples=300, scheduler="serial")
    local = run_study(linear_project, samples=300, workers=2)
    for name in ("inputs", "statuses", "values", "margins"):
        assert np.array_equal(getattr(serial, name), getattr(local, name), equal_nan=True), name
    assert "local Dask cluster of 2" in local.where


def test_the_command_writes_the_reports_and_exits_1_on_a_missed_target(linear_project: Path, tmp_path: Path,
                                                                       capsys: pytest.CaptureFixture) -> None:
    out = tmp_path / "robust"
    code = main(["robust", "--project", str(linear_project), "--scheduler", "serial", "--samples", "500",
                 "--out", str(out), "--json"])
    assert code == 1  # REQ-L-002 is met with P = 0.894 < 0.95
    data = json.loads(capsys.readouterr().out)
    assert data == json.loads((out / "robustness.json").read_text())
    assert data["plan"]["evaluations"] == 500 and data["summary"]["missed"] == 1
    csv_lines = (out / "robustness.csv").read_text().splitlines()
    assert csv_lines[0].startswith("id,name,level,nominal_status") and len(csv_lines) == 4
    rows = {r["id"]: r for r in csv.DictReader(csv_lines)}
    assert rows["REQ-L-001"]["criterion"] == _row(data, "REQ-L-001")["criterion"] != ""
    assert rows["REQ-L-000"]["own_p_pass"] == "" and _row(data, "REQ-L-000")["own_criterion"] is None  # none of its own
    html = (out / "robustness.html").read_text()
    assert "histograms/REQ-L-001.png" in html and "P(PASS)" in html
    assert (out / "histograms" / "REQ-L-001.png").read_bytes().startswith(b"\x89PNG")


def test_the_command_says_when_too_few_samples_can_show_a_target(linear_project: Path, tmp_path: Path,
                                                               capsys: pytest.CaptureFixture) -> None:
    code = main(["robust", "--project", str(linear_project), "--scheduler", "serial", "--samples", "50",
                 "--out", str(tmp_path / "out")])
    assert code == 1
    out = capsys.readouterr().out
    assert "target: REQ-L-002" in out and "even all 50 samples passing could not show it: that takes at least 73" in out
    data = json.loads((tmp_path / "out" / "robustness.json").read_text())
    assert _row(data, "REQ-L-002")["samples_needed"] == 73 and _row(data, "REQ-L-000")["samples_needed"] is None


def test_a_sobol_plan_without_salib_says_how_to_install_it(linear_project: Path, tmp_path: Path,
                                                         monkeypatch: pytest.MonkeyPatch,
                                                         capsys: pytest.CaptureFixture) -> None:
    monkeypatch.setitem(sys.modules, "SALib.sample.sobol", None)  # import raises ImportError
    code = main(["robust", "--project", str(linear_project), "--scheduler", "serial", "--plan", "sobol",
                 "--samples", "64", "--out", str(tmp_path / "out")])
    assert code == 2
    assert capsys.readouterr().err == ("error: a sobol plan needs SALib, which the robust extra installs: "
                                       "pip install 'mrdamper[robust]' (in a checkout: pip install -e '.[robust]')\n")


def test_the_command_exits_0_when_every_target_is_met(linear_project: Path, tmp_path: Path,
                                                      capsys: pytest.CaptureFixture) -> None:
    text = (linear_project / "robustness" / "default.yaml").read_text().replace("REQ-L-002: 0.95", "REQ-L-002: 0.85")
    (linear_project / "robustness" / "default.yaml").write_text(text)
    code = main(["robust", "--project", str(linear_project), "--scheduler", "serial", "--samples", "2000",
                 "--out", str(tmp_path / "out")])
    assert code == 0
    assert "2000 samples (monte-carlo, seed 11)" in capsys.readouterr().out


def test_a_sobol_plan_reports_sobol_indices(linear_project: Path) -> None:
    data = summary.build(run_study(linear_project, samples=1024, method="sobol", scheduler="serial"))
    assert robust_command._plan_words(data["plan"]) == "1024 evaluations, 512 counted samples (sobol, seed 11)"
    line = _row(data, "REQ-L-001")
    assert data["plan"]["evaluations"] == 1024 and data["plan"]["independent"] == 512
    indices = {i["input"]: i for i in line["sensitivity"]["indices"]}
    assert line["sensitivity"]["on"] == "margin"  # every margin is finite
    assert indices["Part.x"]["ST"] == pytest.approx(1.0, abs=0.1)  # the force depends on x alone
    assert indices["Part.k"]["ST"] == pytest.approx(0.0, abs=0.05)
    driver = line["sensitivity"]["driver"]  # its interval lies above 0
    assert driver == line["sensitivity"]["strongest"] and driver["input"] == "Part.x" and driver["low"] > 0.5
    assert line["sensitivity"]["level"] is None and "95 % bootstrap interval" in line["sensitivity"]["rule"]


def test_a_batch_function_that_fails_is_reported_and_its_samples_run_one_by_one(
        linear_project: Path, tmp_path: Path, capsys: pytest.CaptureFixture) -> None:
    copy = shutil.copytree(linear_project, tmp_path / "broken")  # another folder: its own model module
    model = copy / "model" / "__init__.py"
    text = model.read_text().replace("function=_weight, equation", "function=_weight, batch_function=_broken, equation")
    model.write_text(text + '\n\ndef _broken(calls):\n    raise KeyError("a bug in the batch function")\n')
    out = tmp_path / "robust"
    main(["robust", "--project", str(copy), "--scheduler", "serial", "--samples", "300", "--out", str(out), "--json"])
    captured = capsys.readouterr()
    assert "warning: the batch function of PAR-WEIGHT failed" in captured.err  # with --json too
    data = json.loads(captured.out)
    assert data["batch_fallbacks"] == [{"node": "PAR-WEIGHT", "sample": 0,
                                        "reason": "KeyError: 'a bug in the batch function'"}]
    assert "Batch functions that failed" in (out / "robustness.html").read_text()
    broken = run_study(copy, samples=300, scheduler="serial")
    reference = run_study(linear_project, samples=300, scheduler="serial")
    assert set(broken.fallbacks) == {"PAR-WEIGHT"} and not reference.fallbacks
    for name in ("statuses", "values", "margins"):
        assert np.array_equal(getattr(reference, name), getattr(broken, name), equal_nan=True), name
    main(["robust", "--project", str(copy), "--scheduler", "serial", "--samples", "300", "--out", str(out)])
    warning = "warning: the batch function of PAR-WEIGHT failed on samples that succeed alone (first in the batch"
    assert warning in capsys.readouterr().err


def test_an_out_folder_of_other_files_is_refused_before_the_study(linear_project: Path, tmp_path: Path,
                                                                  capsys: pytest.CaptureFixture) -> None:
    out = tmp_path / "results"
    out.mkdir()
    (out / "my_notes.txt").write_text("keep")
    code = main(["robust", "--project", str(linear_project), "--scheduler", "serial", "--out", str(out)])
    assert code == 2
    assert "holds other files and no robustness.json of an earlier report" in capsys.readouterr().err
    assert [p.name for p in out.iterdir()] == ["my_notes.txt"]
    assert sorted(p.name for p in tmp_path.iterdir()) == ["linear", "results"]  # no staging folder
    assert main(["robust", "--project", str(linear_project), "--scheduler", "serial", "--samples", "50",
                 "--out", str(tmp_path / "fresh")]) == 1
    # what it writes: the study's files beside the report set `mrdamper verify` writes for the same design
    main(["verify", "--project", str(linear_project), "--out", str(tmp_path / "verified")])
    verified = {p.relative_to(tmp_path / "verified") for p in (tmp_path / "verified").rglob("*") if p.is_file()}
    fresh = {p.relative_to(tmp_path / "fresh") for p in (tmp_path / "fresh").rglob("*") if p.is_file()}
    assert {p.parts[0] for p in fresh - verified} == {"robustness.json", "robustness.csv", "robustness.html",
                                                      "histograms"}
    assert verified <= fresh and {p.parts[0] for p in fresh} <= robust_report.REPORT_FOLDER.names
    study_link = ('<p>The <a href="robustness.html">robustness study</a> of this design: the probability that each '
                  "requirement holds under its tolerances.</p>")
    nav_link = '<a href="../robustness.html">Robustness</a>'
    for name in verified:  # the same bytes, but for the links to the study in the matrix and the site's navigation
        written, alone = (tmp_path / "fresh" / name).read_bytes(), (tmp_path / "verified" / name).read_bytes()
        if name == Path("traceability.html"):
            assert study_link.encode() + b"\n" in written
            written = written.replace(study_link.encode() + b"\n", b"")
        elif name.parts[0] == "site" and name.suffix == ".html":
            assert written.count(nav_link.encode()) == 1, name
            written = written.replace(nav_link.encode(), b"")
        assert written == alone, name
    page = (tmp_path / "fresh" / "robustness.html").read_text()
    assert 'href="traceability.html"' in page
    linked = re.findall(r'href="traceability.html#([^"]+)"', page)
    matrix = (tmp_path / "fresh" / "traceability.html").read_text()
    assert linked and sorted(linked) == sorted(re.findall(r'<tr id="([^"]+)"', matrix))  # one per requirement


def test_a_value_the_study_does_not_move_is_one_visible_bar_beside_distant_thresholds() -> None:
    constant = estimators.histogram(np.full(16, 3306.1))
    left, heights, widths, label = histogram_bars(constant, [3000.0, 4500.0, 3306.1])
    assert heights == [16] and widths == [pytest.approx(15.0)] and left == [pytest.approx(3306.1 - 7.5)]
    assert label == "16 samples in [3306.1, 3306.1]"
    spread = estimators.histogram(np.linspace(3100.0, 3400.0, 50))
    left, heights, widths, label = histogram_bars(spread, [3000.0, 4500.0])
    assert len(heights) == 30 and sum(heights) == 50 and label is None


def test_samples_whose_value_is_infinite_are_counted_in_the_quantiles_and_said(linear_project: Path,
                                                                               tmp_path: Path) -> None:
    model = linear_project / "model" / "__init__.py"
    text = model.read_text()
    model.write_text("import math\n" + text.replace('return {"force": 3.0 * x + 5.0}',
                                                    'return {"force": math.inf if x > 11.0 else 3.0 * x + 5.0}'))
    result = run_study(linear_project, scheduler="serial")
    data = summary.build(result)
    line = _row(data, "REQ-L-001")
    drawn = result.inputs[result.design.independent, result.study.paths.index("Part.x")]
    above = int(np.sum(drawn > 11.0))
    assert 0.1 * line["samples"] < above == line["fails"]  # x > 11 mm: F = inf > 38 N, and 3 x + 5 <= 38 N
    assert line["infinite_values"] == {"negative": 0, "positive": above}
    assert line["value_quantiles"]["p95"] == math.inf and line["margin_quantiles"]["p05"] == -math.inf
    forces = np.where(drawn > 11.0, math.inf, 3.0 * drawn + 5.0)
    assert line["value_quantiles"]["p50"] == pytest.approx(float(np.quantile(3.0 * drawn + 5.0, 0.5)), abs=0.5)
    assert line["value_quantiles"]["p05"] == pytest.approx(float(np.quantile(np.sort(forces)[:-above], 0.05 * (
        line["samples"] - 1) / (line["samples"] - above - 1))), rel=1e-12)
    robust_report.write_report(data, tmp_path / "out")
    written = _row(json.loads((tmp_path / "out" / "robustness.json").read_text()), "REQ-L-001")
    assert written["value_quantiles"]["p95"] is None and written["infinite_values"]["positive"] == above
    assert f"{above} at +inf" in (tmp_path / "out" / "robustness.html").read_text()


def test_a_parent_that_fails_through_a_child_shows_its_own_criterion(linear_project: Path,
                                                                      capsys: pytest.CaptureFixture) -> None:
    path = linear_project / "requirements" / "reqs.yaml"
    path.write_text(path.read_text().replace("    satisfied_by: [Part]\n  - id: REQ-L-001",
                                             "    satisfied_by: [Part]\n    verified_by: [PAR-LINE]\n"
                                             "    criterion: \"PAR-LINE.force <= 1000 N\"\n  - id: REQ-L-001", 1))
    main(["robust", "--project", str(linear_project), "--scheduler", "serial", "--samples", "200",
          "--out", str(linear_project.parent / "out")])
    rows = {line.split()[0]: line for line in capsys.readouterr().out.splitlines() if line.startswith("REQ-L-")}
    data = json.loads((linear_project.parent / "out" / "robustness.json").read_text())
    parent = next(r for r in data["requirements"] if r["id"] == "REQ-L-000")
    assert parent["own_criterion"]["passes"] == 200 > parent["passes"]  # its children fail some samples
    assert rows["REQ-L-000"].endswith("; own criterion alone P 1.0000")
    assert "own criterion" not in rows["REQ-L-001"]  # a leaf's own criterion is its verdict
