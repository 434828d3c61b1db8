"""Atomic file output: write to a temporary file beside the target, then rename.

A crash or an error half-way never leaves a half-written report behind. A report folder is
replaced whole, so it replaces only what a report folder may: nothing, an empty folder, or an
earlier report of the same kind (:func:`check_replaceable`); never a file, the working folder or
a folder of other files, which replacing would delete.
"""

from __future__ import annotations

import os
import shutil
import tempfile
from collections.abc import Iterator
from contextlib import contextmanager
from pathlib import Path

from mrdamper.errors import OutputError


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


def write_text(target: str | Path, text: str) -> Path:
    """Write ``text`` (UTF-8, ``\\n`` newlines) to ``target`` atomically."""
    with atomic_path(target) as tmp:
        tmp.write_text(text, encoding="utf-8", newline="\n")
    return Path(target)


def write_bytes(target: str | Path, data: bytes) -> Path:
    """Write ``data`` to ``target`` atomically."""
    with atomic_path(target) as tmp:
        tmp.write_bytes(data)
    return Path(target)


def check_replaceable(target: str | Path, marker: str) -> None:
    """OutputError unless a report folder may replace ``target`` whole: it does not exist, is an
    empty folder, or is an earlier report of this kind (``marker``, its main file, is in it). The
    working folder and its parents are refused whatever they hold."""
    target = Path(target)
    where = Path.cwd().resolve()
    resolved = target.resolve()
    if resolved == where or resolved in where.parents:
        raise OutputError("is the working folder or holds it; the reports replace their folder whole, so "
                          "give a folder of their own (e.g. build/reports)", element=str(target))
    if not target.exists() and not target.is_symlink():
        return
    if not target.is_dir() or target.is_symlink():
        raise OutputError("exists and is not a folder; the reports need a folder of their own", element=str(target))
    if any(target.iterdir()) and not (target / marker).is_file():
        raise OutputError(f"holds other files and no {marker} of an earlier report; the reports replace their "
                          "folder whole, which would delete them: give a new or empty folder", element=str(target))


@contextmanager
def atomic_folder(target: str | Path, marker: str | None = None) -> Iterator[Path]:
    """Yield an empty staging folder beside ``target``; on success it replaces ``target`` whole.

    On an exception the staging folder is removed and ``target`` (the previous reports) is
    left as it was: a reader never sees a mix of old and new files. With ``marker`` (the main
    file of this kind of report) ``target`` must pass :func:`check_replaceable` first.
    """
    target = Path(target)
    if marker is not None:
        check_replaceable(target, marker)
    target.parent.mkdir(parents=True, exist_ok=True)
    staging = Path(tempfile.mkdtemp(prefix=f".{target.name}.", suffix=".new", dir=target.parent))
    try:
        yield staging
        for folder, _dirs, _files in os.walk(staging):
            os.chmod(folder, FOLDER_MODE)
        old = None
        if target.exists():
            old = Path(tempfile.mkdtemp(prefix=f".{target.name}.", suffix=".old", dir=target.parent))
            os.replace(target, old / target.name)
        os.replace(staging, target)
        if old is not None:
            shutil.rmtree(old, ignore_errors=True)
    finally:
        if staging.exists():
            shutil.rmtree(staging, ignore_errors=True)
