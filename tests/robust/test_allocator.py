"""The study's allocator settings: freed memory is reused, not faulted in again."""

from __future__ import annotations

import ctypes
import functools
import json
import os
import platform
import subprocess
import sys
import threading
import time
import types
from collections.abc import Iterator

import pytest

from mrdamper.robust import allocator, executors
from mrdamper.robust.allocator import keep_freed_memory

# Eight 20 MB arrays written and freed, twice, in the main thread or in another (where a Dask task
# runs): 160 MB free after each round, more than glibc keeps by default (the main heap's adaptive
# trim threshold is 64 MB at most; a thread's arena unmaps each 64 MiB heap that falls empty), so
# by default the second round faults every page in again. The page faults of the second round are
# printed. numpy's request for huge pages is turned off, so that a fault is one 4 KiB page unless
# the kernel uses huge pages for everything (transparent huge pages "always": fewer faults both
# ways, which the relative bound allows).
ROUNDS = """
import json, resource, sys, threading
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
def rounds():
    round_()
    before = resource.getrusage(resource.RUSAGE_SELF).ru_minflt
    round_()
    print(json.dumps(resource.getrusage(resource.RUSAGE_SELF).ru_minflt - before))
if sys.argv[2] == "thread":
    thread = threading.Thread(target=rounds)
    thread.start()
    thread.join()
else:
    rounds()
"""
PAGES = 8 * 20 * 2**20 // 4096

glibc = pytest.mark.skipif(not sys.platform.startswith("linux") or platform.libc_ver()[0] != "glibc",
                           reason="the settings are glibc's")


def _second_round_faults(mode: str, where: str) -> int:
    """The subprocess starts with glibc's own defaults and no opt-out, whatever this environment says."""
    env = {k: v for k, v in os.environ.items()
           if not k.startswith("MALLOC_") and k not in ("GLIBC_TUNABLES", allocator.OPT_OUT)}
    done = subprocess.run([sys.executable, "-c", ROUNDS, mode, where], capture_output=True, text=True, timeout=120,
                          check=True, env=env)
    return int(json.loads(done.stdout))


@glibc
@pytest.mark.parametrize("where", ["main", "thread"])
def test_freed_memory_is_reused_not_faulted_in_again(where: str) -> None:
    default, kept = _second_round_faults("default", where), _second_round_faults("keep", where)
    assert kept < PAGES // 20  # the same pages, still mapped
    assert 10 * kept < default  # by default they came back from the system (fewer faults with huge pages)


class _Libc:
    """A stand-in for the C library whose ``mallopt`` (a plain function, which takes ctypes'
    ``argtypes`` and ``restype``) records its calls and answers ``answer``."""

    def __init__(self, answer: int) -> None:
        self.calls: list[tuple[int, int]] = []
        self.answer = answer

        def mallopt(number: int, value: int) -> int:
            self.calls.append((number, value))
            return self.answer

        self.mallopt = mallopt


def _system(monkeypatch: pytest.MonkeyPatch, name: str, libc: tuple[str, str]) -> None:
    """The allocator module's own view of the system (its ``sys`` and ``platform`` names), the
    process's own modules untouched."""
    monkeypatch.setattr(allocator, "sys", types.SimpleNamespace(platform=name))
    monkeypatch.setattr(allocator, "platform", types.SimpleNamespace(libc_ver=lambda: libc))


@pytest.fixture
def fake_libc(monkeypatch: pytest.MonkeyPatch) -> Iterator[_Libc]:
    """glibc on Linux whose mallopt answers 1 (seen by the allocator module alone); the cached
    answer cleared before and after, and no opt-out in the environment."""
    libc = _Libc(1)
    _system(monkeypatch, "linux", ("glibc", "2.36"))
    monkeypatch.setattr(allocator, "ctypes", types.SimpleNamespace(CDLL=lambda name: libc, c_int=ctypes.c_int))
    monkeypatch.delenv(allocator.OPT_OUT, raising=False)
    keep_freed_memory.cache_clear()
    yield libc
    keep_freed_memory.cache_clear()


MIB = 2**20
EXPECTED = [(-1, 1024 * MIB), (-2, 64 * MIB), (-3, 32 * MIB)]  # M_TRIM_THRESHOLD, M_TOP_PAD, M_MMAP_THRESHOLD


def test_every_setting_is_made_once(fake_libc: _Libc) -> None:
    assert keep_freed_memory() is True
    assert keep_freed_memory() is True
    assert fake_libc.calls == EXPECTED


def test_a_refused_setting_does_not_stop_the_others(fake_libc: _Libc) -> None:
    fake_libc.answer = 0
    assert keep_freed_memory() is False
    assert fake_libc.calls == EXPECTED


@pytest.mark.parametrize("system", [("linux", ("", "")), ("linux", ("musl", "1.2")), ("darwin", ("", ""))])
def test_off_glibc_nothing_is_set(fake_libc: _Libc, monkeypatch: pytest.MonkeyPatch,
                                  system: tuple[str, tuple[str, str]]) -> None:
    _system(monkeypatch, *system)
    assert keep_freed_memory() is False
    assert fake_libc.calls == []


@pytest.mark.parametrize(("value", "set_"), [("0", False), (" 0 ", False), ("1", True), ("", True)])
def test_the_environment_can_opt_out(fake_libc: _Libc, monkeypatch: pytest.MonkeyPatch, value: str,
                                     set_: bool) -> None:
    monkeypatch.setenv(allocator.OPT_OUT, value)
    assert keep_freed_memory() is set_
    assert fake_libc.calls == (EXPECTED if set_ else [])


def test_every_task_and_a_serial_run_make_the_settings(monkeypatch: pytest.MonkeyPatch) -> None:
    calls: list[str] = []
    monkeypatch.setattr(executors, "keep_freed_memory", lambda: calls.append("set") or True)
    monkeypatch.setattr(executors, "evaluate_batch", lambda task: task)
    seen = {}
    # in a thread of its own, as a Dask task runs: the task sets numba's thread count in it
    thread = threading.Thread(target=lambda: seen.setdefault("task", executors.evaluate_on_worker("task")))
    thread.start()
    thread.join()
    assert seen["task"] == "task" and calls == ["set"]
    assert executors.run_batches(["a", "b"], scheduler=executors.SERIAL) == ["a", "b"]  # type: ignore[list-item]
    assert calls == ["set", "set"]


@pytest.fixture
def fake_preparation(monkeypatch: pytest.MonkeyPatch) -> types.SimpleNamespace:
    """executors' warm() over a one-study cache (so that a second study evicts the first), each
    build taking 0.2 s; ``calls`` records the allocator's settings, builds and freezes."""
    calls: list[str] = []

    @functools.lru_cache(maxsize=1)
    def prepared(root: object, variant: object, paths: tuple[str, ...], held: tuple[str, ...] = ()) -> object:
        calls.append("build")
        time.sleep(0.2)
        return object()

    monkeypatch.setattr(executors, "prepared", prepared)
    monkeypatch.setattr(executors, "warm", lambda *args: prepared(*args) and "digest")
    monkeypatch.setattr(executors, "keep_freed_memory", lambda: calls.append("set") or True)
    monkeypatch.setattr(executors, "freeze_long_lived", lambda: calls.append("freeze") or 1)
    monkeypatch.setattr(executors, "evaluate_batch", lambda task: task)
    return types.SimpleNamespace(calls=calls, task=lambda paths: types.SimpleNamespace(
        root=None, variant=None, paths=paths, held=()))


def test_a_worker_makes_the_settings_before_its_nominal_evaluation_and_freezes_after(
        fake_preparation: types.SimpleNamespace) -> None:
    assert executors.prepare_worker(None, None, ("a.b",), ()) == "digest"
    assert fake_preparation.calls == ["set", "build", "freeze"]


def test_a_worker_freezes_each_time_it_prepares_a_study_afresh(fake_preparation: types.SimpleNamespace) -> None:
    calls, task = fake_preparation.calls, fake_preparation.task
    for _ in range(3):  # a worker that joined later: its first task prepares and freezes
        assert executors.evaluate_on_worker(task(("a.b",)), "digest").paths == ("a.b",)  # type: ignore[arg-type]
    assert calls.count("build") == calls.count("freeze") == 1
    executors.prepare_worker(None, None, ("c.d",), ())  # another study, which evicts the first
    executors.evaluate_on_worker(task(("a.b",)), "digest")  # type: ignore[arg-type] # prepared again
    assert calls.count("build") == calls.count("freeze") == 3


def test_the_task_threads_of_a_late_worker_build_the_study_once(fake_preparation: types.SimpleNamespace) -> None:
    threads = [threading.Thread(target=executors.evaluate_on_worker, args=(fake_preparation.task(("a.b",)), "digest"))
               for _ in range(4)]
    for thread in threads:
        thread.start()
    for thread in threads:
        thread.join()
    assert fake_preparation.calls.count("build") == fake_preparation.calls.count("freeze") == 1


def test_a_serial_run_freezes_nothing(monkeypatch: pytest.MonkeyPatch) -> None:
    calls: list[str] = []
    monkeypatch.setattr(executors, "freeze_long_lived", lambda: calls.append("freeze") or 1)
    monkeypatch.setattr(executors, "evaluate_batch", lambda task: task)
    assert executors.run_batches(["a"], scheduler=executors.SERIAL) == ["a"]  # type: ignore[list-item]
    assert calls == []


# In a process of its own (a freeze would keep this test session's cyclic garbage): garbage made
# before the freeze is collected, what is alive is frozen and still freed by its last reference.
FREEZE = """
import gc, json, weakref
from mrdamper.robust.allocator import freeze_long_lived
gc.disable()  # no automatic collection: only the freeze's own collects the garbage
class Node:
    pass
garbage = Node()
garbage.self = garbage
dead = weakref.ref(garbage)
del garbage
alive = [Node() for _ in range(50_000)]
kept = weakref.ref(alive[0])
study = Node()  # a prepared study: alive and cyclic when frozen, dropped later
study.self = study
evicted = weakref.ref(study)
frozen = freeze_long_lived()
result = {"frozen": frozen, "count": gc.get_freeze_count(), "collected": dead() is None}
del alive
result["freed"] = kept() is None
del study
gc.collect()
result["kept_while_frozen"] = evicted() is not None
freeze_long_lived()  # the next study's freeze
result["evicted_collected"] = evicted() is None
print(json.dumps(result))
"""


def test_the_freeze_collects_first_and_keeps_what_lives() -> None:
    done = subprocess.run([sys.executable, "-c", FREEZE], capture_output=True, text=True, timeout=120, check=True)
    result = json.loads(done.stdout)
    assert result["collected"] and result["freed"]
    assert result["frozen"] == result["count"] >= 50_000
    assert result["kept_while_frozen"] and result["evicted_collected"]  # a later freeze does not keep it for good
