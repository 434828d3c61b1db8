"""What a requirement's sensitivity is computed on, and which message is the study's first error."""

from __future__ import annotations

import csv
from pathlib import Path

import numpy as np

from mrdamper.export import robust_report
from mrdamper.robust import summary
from mrdamper.robust.study import run_study

X_AND_K = """
    study: default
    plan: {method: monte-carlo, samples: 300, seed: 11, batch: 300}
    inputs:
      Part.x: {distribution: normal, sigma: 1 mm, source: test}
      Part.k: {distribution: normal, relative_sigma: 10 %, source: test}
"""


def _edit(path: Path, old: str, new: str) -> None:
    text = path.read_text()
    assert old in text, old
    path.write_text(text.replace(old, new, 1))


def _row(data: dict, rid: str) -> dict:
    return next(r for r in data["requirements"] if r["id"] == rid)


def test_a_parent_failing_through_its_child_is_driven_by_what_drives_the_child(linear_project: Path,
                                                                               write_study) -> None:
    # REQ-L-000's own criterion (weight <= 1000 N) always holds and moves with k alone, while its
    # child REQ-L-001 (force <= 38 N) fails with large x: its failures are x's, so is its driver
    reqs = linear_project / "requirements" / "reqs.yaml"
    _edit(reqs, "    satisfied_by: [Part]\n  - id: REQ-L-001",
          "    satisfied_by: [Part]\n    verified_by: [PAR-WEIGHT]\n    criterion: \"PAR-WEIGHT.weight <= 1000 N\"\n"
          "  - id: REQ-L-001")
    _edit(reqs, '"PAR-WEIGHT.weight >= 7 N"', '"PAR-WEIGHT.weight >= 1 N"')
    write_study(linear_project, X_AND_K)
    data = summary.build(run_study(linear_project, scheduler="serial"))
    parent, child = _row(data, "REQ-L-000"), _row(data, "REQ-L-001")
    assert parent["own_criterion"]["p_pass"] == 1.0 and 0.5 < parent["p_pass"] == child["p_pass"] < 1.0
    assert parent["sensitivity"]["on"] == "pass" and parent["sensitivity"]["driver"]["input"] == "Part.x"
    assert child["sensitivity"]["on"] == "margin" and child["sensitivity"]["driver"]["input"] == "Part.x"
    row = next(csv.DictReader(robust_report.render_csv(data).splitlines()))  # the CSV's first row: REQ-L-000
    assert row["id"] == "REQ-L-000" and row["criterion"] == "PAR-WEIGHT.weight <= 1000 N"
    own = [float(row[k]) for k in ("own_p_pass", "own_p_low", "own_p_high")]
    assert own == [1.0, *parent["own_criterion"]["interval"]]


def test_an_infinite_margin_keeps_a_rank_sensitivity_on_the_margin(linear_project: Path, write_study) -> None:
    # force = +inf for x > 12.5 mm (a response that never settles): ranks put it last, so the
    # margin's rank correlation with x stays -1, where the pass indicator's would be weaker
    model = linear_project / "model" / "__init__.py"
    _edit(model, 'return {"force": 3.0 * x + 5.0}', 'return {"force": float("inf") if x > 12.5 else 3.0 * x + 5.0}')
    write_study(linear_project, X_AND_K.replace("monte-carlo", "latin-hypercube").replace("300", "400"))
    result = run_study(linear_project, scheduler="serial")
    line = _row(summary.build(result), "REQ-L-001")
    assert line["infinite_values"]["positive"] > 0
    assert line["sensitivity"]["on"] == "margin"
    rho = {i["input"]: i["rho"] for i in line["sensitivity"]["indices"]}
    assert rho["Part.x"] < -0.999 and abs(rho["Part.k"]) < 0.2  # +inf ties share their ranks


def test_the_first_error_is_an_error_not_an_earlier_not_verified(linear_project: Path, write_erring_study) -> None:
    # REQ-L-002 loses its verification case (NOT-VERIFIED from sample 0); REQ-L-001's solver raises
    # for a negative delay, from a later sample on
    _edit(linear_project / "requirements" / "reqs.yaml", "    verified_by: [PAR-WEIGHT]\n", "")
    write_erring_study(linear_project, 40, 1, 40)
    result = run_study(linear_project, scheduler="serial")
    first = int(np.argmax(result.inputs[:, 1] < 0.0))
    assert first > 0 and "REQ-L-002" not in result.errors
    data = summary.build(result)
    assert _row(data, "REQ-L-002")["not_verified"] == 40
    found = data["summary"]["first_error"]
    assert (found["sample"], found["requirement"]) == (first, "REQ-L-001") and "ValueError" in found["text"]


def test_a_margin_infinite_in_every_sample_says_so_and_warns_nothing(linear_project: Path, write_study) -> None:
    import warnings  # noqa: PLC0415

    model = linear_project / "model" / "__init__.py"
    _edit(model, 'return {"force": 3.0 * x + 5.0}', 'return {"force": float("inf")}')  # never settles, say
    write_study(linear_project, X_AND_K.replace("300", "20"))
    with warnings.catch_warnings():
        warnings.simplefilter("error", RuntimeWarning)  # numpy's inf - inf warning used to reach the terminal
        line = _row(summary.build(run_study(linear_project, scheduler="serial")), "REQ-L-001")
    assert line["sensitivity"]["strongest"] is None
    assert line["sensitivity"]["why"] == "the margin is -inf in every sample"
    assert robust_report.describe_driver(line["sensitivity"]) == "none (the margin is -inf in every sample)"
