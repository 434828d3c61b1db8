"""The report set is written as a set: a run that fails or is killed half way leaves the previous
reports as they were (never a mix), and the files get the permissions of the user's umask."""

from __future__ import annotations

import os
import signal
import subprocess
import sys
from pathlib import Path

import pytest

from mrdamper import atomic
from mrdamper.cli import main
from mrdamper.export import report_set

THRESHOLD = '"PAR-SAG.deflection <= 5 cm"'


def _snapshot(folder: Path) -> dict[str, bytes]:
    return {str(p.relative_to(folder)): p.read_bytes() for p in sorted(folder.rglob("*")) if p.is_file()}


def _first_reports(springmass: Path, out: Path) -> dict[str, bytes]:
    assert main(["verify", "--project", str(springmass), "--out", str(out)]) == 1  # the fixture fails one
    before = _snapshot(out)
    assert "traceability.json" in before and "junit.xml" in before
    # the next run writes other reports: a mix of old and new files would show
    reqs = next((springmass / "requirements").glob("*.yaml"))
    reqs.write_text(reqs.read_text().replace(THRESHOLD, '"PAR-SAG.deflection <= 6 cm"'))
    return before


def test_a_run_that_fails_half_way_leaves_the_previous_reports(springmass: Path, tmp_path: Path, monkeypatch,
                                                               capsys):
    out = tmp_path / "out"
    before = _first_reports(springmass, out)

    def broken(data: dict) -> str:
        raise RuntimeError("the junit renderer failed")

    monkeypatch.setattr(report_set, "render_junit", broken)  # after the json, md, csv, diagrams and html
    assert main(["verify", "--project", str(springmass), "--out", str(out)]) == 2
    assert "the junit renderer failed" in capsys.readouterr().err
    assert _snapshot(out) == before
    assert sorted(p.name for p in tmp_path.iterdir() if p.name.startswith(".out.")) == []  # no staging left


def test_a_run_killed_half_way_leaves_the_previous_reports(springmass: Path, tmp_path: Path):
    out = tmp_path / "out"
    before = _first_reports(springmass, out)
    script = (
        "import os, signal, sys\n"
        "from mrdamper.export import report_set\n"
        "report_set.render_junit = lambda data: os.kill(os.getpid(), signal.SIGKILL)\n"
        "from mrdamper.cli import main\n"
        f"sys.exit(main(['verify', '--project', {str(springmass)!r}, '--out', {str(out)!r}]))\n"
    )
    killed = subprocess.run([sys.executable, "-c", script], capture_output=True, timeout=300, check=False)
    assert killed.returncode == -signal.SIGKILL, killed.stderr.decode()[-2000:]
    assert _snapshot(out) == before
    staging = [p for p in tmp_path.iterdir() if p.name.startswith(".out.") and p.name.endswith(".new")]
    assert len(staging) == 1  # the kill came half way: the new set was begun beside the old one
    written = _snapshot(staging[0])
    assert "traceability.json" in written and "junit.xml" not in written
    assert written["traceability.json"] != before["traceability.json"]


@pytest.mark.skipif(os.name != "posix", reason="file modes are POSIX")
def test_the_reports_get_the_permissions_of_the_umask(springmass: Path, tmp_path: Path):
    out = tmp_path / "out"
    main(["verify", "--project", str(springmass), "--out", str(out)])
    files = [p for p in out.rglob("*") if p.is_file()]
    folders = [out, *(p for p in out.rglob("*") if p.is_dir())]
    assert files and {p.stat().st_mode & 0o777 for p in files} == {atomic.FILE_MODE}
    assert {p.stat().st_mode & 0o777 for p in folders} == {atomic.FOLDER_MODE}
