"""The hint a message gives for a misspelt name: one home, so every loader and lookup suggests alike."""

from __future__ import annotations

import difflib
from collections.abc import Iterable


def closest(name: str, known: Iterable[str], *, fold: bool = False) -> str | None:
    """The known name closest to ``name`` (difflib ratio at least 0.75), or None; with ``fold``,
    compared case-folded and returned as it is written."""
    written = {(str(k).lower() if fold else str(k)): str(k) for k in known}
    close = difflib.get_close_matches(name.lower() if fold else name, list(written), n=1, cutoff=0.75)
    return written[close[0]] if close else None


def did_you_mean(name: str, known: Iterable[str], *, fold: bool = False) -> str:
    """`` (did you mean 'X'?)`` for the closest known id (see :func:`closest`), or an empty string."""
    close = closest(name, known, fold=fold)
    return f" (did you mean {close!r}?)" if close else ""


__all__ = ["closest", "did_you_mean"]
