"""Speed of the quarter-car integrators (issues 3 and 12): run `python benchmarks/simulation.py`.

Prints: seconds per 10 s Bouc-Wen step simulation for the compiled fixed-step RK4 (1 ms)
and for scipy solve_ivp (LSODA, rtol 1e-6), their ratio and the maximum zs deviation;
batch throughput in simulated seconds per wall second for 1, 100, 1,000 and 10,000
variants (with the numba threads and threading layer they ran on), and beside each the
same per second of CPU time the process used (summed over its threads: what one core gives,
little changed by other load on the machine);
the batch's deviation from a tight reference; the closed loop: time per 10 s run of every
controller compiled in the kernel and called from Python per step, and the batch
throughput of skyhook and PID beside the open loop's; peak resident memory.
"""

from __future__ import annotations

import os
import resource
import time

from mrdamper import cli

cli.limit_blas_threads()  # as the command line does, before numpy loads

import numpy as np  # noqa: E402

import numba  # noqa: E402

from mrdamper.solvers import dampers, roads  # noqa: E402
from mrdamper.solvers.quarter_car import (  # noqa: E402
    QuarterCarParams,
    _reference,
    simulate,
    simulate_batch,
)
from mrdamper.solvers.semi_active import CONTROLLER_NAMES, build_controller  # noqa: E402


def _best(fn, repeat: int = 3) -> float:  # noqa: ANN001
    times = []
    for _ in range(repeat):
        start = time.perf_counter()
        fn()
        times.append(time.perf_counter() - start)
    return min(times)


def _best_with_cpu(fn, repeat: int) -> tuple[float, float]:  # noqa: ANN001
    """(wall s, process CPU s) of the fastest of ``repeat`` runs by wall time."""
    runs = []
    for _ in range(repeat):
        start, cpu = time.perf_counter(), time.process_time()
        fn()
        runs.append((time.perf_counter() - start, time.process_time() - cpu))
    return min(runs)


def main() -> None:
    car, damper, road = QuarterCarParams(), dampers.BOUC_WEN_THESIS, roads.StepRoad()
    simulate(car, damper, road, duration_s=1.0)  # compile (cached after the first run)
    fast_s = _best(lambda: simulate(car, damper, road, duration_s=10.0, dt_s=1e-3))
    lsoda_s = _best(lambda: _reference(car, damper, road, 10000, 1e-3, None, solver="LSODA", rtol=1e-6, atol=1e-9), 1)
    fast = simulate(car, damper, road, duration_s=10.0, dt_s=1e-3)
    lsoda = _reference(car, damper, road, 10000, 1e-3, None, solver="LSODA", rtol=1e-6, atol=1e-9)
    tight = simulate(car, damper, road, duration_s=10.0, dt_s=1e-3, method="reference")
    print("single 10 s Bouc-Wen step simulation")
    print(f"  fast RK4 (1 ms, compiled)      {fast_s * 1e3:9.2f} ms")
    print(f"  solve_ivp LSODA rtol 1e-6      {lsoda_s * 1e3:9.2f} ms")
    print(f"  ratio LSODA / fast             {lsoda_s / fast_s:9.1f} x")
    print(f"  max |zs| deviation fast-LSODA  {np.max(np.abs(fast.zs - lsoda.zs)):9.2e} m")
    print(f"  max |zs| deviation fast-tight  {np.max(np.abs(fast.zs - tight.zs)):9.2e} m (DOP853 rtol 1e-10)")
    print("batch throughput (10 s Bouc-Wen step, 1 ms, zs recorded every 10 ms, sprung mass varied)")
    for n in (1, 100, 1_000, 10_000):
        cars = [QuarterCarParams(sprung_mass_kg=2000.0 + 1000.0 * i / max(1, n - 1)) for i in range(n)]
        batch_kwargs = dict(duration_s=10.0, dt_s=1e-3, record=("zs",), record_every=10)
        simulate_batch(cars[:2] if n > 1 else cars, damper, road, **batch_kwargs)
        if n == 1:
            print(f"  numba: {numba.get_num_threads()} threads, threading layer {numba.threading_layer()}, "
                  f"{os.cpu_count()} CPUs")
        wall, cpu = _best_with_cpu(lambda cars=cars, kw=batch_kwargs: simulate_batch(cars, damper, road, **kw),
                                   2 if n > 1000 else 3)
        print(f"  {n:6d} variants  {wall:8.3f} s wall  {n * 10.0 / wall:12.0f} simulated s / wall s"
              f"  ({n * 10.0 / cpu:6.0f} per CPU s)")
        if n == 10_000:
            batch = simulate_batch(cars, damper, road, **batch_kwargs)
            worst = 0.0
            for i in (0, n // 2, n - 1):
                ref = simulate(cars[i], damper, road, duration_s=10.0, dt_s=1e-2, method="reference")
                worst = max(worst, float(np.max(np.abs(batch["zs"][i] - ref.zs))))
            print(f"  max |zs| deviation of 3 batch variants from the tight reference: {worst:.2e} m")
    closed_loop(car, road)
    peak_mb = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024.0
    print(f"peak resident memory {peak_mb:.0f} MB")


def closed_loop(car: QuarterCarParams, road: roads.Road) -> None:
    """Every controller on the step, compiled and per-step Python; batches beside the open loop."""
    print("closed loop, 10 s Bouc-Wen step at 1 ms (compiled kernel / Python call per step)")
    for name in CONTROLLER_NAMES:
        controller = build_controller(name, car, dampers.BOUC_WEN_THESIS, road=road)

        def run(method: str, controller=controller) -> None:  # noqa: ANN001
            simulate(car, controller.damper, road, duration_s=10.0, dt_s=1e-3, controller=controller, method=method)

        run("rk4")
        fast, slow = _best(lambda: run("rk4")), _best(lambda: run("rk4-python"), 1)
        print(f"  {name:17s} {fast * 1e3:8.2f} ms  {slow * 1e3:8.1f} ms  ({slow / fast:5.0f} x)")
    print("batch throughput, 1000 variants (sprung mass varied), zs every 10 ms, simulated s / wall s")
    n = 1000
    cars = [QuarterCarParams(sprung_mass_kg=2000.0 + 1000.0 * i / (n - 1)) for i in range(n)]
    kwargs = dict(duration_s=10.0, dt_s=1e-3, record=("zs",), record_every=10)
    open_wall = _best(lambda: simulate_batch(cars, dampers.BOUC_WEN_THESIS, road, **kwargs), 2)
    print(f"  {'open loop':17s} {n * 10.0 / open_wall:12.0f}")
    for name in ("skyhook", "pid", "pid-mr", "lqr"):
        ctrls = [build_controller(name, c, dampers.BOUC_WEN_THESIS, road=road) for c in cars[:1]] * n
        ctrl_damper = ctrls[0].damper
        simulate_batch(cars[:2], ctrl_damper, road, controllers=ctrls[:2], **kwargs)
        wall = _best(lambda ctrls=ctrls, d=ctrl_damper: simulate_batch(cars, d, road, controllers=ctrls, **kwargs), 2)
        print(f"  {name:17s} {n * 10.0 / wall:12.0f}  ({open_wall / wall:4.2f} of the open loop)")


if __name__ == "__main__":
    main()
