"""Atomic file output: write to a temporary file beside the target, then rename.

A crash or an error half-way never leaves a half-written report behind. A report folder is
replaced whole, so it replaces only what a report folder may: nothing, an empty folder, or an
earlier report of the same kind (:func:`check_replaceable`); never a file, the working folder or
a folder of other files, which replacing would delete.
"""

from __future__ import annotations

import os
import re
import shutil
import signal
import tempfile
import threading
from collections.abc import Callable, Iterator, Mapping
from contextlib import ExitStack, contextmanager
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from mrdamper.errors import OutputError

Handler = Callable[[int, Any], Any] | int | signal.Handlers  # what signal.signal takes
HANDLER_TRIES = 20


def _umask() -> int:
    mask = os.umask(0)
    os.umask(mask)
    return mask


UMASK = _umask()
FILE_MODE = 0o666 & ~UMASK  # what open() would give: temp files are 0600 until renamed
FOLDER_MODE = 0o777 & ~UMASK


@contextmanager
def atomic_path(target: str | Path) -> Iterator[Path]:
    """Yield a temporary path in the target's folder; rename it onto ``target`` on success.

    On an exception the temporary file is removed and ``target`` is left untouched.
    The suffix of ``target`` is kept so that tools choosing a format by suffix
    (matplotlib's ``savefig``) still work.
    """
    target = Path(target)
    target.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp_name = tempfile.mkstemp(
        prefix=f".{target.name}.", suffix=f".tmp{target.suffix}", dir=target.parent
    )
    os.close(fd)
    tmp = Path(tmp_name)
    try:
        yield tmp
        os.chmod(tmp, FILE_MODE)
        os.replace(tmp, target)
    finally:
        if tmp.exists():
            tmp.unlink()


def _swap(staging: Path, target: Path) -> None:
    """``staging`` in the place of ``target``; the previous ``target`` removed, or put back if the
    second rename fails (OutputError if it cannot be moved aside: a mount point, no permission)."""
    old = None
    if target.exists():
        old = Path(tempfile.mkdtemp(prefix=f".{target.name}.", suffix=".old", dir=target.parent))
        try:
            os.replace(target, old / target.name)
        except OSError as err:
            old.rmdir()
            raise OutputError(f"cannot be moved aside for the new reports: {err.strerror or err}",
                              element=str(target)) from None
    try:
        os.replace(staging, target)
    except BaseException:
        if old is not None:  # the previous reports back in place
            os.replace(old / target.name, target)
            old.rmdir()
        raise
    if old is not None:
        shutil.rmtree(old, ignore_errors=True)


def write_text(target: str | Path, text: str) -> Path:
    """Write ``text`` (UTF-8, ``\\n`` newlines) to ``target`` atomically."""
    with atomic_path(target) as tmp:
        tmp.write_text(text, encoding="utf-8", newline="\n")
    return Path(target)


# the names of what this module writes beside a target: ``.<name>.<random>.new``/``.old``/``.probe``
# (folders) and ``.<name>.<random>.tmp<suffix>`` (files)
_STAGED = re.compile(r"^\.(?P<name>.+)\.[A-Za-z0-9_]{8}\.(?:new|old|probe|tmp(?:\.[^.]+)?)$")


def target_of(path: Path) -> Path:
    """The target a temporary path of this module stands beside (``path`` itself if it is none)."""
    staged = _STAGED.match(path.name)
    return path.with_name(staged["name"]) if staged else path


def write_texts(texts: Mapping[Path, str]) -> list[Path]:
    """Write each text (UTF-8, ``\\n`` newlines) to its target, all or none: every one is written
    beside its target first, and only then are they renamed onto theirs (a failure while writing
    leaves every target as it was)."""
    with ExitStack() as renames:  # unwound in reverse: each temporary file renamed onto its target
        for target, text in texts.items():
            renames.enter_context(atomic_path(target)).write_text(text, encoding="utf-8", newline="\n")
    return list(texts)


def write_bytes(target: str | Path, data: bytes) -> Path:
    """Write ``data`` to ``target`` atomically."""
    with atomic_path(target) as tmp:
        tmp.write_bytes(data)
    return Path(target)


#: What a file browser leaves in a folder it showed; a report folder holding them is still one.
DESKTOP_FILES = frozenset({".DS_Store", "Thumbs.db", "desktop.ini"})


@dataclass(frozen=True)
class ReportFolder:
    """What a kind of report folder holds: its main file (what marks an earlier report) and every
    name it writes at its top level."""

    main_file: str
    names: frozenset[str]


def check_replaceable(target: str | Path, kind: ReportFolder) -> None:
    """OutputError unless a report folder of ``kind`` may replace ``target`` whole: it does not
    exist (and the nearest folder that does is a folder), is an empty folder, or is an earlier
    report of that kind (its main file is there and, at its top level, nothing but the names it
    writes and :data:`DESKTOP_FILES`; what its subfolders hold is not looked at). A file, a
    symbolic link, the working folder and its parents are refused."""
    target = Path(target)
    try:
        resolved, where = target.resolve(), Path.cwd().resolve()
    except (OSError, RuntimeError) as err:  # a symbolic link loop
        raise OutputError(f"cannot be resolved: {err}", element=str(target)) from None
    if resolved == where or resolved in where.parents:
        raise OutputError("is the working folder or holds it; the reports replace their folder whole, so "
                          "give a folder of their own (such as the default, build/verify or build/robust)",
                          element=str(target))
    if target.is_symlink():
        raise OutputError(f"is a symbolic link (to {os.readlink(target)}); the reports replace their folder "
                          "whole, so give the folder itself", element=str(target))
    if not target.exists():
        existing = next(p for p in target.absolute().parents if p.exists())
        if not existing.is_dir():
            raise OutputError(f"cannot be made: {existing} is not a folder", element=str(target))
        _check_writable(existing, target)
        return
    if not target.is_dir():
        raise OutputError("exists and is not a folder; the reports need a folder of their own", element=str(target))
    entries = {p.name for p in target.iterdir()} - DESKTOP_FILES
    if not entries or (kind.main_file in entries and entries <= kind.names):
        _check_writable(target.absolute().parent, target)
        return
    foreign = sorted(entries - kind.names)
    what = (f"{', '.join(foreign[:3])}{' ...' if len(foreign) > 3 else ''}, which these reports never write"
            if kind.main_file in entries else f"other files and no {kind.main_file} of an earlier report")
    raise OutputError(f"holds {what}; the reports replace their folder whole, which would delete them: give a new "
                      "or empty folder", element=str(target))


def set_handler(sent: int, handler: Handler) -> BaseException | None:
    """``signal.signal(sent, handler)``, tried until it takes (at most :data:`HANDLER_TRIES`
    times, then the error is raised: one that signal.signal itself gives never goes away).
    CPython runs the pending signals' handlers before it changes one, and when such a handler
    raises, nothing is changed: the first such exception is returned, for the caller to raise
    once its handlers are all in place. A signal pending twice counts once, so a flood of them
    takes a try or two."""
    raised: BaseException | None = None
    for _ in range(HANDLER_TRIES):
        try:
            signal.signal(sent, handler)
        except BaseException as err:  # noqa: BLE001 - a pending signal's own handler
            raised = raised or err
            continue
        return raised
    raise raised  # type: ignore[misc] # every try raised


@contextmanager
def handler_during(sent: int, handler: Handler) -> Iterator[None]:
    """``handler`` for signal ``sent`` during the block, the previous one back after it (each set
    with :func:`set_handler`, so a pending signal cannot leave either in place). Outside the main
    thread, or when the present handler was set outside Python (which Python cannot put back),
    nothing changes."""
    if threading.current_thread() is not threading.main_thread() or signal.getsignal(sent) is None:
        yield
        return
    previous = signal.getsignal(sent)
    try:
        raised = set_handler(sent, handler)
        if raised is not None:
            raise raised
        yield
    finally:
        raised = set_handler(sent, previous)  # type: ignore[arg-type] # not None: checked above
        if raised is not None:
            raise raised


@contextmanager
def signals_deferred() -> Iterator[None]:
    """A SIGINT or SIGTERM that arrives inside the block is raised again after it, also when the
    block raises (SIGTERM, the stronger, if both came), so that the block is not cut short.
    Python runs its signal handlers in the main thread, whichever thread the signal reached, so
    this works there; in another thread the block runs as is. A signal that is ignored, or whose
    handler was set outside Python, is left alone. Known limit: Python may run a pending handler
    between any two instructions, so under a flood of signals one that raises while the handlers
    are being put back can leave a deferring handler installed (a review's stress loop: 32 of
    78,599 runs); the console script ends by the signal then, so only an in-process caller keeps it."""
    if threading.current_thread() is not threading.main_thread():
        yield
        return
    caught: list[int] = []
    previous: dict[int, Handler] = {}
    installed = False  # a signal whose own handler raised while the others went in is delivered
    try:
        for sent in (signal.SIGINT, signal.SIGTERM):
            handler = signal.getsignal(sent)
            if handler is None or handler is signal.SIG_IGN:
                continue
            previous[sent] = handler
            raised = set_handler(sent, lambda signum, frame: caught.append(signum))
            if raised is not None:  # SIGTERM's own handler, with SIGINT's deferred: the stronger
                raise raised
        installed = True
        yield
    finally:
        raised = None
        for sent, handler in reversed(previous.items()):
            raised = set_handler(sent, handler) or raised
        if raised is not None:
            raise raised  # a signal that came while the handlers were put back, from its own handler
        if caught and installed:
            signal.raise_signal(signal.SIGTERM if signal.SIGTERM in caught else signal.SIGINT)


def _check_writable(folder: Path, target: Path) -> None:
    """OutputError naming ``target`` unless a folder can be made in ``folder`` (and is removed
    again): what the staging folder and the swap need, tried rather than read from the mode bits,
    which a read-only file system, an immutable folder or root's rights make untrue."""
    try:
        Path(tempfile.mkdtemp(prefix=f".{target.name}.", suffix=".probe", dir=folder)).rmdir()
    except OSError as err:
        raise OutputError(f"cannot be written: {folder}: {err.strerror or err}", element=str(target)) from None


@contextmanager
def atomic_folder(target: str | Path, kind: ReportFolder | None = None) -> Iterator[Path]:
    """Yield an empty staging folder beside ``target``; on success it replaces ``target`` whole.

    On an exception the staging folder is removed and ``target`` (the previous reports) is
    left as it was: a reader never sees a mix of old and new files. With ``kind``, ``target``
    must pass :func:`check_replaceable` first. The swap (the old folder aside, the new one in
    its place, the old one removed) defers SIGINT and SIGTERM to its end.
    """
    target = Path(target)
    if kind is not None:
        check_replaceable(target, kind)
    target.parent.mkdir(parents=True, exist_ok=True)
    staging = Path(tempfile.mkdtemp(prefix=f".{target.name}.", suffix=".new", dir=target.parent))
    try:
        yield staging
        for folder, _dirs, _files in os.walk(staging):
            os.chmod(folder, FOLDER_MODE)
        with signals_deferred():
            _swap(staging, target)
    finally:
        if staging.exists():
            shutil.rmtree(staging, ignore_errors=True)
