"""Every verdict is live: each requirement's value moves when a value it depends on moves, and
the vacuity rule (MR-015) finds a requirement that cannot fail."""

from __future__ import annotations

import math
from pathlib import Path

import pytest

from mrdamper.cli import main
from mrdamper.sysml.evaluator import Evaluator
from mrdamper.sysml.graph import SystemModel
from mrdamper.verify.project import load_project

# 1 %: inside every envelope, far above solver round-off; halving: for a value at a plateau (the
# skyhook on the 20.8 rad/s sine has no force headroom, so 1 % moves nothing)
PERTURBATIONS = (1.01, 0.5)
MAX_TRIES = 24  # PAR-ENVELOPE reads ten envelope values and the fill factor before any length


@pytest.fixture(scope="module")
def project():
    return load_project(None, "optimized")


def _declared_inputs(model: SystemModel, value_id: str, baseline: dict) -> list[str]:
    """Upstream values no constraint computes (design and scenario values) with a number in them."""
    found = []
    for node in model.upstream(value_id):
        if model.kind(node) != "value" or model.producer(node) is not None:
            continue
        record = baseline.get(node)
        if record is not None and isinstance(record.value, float) and record.value not in (0.0,):
            found.append(node)
    return found


@pytest.mark.slow
def test_every_requirement_value_moves_when_one_value_upstream_moves(project):
    model = project.model
    evaluator = Evaluator()
    baseline = evaluator.evaluate(model).values
    checked = 0
    for req in project.requirements:
        if req.criterion is None:
            continue
        target = req.criterion.value
        inputs = _declared_inputs(model, target, baseline)
        assert inputs, f"{req.id}: {target} depends on no design or scenario value"
        before = baseline[target].value
        assert before is not None and math.isfinite(before), req.id
        # a node's outputs need not all read every input: try the cheapest inputs until one moves it
        candidates = sorted(inputs, key=lambda n: (len(model.influences(n)), n))[:MAX_TRIES]
        tried = [(node, factor) for factor in PERTURBATIONS for node in candidates]
        for node, factor in tried:
            moved = evaluator.evaluate(model, {node: baseline[node].value * factor}).values[target].value
            if moved is not None and moved != before:
                break
        else:
            pytest.fail(f"{req.id}: {target} stayed {before!r} when each of {candidates} moved by "
                        f"{', '.join(f'x{f}' for f in PERTURBATIONS)}")
        checked += 1
    assert checked >= 30


def test_the_builtin_project_has_no_vacuous_requirement(project):
    assert [f.render() for f in project.findings if f.rule == "MR-015"] == []


def _add_requirement(project: Path, text: str) -> None:
    path = project / "requirements" / "reqs.yaml"
    path.write_text(path.read_text() + text)


def test_a_requirement_that_reads_a_declared_input_fails_strict_verification(springmass: Path, capsys):
    _add_requirement(springmass, """  - id: REQ-T-VAC
    text: The stiffness shall be at least 1 kN/m.
    derived_from: [REQ-T-000]
    satisfied_by: [Oscillator]
    verified_by: [PAR-FREQ]
    criterion: "Oscillator.stiffness >= 1 kN/m"
""")
    assert main(["check", "--project", str(springmass)]) == 0
    assert main(["check", "--project", str(springmass), "--strict"]) == 1
    out = capsys.readouterr().out
    assert "MR-015 REQ-T-VAC: cannot fail: its criterion reads the declared input Oscillator.stiffness" in out
    assert main(["verify", "--project", str(springmass), "--strict", "--out", str(springmass / "out")]) == 1
    assert "MR-015 REQ-T-VAC" in capsys.readouterr().out


def test_check_reports_a_broken_project_as_file_and_line(springmass: Path, capsys):
    _add_requirement(springmass, """  - id: REQ-T-BAD
    text: The frequency shall be known.
    derived_from: [REQ-T-000]
    verified_by: [PAR-FREQ]
    criterion: "PAR-FREQ.frequncy >= 1 Hz"
""")
    assert main(["check", "--project", str(springmass)]) == 2
    err = capsys.readouterr().err
    assert "reqs.yaml:" in err and "PAR-FREQ.frequncy" in err and "did you mean 'PAR-FREQ.frequency'" in err
