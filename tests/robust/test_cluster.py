"""Dask clusters: a scheduler and a worker started with Dask's own commands as separate
processes, and a worker killed mid-study. Both must give the serial run's results exactly."""

from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
import time
from collections.abc import Iterator
from pathlib import Path

import numpy as np
import pytest

from mrdamper.cli import main
from mrdamper.robust.study import run_study

distributed = pytest.importorskip("distributed")
DASK = Path(sys.executable).parent / "dask"
STARTUP_S = 60


def _stop(process: subprocess.Popen) -> None:
    if process.poll() is None:
        process.terminate()
        try:
            process.wait(timeout=20)
        except subprocess.TimeoutExpired:
            process.kill()
            process.wait()


@pytest.fixture
def dask_cluster(tmp_path: Path) -> Iterator[str]:
    """``dask scheduler`` and ``dask worker`` (two processes) on localhost; yields the address."""
    file = tmp_path / "scheduler.json"
    logs = (tmp_path / "scheduler.log").open("w"), (tmp_path / "worker.log").open("w")
    # --dashboard-address :0: the scheduler's HTTP server runs even with --no-dashboard, on 8787 by default
    scheduler = subprocess.Popen([str(DASK), "scheduler", "--host", "127.0.0.1", "--port", "0", "--no-dashboard",
                                  "--dashboard-address", ":0", "--scheduler-file", str(file)],
                                 stdout=logs[0], stderr=subprocess.STDOUT)
    worker = None
    try:
        deadline = time.monotonic() + STARTUP_S
        while not file.exists() and time.monotonic() < deadline:
            time.sleep(0.2)
        address = json.loads(file.read_text())["address"]
        worker = subprocess.Popen([str(DASK), "worker", address, "--nworkers", "2", "--nthreads", "1",
                                   "--no-dashboard"], stdout=logs[1], stderr=subprocess.STDOUT)
        with distributed.Client(address, timeout="30s") as client:
            client.wait_for_workers(2, timeout=STARTUP_S)
        yield address
    finally:
        if worker is not None:
            _stop(worker)
        _stop(scheduler)
        for log in logs:
            log.close()


@pytest.mark.slow
def test_a_remote_scheduler_gives_the_serial_reports_byte_for_byte(linear_project: Path, tmp_path: Path,
                                                                   dask_cluster: str) -> None:
    common = ["robust", "--project", str(linear_project), "--samples", "600"]
    assert main([*common, "--scheduler", "serial", "--out", str(tmp_path / "serial")]) == 1
    assert main([*common, "--scheduler", dask_cluster, "--out", str(tmp_path / "remote")]) == 1
    for name in ("robustness.json", "robustness.csv", "robustness.html", "histograms/REQ-L-001.png"):
        assert (tmp_path / "serial" / name).read_bytes() == (tmp_path / "remote" / name).read_bytes(), name


@pytest.mark.slow
def test_a_worker_killed_mid_study_is_replaced_and_every_sample_counted_once(linear_project: Path) -> None:
    text = (linear_project / "robustness" / "default.yaml").read_text().replace("batch: 500", "batch: 2")
    (linear_project / "robustness" / "default.yaml").write_text(text)
    serial = run_study(linear_project, "slow", samples=40, scheduler="serial")  # PAR-LINE sleeps 50 ms
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=":0",
                                  silence_logs=50) as cluster, distributed.Client(cluster) as client:
        before = set(client.run(os.getpid).values())
        killed: list[int] = []
        killed_after: list[int] = []

        def kill_one(done: int, total: int) -> None:
            if not killed:
                victim = sorted(client.run(os.getpid).values())[0]
                os.kill(victim, signal.SIGKILL)
                killed.append(victim)
                killed_after.append(total - done)  # batches still to come

        result = run_study(linear_project, "slow", samples=40, scheduler=cluster.scheduler_address,
                           progress=kill_one)
        client.wait_for_workers(2, timeout=STARTUP_S)
        after = set(client.run(os.getpid).values())
    assert killed and killed[0] in before and killed[0] not in after  # the nanny started a new worker
    assert killed_after[0] >= 15  # killed after the first of 20 batches, with both workers busy
    assert result.statuses.shape == (40, 3)
    for name in ("inputs", "statuses", "values", "margins"):
        assert np.array_equal(getattr(serial, name), getattr(result, name), equal_nan=True), name


@pytest.mark.slow
@pytest.mark.parametrize("after_s", [0.0, 3.0], ids=["while-the-workers-start", "mid-study"])
def test_ctrl_c_stops_a_local_cluster_study_with_one_line_and_no_worker_left(linear_project: Path, tmp_path: Path,
                                                                            after_s: float) -> None:
    """A Ctrl-C as soon as the worker processes exist (they take a second or more to import and
    join: the command defers it until they are up), or once they run their batches."""
    psutil = pytest.importorskip("psutil")
    out = tmp_path / "out"
    command = [str(Path(sys.executable).parent / "mrdamper"), "robust", "--project", str(linear_project),
               "--variant", "slow", "--samples", "2000", "--workers", "2", "--out", str(out)]
    study = subprocess.Popen(command, stdout=subprocess.PIPE, stderr=subprocess.PIPE, start_new_session=True)
    try:
        parent = psutil.Process(study.pid)
        deadline = time.monotonic() + STARTUP_S
        while len(parent.children(recursive=True)) < 3 and time.monotonic() < deadline:  # 2 workers + a tracker
            time.sleep(0.2)
        time.sleep(after_s)
        workers = parent.children(recursive=True)
        os.killpg(study.pid, signal.SIGINT)  # what a terminal's Ctrl-C does
        _, err = study.communicate(timeout=60)
    finally:
        _stop(study)
    assert study.returncode == -signal.SIGINT  # the console script ends by the signal, as a shell expects
    assert err.decode() == "error: interrupted; nothing was left half-written\n"
    assert not out.exists()
    _, alive = psutil.wait_procs(workers, timeout=20)
    assert alive == []
