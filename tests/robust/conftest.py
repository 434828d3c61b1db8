"""A small project with known answers for the robustness tests, written into a temp folder.

``Part.x`` (mm) drives ``PAR-LINE.force = 3 N/mm x + 5 N`` (linear, so a normal x gives an
exactly normal force); ``Part.k`` is computed by ``PAR-CAL`` (a calibrated constant, 4 N/kg) and
``PAR-WEIGHT.weight = k y``. ``Part.delay`` (s) makes ``PAR-LINE`` sleep, for the test that kills
a worker mid-study (variant ``slow``); a negative delay makes it raise.
"""

from __future__ import annotations

import textwrap
from collections.abc import Callable
from pathlib import Path

import pytest

MODEL = '''
"""A linear test system for the robustness studies."""

import time

from mrdamper.sysml.elements import Binding, Block, ConstraintBlock, ConstraintUsage, Parameter, ValueProperty

NAME = "linear test system"


def _line(x, delay):
    time.sleep(delay)  # a negative delay raises: an ERROR of the sample
    return {"force": 3.0 * x + 5.0}


def _calibrate():
    return {"k": 4.0}


def _weight(k, y):
    return {"weight": k * y}


def build():
    return [
        Block(id="Part", values=[
            ValueProperty(name="x", unit="mm", default=10.0),
            ValueProperty(name="y", unit="kg", default=2.0, domain="positive"),
            ValueProperty(name="k", unit="N/kg"),
            ValueProperty(name="delay", unit="s", default=0.0),
            ValueProperty(name="label", unit="", default="plain"),
            ValueProperty(name="teeth", unit="", default=12.0, domain="count"),
            ValueProperty(name="temp", unit="degC", default=20.0),
        ]),
        ConstraintBlock(id="Line", function=_line, equation="F = 3 x + 5",
                        parameters=[Parameter(name="x", unit="mm"), Parameter(name="delay", unit="s"),
                                    Parameter(name="force", direction="out", unit="N")]),
        ConstraintBlock(id="Calibration", function=_calibrate, equation="k = 4",
                        parameters=[Parameter(name="k", direction="out", unit="N/kg")]),
        ConstraintBlock(id="Weight", function=_weight, equation="W = k y",
                        parameters=[Parameter(name="k", unit="N/kg"), Parameter(name="y", unit="kg"),
                                    Parameter(name="weight", direction="out", unit="N")]),
        ConstraintUsage(id="PAR-LINE", type="Line", owner="Part",
                        bindings=[Binding(parameter="x", value="Part.x"),
                                  Binding(parameter="delay", value="Part.delay")]),
        ConstraintUsage(id="PAR-CAL", type="Calibration", owner="Part",
                        bindings=[Binding(parameter="k", value="Part.k")]),
        ConstraintUsage(id="PAR-WEIGHT", type="Weight", owner="Part",
                        bindings=[Binding(parameter="k", value="Part.k"), Binding(parameter="y", value="Part.y")]),
    ]
'''

REQUIREMENTS = """
document: linear
level: system
requirements:
  - id: REQ-L-000
    text: The part shall behave.
    level: stakeholder
    satisfied_by: [Part]
  - id: REQ-L-001
    text: The force shall be at most 38 N.
    derived_from: [REQ-L-000]
    satisfied_by: [Part]
    verified_by: [PAR-LINE]
    criterion: "PAR-LINE.force <= 38 N"
  - id: REQ-L-002
    text: The weight shall be at least 7 N.
    derived_from: [REQ-L-000]
    satisfied_by: [Part]
    verified_by: [PAR-WEIGHT]
    criterion: "PAR-WEIGHT.weight >= 7 N"
"""

STUDY = """
study: default
doc: x normal (sigma 1 mm), the computed k normal (10 %)
plan: {method: monte-carlo, samples: 4000, seed: 11, batch: 500}
inputs:
  Part.x:
    distribution: normal
    sigma: 1 mm
    source: test
  Part.k:
    distribution: normal
    relative_sigma: 10 %
    source: test
targets:
  REQ-L-001: 0.8
  REQ-L-002: 0.95
"""

#: x and a delay that is negative (PAR-LINE raises: an ERROR) in about half of the samples
_ERRING_STUDY = """
study: default
plan: {method: monte-carlo, samples: %d, seed: %d, batch: %d}
inputs:
  Part.x: {distribution: normal, sigma: 1 mm, source: test}
  Part.delay: {distribution: uniform, low: -1 ms, high: 1 ms, source: test}
"""

VARIANTS = {
    "base.yaml": "variant: base\ndoc: the model's values\ndefault: true\n",
    "slow.yaml": "variant: slow\ndoc: PAR-LINE sleeps\nvalues:\n  Part.delay: {value: 0.05 s, source: test}\n",
}


@pytest.fixture
def linear_project(tmp_path: Path) -> Path:
    """The linear test project with its study (``robustness/default.yaml``) in a temp folder."""
    root = tmp_path / "linear"
    for folder in ("model", "requirements", "robustness", "variants", "analyses"):
        (root / folder).mkdir(parents=True)
    (root / "model" / "__init__.py").write_text(textwrap.dedent(MODEL))
    (root / "requirements" / "reqs.yaml").write_text(REQUIREMENTS.lstrip())
    (root / "robustness" / "default.yaml").write_text(STUDY.lstrip())
    for name, text in VARIANTS.items():
        (root / "variants" / name).write_text(text)
    return root


def _write_study(root: Path, text: str, name: str = "default.yaml") -> Path:
    path = root / "robustness" / name
    path.write_text(textwrap.dedent(text).lstrip())
    return path


@pytest.fixture
def write_study() -> Callable[..., Path]:
    """``write_study(root, text, name="default.yaml")``: replace or add a study of a project."""
    return _write_study


@pytest.fixture
def write_erring_study() -> Callable[..., Path]:
    """``write_erring_study(root, samples, seed, batch)``: a Monte Carlo study of x and of a delay
    that is negative (PAR-LINE raises: an ERROR of the sample) in about half of the samples."""
    return lambda root, samples, seed, batch: _write_study(root, _ERRING_STUDY % (samples, seed, batch))
