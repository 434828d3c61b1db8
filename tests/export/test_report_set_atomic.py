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


def test_a_folder_of_other_files_is_refused_before_the_run(springmass: Path, tmp_path: Path, capsys):
    out = tmp_path / "build"
    (out / "verify").mkdir(parents=True)
    (out / "notes.txt").write_text("mine")
    assert main(["verify", "--project", str(springmass), "--out", str(out)]) == 2
    err = capsys.readouterr().err
    assert err == (f"error: {out}: holds other files and no traceability.json of an earlier report; the reports "
                   "replace their folder whole, which would delete them: give a new or empty folder\n")
    assert (out / "notes.txt").read_text() == "mine" and (out / "verify").is_dir()


def test_a_file_and_the_working_folder_are_refused(springmass: Path, tmp_path: Path, monkeypatch, capsys):
    (tmp_path / "a.txt").write_text("precious")
    assert main(["verify", "--project", str(springmass), "--out", str(tmp_path / "a.txt")]) == 2
    assert "exists and is not a folder" in capsys.readouterr().err
    monkeypatch.chdir(tmp_path)
    for out in (".", str(tmp_path.parent)):
        assert main(["verify", "--project", str(springmass), "--out", out]) == 2
        assert "is the working folder or holds it" in capsys.readouterr().err
    assert (tmp_path / "a.txt").read_text() == "precious"


def test_an_empty_folder_and_an_earlier_report_are_replaced_but_not_one_with_foreign_files(springmass: Path,
                                                                                          tmp_path: Path, capsys):
    out = tmp_path / "out"
    out.mkdir()
    assert main(["verify", "--project", str(springmass), "--out", str(out)]) == 1
    assert {p.name for p in out.iterdir()} <= report_set.REPORT_FOLDER.names  # the kind names all it writes
    assert main(["verify", "--project", str(springmass), "--out", str(out)]) == 1  # an earlier report: replaced
    (out / ".DS_Store").write_text("a file browser's")  # an earlier report still
    assert main(["verify", "--project", str(springmass), "--out", str(out)]) == 1
    (out / "my_notes.txt").write_text("mine")
    assert main(["verify", "--project", str(springmass), "--out", str(out)]) == 2
    assert f"error: {out}: holds my_notes.txt, which these reports never write;" in capsys.readouterr().err
    assert (out / "my_notes.txt").read_text() == "mine" and (out / "traceability.json").is_file()


def test_a_path_under_a_file_and_a_symbolic_link_are_refused_before_the_run(springmass: Path, tmp_path: Path,
                                                                             capsys):
    (tmp_path / "notes.txt").write_text("mine")
    assert main(["verify", "--project", str(springmass), "--out", str(tmp_path / "notes.txt" / "x")]) == 2
    assert f"cannot be made: {tmp_path / 'notes.txt'} is not a folder" in capsys.readouterr().err
    (tmp_path / "real").mkdir()
    (tmp_path / "link").symlink_to(tmp_path / "real")
    assert main(["verify", "--project", str(springmass), "--out", str(tmp_path / "link")]) == 2
    assert "is a symbolic link" in capsys.readouterr().err
    (tmp_path / "loop").symlink_to(tmp_path / "loop")
    assert main(["verify", "--project", str(springmass), "--out", str(tmp_path / "loop")]) == 2
    assert "cannot be resolved" in capsys.readouterr().err


def test_atomic_folder_checks_its_target_when_given_a_kind(tmp_path: Path):
    (tmp_path / "out").mkdir()
    (tmp_path / "out" / "other.txt").write_text("x")
    kind = atomic.ReportFolder("report.json", frozenset({"report.json"}))
    with pytest.raises(atomic.OutputError, match="holds other files and no report.json"), \
            atomic.atomic_folder(tmp_path / "out", kind):
        pass
    assert (tmp_path / "out" / "other.txt").read_text() == "x"
    assert [p.name for p in tmp_path.iterdir()] == ["out"]  # no staging folder was made


@pytest.mark.skipif(os.name != "posix", reason="POSIX signals")
@pytest.mark.parametrize(("sent", "code", "word"), [(signal.SIGTERM, 143, "terminated"),
                                                    (signal.SIGINT, 130, "interrupted")])
@pytest.mark.parametrize("entry", ["main", "run"])
def test_a_signal_half_way_leaves_the_previous_reports_and_no_staging(springmass: Path, tmp_path: Path,
                                                                      sent: int, code: int, word: str, entry: str):
    out = tmp_path / "out"
    before = _first_reports(springmass, out)
    words = ["verify", "--project", str(springmass), "--out", str(out)]
    call = f"sys.exit(main({words!r}))" if entry == "main" else f"sys.argv = ['mrdamper', *{words!r}]; run()"
    script = (
        "import os, signal, sys, time\n"
        "from mrdamper.export import report_set\n"
        f"report_set.render_junit = lambda data: (os.kill(os.getpid(), {int(sent)}), time.sleep(5), '')[2]\n"
        "from mrdamper.cli import main, run\n"
        f"{call}\n"
    )
    stopped = subprocess.run([sys.executable, "-c", script], capture_output=True, timeout=300, check=False)
    # main returns the shell's code; the console script (run) then ends by the signal itself
    assert stopped.returncode == (code if entry == "main" else -sent), stopped.stderr.decode()[-2000:]
    assert stopped.stderr.decode().endswith(f"error: {word}; nothing was left half-written\n")
    assert _snapshot(out) == before
    assert sorted(p.name for p in tmp_path.iterdir() if p.name.startswith(".out.")) == []


KIND = atomic.ReportFolder("report.json", frozenset({"report.json"}))


def _old_report(tmp_path: Path) -> Path:
    """A report folder of :data:`KIND` holding the old report."""
    out = tmp_path / "out"
    out.mkdir()
    (out / "report.json").write_text("old")
    return out


def _signals_after_the_first_rename(*sent: int):  # noqa: ANN202 - (os.replace stand-in, its renames)
    """An os.replace that sends ``sent`` once the old folder is aside and the new one not yet in place."""
    real, renames = os.replace, []

    def replace(source, destination) -> None:  # noqa: ANN001
        real(source, destination)
        renames.append(destination)
        if len(renames) == 1:
            for signum in sent:
                os.kill(os.getpid(), signum)

    return replace, renames


@pytest.mark.skipif(os.name != "posix", reason="POSIX signals")
@pytest.mark.parametrize("sent", [signal.SIGINT, signal.SIGTERM])
def test_a_signal_between_the_two_renames_waits_for_the_swap_to_end(tmp_path: Path, monkeypatch, sent: int):
    import threading  # noqa: PLC0415

    out, real = _old_report(tmp_path), os.replace
    replace, renames = _signals_after_the_first_rename(sent)

    class Stop(BaseException):
        pass

    def stop(signum, frame):  # noqa: ANN001, ANN202
        raise Stop

    previous = signal.signal(sent, stop)
    idle = threading.Event()
    other = threading.Thread(target=idle.wait, daemon=True)  # a process with other threads, as a real run
    other.start()
    monkeypatch.setattr(os, "replace", replace)
    try:
        with pytest.raises(Stop), atomic.atomic_folder(out, KIND) as staging:
            (staging / "report.json").write_text("new")
    finally:
        monkeypatch.setattr(os, "replace", real)
        signal.signal(sent, previous)
        idle.set()
    assert len(renames) == 2  # the swap ran to its end; the signal came after it
    assert (out / "report.json").read_text() == "new"
    assert [p.name for p in tmp_path.iterdir()] == ["out"]  # no old folder or staging left beside it


def _raising(signum, frame):  # noqa: ANN001, ANN202
    raise RuntimeError(signal.Signals(signum).name)


@pytest.mark.skipif(os.name != "posix", reason="POSIX signals")
@pytest.mark.parametrize(("handlers", "expected"), [
    ({signal.SIGINT: _raising, signal.SIGTERM: _raising}, "SIGTERM"),  # the stronger of the two
    ({signal.SIGINT: _raising, signal.SIGTERM: signal.SIG_IGN}, "SIGINT"),  # an ignored one loses nothing
])
def test_of_two_signals_during_the_swap_the_one_that_acts_is_raised_again(tmp_path: Path, monkeypatch,
                                                                           handlers: dict, expected: str):
    out, real = _old_report(tmp_path), os.replace
    replace, _ = _signals_after_the_first_rename(signal.SIGINT, signal.SIGTERM)
    previous = {sent: signal.signal(sent, handler) for sent, handler in handlers.items()}
    monkeypatch.setattr(os, "replace", replace)
    try:
        with pytest.raises(RuntimeError, match=expected), atomic.atomic_folder(out, KIND) as staging:
            (staging / "report.json").write_text("new")
        back = {sent: signal.getsignal(sent) for sent in handlers}
    finally:
        monkeypatch.setattr(os, "replace", real)
        for sent, handler in previous.items():
            signal.signal(sent, handler)
    assert (out / "report.json").read_text() == "new"
    assert back == handlers  # every handler back in place


@pytest.mark.skipif(os.name != "posix", reason="POSIX signals")
def test_a_signal_during_a_swap_that_fails_is_raised_with_the_old_reports_back(tmp_path: Path, monkeypatch):
    import errno  # noqa: PLC0415

    out, real = _old_report(tmp_path), os.replace
    signalling, _ = _signals_after_the_first_rename(signal.SIGINT)
    calls = []

    def replace(source, destination) -> None:  # noqa: ANN001
        calls.append(destination)
        if len(calls) == 2:  # the new folder into place
            raise OSError(errno.EIO, "Input/output error")
        if len(calls) == 1:
            signalling(source, destination)
        else:
            real(source, destination)

    previous = signal.signal(signal.SIGINT, _raising)
    monkeypatch.setattr(os, "replace", replace)
    try:
        with pytest.raises(RuntimeError, match="SIGINT"), atomic.atomic_folder(out, KIND) as staging:
            (staging / "report.json").write_text("new")
    finally:
        monkeypatch.setattr(os, "replace", real)
        signal.signal(signal.SIGINT, previous)
    assert (out / "report.json").read_text() == "old"  # put back
    assert [p.name for p in tmp_path.iterdir()] == ["out"]


def test_set_handler_tries_again_when_a_pending_signals_handler_raises(monkeypatch):
    real, attempts = signal.signal, []

    def pending_first(sent, handler):  # noqa: ANN001, ANN202 - CPython runs pending handlers first
        attempts.append(handler)
        if len(attempts) == 1:
            raise KeyboardInterrupt  # the pending signal's handler raised; nothing was changed
        return real(sent, handler)

    previous = signal.getsignal(signal.SIGINT)
    monkeypatch.setattr(signal, "signal", pending_first)
    try:
        raised = atomic.set_handler(signal.SIGINT, _raising)
        assert signal.getsignal(signal.SIGINT) is _raising and isinstance(raised, KeyboardInterrupt)
    finally:
        real(signal.SIGINT, previous)
    assert len(attempts) == 2


def test_a_folder_that_cannot_be_moved_aside_is_an_error_that_leaves_nothing_beside_it(tmp_path: Path,
                                                                                       monkeypatch):
    import errno  # noqa: PLC0415

    out = _old_report(tmp_path)

    def busy(source, destination) -> None:  # noqa: ANN001
        raise OSError(errno.EBUSY, "Device or resource busy")

    with pytest.raises(atomic.OutputError, match="cannot be moved aside for the new reports: Device or resource busy"):
        with atomic.atomic_folder(out, KIND) as staging:
            (staging / "report.json").write_text("new")
            monkeypatch.setattr(os, "replace", busy)
    monkeypatch.undo()
    assert (out / "report.json").read_text() == "old"
    assert [p.name for p in tmp_path.iterdir()] == ["out"]  # no staging and no empty .old folder


def test_set_handler_gives_up_on_an_error_of_signal_signal_itself():
    with pytest.raises((OSError, ValueError)):  # SIGKILL cannot be caught: every try fails alike
        atomic.set_handler(signal.SIGKILL, signal.SIG_IGN)


@pytest.mark.parametrize("window", ["cli", "executors"])
def test_a_signal_pending_as_a_window_opens_leaves_the_previous_handler(monkeypatch, window: str):
    from mrdamper import cli  # noqa: PLC0415
    from mrdamper.robust import executors  # noqa: PLC0415

    sent = signal.SIGTERM if window == "cli" else signal.SIGINT
    opening = cli._sigterm_raises if window == "cli" else executors._start_up_shielded
    real, calls = signal.signal, []

    def pending_first(signum, handler):  # noqa: ANN001, ANN202 - CPython runs a pending handler first
        calls.append(handler)
        if len(calls) == 1:
            raise KeyboardInterrupt  # that handler raised: nothing was changed
        return real(signum, handler)

    previous = signal.getsignal(sent)
    monkeypatch.setattr(signal, "signal", pending_first)
    with pytest.raises(KeyboardInterrupt), opening():
        pass
    monkeypatch.undo()
    assert signal.getsignal(sent) is previous
    assert len(calls) == 3  # the window's handler taken on the second try, then the previous put back


def test_several_texts_are_written_all_or_none(tmp_path: Path):
    first, blocked = tmp_path / "a.yaml", tmp_path / "file" / "b.yaml"
    (tmp_path / "file").write_text("not a folder")
    first.write_text("old")
    with pytest.raises(OSError):
        atomic.write_texts({first: "new", blocked: "new"})
    assert first.read_text() == "old" and sorted(p.name for p in tmp_path.iterdir()) == ["a.yaml", "file"]
    assert atomic.write_texts({first: "new", tmp_path / "c.yaml": "c"}) == [first, tmp_path / "c.yaml"]
    assert first.read_text() == "new" and (tmp_path / "c.yaml").read_text() == "c"
