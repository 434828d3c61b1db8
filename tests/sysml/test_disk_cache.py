"""The persistent evaluation cache: content-addressed reuse, exact invalidation, robustness."""

from __future__ import annotations

import math
import os
import shutil
from pathlib import Path

import numpy as np
import pytest

from mrdamper.sysml import disk_cache
from mrdamper.sysml.disk_cache import EvaluationCache, source_digest
from mrdamper.sysml.evaluator import Evaluation, Evaluator, NodeStatus
from mrdamper.verify import run
from mrdamper.verify.project import Project, load_project
from mrdamper.verify.run import verify


@pytest.fixture
def new_process(monkeypatch: pytest.MonkeyPatch):  # noqa: ANN201 - a callable
    """Forget the in-memory caches, as a new process would: only the files remain."""
    monkeypatch.setattr(run, "_CACHES", {})
    return lambda: monkeypatch.setattr(run, "_CACHES", {})


def _recomputed(evaluation: Evaluation) -> set[str]:
    """The nodes that ran and succeeded (an ERROR is never cached, so it always runs again)."""
    return {n for n in evaluation.computed if evaluation.nodes[n].status is NodeStatus.OK}


def _downstream(project: Project, value: str) -> set[str]:
    model = project.model
    return model.influences(value) & (set(model.ids("usage")) | set(model.ids("analysis")))


def _inputs(evaluation: Evaluation, node: str) -> list[tuple[str, object]]:
    return [(i.parameter, i.value) for i in evaluation.nodes[node].inputs]


def test_a_second_run_from_the_files_computes_only_what_failed(springmass: Path, tmp_path: Path, new_process) -> None:
    first = verify(springmass, cache=tmp_path / "cache")
    assert first.evaluation.computed == ["AN-BROKEN", "PAR-FREQ", "PAR-SAG"]
    new_process()
    second = verify(springmass, cache=tmp_path / "cache")
    assert second.evaluation.computed == ["AN-BROKEN"]  # the error runs again; nothing else does
    assert {n: r.outputs for n, r in second.evaluation.nodes.items()} == \
        {n: r.outputs for n, r in first.evaluation.nodes.items()}
    assert [(v.id, v.status, v.value) for v in second.verdicts] == [(v.id, v.status, v.value) for v in first.verdicts]


def test_editing_a_requirement_threshold_recomputes_nothing(springmass: Path, tmp_path: Path, new_process) -> None:
    verify(springmass, cache=tmp_path / "cache")
    document = springmass / "requirements" / "reqs.yaml"
    document.write_text(document.read_text().replace("PAR-FREQ.frequency >= 1.5 Hz", "PAR-FREQ.frequency >= 2.5 Hz"))
    new_process()
    edited = verify(springmass, cache=tmp_path / "cache")
    assert _recomputed(edited.evaluation) == set()
    assert {v.id: v.status.value for v in edited.verdicts}["REQ-T-001"] == "FAIL"  # the new threshold is judged


@pytest.mark.parametrize("value", ["Oscillator.gravity", "Oscillator.mass"])
def test_overriding_an_upstream_value_recomputes_exactly_its_dataflow_descendants(
    springmass: Path, tmp_path: Path, value: str, new_process
) -> None:
    base = verify(springmass, cache=tmp_path / "cache")
    new_process()
    changed = verify(springmass, cache=tmp_path / "cache", overrides={value: 2.0})
    expected = _downstream(base.project, value) - {"AN-BROKEN"}  # AN-BROKEN errors, never cached
    assert expected
    assert _recomputed(changed.evaluation) == expected


def test_a_corrupt_cache_file_is_ignored_and_rewritten(springmass: Path, tmp_path: Path, new_process) -> None:
    folder = tmp_path / "cache"
    first = verify(springmass, cache=folder)
    files = sorted(folder.glob("*/*.npz"))
    assert len(files) == 2  # PAR-FREQ and PAR-SAG; the error is not stored
    files[0].write_bytes(files[0].read_bytes()[:40])  # truncated
    files[1].write_bytes(b"not a zip file at all")
    new_process()
    again = verify(springmass, cache=folder)
    assert again.evaluation.computed == ["AN-BROKEN", "PAR-FREQ", "PAR-SAG"]
    assert [(v.id, v.status, v.value) for v in again.verdicts] == [(v.id, v.status, v.value) for v in first.verdicts]
    new_process()
    assert verify(springmass, cache=folder).evaluation.computed == ["AN-BROKEN"]  # rewritten whole


def test_without_the_cache_every_node_is_computed(springmass: Path, tmp_path: Path) -> None:
    verify(springmass, cache=tmp_path / "cache")
    assert verify(springmass, cache=False).evaluation.computed == ["AN-BROKEN", "PAR-FREQ", "PAR-SAG"]


def test_the_default_folder_is_in_the_project_or_where_the_environment_says(
    springmass: Path, tmp_path: Path, monkeypatch: pytest.MonkeyPatch, new_process
) -> None:
    monkeypatch.delenv(disk_cache.CACHE_ENV, raising=False)
    shutil.rmtree(springmass / ".mrdamper-cache", ignore_errors=True)  # in case the fixture was verified in place
    assert disk_cache.project_cache_folder(springmass) == springmass / ".mrdamper-cache"
    monkeypatch.setenv(disk_cache.CACHE_ENV, str(tmp_path / "elsewhere"))
    verify(springmass)
    assert len(list((tmp_path / "elsewhere").glob("*/*.npz"))) == 2
    assert not (springmass / ".mrdamper-cache").exists()


def test_an_edit_of_the_model_source_changes_the_code_version(springmass: Path) -> None:
    before = run.code_version(springmass)
    init = springmass / "model" / "__init__.py"
    init.write_text(init.read_text() + "\n# an edit\n")
    assert run.code_version(springmass) != before


def test_another_code_version_never_meets_an_old_result(tmp_path: Path, springmass: Path) -> None:
    model = load_project(springmass).model
    store = EvaluationCache(tmp_path / "cache")
    assert Evaluator("a", cache=store).evaluate(model).computed == ["AN-BROKEN", "PAR-FREQ", "PAR-SAG"]
    assert Evaluator("b", cache=store).evaluate(model).computed == ["AN-BROKEN", "PAR-FREQ", "PAR-SAG"]
    assert Evaluator("a", cache=EvaluationCache(tmp_path / "cache")).evaluate(model).computed == ["AN-BROKEN"]


def test_an_entry_round_trips_floats_series_and_measures_without_pickle(tmp_path: Path) -> None:
    series = {"t": np.linspace(0.0, 1.0, 11), "count": np.arange(11), "force_N": np.full(11, -3.5)}
    outputs = {"a": 1.0 / 3.0, "never": math.inf, "b": -0.0}
    EvaluationCache(tmp_path).put("ab" + "0" * 62, (outputs, series, {"a": "force_N"}))
    got = EvaluationCache(tmp_path).get("ab" + "0" * 62)
    assert got is not None
    outputs_back, series_back, measures_back = got
    assert outputs_back == outputs and math.copysign(1.0, outputs_back["b"]) == -1.0
    assert measures_back == {"a": "force_N"}
    for name, values in series.items():
        np.testing.assert_array_equal(series_back[name], values)
        assert series_back[name].dtype == values.dtype
    with np.load(tmp_path / "ab" / ("ab" + "0" * 62 + ".npz"), allow_pickle=False) as archive:
        assert sorted(archive.files) == ["meta", "series/count", "series/force_N", "series/t"]


def test_an_entry_filed_under_another_key_or_not_numeric_is_not_served(tmp_path: Path) -> None:
    store = EvaluationCache(tmp_path)
    key, other = "cd" + "1" * 62, "cd" + "2" * 62
    store.put(key, ({"x": 1.0}, {}, {}))
    store.path(key).rename(store.path(other))
    assert EvaluationCache(tmp_path).get(other) is None
    store.put("ef" + "3" * 62, ({"x": 1.0}, {"labels": np.array(["a", "b"], dtype=object)}, {}))
    assert not store.path("ef" + "3" * 62).exists()  # kept in memory, never pickled
    assert store.get("ef" + "3" * 62) is not None


def test_prune_deletes_the_least_recently_used_files_first(tmp_path: Path) -> None:
    store = EvaluationCache(tmp_path)
    keys = [f"{i:02d}" + "4" * 62 for i in range(3)]
    for age, key in enumerate(keys):
        store.put(key, ({"x": float(age)}, {"t": np.zeros(1000)}, {}))
        stamp = 1_000_000 + age
        os.utime(store.path(key), (stamp, stamp))
    size = store.path(keys[0]).stat().st_size
    assert store.prune(max_bytes=2 * size) == 1
    assert [store.path(k).exists() for k in keys] == [False, True, True]


def test_the_source_digest_sees_contents_and_names_but_not_bytecode(tmp_path: Path) -> None:
    (tmp_path / "pkg").mkdir()
    (tmp_path / "pkg" / "a.py").write_text("x = 1\n")
    first = source_digest([tmp_path / "pkg"])
    (tmp_path / "pkg" / "__pycache__").mkdir()
    (tmp_path / "pkg" / "__pycache__" / "a.cpython-311.pyc").write_bytes(b"\0")
    assert source_digest([tmp_path / "pkg"]) == first
    (tmp_path / "pkg" / "a.py").write_text("x = 2\n")
    assert source_digest([tmp_path / "pkg"]) != first


@pytest.mark.slow
def test_the_built_in_project_after_a_gap_change_recomputes_exactly_what_the_gap_reaches(
    tmp_path: Path, new_process
) -> None:
    folder = tmp_path / "cache"
    base = verify(None, "optimized", cache=folder)
    new_process()
    assert verify(None, "optimized", cache=folder).evaluation.computed == []
    gap = "MRDamper.Geometry.Gap.thickness"
    value = base.evaluation.values[gap].value
    changed = verify(None, "optimized", cache=folder, overrides={gap: 1.05 * value})
    downstream = _downstream(base.project, gap)
    assert set(changed.evaluation.computed) <= downstream
    # a node downstream runs again exactly when its inputs changed: one fed by a value the
    # gap does not move (the 0 A field, say) is served from the cache
    moved = {n for n in downstream if _inputs(changed.evaluation, n) != _inputs(base.evaluation, n)}
    assert set(changed.evaluation.computed) == moved
    assert len(moved) > len(downstream) / 2
    assert all(r.status is NodeStatus.OK for r in changed.evaluation.nodes.values())


def test_every_library_the_physics_imports_enters_the_code_digest() -> None:
    # a cached result is only as current as the libraries that computed it: each third-party package
    # that the solvers or the model import (at the top or inside a function) must be in DEPENDENCIES
    import ast  # noqa: PLC0415
    import re  # noqa: PLC0415
    import sys  # noqa: PLC0415
    from importlib import metadata  # noqa: PLC0415

    root = Path(__file__).resolve().parents[2]
    imported: set[str] = set()
    for path in [*(root / "mrdamper" / "solvers").rglob("*.py"), *(root / "model").rglob("*.py")]:
        for node in ast.walk(ast.parse(path.read_text())):
            if isinstance(node, ast.Import):
                imported.update(alias.name.split(".")[0] for alias in node.names)
            elif isinstance(node, ast.ImportFrom) and node.level == 0 and node.module:
                imported.add(node.module.split(".")[0])
    def normal(name: str) -> str:  # PEP 503: scikit_fem, Scikit.FEM and scikit-fem are one
        return re.sub(r"[-_.]+", "-", name).lower()

    distributions = metadata.packages_distributions()
    third_party = {normal(dist) for name in imported - set(sys.stdlib_module_names) - {"mrdamper", "model"}
                   for dist in distributions.get(name, [name])}
    third_party.discard("pyyaml")  # the model reads its study with it; the values it reads are in the keys
    assert {"numpy", "scipy", "numba", "scikit-fem"} <= third_party  # the scan sees the solvers' imports
    assert third_party <= {normal(name) for name in disk_cache.DEPENDENCIES}
