"""The study's allocator setting: freed memory is reused, not faulted in again."""

from __future__ import annotations

import json
import platform
import subprocess
import sys

import pytest

from mrdamper.robust import executors
from mrdamper.robust.allocator import keep_freed_memory

# Eight 20 MB arrays written and freed, twice: 160 MB free at the top of the heap after each
# round, more than glibc's adaptive trim threshold (64 MB at most), so by default the second
# round faults every page in again. The page faults of the second round are printed. numpy's
# request for huge pages is turned off, so that a fault is one 4 KiB page on every kernel.
ROUNDS = """
import json, resource, sys
import numpy as np
try:
    from numpy._core.multiarray import _set_madvise_hugepage
except ImportError:  # numpy 1
    from numpy.core.multiarray import _set_madvise_hugepage
_set_madvise_hugepage(False)
if sys.argv[1] == "keep":
    from mrdamper.robust.allocator import keep_freed_memory
    assert keep_freed_memory()
def round_():
    arrays = [np.ones(20 * 2**20 // 8) for _ in range(8)]
    del arrays
round_()
before = resource.getrusage(resource.RUSAGE_SELF).ru_minflt
round_()
print(json.dumps(resource.getrusage(resource.RUSAGE_SELF).ru_minflt - before))
"""
PAGES = 8 * 20 * 2**20 // 4096

glibc = pytest.mark.skipif(not sys.platform.startswith("linux") or platform.libc_ver()[0] != "glibc",
                           reason="the setting is glibc's")


def _second_round_faults(mode: str) -> int:
    done = subprocess.run([sys.executable, "-c", ROUNDS, mode], capture_output=True, text=True, timeout=120,
                          check=True)
    return int(json.loads(done.stdout))


@glibc
def test_freed_memory_is_reused_not_faulted_in_again() -> None:
    default, kept = _second_round_faults("default"), _second_round_faults("keep")
    assert kept < PAGES // 20  # the same pages, still mapped
    assert 10 * kept < default  # by default they came back from the system (fewer faults with huge pages)


@glibc
def test_setting_is_made_once_and_reports_success() -> None:
    assert keep_freed_memory() is True
    assert keep_freed_memory() is True


def test_off_glibc_nothing_is_set(monkeypatch: pytest.MonkeyPatch) -> None:
    keep_freed_memory.cache_clear()
    monkeypatch.setattr(platform, "libc_ver", lambda: ("", ""))
    try:
        assert keep_freed_memory() is False
    finally:
        keep_freed_memory.cache_clear()


def test_every_task_runs_with_the_setting(monkeypatch: pytest.MonkeyPatch) -> None:
    calls: list[str] = []
    monkeypatch.setattr(executors, "keep_freed_memory", lambda: calls.append("set") or True)
    monkeypatch.setattr(executors, "evaluate_batch", lambda task: task)
    assert executors.evaluate_on_worker("task") == "task"  # type: ignore[arg-type]
    assert calls == ["set"]
