"""The built-in project's samples evaluated as one batch give each sample the verdicts of its own
evaluation, and the same bits in a fresh process.

In a batch the FEM cross-check starts every field from the batch's first (its potential and its
factorised Jacobian: chord steps to the Newton tolerance) and the open-loop cases run in one
kernel call; a batch of one does neither, so it is each sample evaluated alone.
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
    evaluate_batch,
    nominal,
    nominal_overrides,
)
from mrdamper.robust.document import load_study, study_path
from mrdamper.robust.study import draw_inputs

SAMPLES = 4
#: the FEM outputs of a chord start agree with a cold solve to the Newton tolerance (1e-8 relative
#: residual); the deviations in percent downstream of them are differences of near numbers
REL = 1e-6

def _digest(result: BatchResult) -> str:
    arrays = (result.statuses, result.values, result.margins)
    return hashlib.sha256(b"".join(np.ascontiguousarray(a).tobytes() for a in arrays)).hexdigest()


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
def test_a_batch_gives_every_sample_the_verdicts_of_its_own_evaluation(task: BatchTask, together: BatchResult):
    requirements = len(nominal(None, None).requirement_ids)
    assert together.statuses.shape == (SAMPLES, requirements)
    for i in range(SAMPLES):
        alone = evaluate_batch(BatchTask(None, None, task.paths, task.held, task.values[i:i + 1], i))
        np.testing.assert_array_equal(together.statuses[i], alone.statuses[0])
        np.testing.assert_allclose(together.values[i], alone.values[0], rtol=REL, atol=1e-12, equal_nan=True)
        np.testing.assert_allclose(together.margins[i], alone.margins[0], rtol=REL, atol=1e-9, equal_nan=True)
    defined = together.values[:, ~np.isnan(together.values).any(axis=0)]  # NaN != NaN would make rows differ
    assert len({tuple(row) for row in defined.round(12).tolist()}) == SAMPLES  # each sample its own values


@pytest.mark.slow
def test_a_fresh_process_gives_the_batch_the_same_bits(together: BatchResult):
    done = subprocess.run([sys.executable, __file__], capture_output=True, text=True, check=True, timeout=600)
    assert done.stdout.strip() == _digest(together)


if __name__ == "__main__":  # the fresh process of the test above
    print(_digest(evaluate_batch(_first_batch())))
