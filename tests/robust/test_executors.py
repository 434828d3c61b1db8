"""Threads and memory of the batches: a Dask task runs its batch on one numba thread whatever its
worker's environment says, and the local cluster's workers start single-threaded and with
glibc's own malloc trimming (not Dask's)."""

from __future__ import annotations

import os
import signal
import subprocess
import threading
import time
from pathlib import Path

import numba
import numpy as np
import pytest

from mrdamper.cli import main
from mrdamper.robust import executors
from mrdamper.robust.batch import evaluate_batch, nominal, nominal_overrides
from mrdamper.robust.document import load_study, study_path
from mrdamper.robust.executors import (
    DROPPED_DASK_SETTING,
    PROFILER_SETTING,
    QUIET_SETTINGS,
    SINGLE_THREADED,
    evaluate_on_worker,
    local_cluster,
)
from mrdamper.robust.study import batches, draw_inputs


def _first_task(root: Path):  # noqa: ANN202 - a BatchTask
    key = str(root.resolve())
    base = nominal(key, None)
    study = load_study(study_path(base.project.root), base.project.model).with_plan(samples=40)
    _, _, inputs = draw_inputs(study, nominal_overrides(base, study.paths))
    return batches(key, None, study, inputs)[0]


@pytest.mark.skipif(numba.config.NUMBA_NUM_THREADS < 2, reason="numba has one thread here anyway")
def test_a_task_runs_its_batch_on_one_numba_thread_and_gives_the_serial_arrays(linear_project: Path) -> None:
    task = _first_task(linear_project)
    seen: dict[str, object] = {}

    def worker_thread() -> None:  # numba's thread count belongs to the calling thread
        numba.set_num_threads(numba.config.NUMBA_NUM_THREADS)  # a `dask worker` with numba's default
        seen["before"] = numba.get_num_threads()
        seen["result"] = evaluate_on_worker(task)
        seen["after"] = numba.get_num_threads()

    thread = threading.Thread(target=worker_thread)
    thread.start()
    thread.join()
    assert seen["before"] == numba.config.NUMBA_NUM_THREADS and seen["after"] == 1
    serial = evaluate_batch(task)
    result = seen["result"]
    assert result.start == serial.start and result.messages == serial.messages and result.errors == serial.errors
    for name in ("statuses", "values", "margins"):
        assert np.array_equal(getattr(result, name), getattr(serial, name), equal_nan=True), name


def test_the_local_cluster_starts_workers_with_one_blas_and_numba_thread_and_no_malloc_trim(
        monkeypatch: pytest.MonkeyPatch) -> None:
    distributed = pytest.importorskip("distributed")
    import dask  # noqa: PLC0415

    monkeypatch.delenv("MALLOC_TRIM_THRESHOLD_", raising=False)
    assert dask.config.get(DROPPED_DASK_SETTING) is not None  # Dask's default, which a worker would get

    def environment() -> dict[str, object]:
        import os  # noqa: PLC0415 - runs in the worker

        import numba  # noqa: PLC0415

        names = (*SINGLE_THREADED, "MALLOC_TRIM_THRESHOLD_")
        return {"numba": numba.get_num_threads(), "profiler": dask.config.get(PROFILER_SETTING),
                **{key: dask.config.get(key) for key in QUIET_SETTINGS},
                "sigint blocked": signal.SIGINT in signal.pthread_sigmask(signal.SIG_BLOCK, []),
                **{k: os.environ.get(k) for k in names}}

    caller = dask.config.get(PROFILER_SETTING), dask.config.get(DROPPED_DASK_SETTING)
    with local_cluster(2) as cluster, distributed.Client(cluster) as client:
        seen = client.run(environment)
        during = dask.config.get(PROFILER_SETTING), dask.config.get(DROPPED_DASK_SETTING)
        periods = {k: cluster.scheduler.periodic_callbacks[k].callback_time for k in ("tick", "monitor")}
        client.restart()  # as the nannies restart workers that died
        again = client.run(environment)
    assert len(seen) == 2 and len(again) == 2
    for found in (*seen.values(), *again.values()):
        assert found == {"numba": 1, "profiler": False, "sigint blocked": True, **SINGLE_THREADED,
                         "MALLOC_TRIM_THRESHOLD_": None, **QUIET_SETTINGS}
    assert during == caller  # the caller keeps its own settings while the study runs
    assert periods == {"tick": 1000, "monitor": 5000}  # the scheduler, in this process, checks less often too
    assert dask.config.get(DROPPED_DASK_SETTING) is not None  # the setting is back for other clusters
    assert "MALLOC_TRIM_THRESHOLD_" not in os.environ


@pytest.mark.skipif(not Path("/proc/self/status").exists(), reason="reads a process's signal mask from /proc")
def test_a_ctrl_c_while_the_workers_start_is_held_until_they_are_up() -> None:
    """What the local cluster's start-up runs under: the signal is raised after the block, not
    in it and not lost, a process started in it has SIGINT blocked, and this thread's mask and
    handler are back afterwards."""
    handler, mask = signal.getsignal(signal.SIGINT), signal.pthread_sigmask(signal.SIG_BLOCK, [])
    reached = []
    done = threading.Event()
    older = threading.Thread(target=done.wait)  # started before, as numba's pool: the signal may reach it
    older.start()
    try:
        with pytest.raises(KeyboardInterrupt), executors._start_up_shielded():
            os.kill(os.getpid(), signal.SIGINT)
            time.sleep(0.05)  # Python runs the handler in this thread soon after
            child = subprocess.run(["grep", "SigBlk", "/proc/self/status"], capture_output=True, text=True,
                                   check=True)
            reached.append(int(child.stdout.split()[1], 16))
    finally:
        done.set()
        older.join()
    assert reached and reached[0] & (1 << (signal.SIGINT - 1))
    assert signal.getsignal(signal.SIGINT) is handler and signal.pthread_sigmask(signal.SIG_BLOCK, []) == mask


def test_a_scheduler_without_workers_is_an_error_not_a_wait(linear_project: Path, tmp_path: Path,
                                                            monkeypatch: pytest.MonkeyPatch,
                                                            capsys: pytest.CaptureFixture) -> None:
    distributed = pytest.importorskip("distributed")
    monkeypatch.setattr(executors, "WORKER_TIMEOUT_S", 1)
    with distributed.LocalCluster(n_workers=0, processes=False, dashboard_address=":0") as empty:
        code = main(["robust", "--project", str(linear_project), "--scheduler", empty.scheduler_address,
                     "--samples", "10", "--out", str(tmp_path / "out")])
    assert code == 2
    err = capsys.readouterr().err
    assert f"the Dask scheduler at {empty.scheduler_address} has no worker (waited 1 s)" in err
    assert not (tmp_path / "out").exists()


def test_a_refused_connection_is_reported_at_once(linear_project: Path, tmp_path: Path,
                                                  capsys: pytest.CaptureFixture) -> None:
    import socket  # noqa: PLC0415

    with socket.socket() as taken:  # a port that was free and is closed again: nothing listens
        taken.bind(("127.0.0.1", 0))
        port = taken.getsockname()[1]
    code = main(["robust", "--project", str(linear_project), "--scheduler", f"tcp://127.0.0.1:{port}",
                 "--samples", "10", "--out", str(tmp_path / "out")])
    assert code == 2
    assert f"cannot reach the Dask scheduler at tcp://127.0.0.1:{port}: Connection refused" in capsys.readouterr().err


def test_a_worker_that_cannot_prepare_the_study_or_gives_other_results_is_refused_by_name() -> None:
    from mrdamper.errors import LoadError  # noqa: PLC0415

    executors._check_workers({"tcp://a:1": "f00d", "tcp://b:2": "f00d"}, "f00d")
    lost = LoadError("no model package (model/__init__.py) in the project", file="/srv/project")
    with pytest.raises(executors.ClusterError, match=r"the worker at tcp://b:2 cannot prepare the study: "
                       r"/srv/project: no model package .* \(every worker needs this mrdamper"):
        executors._check_workers({"tcp://a:1": "f00d", "tcp://b:2": lost}, "f00d")
    with pytest.raises(executors.ClusterError, match=r"1 of 2 workers give the nominal design other results than "
                       r"this process \(first: tcp://b:2\)"):
        executors._check_workers({"tcp://a:1": "f00d", "tcp://b:2": "beef"}, "f00d")


def test_the_fingerprint_follows_every_nominal_number_to_the_bit(linear_project: Path) -> None:
    import dataclasses  # noqa: PLC0415

    from mrdamper.robust.batch import fingerprint  # noqa: PLC0415

    base = nominal(str(linear_project.resolve()), None)
    first = base.verdicts[1]
    assert first.value is not None
    nudged = dataclasses.replace(first, value=float(np.nextafter(first.value, np.inf)))
    other = dataclasses.replace(base, verdicts=[base.verdicts[0], nudged, *base.verdicts[2:]])
    assert fingerprint(base) == fingerprint(dataclasses.replace(base)) != fingerprint(other)


def test_a_task_on_a_worker_whose_nominal_results_differ_is_refused(linear_project: Path) -> None:
    from mrdamper.robust.batch import fingerprint  # noqa: PLC0415

    task = _first_task(linear_project)
    expected = fingerprint(nominal(task.root, task.variant))
    assert evaluate_on_worker(task, expected).statuses.shape[0] == task.values.shape[0]
    with pytest.raises(executors.ClusterError, match="this worker gives the nominal design other results"):
        evaluate_on_worker(task, "0123456789abcdef")
