"""glibc's allocator set for a process that evaluates a study's batches: freed memory is kept for
reuse instead of being handed back to the system and faulted in again.

A sample allocates and frees the same large arrays over and over: each simulation's record (up to
25 MB for a batch of 8), the field solver's Newton arrays, the metrics' filtered series. glibc
maps an allocation above its mmap threshold afresh and gives the free memory at the top of its
heap back once there is more than its trim threshold. Both thresholds adapt (up to 32 MB and
64 MB), but a batch's working set swings by more than that, so the pages are faulted in and
zeroed again in every batch: about 3,300 page faults a sample and 6-9 ms of system time (of
120-180 ms) on 2026-12-25. :func:`keep_freed_memory` fixes the mmap threshold at glibc's largest
and the trim threshold at :data:`TRIM_THRESHOLD_BYTES`: about 100 faults a sample, for a peak
resident size about 7 % larger (553 against 518 MB in one process). Results are unchanged: only
where the memory comes from changes.

Dask's own workers start with ``MALLOC_TRIM_THRESHOLD_=65536`` (see
:mod:`mrdamper.robust.executors`); the setting here is made at run time, so it holds on a worker
started by ``dask worker`` as well as on the local cluster's.
"""

from __future__ import annotations

import ctypes
import functools
import platform
import sys

#: glibc's largest mmap threshold on a 64-bit system (DEFAULT_MMAP_THRESHOLD_MAX): larger
#: allocations are always mapped afresh.
MMAP_THRESHOLD_BYTES = 32 * 2**20
#: Free memory at the top of the heap kept for reuse before any is handed back.
TRIM_THRESHOLD_BYTES = 2**30
_M_TRIM_THRESHOLD, _M_MMAP_THRESHOLD = -1, -3  # <malloc.h>


@functools.cache
def keep_freed_memory() -> bool:
    """Set this process's glibc thresholds (:data:`MMAP_THRESHOLD_BYTES`,
    :data:`TRIM_THRESHOLD_BYTES`), once; whether glibc took them (False where the C library is
    not glibc, which is then left as it is)."""
    if not sys.platform.startswith("linux") or platform.libc_ver()[0] != "glibc":
        return False
    mallopt = getattr(ctypes.CDLL(None), "mallopt", None)
    if mallopt is None:
        return False
    mallopt.argtypes, mallopt.restype = (ctypes.c_int, ctypes.c_int), ctypes.c_int
    return mallopt(_M_MMAP_THRESHOLD, MMAP_THRESHOLD_BYTES) == 1 and mallopt(_M_TRIM_THRESHOLD,
                                                                            TRIM_THRESHOLD_BYTES) == 1


__all__ = ["MMAP_THRESHOLD_BYTES", "TRIM_THRESHOLD_BYTES", "keep_freed_memory"]
