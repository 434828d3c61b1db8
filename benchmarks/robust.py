"""Speed of robust verification on the built-in project (default study, optimized variant).

Prints, with ``python benchmarks/robust.py [--per-sample B] [--per-worker N] [--repeat K] [--full]``:

1. the cost of one sample of a batch against one warm deterministic evaluation (numba kernels
   compiled, no cached result) of every requirement, both in this process on one numba thread and
   with freed memory kept for reuse and the prepared study frozen out of the garbage collector's
   walks, as a study's worker runs (medians of ``K`` evaluations and of
   ``K`` batches), with nothing held and with the study's held usages (the PID design, the skyhook
   band), against the target (within 3 x the warm evaluation divided by the number of
   requirements); the share of the warm evaluation its compiled RK4 loops take, against the share
   of it the target allows a whole sample; and the share of a sample the FEM cross-check of the
   magnetics takes (the usages typed ``MagneticsCrossCheck``: three currents of one geometry), in
   one batch and in a loop of
   one evaluation per sample; where a sample's time goes, block by block; and the time of the
   compiled quarter-car RK4 loops alone, per sample (the floor no batching of the rest can go
   below) against the same target, and by damper model and controller;
2. the throughput of a local Dask cluster of 1 and of 2 worker processes, started as
   ``mrdamper robust`` starts them (:func:`mrdamper.robust.executors.local_cluster`; workers loaded
   and the nominal design evaluated before the clock starts, the start-up printed apart), both
   clusters up at once and their ``K`` runs alternating, so that the machine's changes of speed
   fall on both; the best run of each and their ratio, and the median ratio of the runs paired
   in time (target >= 1.7), with the workers' CPU time as a share of their cores' wall time and
   their CPU time a sample (what the ratio is made of);
3. the time 1,000 samples of every requirement take on 2 workers (target <= 5 min): measured
   with ``--full``, otherwise projected from the 2-worker throughput.

The machine is shared: read the shares and ratios, and best-of-K, rather than absolute seconds.
"""

from __future__ import annotations

import argparse
import collections
import contextlib
import os
import statistics
import time
from collections.abc import Iterator

from mrdamper import cli

cli.limit_blas_threads()  # as the command line does, before numpy loads

import numpy as np  # noqa: E402

from mrdamper.robust.allocator import freeze_long_lived, keep_freed_memory  # noqa: E402
from mrdamper.robust.batch import (  # noqa: E402
    BatchTask,
    ResultStore,
    SampleCache,
    evaluate_batch,
    nominal,
    nominal_overrides,
    prepared,
)
from mrdamper.robust.document import Study, load_study, study_path  # noqa: E402
from mrdamper.robust.executors import local_cluster, prepare_worker, run_batches  # noqa: E402
from mrdamper.robust.study import batches, draw_inputs, run_study  # noqa: E402
from mrdamper.sysml.elements import ConstraintUsage  # noqa: E402
from mrdamper.sysml.evaluator import Evaluator  # noqa: E402
from mrdamper.verify.verdicts import judge  # noqa: E402

TARGET_SAMPLES = 1000
TARGET_SECONDS = 300.0
TARGET_SPEEDUP = 1.7
TARGET_SAMPLE_FACTOR = 3.0
FEM_BLOCK = "MagneticsCrossCheck"  # model/magnetics_check.py: network against the axisymmetric FEM


def _samples(count: int) -> tuple[Study, np.ndarray]:
    """The default study (its plan asking for ``count`` samples) and its input sample."""
    base = nominal(None, None)
    study = load_study(study_path(base.project.root), base.project.model).with_plan(samples=count)
    _, _, inputs = draw_inputs(study, nominal_overrides(base, study.paths))
    return study, inputs


def per_sample_cost(count: int, repeat: int = 3) -> None:
    """Item 1: one sample (of a batch of ``count``) against one warm evaluation of every requirement,
    both on one numba thread, as a worker of the study runs (``prange`` would otherwise spread a
    batch's open-loop runs over the cores and the floor would count wall time, not a core's); the
    medians of ``repeat`` warm evaluations and, with the study's held usages, of ``repeat`` batches
    of other samples (the machine's speed varies from run to run)."""
    import numba  # noqa: PLC0415 - loaded by the model anyway

    numba.set_num_threads(1)
    keep_freed_memory()  # as every task of a study does
    started = time.perf_counter()
    base = nominal(None, None)
    print(f"load + nominal evaluation: {time.perf_counter() - started:.1f} s "
          f"({len(base.requirement_ids)} requirements, variant {base.project.variant})")
    runs, kernel_runs = [], []
    for _ in range(repeat):
        with kernel_clock() as by_kind:
            started = time.perf_counter()
            evaluation = Evaluator(cache=ResultStore()).evaluate(base.project.model)  # type: ignore[arg-type]
            judge(base.project.model, evaluation)
            runs.append(time.perf_counter() - started)
        kernel_runs.append(_totals(by_kind))
    verify_s = statistics.median(runs)
    study, inputs = _samples(count * repeat)
    n = len(base.requirement_ids)
    print(f"one warm evaluation of every requirement, no cached result: {verify_s:.2f} s, the median of {repeat} "
          f"({min(runs):.2f}-{max(runs):.2f} s; {1e3 * verify_s / n:.1f} ms per requirement)")
    share = statistics.median(k[2] / r for k, r in zip(kernel_runs, runs, strict=True))
    allowed = 100 * TARGET_SAMPLE_FACTOR / n
    print(f"  of which the compiled quarter-car RK4 loops: {kernel_runs[0][1]:,.0f} steps, {100 * share:.1f} % of the "
          f"evaluation (the median of {repeat}), where the target allows a whole sample {allowed:.1f} % of it "
          f"({TARGET_SAMPLE_FACTOR:g} / {n})")
    sample_s = 0.0
    for held in ((), study.held):
        prepared(None, None, study.paths, held)
        freeze_long_lived()  # as a worker prepared for the study does
        times = []
        for k in range(repeat if held else 1):
            started = time.perf_counter()
            evaluate_batch(BatchTask(None, None, study.paths, held, inputs[k * count:(k + 1) * count], k * count))
            times.append((time.perf_counter() - started) / count)
        sample_s = statistics.median(times)
        print(f"one sample of every requirement, holding {', '.join(held) or 'nothing'} (the median of {len(times)} "
              f"batch(es) of {count}: {', '.join(f'{1e3 * t:.0f}' for t in times)} ms, this process): "
              f"{sample_s:.3f} s ({1e3 * sample_s / n:.1f} ms per requirement) = "
              f"{sample_s / verify_s:.2f} x the warm evaluation")
    target_s = TARGET_SAMPLE_FACTOR * verify_s / n
    print(f"target: a sample within {TARGET_SAMPLE_FACTOR:g} x the warm evaluation / its {n} requirements = "
          f"{1e3 * target_s:.0f} ms; the study's sample: {1e3 * sample_s:.0f} ms, "
          f"{'met' if sample_s <= target_s else 'not met'} ({sample_s / target_s:.1f} x the target)")
    fem_share(study, inputs[:count])
    kernel_floor(study, inputs[:count], target_s, kernel_runs[0][1])


def fem_share(study: Study, inputs: np.ndarray) -> None:
    """The time of the FEM cross-check usages per sample (one geometry, its currents; the study's
    held usages) and their share of the sample, from the evaluator's own node times, in one batch
    and in a loop of one evaluation per sample (no batch function: every field solved from A = 0)."""
    ready = prepared(None, None, study.paths, study.held)
    fem = [u.id for u in ready.model.elements(ConstraintUsage) if u.type == FEM_BLOCK]
    samples = [{p: float(v) for p, v in zip(study.paths, row, strict=True)} for row in inputs]
    for how in ("one batch", "a loop of evaluations"):
        started = time.perf_counter()
        if how == "one batch":
            evaluator = Evaluator(cache=SampleCache(ready.nominal.cache), keep_series=False)  # type: ignore[arg-type]
            evaluations = evaluator.evaluate_batch(ready.model, samples, reference=ready.reference)
        else:
            evaluations = [Evaluator(cache=SampleCache(ready.nominal.cache), keep_series=False).evaluate(  # type: ignore[arg-type]
                ready.model, sample) for sample in samples]
        for evaluation in evaluations:
            judge(ready.model, evaluation)
        total_s = (time.perf_counter() - started) / len(samples)
        fem_s = sum(e.nodes[i].seconds for e in evaluations for i in fem if e.nodes[i].computed) / len(samples)
        print(f"{how}: {1e3 * total_s:.0f} ms a sample, of which the FEM cross-check ({len(fem)} currents of "
              f"one geometry, {', '.join(sorted(fem))}) {1e3 * fem_s:.0f} ms = {100 * fem_s / total_s:.0f} %")
        if how == "one batch":
            by_block: collections.Counter[str] = collections.Counter()
            for evaluation in evaluations:
                for node, result in evaluation.nodes.items():
                    if result.computed:
                        by_block[ready.model.element(node).type] += result.seconds / len(samples)
            print("  by block (ms a sample): " + ", ".join(f"{block} {1e3 * seconds:.1f}"
                                                          for block, seconds in by_block.most_common(8)))


@contextlib.contextmanager
def kernel_clock() -> Iterator[collections.defaultdict[tuple[int, int, int], list[float]]]:
    """Time every call of :func:`mrdamper.solvers.integrators.batch` (every simulation's compiled
    RK4 loop) made inside the block: yields {(damper kind, controller code, variants a call):
    [calls, variant steps, seconds]}, filled as the calls return."""
    from mrdamper.solvers import integrators  # noqa: PLC0415

    kernel = integrators.batch
    by_kind: collections.defaultdict[tuple[int, int, int], list[float]] = collections.defaultdict(lambda: [0, 0, 0.0])

    def timed(*args: object, **kwargs: object) -> object:
        started = time.perf_counter()
        try:
            return kernel(*args, **kwargs)
        finally:
            variants, steps = args[0].shape[0], args[7].shape[2]  # type: ignore[attr-defined]
            entry = by_kind[(int(args[2]), int(args[4]), variants)]  # type: ignore[call-overload] # kind, controller
            entry[0] += 1
            entry[1] += variants * steps
            entry[2] += time.perf_counter() - started

    integrators.batch = timed
    try:
        yield by_kind
    finally:
        integrators.batch = kernel


def _totals(by_kind: collections.defaultdict[tuple[int, int, int], list[float]]) -> tuple[float, float, float]:
    """(kernel calls, variant steps, seconds) over every entry of :func:`kernel_clock`'s record."""
    calls, steps, spent = (sum(e[i] for e in by_kind.values()) for i in range(3))
    return calls, steps, spent


def kernel_floor(study: Study, inputs: np.ndarray, target_s: float, evaluation_steps: float) -> None:
    """The compiled quarter-car RK4 loops' own time in one batch of the study (timed around each
    call of :func:`mrdamper.solvers.integrators.batch`, every simulation's kernel), per sample,
    against the per-sample target: a floor that batching the rest of the evaluation cannot lower;
    its steps a sample against the ``evaluation_steps`` of one warm evaluation;
    and the same by damper model and controller (the designed damper's ``tanh`` and the stages'
    chain of divisions are where a step's time goes)."""
    from mrdamper.solvers import integrators  # noqa: PLC0415
    from mrdamper.solvers.dampers import DAMPER_KINDS  # noqa: PLC0415

    with kernel_clock() as by_kind:
        evaluate_batch(BatchTask(None, None, study.paths, study.held, inputs, 0))
    count = inputs.shape[0]
    calls, steps, spent = _totals(by_kind)
    if not steps:
        print("the compiled quarter-car RK4 loops: not called (every simulation ran another way)")
        return
    print(f"the compiled quarter-car RK4 loops alone: {calls / count:.1f} kernel calls and {steps / count:,.0f} "
          f"steps a sample in {1e3 * spent / count:.0f} ms ({1e9 * spent / steps:.0f} ns a step) = "
          f"{spent / count / target_s:.1f} x the per-sample target by themselves; "
          f"{'the same steps as' if steps / count == evaluation_steps else 'against'} the warm evaluation's "
          f"{evaluation_steps:,.0f}")
    kinds = {cls.kind: name for name, cls in DAMPER_KINDS.items()}
    controllers = {code: name for name, code in integrators.CONTROLLER_CODES.items()}
    for (kind, controller, variants), (n, k_steps, seconds) in sorted(by_kind.items(), key=lambda e: -e[1][2]):
        print(f"  {kinds.get(kind, kind)} damper, controller {controllers[controller]}, {variants} variant(s) a call: "
              f"{k_steps / count:,.0f} steps a sample in {1e3 * seconds / count:.1f} ms "
              f"({1e9 * seconds / k_steps:.0f} ns a step, {n / count:.1f} calls)")


def throughputs(count: int, repeat: int = 1) -> tuple[float, float, float]:
    """Samples per second of local clusters of 1 and of 2 worker processes, started as ``mrdamper
    robust`` starts them (start-up excluded): the best of ``repeat`` runs each, of ``count`` samples
    a worker, and the median ratio of the runs paired in time. Both clusters are up at once and
    their runs alternate (1 and 2 workers, then 2 and 1, ...), so that a change of the shared
    machine's speed during the benchmark falls on both sides of each pair rather than on one of
    them, and a steady drift on either side in turn. Returns (1-worker best, 2-worker best,
    median paired ratio)."""
    import distributed  # noqa: PLC0415

    plans = {workers: _samples(workers * count) for workers in (1, 2)}
    tasks = {workers: batches(None, None, study, inputs) for workers, (study, inputs) in plans.items()}
    with contextlib.ExitStack() as stack:
        clusters = {}
        for workers, (study, _inputs) in plans.items():
            started = time.perf_counter()
            cluster = stack.enter_context(local_cluster(workers))
            client = stack.enter_context(distributed.Client(cluster))
            client.run(prepare_worker, None, None, study.paths, study.held)
            clusters[workers] = (cluster.scheduler_address, list(client.run(os.getpid).values()),
                                 time.perf_counter() - started)
        runs: dict[int, list[tuple[float, float, float]]] = {1: [], 2: []}
        for round_ in range(repeat):
            for workers in (1, 2) if round_ % 2 == 0 else (2, 1):  # a steady drift falls on either side in turn
                address, pids, _ = clusters[workers]
                others = [os.getpid(), *clusters[3 - workers][1]]  # the client, both schedulers, the idle cluster
                cpu_before, rest_before, begun = _cpu_seconds(pids), _cpu_seconds(others), time.perf_counter()
                run_batches(tasks[workers], scheduler=address)
                runs[workers].append((time.perf_counter() - begun, _cpu_seconds(pids) - cpu_before,
                                      _cpu_seconds(others) - rest_before))
    best = {}
    for workers, timed in runs.items():
        samples = workers * count
        seconds, cpu, rest = min(timed)
        best[workers] = samples / seconds
        print(f"{workers} worker(s): {samples} samples in {seconds:.1f} s = {best[workers]:.3f} samples/s, best of "
              f"{repeat} ({', '.join(f'{samples / r[0]:.3f}' for r in timed)}) (start-up and nominal evaluation "
              f"{clusters[workers][2]:.1f} s); in the best run the workers' CPU time was "
              f"{100 * cpu / seconds / workers:.0f} % of their cores' wall time (all their threads), "
              f"{1e3 * cpu / samples:.0f} ms a sample, and this process (client, schedulers) with the idle "
              f"cluster's workers took {100 * rest / seconds:.0f} % of a core")
    paired = [2 * one[0] / two[0] for one, two in zip(runs[1], runs[2], strict=True)]
    return best[1], best[2], statistics.median(paired)


def _cpu_seconds(pids: list[int]) -> float:
    """User and system CPU seconds the processes ``pids`` (all their threads) have used so far;
    NaN when one of them has gone (a worker restarted)."""
    import psutil  # noqa: PLC0415 - a dependency of distributed

    try:
        return sum(sum(psutil.Process(pid).cpu_times()[:2]) for pid in pids)
    except psutil.NoSuchProcess:
        return float("nan")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--per-sample", type=int, default=8,
                        help="samples (one batch: the default plan's 8) in the per-sample cost")
    parser.add_argument("--per-worker", type=int, default=128,
                        help="samples per worker in the timed runs (the default: 16 batches of the default plan's "
                        "8 a worker, so that the last batch's imbalance between two workers is a small share "
                        "of a run, as in a study of 1,000)")
    parser.add_argument("--repeat", type=int, default=3,
                        help="timed runs per cluster (the best of each is kept, and the median ratio of the runs "
                        "paired in time), and warm evaluations and batches in the per-sample cost (their medians "
                        "are kept)")
    parser.add_argument("--full", action="store_true", help="run the 1,000 samples on 2 workers for real")
    args = parser.parse_args()
    per_sample_cost(args.per_sample, args.repeat)
    one, two, paired = throughputs(args.per_worker, args.repeat)
    print(f"2 workers / 1 worker: {two / one:.2f} x the best runs, {paired:.2f} x the median of the "
          f"{args.repeat} runs paired in time (target >= {TARGET_SPEEDUP})")
    if args.full:
        started = time.perf_counter()
        run_study(samples=TARGET_SAMPLES, workers=2)
        seconds = time.perf_counter() - started
        print(f"{TARGET_SAMPLES} samples on 2 workers: {seconds:.0f} s, start-up included "
              f"(target <= {TARGET_SECONDS:.0f} s)")
    else:
        projected = TARGET_SAMPLES / two
        print(f"{TARGET_SAMPLES} samples on 2 workers, projected from the measured throughput: {projected:.0f} s "
              f"= {projected / 60:.1f} min, start-up excluded (target <= {TARGET_SECONDS:.0f} s; --full measures it)")


if __name__ == "__main__":
    main()
