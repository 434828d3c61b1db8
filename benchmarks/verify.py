"""Wall time of verifying the built-in project (issue 12): run ``python benchmarks/verify.py``.

Works on a copy of the project (model, variants, requirements, analyses) in a temporary
folder, with its own evaluation cache, so that it can edit a threshold. Prints, for the
default variant:

- cold: ``verify(cache=False)``, every node computed (numba kernels load from their cache);
- warm in-process: the same run again in this process (served from memory);
- warm from the disk cache: the in-memory cache forgotten, as a new process would;
- after editing one requirement threshold, and after changing the damper gap;
- the same from the command line, a fresh process each (imports and reports included);
- ``mrdamper --help``;
- the engine's overhead: a cold run's wall time over the sum of the solver calls it made.

Each figure is ``verify()``'s own time (load, evaluate, judge) and how many nodes ran.
"""

from __future__ import annotations

import os
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

from mrdamper import cli

cli.limit_blas_threads()  # as the command line does, before numpy loads

from mrdamper.sysml import disk_cache  # noqa: E402
from mrdamper.verify import run  # noqa: E402
from mrdamper.verify.project import builtin_project  # noqa: E402

GAP = "MRDamper.Geometry.Gap.thickness"
THRESHOLD = ("AN-OL-STEP-BW.max_travel <= 4.5 in", "AN-OL-STEP-BW.max_travel <= 4.4 in")


def _copy_project(target: Path) -> Path:
    for folder in ("model", "variants", "requirements", "analyses"):
        shutil.copytree(builtin_project() / folder, target / folder, ignore=shutil.ignore_patterns("__pycache__"))
    return target


def _line(label: str, verified: run.VerificationRun) -> None:
    computed = verified.evaluation.computed
    solvers = sum(verified.evaluation.nodes[n].seconds for n in computed)
    print(f"  {label:34s} {verified.seconds:6.2f} s   {len(computed):3d} of {len(verified.evaluation.nodes)} nodes "
          f"computed ({solvers:5.2f} s in them)")


def _edit_threshold(project: Path) -> None:
    for document in (project / "requirements").glob("*.yaml"):
        text = document.read_text()
        if THRESHOLD[0] in text:
            document.write_text(text.replace(*THRESHOLD))
            return
    raise SystemExit(f"no requirement says {THRESHOLD[0]!r}: update benchmarks/verify.py")


def _cli(project: Path, out: Path, env: dict[str, str]) -> float:
    started = time.perf_counter()
    subprocess.run([sys.executable, "-m", "mrdamper", "verify", "--project", str(project), "--out", str(out)],
                   env=env, stdout=subprocess.DEVNULL, check=False)
    return time.perf_counter() - started


def _help_wall(repeat: int = 3) -> float:
    best = float("inf")
    for _ in range(repeat):
        started = time.perf_counter()
        subprocess.run([sys.executable, "-m", "mrdamper", "--help"], stdout=subprocess.DEVNULL, check=True)
        best = min(best, time.perf_counter() - started)
    return best


def main() -> None:
    with tempfile.TemporaryDirectory(prefix="mrdamper-bench-") as scratch:
        root = Path(scratch)
        project, cache = _copy_project(root / "project"), root / "cache"
        print("verify() of the built-in project (a copy), default variant")
        cold = run.verify(project, cache=False)
        _line("cold (no cache)", cold)
        _line("first run into an empty cache", run.verify(project, cache=cache))
        _line("warm in-process", run.verify(project, cache=cache))
        run._CACHES.clear()  # noqa: SLF001 - forget the memory, keep the files: a new process
        _line("warm from the disk cache", run.verify(project, cache=cache))
        _edit_threshold(project)
        run._CACHES.clear()  # noqa: SLF001
        _line("after editing one threshold", run.verify(project, cache=cache))
        gap = cold.evaluation.values[GAP].value
        run._CACHES.clear()  # noqa: SLF001
        _line("after changing the gap (+5 %)", run.verify(project, cache=cache, overrides={GAP: 1.05 * gap}))
        solvers = sum(n.seconds for n in cold.evaluation.nodes.values())
        print(f"  engine overhead (cold): {cold.seconds:.2f} s wall / {solvers:.2f} s in solver calls = "
              f"{cold.seconds / solvers:.2f}")
        print("mrdamper verify from the command line (fresh process: imports, load, evaluation, reports)")
        env = {**os.environ, disk_cache.CACHE_ENV: str(root / "cli-cache")}
        print(f"  cold (empty cache)                 {_cli(project, root / 'out', env):6.2f} s")
        print(f"  warm (disk cache)                  {_cli(project, root / 'out', env):6.2f} s")
        print(f"mrdamper --help                      {_help_wall():6.2f} s")


if __name__ == "__main__":
    main()
