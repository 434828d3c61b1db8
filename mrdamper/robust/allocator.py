"""How a process that evaluates a study's batches keeps its memory: glibc's allocator set so that
freed memory is kept for reuse instead of being handed back to the system and faulted in again,
and the long-lived objects of a prepared study kept out of the cyclic garbage collector's way.

A sample allocates and frees the same large arrays over and over: each simulation's record (up to
25 MB for a batch of 8), the field solver's Newton arrays, the metrics' filtered series. glibc
maps an allocation above its mmap threshold afresh and gives free memory back to the system: at
the top of the main heap beyond its trim threshold, and in a thread's arena (where a Dask task
runs) every 64 MiB heap that falls empty, unless the top pad asks to keep it. The thresholds
adapt (up to 32 MB and 64 MB), but a batch's working set swings by more than that, so the pages
are faulted in and zeroed again in every batch. :func:`keep_freed_memory` fixes the three
settings (:data:`SETTINGS`). Measured on 2026-12-25 in one process, batches of 8 (120-220 ms a
sample), page faults and system time a sample:

- glibc's adaptive defaults (the local cluster's workers), the main thread: about 3,300 and
  6-9 ms; with the thresholds about 100 and 0-0.5 ms;
- Dask's ``MALLOC_TRIM_THRESHOLD_=65536`` (what ``dask worker`` starts with), in a thread as a
  task runs: about 27,000 and 70-80 ms; with the thresholds alone 3,000-4,500 and 9-21 ms, with
  the top pad as well 100-1,300 and 0-3.5 ms.

The price is memory held, not handed back, for the rest of the process's life: each thread
arena keeps its largest size (a task thread: one batch's peak), and the main heap keeps up to
:data:`TRIM_THRESHOLD_BYTES` free at its top. A study's worker evaluating batches on one thread
peaked at 556-558 MB of resident memory against 513-518 MB without the settings; a worker with
more task threads holds one batch's peak per thread, which Dask's memory manager counts as
unmanaged memory, and other clients' tasks on a shared worker run under the same settings. Set
:data:`OPT_OUT` to ``0`` in a worker's environment to leave glibc as it is. Results are unchanged:
only where the memory comes from changes.

The settings are made at run time, so they hold on a worker started by ``dask worker`` as well as
on the local cluster's (see :mod:`mrdamper.robust.executors`). Under a preloaded allocator
(jemalloc, tcmalloc), glibc's ``mallopt`` still answers yes and changes nothing.

The garbage collector: a prepared study (the model, its nominal results, the compiled kernels'
dispatchers) is some 270,000 tracked objects that live as long as the process, and every full
(oldest-generation) collection walks them all: 170-200 ms each, twice in 128 samples of one
process on 2026-12-25 (2.7-3.4 ms a sample), landing in whichever block happened to allocate
(benchmarks/robust.py once showed the coil-current block at 21 ms a sample instead of 3).
:func:`freeze_long_lived` collects once and moves what survives to the permanent generation
(``gc.freeze``): the same 128 samples then spent 11-13 ms in full collections in all. Objects
frozen are still freed when their last reference goes; a cycle among them that becomes garbage
waits for the next freeze, which unfreezes and collects first (a worker preparing another study).
"""

from __future__ import annotations

import ctypes
import functools
import gc
import os
import platform
import sys

#: The mmap threshold (bytes): the largest mallopt(3) documents for 64-bit systems (newer glibc
#: takes more); a larger allocation is mapped afresh each time.
MMAP_THRESHOLD_BYTES = 32 * 2**20
#: Free memory at the top of the main heap kept for reuse before any is handed back (bytes).
TRIM_THRESHOLD_BYTES = 2**30
#: Memory kept beyond what is in use when a heap shrinks, so that a thread arena keeps its
#: heaps (bytes: one thread heap's worth). glibc also adds it to every growth of the main heap
#: and maps each new thread heap whole: address space and commit charge, not resident memory.
TOP_PAD_BYTES = 64 * 2**20
#: mallopt's parameter numbers (<malloc.h>) and the values set.
SETTINGS = {"M_TRIM_THRESHOLD": (-1, TRIM_THRESHOLD_BYTES), "M_TOP_PAD": (-2, TOP_PAD_BYTES),
            "M_MMAP_THRESHOLD": (-3, MMAP_THRESHOLD_BYTES)}
#: The environment variable that, set to ``0``, leaves glibc's allocator as it is.
OPT_OUT = "MRDAMPER_KEEP_FREED_MEMORY"


@functools.cache
def keep_freed_memory() -> bool:
    """Make :data:`SETTINGS` in this process (once, each on its own): whether glibc took every
    one. False, with nothing changed, where the C library is not glibc or :data:`OPT_OUT` is
    ``0``."""
    if os.environ.get(OPT_OUT, "").strip() == "0":
        return False
    if not sys.platform.startswith("linux") or platform.libc_ver()[0] != "glibc":
        return False
    mallopt = getattr(ctypes.CDLL(None), "mallopt", None)
    if mallopt is None:
        return False
    mallopt.argtypes, mallopt.restype = (ctypes.c_int, ctypes.c_int), ctypes.c_int
    taken = [mallopt(number, value) == 1 for number, value in SETTINGS.values()]
    return all(taken)


def freeze_long_lived() -> int:
    """Collect cyclic garbage once and move every object that survives out of the collector's
    generations (``gc.freeze``), for a process that has just prepared a study: the full
    collections of its batches then walk only the objects made since. What an earlier freeze
    kept is unfrozen first, so that a study the process no longer holds (the preparations are
    cached four at a time) is collected, not kept for good. Returns the number of objects now
    frozen."""
    gc.unfreeze()
    gc.collect()
    gc.freeze()
    return gc.get_freeze_count()


__all__ = ["MMAP_THRESHOLD_BYTES", "OPT_OUT", "SETTINGS", "TOP_PAD_BYTES", "TRIM_THRESHOLD_BYTES",
           "freeze_long_lived", "keep_freed_memory"]
