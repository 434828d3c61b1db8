"""The built-in project's samples evaluated as one batch give each sample what it gets alone,
bit for bit, values within the solvers' tolerance of a plain evaluation, and the same bits in a
fresh process.

In a study the FEM cross-check starts every field from the nominal design's (its potential and
its factorised Jacobian: chord steps to the Newton tolerance), whatever the batch, and the
open-loop cases of a batch run in one kernel call (the same bits as one by one); a plain
evaluation solves every field from A = 0.
"""

from __future__ import annotations

import hashlib
import subprocess
import sys

import numpy as np
import pytest

from mrdamper.robust.batch import (
    BatchResult,
    BatchTask,
    SampleCache,
    evaluate_batch,
    nominal,
    nominal_overrides,
    prepared,
    verdict_row,
)
from mrdamper.robust.document import load_study, study_path
from mrdamper.robust.study import draw_inputs
from mrdamper.sysml.evaluator import Evaluator
from mrdamper.verify.verdicts import judge

SAMPLES = 4
#: the FEM outputs of a chord start agree with a cold solve to the Newton tolerance (1e-8 relative
#: residual); the deviations in percent downstream of them are differences of near numbers
REL = 1e-6


def _arrays(result: BatchResult) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    return result.statuses, result.values, result.margins


def _digest(result: BatchResult) -> str:
    return hashlib.sha256(b"".join(np.ascontiguousarray(a).tobytes() for a in _arrays(result))).hexdigest()


def _first_batch() -> BatchTask:
    """The default study's first SAMPLES samples as one batch."""
    base = nominal(None, None)
    study = load_study(study_path(base.project.root), base.project.model).with_plan(samples=SAMPLES)
    _, _, inputs = draw_inputs(study, nominal_overrides(base, study.paths))
    return BatchTask(None, None, study.paths, study.held, inputs, 0)


@pytest.fixture(scope="module")
def task() -> BatchTask:
    return _first_batch()


@pytest.fixture(scope="module")
def together(task: BatchTask) -> BatchResult:
    return evaluate_batch(task)


@pytest.mark.slow
def test_a_sample_gets_the_same_bits_in_any_batch(task: BatchTask, together: BatchResult):
    requirements = len(nominal(None, None).requirement_ids)
    assert together.statuses.shape == (SAMPLES, requirements)
    for i in range(SAMPLES):
        alone = evaluate_batch(BatchTask(None, None, task.paths, task.held, task.values[i:i + 1], i))
        assert _digest(alone) == _digest(BatchResult(0, *(a[i:i + 1] for a in _arrays(together)), {}))
    defined = together.values[:, ~np.isnan(together.values).any(axis=0)]  # NaN != NaN would make rows differ
    assert len({tuple(row) for row in defined.round(12).tolist()}) == SAMPLES  # each sample its own values


@pytest.mark.slow
def test_a_batch_gives_every_sample_the_verdicts_of_a_plain_evaluation(task: BatchTask, together: BatchResult):
    ready = prepared(None, None, task.paths, task.held)
    for i, row in enumerate(task.values):
        sample = {p: float(v) for p, v in zip(task.paths, row, strict=True)}
        evaluator = Evaluator(cache=SampleCache(ready.nominal.cache), keep_series=False)  # type: ignore[arg-type]
        evaluation = evaluator.evaluate(ready.model, sample)
        statuses, values, margins = verdict_row(judge(ready.model, evaluation, chains=False))
        np.testing.assert_array_equal(together.statuses[i], statuses)
        np.testing.assert_allclose(together.values[i], values, rtol=REL, atol=1e-12, equal_nan=True)
        np.testing.assert_allclose(together.margins[i], margins, rtol=REL, atol=1e-9, equal_nan=True)


@pytest.mark.slow
def test_a_fresh_process_gives_the_batch_the_same_bits(together: BatchResult):
    done = subprocess.run([sys.executable, __file__], capture_output=True, text=True, check=True, timeout=600)
    assert done.stdout.strip() == _digest(together)


if __name__ == "__main__":  # the fresh process of the test above
    print(_digest(evaluate_batch(_first_batch())))
