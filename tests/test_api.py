"""The Python API for notebooks: ``mrdamper.verify(project, variant=...)`` and what it returns."""

from __future__ import annotations

import json
import subprocess
import sys
from html.parser import HTMLParser
from pathlib import Path

import pytest

import mrdamper
from mrdamper.cli import main
from mrdamper.errors import MrdamperError


def test_importing_mrdamper_imports_no_solver_numpy_or_model():
    probe = ("import sys, mrdamper; print(sorted(m for m in sys.modules if m.split('.')[0] in "
             "('numpy', 'scipy', 'numba', 'networkx', 'pydantic') "
             "or m.startswith(('mrdamper.solvers', 'mrdamper.api'))))")
    done = subprocess.run([sys.executable, "-c", probe], capture_output=True, text=True, check=True)
    assert done.stdout.strip() == "[]"


def test_verify_returns_the_verdicts_of_the_project_and_variant(springmass: Path):
    run = mrdamper.verify(springmass)
    assert isinstance(run, mrdamper.Verification)
    assert (run.project, run.variant, run.passed) == ("spring-mass test system", "stiff", False)
    assert run.summary == {"total": 4, "pass": 1, "fail": 1, "error": 2, "not_verified": 0}
    assert [v.id for v in run] == ["REQ-T-000", "REQ-T-001", "REQ-T-002", "REQ-T-003"] and len(run) == 4
    assert run["REQ-T-001"].status.value == "PASS" and run["REQ-T-001"].unit == "Hz"
    soft = mrdamper.verify(str(springmass), variant="soft")
    assert soft.variant == "soft" and soft["REQ-T-001"].value == pytest.approx(run["REQ-T-001"].value / 2)
    with pytest.raises(KeyError, match="no requirement 'REQ-T-999'"):
        run["REQ-T-999"]


def test_the_verify_package_stays_importable_beside_the_function():
    import mrdamper.verify.run as run_module

    assert callable(mrdamper.verify) and mrdamper.verify.run is run_module
    assert mrdamper.verify.run.verify is run_module.verify


def test_bad_input_raises_the_error_the_cli_would_print(springmass: Path):
    with pytest.raises(MrdamperError, match="unknown variant 'wobbly'"):
        mrdamper.verify(springmass, variant="wobbly")


def test_to_dict_is_what_verify_json_prints(springmass: Path, tmp_path: Path, capsys):
    main(["verify", "--project", str(springmass), "--out", str(tmp_path / "out"), "--json"])
    printed = json.loads(capsys.readouterr().out)
    data = mrdamper.verify(springmass).to_dict()
    assert data == printed


def test_to_frame_has_a_row_per_requirement_indexed_by_id(springmass: Path):
    pytest.importorskip("pandas")
    frame = mrdamper.verify(springmass).to_frame()
    assert list(frame.index) == ["REQ-T-000", "REQ-T-001", "REQ-T-002", "REQ-T-003"]
    assert {"name", "status", "value", "unit", "accepted", "margin", "relative_margin"} <= set(frame.columns)
    assert frame.loc["REQ-T-002", "status"] == "FAIL" and frame.loc["REQ-T-002", "accepted"] == "<= 5 cm"
    assert frame.loc["REQ-T-002", "margin"] == pytest.approx(-1.13125)


def test_to_frame_without_pandas_says_how_to_get_it(springmass: Path, monkeypatch):
    run = mrdamper.verify(springmass)
    monkeypatch.setitem(sys.modules, "pandas", None)  # import pandas now raises ImportError
    with pytest.raises(ImportError, match="needs pandas, which mrdamper does not install: pip install pandas"):
        run.to_frame()


class _Rows(HTMLParser):
    def __init__(self) -> None:
        super().__init__()
        self.codes: list[str] = []
        self.open: list[str] = []
        self._in_code = False

    def handle_starttag(self, tag, attrs):
        self.open.append(tag)
        self._in_code = tag == "code"

    def handle_endtag(self, tag):
        assert self.open.pop() == tag
        self._in_code = False

    def handle_data(self, data):
        if self._in_code:
            self.codes.append(data)


def test_jupyter_shows_the_tree_with_coloured_verdicts(springmass: Path):
    html = mrdamper.verify(springmass)._repr_html_()
    rows = _Rows()
    rows.feed(html)
    assert rows.open == []
    assert rows.codes[0::2] == ["REQ-T-000", "REQ-T-001", "REQ-T-002", "REQ-T-003"]
    assert "background:#c62828" in html and "background:#2e7d32" in html  # FAIL red, PASS green
    assert "+0.513168 Hz (+34.2 %)" in html and "4 requirements, 1 pass, 1 fail, 2 error" in html


def test_the_repr_reads_as_the_terminal_tree(springmass: Path):
    lines = repr(mrdamper.verify(springmass)).splitlines()
    assert lines[0] == ("<Verification spring-mass test system (stiff): 4 requirements, 1 pass, 1 fail, 2 error, "
                        "0 not verified>")
    assert lines[1].startswith("ERROR        REQ-T-000") and lines[2].startswith("PASS           REQ-T-001")
    assert "\033[" not in "\n".join(lines)


def test_write_reports_writes_the_report_set_and_the_site(springmass: Path, tmp_path: Path):
    reports = mrdamper.verify(springmass).write_reports(tmp_path / "out")
    assert "site/index.html" in reports.files and (tmp_path / "out" / "junit.xml").is_file()
