"""DOT to SVG or PNG through Graphviz's ``dot``, or the pip-installed ``graphviz-pure`` without it.

System Graphviz is used when ``dot`` is on the PATH; otherwise ``graphviz-pure`` (a Rust
port of ``dot``, a dependency of mrdamper, so SVGs appear after ``pip install`` alone).
:func:`render` says which one drew a diagram. When neither is there :func:`render`
raises :class:`RenderError` saying how to install one, and :func:`note_unavailable`
says so once on stderr for callers that go on without SVGs; DOT and Mermaid export
never need a renderer.
"""

from __future__ import annotations

import hashlib
import shutil
import subprocess
from collections.abc import Iterator
from contextlib import contextmanager
import sys
import sysconfig
from pathlib import Path
from typing import NamedTuple

from mrdamper import atomic
from mrdamper.errors import MrdamperError

FORMATS = ("svg", "png")
SYSTEM = "graphviz"
PURE = "graphviz-pure"
INSTALL_HINT = ("pip install graphviz-pure (a dependency of mrdamper), or Graphviz itself: "
                "apt-get install graphviz, brew install graphviz")

_noted: list[str] = []  # the formats already reported missing (the note is printed once)


class RenderError(MrdamperError, RuntimeError):
    """No renderer is installed, or the renderer failed to lay out a diagram."""


class Renderer(NamedTuple):
    """A program that lays out DOT: its name (``graphviz`` or ``graphviz-pure``) and path."""

    name: str
    program: str


class Rendered(NamedTuple):
    """A rendered diagram: the output bytes, the renderer's warnings (stderr) and its name."""

    output: bytes
    warnings: str
    renderer: str


def dot_program() -> str | None:
    """The path of Graphviz's ``dot``, or None when system Graphviz is not installed."""
    return shutil.which("dot")


def pure_program() -> str | None:
    """The path of ``graphviz-pure``: beside this interpreter's scripts (a venv not on the PATH), else on the PATH."""
    for folder in (sysconfig.get_path("scripts"), str(Path(sys.executable).parent)):
        found = shutil.which(PURE, path=folder)
        if found is not None:
            return found
    return shutil.which(PURE)


def renderers() -> list[Renderer]:
    """Every renderer installed, in order of preference (system Graphviz first)."""
    found = [Renderer(SYSTEM, dot_program()), Renderer(PURE, pure_program())]
    return [r for r in found if r.program is not None]


def renderer() -> Renderer | None:
    """The renderer :func:`render` uses, or None when neither is installed."""
    available = renderers()
    return available[0] if available else None


_KEPT_IN: list[Path | None] = []  # the folder renders are kept in while a report set is written


@contextmanager
def kept_in(folder: Path | None) -> Iterator[None]:
    """Within the block, keep every render in ``folder`` (content-addressed by the renderer, the
    format and the DOT text) and reuse it; None keeps nothing. A plain list, not a context
    variable, so that the threads a report set renders in see it too."""
    _KEPT_IN.append(folder)
    try:
        yield
    finally:
        _KEPT_IN.pop()


def kept_folder() -> Path | None:
    """The folder :func:`kept_in` keeps renders in now, None outside it (or when it keeps none)."""
    return _KEPT_IN[-1] if _KEPT_IN else None


def _kept_path(chosen: Renderer, fmt: str, dot_text: str) -> Path | None:
    folder = _KEPT_IN[-1] if _KEPT_IN else None
    if folder is None or chosen.program is None:
        return None
    program = Path(chosen.program)
    stamp = program.stat().st_mtime_ns if program.exists() else 0
    key = hashlib.sha256(f"{chosen.name}\0{program}\0{stamp}\0{fmt}\0{dot_text}".encode()).hexdigest()
    return folder / f"{key}.{fmt}"


def render(dot_text: str, fmt: str, *, timeout_s: float = 60.0, using: Renderer | None = None) -> Rendered:
    """``dot -T<fmt>`` of a DOT text with ``using`` (default: :func:`renderer`); inside
    :func:`kept_in` a render made before is read back instead."""
    if fmt not in FORMATS:
        raise RenderError(f"cannot render {fmt!r}; choose one of {', '.join(FORMATS)}")
    chosen = using or renderer()
    if chosen is None:
        raise RenderError(f"rendering {fmt} needs Graphviz's `dot` or graphviz-pure, and neither is installed "
                          f"({INSTALL_HINT}); DOT and Mermaid export work without them")
    kept = _kept_path(chosen, fmt, dot_text)
    if kept is not None and kept.is_file():
        return Rendered(kept.read_bytes(), "", chosen.name)
    done = _run(chosen, fmt, dot_text, timeout_s)
    if kept is not None and not done.warnings:
        try:
            atomic.write_bytes(kept, done.output)
        except OSError:  # a read-only cache costs time, never a diagram
            pass
    return done


def _run(chosen: Renderer, fmt: str, dot_text: str, timeout_s: float) -> Rendered:
    try:
        done = subprocess.run([chosen.program, f"-T{fmt}"], input=dot_text.encode("utf-8"), capture_output=True,
                              timeout=timeout_s, check=False)
    except subprocess.TimeoutExpired:
        raise RenderError(f"{chosen.name} -T{fmt} took longer than {timeout_s:g} s") from None
    if done.returncode != 0:
        message = done.stderr.decode("utf-8", "replace").strip().splitlines()
        raise RenderError(f"{chosen.name} -T{fmt} failed: {message[0] if message else f'exit code {done.returncode}'}")
    return Rendered(done.stdout, done.stderr.decode("utf-8", "replace"), chosen.name)


def note_unavailable(fmt: str) -> None:
    """Say on stderr, once per process, that ``fmt`` diagrams are left out because no renderer is installed."""
    if not _noted:
        print(f"note: no {fmt.upper()} diagrams written: neither Graphviz's `dot` nor graphviz-pure is "
              f"installed ({INSTALL_HINT})", file=sys.stderr)
    _noted.append(fmt)
