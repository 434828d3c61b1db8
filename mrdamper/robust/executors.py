"""Where the batches run: in this process, on a local Dask cluster, or on a running Dask cluster.

- ``serial``: every batch in this process, in order (``distributed`` is not imported);
- no address: a ``distributed.LocalCluster`` of worker processes (one thread each, one per core
  unless told), started for the study and closed after it;
- ``tcp://host:8786``: a ``distributed.Client`` to a cluster started with Dask's own commands
  (``dask scheduler``, ``dask worker``); every worker must import mrdamper and read the project.

Each batch is one task with a key of its own and ``retries``; a worker that dies mid-study
loses its tasks, and the scheduler runs them again elsewhere (``distributed.scheduler.
allowed-failures``). Results are placed by batch index, whichever order they finish in and
however often a batch ran, so every sample is counted exactly once and the same seed gives
the same arrays on every scheduler.

Threads: the batches are the parallelism, so a worker runs each batch on one thread. The local
cluster's processes start with one BLAS/OpenMP/numba thread (:data:`SINGLE_THREADED`), and every
task also sets numba's thread count to 1 in the thread that runs it (:func:`evaluate_on_worker`),
so that a worker started by ``dask worker`` (or a ``LocalCluster`` started without that
environment) does not run numba's ``prange`` kernels on every core from every worker process:
with one worker per core, numba's default (a thread per core in each worker) puts a thread of
every worker on every core.

Memory: Dask starts its worker processes with ``MALLOC_TRIM_THRESHOLD_=65536`` (its
``distributed.nanny.pre-spawn-environ``), which hands freed memory back to the system at once
and turns off glibc's adaptive mmap threshold, so every temporary array of the field solver's
Newton steps is mapped and faulted in afresh. The local cluster starts its workers without it
(glibc's default): in one process a sample took 0.55-0.56 s without it and 0.64-0.80 s with
it, with 5 x the page faults (61,000 against 12,000 a sample). Every task, and a serial study,
then also makes glibc's settings that keep freed memory for reuse
(:func:`~mrdamper.robust.allocator.keep_freed_memory`), on any cluster. A Dask worker prepared for
a study (:func:`prepare_worker`) then freezes what the preparation left out of the garbage
collector's full collections (:func:`~mrdamper.robust.allocator.freeze_long_lived`); a serial
study does not (its process may live on).

Profiler: a Dask worker's event loop samples the stack of the thread that runs the task every
10 ms, for the dashboard's profile page. The
local cluster turns that off (:data:`PROFILER_SETTING`; its dashboard is on a random port, for no
one): benchmarks/robust.py's throughput, alternating runs on 2026-12-22, was 5.98-6.13 samples/s
on one worker and 9.6-11.2 on two with it, 6.31-6.34 and 11.6-12.2 without (2 workers / 1: 1.61 and
1.83 against 1.83 and 1.93). A cluster started with ``dask worker`` keeps its own setting
(``DASK_DISTRIBUTED__WORKER__PROFILE__ENABLED=False`` turns it off there).
"""

from __future__ import annotations

import contextlib
import copy
import logging
import os
import signal
import socket
import threading
import urllib.parse
import uuid
from collections.abc import Callable, Iterator, Sequence
from typing import Any

from mrdamper.atomic import handler_during, signals_deferred
from mrdamper.errors import MrdamperError
from mrdamper.robust.allocator import freeze_long_lived, keep_freed_memory
from mrdamper.robust.batch import BatchResult, BatchTask, evaluate_batch, fingerprint, nominal, prepared, warm

SERIAL = "serial"
#: Reruns of a task that raised (a worker that died is rescheduled by Dask whatever this says).
RETRIES = 2
#: Seconds to wait for a remote scheduler to answer.
CONNECT_TIMEOUT_S = 20
#: Seconds to wait for a remote scheduler to have a worker.
WORKER_TIMEOUT_S = 30
#: Environment of the local cluster's worker processes: one thread for BLAS, OpenMP and numba.
SINGLE_THREADED = {"OMP_NUM_THREADS": "1", "MKL_NUM_THREADS": "1", "OPENBLAS_NUM_THREADS": "1",
                   "NUMBA_NUM_THREADS": "1"}

#: The Dask setting the local cluster drops (None keeps it out of the workers' environment).
DROPPED_DASK_SETTING = "distributed.nanny.pre-spawn-environ.MALLOC_TRIM_THRESHOLD_"
#: The worker's statistical profiler (its event loop samples the task thread's stack every 10 ms,
#: for the dashboard's profile page), which the local cluster turns off.
PROFILER_SETTING = "distributed.worker.profile.enabled"
#: What else the local cluster's scheduler, nannies and workers check less often than Dask's
#: defaults: the event loops' health tick (every 20 ms), the system monitor (500 ms, the
#: dashboard's CPU and memory plots) and the workers' memory monitor (100 ms). Idle, with Dask's
#: defaults, the command's process used 5.6 % of a core and each of 2 workers 2.4-2.6 %, with
#: these 0.9 % and 0.3 % (2026-12-25, 8 s idle after a 3 s settle).
QUIET_SETTINGS = {"distributed.admin.tick.interval": "1s", "distributed.admin.system-monitor.interval": "5s",
                  "distributed.worker.memory.monitor-interval": "500ms"}

#: What a worker of a study needs (the end of the errors that refuse one).
WORKER_NEEDS = ("every worker needs this mrdamper with the robust extra, the project at the same path and the same "
                "libraries")

Progress = Callable[[int, int], None]


class ClusterError(MrdamperError, RuntimeError):
    """Dask is not installed, the scheduler cannot be reached, or its workers disagree."""


def describe(scheduler: str | None, workers: int | None) -> str:
    """Where a study runs, in words."""
    if scheduler == SERIAL:
        return "this process (serial)"
    if scheduler is None:
        count = workers or os.cpu_count() or 1
        return f"a local Dask cluster of {count} worker process{'es' if count != 1 else ''}"
    return f"the Dask scheduler at {scheduler}"


def run_batches(tasks: Sequence[BatchTask], *, scheduler: str | None = None, workers: int | None = None,
                progress: Progress | None = None) -> list[BatchResult]:
    """Evaluate every batch; results in the order of ``tasks``. A serial run sets this process's
    allocator for the rest of its life (:func:`~mrdamper.robust.allocator.keep_freed_memory`),
    as every Dask task sets its worker's, but freezes nothing: it may run in a process that lives
    on (a notebook, a test session), whose cyclic garbage a freeze would keep."""
    if not tasks:
        return []
    report = progress or (lambda done, total: None)
    if scheduler == SERIAL:
        keep_freed_memory()
        results = []
        for task in tasks:
            results.append(evaluate_batch(task))
            report(len(results), len(tasks))
        return results
    distributed = _distributed()
    if scheduler is None:
        with local_cluster(workers) as cluster, distributed.Client(cluster) as client:
            return _on_client(client, tasks, report)
    _probe(scheduler)
    try:
        client = distributed.Client(scheduler, timeout=f"{CONNECT_TIMEOUT_S}s")
    except (OSError, TimeoutError, ValueError) as err:
        raise ClusterError(f"cannot reach the Dask scheduler at {scheduler}: {err}") from None
    with client:
        try:
            client.wait_for_workers(1, timeout=WORKER_TIMEOUT_S)
        except TimeoutError:
            raise ClusterError(f"the Dask scheduler at {scheduler} has no worker (waited {WORKER_TIMEOUT_S} s); "
                               f"start one with: dask worker {scheduler}") from None
        return _on_client(client, tasks, report)


def _probe(scheduler: str) -> None:
    """ClusterError at once when nothing listens at a ``tcp://host:port`` address (Dask's client
    would retry a refused connection for its whole timeout); other addresses are left to Dask."""
    parts = urllib.parse.urlsplit(scheduler)
    try:
        host, port = parts.hostname, parts.port
    except ValueError:  # a port that is not a number: Dask says so
        return
    if parts.scheme != "tcp" or host is None or port is None:
        return
    try:
        with socket.create_connection((host, port), timeout=CONNECT_TIMEOUT_S):
            pass
    except OSError as err:
        raise ClusterError(f"cannot reach the Dask scheduler at {scheduler}: {err.strerror or err}") from None


@contextlib.contextmanager
def local_cluster(workers: int | None = None) -> Iterator[Any]:
    """The ``distributed.LocalCluster`` a study without a scheduler address runs on: ``workers``
    processes (default one per core) of one thread each, single-threaded BLAS and numba, glibc's
    own malloc trimming in place of Dask's (:data:`DROPPED_DASK_SETTING`), no statistical
    profiler (:data:`PROFILER_SETTING`) and fewer health and memory checks (:data:`QUIET_SETTINGS`);
    closed on exit."""
    distributed = _distributed()
    import dask  # noqa: PLC0415 - installed with distributed

    count = workers or os.cpu_count() or 1
    # ":0": the scheduler's HTTP server (which runs even without a dashboard) on a free port, so
    # that two studies, or a study and a test, can run on one machine (None means port 8787)
    # the settings reach the workers through each nanny's own configuration (a deep copy: the
    # nanny keeps a shallow one, which dask.config.set's exit would turn back, and a worker it
    # restarts would have the profiler again); the caller has its own settings back at once
    cluster = None
    try:
        with dask.config.set({DROPPED_DASK_SETTING: None, PROFILER_SETTING: False, **QUIET_SETTINGS}), \
                _start_up_shielded():
            own = {"distributed": copy.deepcopy(dask.config.get("distributed"))}
            cluster = distributed.LocalCluster(n_workers=count, threads_per_worker=1, processes=True,
                                               dashboard_address=":0", silence_logs=logging.CRITICAL,
                                               env=SINGLE_THREADED, config=own)
    except BaseException:  # a Ctrl-C deferred until the workers were up, or a failed start
        if cluster is not None:
            cluster.close()
        raise
    with cluster:
        yield cluster


@contextlib.contextmanager
def _start_up_shielded() -> Iterator[None]:
    """While the local cluster starts its worker processes: a SIGINT or SIGTERM this process gets
    is deferred, and raised again once the workers are up (:func:`~mrdamper.atomic.
    signals_deferred`; the caller then closes the cluster), and SIGINT is blocked in the threads
    started meanwhile, so the worker processes they spawn keep it blocked for their lives. A
    Ctrl-C reaches the whole process group, and only the command itself should handle it, closing
    the cluster, rather than every worker printing its traceback; nor may it be lost while the
    workers start, which takes seconds on a loaded machine. The multiprocessing resource tracker
    is started first, because starting it unblocks the signals in the thread that starts it.
    Without ``pthread_sigmask`` (Windows) SIGINT is ignored during the start instead; a Ctrl-C
    then is lost, and whether the workers take one is not checked there (on POSIX an ignored
    signal stays ignored in a child; Windows does not carry it over)."""
    if not hasattr(signal, "pthread_sigmask"):
        with handler_during(signal.SIGINT, signal.SIG_IGN):
            yield
        return
    from multiprocessing import resource_tracker  # noqa: PLC0415 - only with a local cluster

    resource_tracker.ensure_running()
    with signals_deferred():
        previous = signal.pthread_sigmask(signal.SIG_BLOCK, {signal.SIGINT})
        try:
            yield
        finally:
            signal.pthread_sigmask(signal.SIG_SETMASK, previous)  # a pending SIGINT is deferred here


def evaluate_on_worker(task: BatchTask, expected: str | None = None) -> BatchResult:
    """:func:`~mrdamper.robust.batch.evaluate_batch` on one numba thread, with freed memory kept
    for reuse (:func:`~mrdamper.robust.allocator.keep_freed_memory`): the function a Dask task
    runs. numba's thread count is per calling thread, so it is set here, in the thread that runs
    the batch, whatever the worker's environment says. Given the ``expected`` fingerprint of the
    nominal results (the client's), a worker whose own differs refuses the batch: one that joined
    the cluster after the study's check of the workers cannot slip other results in."""
    import numba  # noqa: PLC0415 - loaded by the model anyway

    keep_freed_memory()
    if numba.get_num_threads() != 1:
        numba.set_num_threads(1)
    if expected is not None and _warm_frozen(task.root, task.variant, task.paths, task.held) != expected:
        raise ClusterError(f"this worker gives the nominal design other results than the command: {WORKER_NEEDS}")
    return evaluate_batch(task)


def prepare_worker(root: str | None, variant: str | None, paths: tuple[str, ...], held: tuple[str, ...] = ()
                   ) -> str:
    """:func:`~mrdamper.robust.batch.warm` with freed memory kept for reuse first, so that the
    worker's nominal evaluation already runs under the settings its tasks make, and what it
    prepared then frozen out of the garbage collector's walks
    (:func:`~mrdamper.robust.allocator.freeze_long_lived`): the function ``Client.run`` calls on
    every worker. Returns the fingerprint of its nominal results."""
    keep_freed_memory()
    return _warm_frozen(root, variant, paths, held)


_PREPARING = threading.Lock()


def _warm_frozen(root: str | None, variant: str | None, paths: tuple[str, ...], held: tuple[str, ...]) -> str:
    """:func:`~mrdamper.robust.batch.warm`, and :func:`~mrdamper.robust.allocator.freeze_long_lived`
    whenever that prepared the study afresh (:func:`prepare_worker`, the first task of a worker
    that joined or was restarted later, a study prepared again after the cache let it go). One
    thread at a time: the task threads of a worker that joins late would otherwise each build
    the study, and a freeze would keep the copies the cache then drops."""
    with _PREPARING:
        built = prepared.cache_info().misses
        found = warm(root, variant, paths, held)
        if prepared.cache_info().misses != built:
            freeze_long_lived()
    return found


def _check_workers(seen: dict[str, object], expected: str) -> None:
    """ClusterError unless every worker prepared the study (``seen``: address -> the fingerprint
    of its nominal results, or the exception it raised) and gives the nominal design what this
    process does (``expected``): results that depend on the worker would not be the same bits on
    every cluster."""
    for address, found in sorted(seen.items()):
        if isinstance(found, BaseException):
            raise ClusterError(f"the worker at {address} cannot prepare the study: {found} ({WORKER_NEEDS})")
    differ = sorted(address for address, found in seen.items() if found != expected)
    if differ:
        raise ClusterError(f"{len(differ)} of {len(seen)} workers give the nominal design other results than this "
                           f"process (first: {differ[0]}): {WORKER_NEEDS}")


def _distributed() -> Any:  # noqa: ANN401 - the module
    try:
        import distributed  # noqa: PLC0415 - optional extra, heavy import
    except ImportError:
        raise ClusterError("a Dask run needs the robust extra: pip install 'mrdamper[robust]' (in a checkout: "
                           "pip install -e '.[robust]'), or pass --scheduler serial") from None
    return distributed


def _on_client(client: Any, tasks: Sequence[BatchTask], report: Progress) -> list[BatchResult]:  # noqa: ANN401
    distributed = _distributed()
    first = tasks[0]
    seen = client.run(prepare_worker, first.root, first.variant, first.paths, first.held, on_error="return")
    expected = fingerprint(nominal(first.root, first.variant))
    _check_workers(seen, expected)
    run = uuid.uuid4().hex[:12]
    futures = [client.submit(evaluate_on_worker, task, expected, key=f"mrdamper-robust-{run}-{i:06d}",
                             retries=RETRIES, pure=False) for i, task in enumerate(tasks)]
    position = {future.key: i for i, future in enumerate(futures)}
    results: list[BatchResult | None] = [None] * len(tasks)
    done = 0
    for future in distributed.as_completed(futures):
        i = position[future.key]
        if results[i] is None:
            results[i] = future.result()
            done += 1
            report(done, len(tasks))
        future.release()
    missing = [i for i, r in enumerate(results) if r is None]
    if missing:
        raise ClusterError(f"{len(missing)} batches never returned (first: {missing[0]})")
    return results  # type: ignore[return-value]


__all__ = ["CONNECT_TIMEOUT_S", "DROPPED_DASK_SETTING", "PROFILER_SETTING", "RETRIES", "SERIAL", "SINGLE_THREADED",
           "WORKER_NEEDS", "WORKER_TIMEOUT_S", "ClusterError", "describe", "evaluate_on_worker", "local_cluster",
           "prepare_worker", "run_batches"]
