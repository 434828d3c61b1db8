"""The evaluator's result cache: in memory, and optionally on disk, content-addressed.

An entry is what one node returned: its outputs (floats), its time series (numeric arrays)
and the names of the series each output is measured on. The evaluator addresses it by a
hash of everything the result depends on (:meth:`Evaluator._key`: node, constraint block,
the function's qualified name and source text, a digest of the code, every input), so an
entry is never stale: a changed input or code is a different key, and the old entry is just
not asked for again. Entries not used for a while are pruned (:meth:`EvaluationCache.prune`).

On disk (``folder``) each entry is one ``<key[:2]>/<key>.npz`` (numpy's zip of arrays, read
with ``allow_pickle=False``): the series as arrays and a JSON text ``meta`` holding the
key, the outputs and the measures. Files are written atomically (temp file + rename), so a
reader sees a whole entry or none; an unreadable file (truncated, foreign, another format)
counts as absent and is rewritten by the next result. The folder is safe to delete.
"""

from __future__ import annotations

import hashlib
import json
import os
import sys
from collections.abc import Iterable
from importlib import metadata
from pathlib import Path
from typing import Protocol

import numpy as np

from mrdamper import atomic

FORMAT = 1  # of the files; a new layout gets a new number (old files then read as absent)
MAX_BYTES = 512 * 2**20  # the disk folder is pruned to this, least recently used first
DEPENDENCIES = ("numpy", "scipy", "numba", "control", "pint", "scikit-fem")  # their versions enter the code digest

Entry = tuple[dict[str, float], dict[str, np.ndarray], dict[str, str]]  # outputs, series, measures
CACHE_ENV = "MRDAMPER_CACHE_DIR"  # a cache folder for every project, in place of each one's own
CACHE_FOLDER = ".mrdamper-cache"  # in the project root, unless CACHE_ENV names another
SHIPPED_FOLDER = "_project"  # where a wheel carries the built-in project inside the package (setup.py)


def shipped_project() -> Path:
    """Where a wheel carries the built-in project: ``mrdamper/_project`` of the installed package
    (a checkout has no such folder)."""
    return Path(__file__).resolve().parents[1] / SHIPPED_FOLDER


def is_shipped(root: Path) -> bool:
    """Whether ``root`` is the built-in project a wheel carries inside the installed package (no
    place to write caches or reports)."""
    return Path(root).resolve() == shipped_project()


def project_cache_folder(root: Path) -> Path:
    """The cache folder of the project at ``root``: ``$MRDAMPER_CACHE_DIR``, or ``<root>/.mrdamper-cache``;
    for the built-in project a wheel carries (inside the installed package, no place to write),
    the user's cache folder (``$XDG_CACHE_HOME`` or ``~/.cache``) ``/mrdamper/<version>``."""
    named = os.environ.get(CACHE_ENV)
    if named:
        return Path(named)
    if is_shipped(root):
        from mrdamper import __version__  # noqa: PLC0415

        return Path(os.environ.get("XDG_CACHE_HOME") or Path.home() / ".cache") / "mrdamper" / __version__
    return Path(root) / CACHE_FOLDER


class ResultCache(Protocol):
    """What the evaluator needs of a store: ``get`` an entry by key (or None) and ``put`` one."""

    def get(self, key: str) -> Entry | None:
        """The entry stored under ``key``, None if there is none."""
        ...

    def put(self, key: str, entry: Entry) -> None:
        """Store ``entry`` under ``key``."""
        ...


class EvaluationCache:
    """Results by key: a dict in memory, and the files under ``folder`` when one is given."""

    def __init__(self, folder: Path | None = None) -> None:
        self.folder = None if folder is None else Path(folder)
        self._memory: dict[str, Entry] = {}

    def get(self, key: str) -> Entry | None:
        """The entry of ``key`` from memory, else from disk (then kept in memory), else None."""
        if key in self._memory:
            return self._memory[key]
        entry = self._read(key) if self.folder is not None else None
        if entry is not None:
            self._memory[key] = entry
        return entry

    def put(self, key: str, entry: Entry) -> None:
        """Keep ``entry`` in memory and, if it can be stored without pickling, on disk."""
        self._memory[key] = entry
        if self.folder is not None:
            self._write(key, entry)

    def path(self, key: str) -> Path:
        """The file of ``key`` (whether or not it exists)."""
        if self.folder is None:
            raise ValueError("an in-memory cache has no files")
        return self.folder / key[:2] / f"{key}.npz"

    def prune(self, max_bytes: int = MAX_BYTES) -> int:
        """Delete the least recently used files until the folder holds at most ``max_bytes``;
        returns how many were deleted."""
        if self.folder is None or not self.folder.is_dir():
            return 0
        files = []
        for path in self.folder.glob("*/*.npz"):
            try:
                stat = path.stat()
            except OSError:
                continue
            files.append((stat.st_mtime, stat.st_size, path))
        total = sum(size for _, size, _ in files)
        deleted = 0
        for _, size, path in sorted(files):
            if total <= max_bytes:
                break
            path.unlink(missing_ok=True)
            total -= size
            deleted += 1
        return deleted

    # -- files ----------------------------------------------------------------------
    def _read(self, key: str) -> Entry | None:
        path = self.path(key)
        try:
            with path.open("rb") as stream:
                archive = np.load(stream, allow_pickle=False)
                if not isinstance(archive, np.lib.npyio.NpzFile):
                    return None
                with archive:
                    meta = json.loads(str(archive["meta"][()]))
                    if meta.get("format") != FORMAT or meta.get("key") != key:
                        return None
                    series = {name: archive[f"series/{name}"] for name in meta["series"]}
            outputs = {str(k): float(v) for k, v in meta["outputs"].items()}
            measures = {str(k): str(v) for k, v in meta["measures"].items()}
        except Exception:  # noqa: BLE001 - absent or unreadable: a miss, rewritten by the next result
            return None
        try:
            os.utime(path)  # the last use, for prune
        except OSError:
            pass
        return outputs, series, measures

    def _write(self, key: str, entry: Entry) -> None:
        outputs, series, measures = entry
        arrays = {f"series/{name}": np.asarray(values) for name, values in series.items()}
        if any(a.dtype.kind not in "biuf" for a in arrays.values()):
            return  # not a numeric series: kept in memory only, never pickled
        meta = {"format": FORMAT, "key": key, "outputs": outputs, "measures": measures, "series": list(series)}
        path = self.path(key)
        try:
            with atomic.atomic_path(path) as tmp, tmp.open("wb") as stream:
                np.savez(stream, meta=np.array(json.dumps(meta, sort_keys=True)), **arrays)
        except OSError as err:  # a read-only or full disk costs speed, never a result
            print(f"warning: cannot write the evaluation cache {path}: {err.strerror}", file=sys.stderr)


def source_digest(folders: Iterable[Path]) -> str:
    """A hash of every file under ``folders`` (names and contents, ``__pycache__`` and hidden
    files left out), the Python version and the versions of :data:`DEPENDENCIES`: what a
    result may depend on beyond its inputs."""
    digest = hashlib.sha256(sys.version.encode())
    for name in DEPENDENCIES:
        try:
            digest.update(f"{name}=={metadata.version(name)}".encode())
        except metadata.PackageNotFoundError:
            digest.update(f"{name} absent".encode())
    for folder in folders:
        folder = Path(folder)
        for path in sorted(p for p in folder.rglob("*") if p.is_file() and _is_source(p.relative_to(folder))):
            digest.update(str(path.relative_to(folder)).encode() + b"\0")
            digest.update(hashlib.sha256(path.read_bytes()).digest())
    return digest.hexdigest()


def _is_source(relative: Path) -> bool:
    return not any(part == "__pycache__" or part.startswith(".") for part in relative.parts) and \
        relative.suffix not in (".pyc", ".pyo")
