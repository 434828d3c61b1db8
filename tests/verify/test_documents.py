from __future__ import annotations

from pathlib import Path

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from mrdamper.errors import LoadError
from mrdamper.sysml.criteria import parse as parse_criterion
from mrdamper.verify.documents import load_analyses, load_requirements


@pytest.mark.parametrize(("text", "comparator", "threshold", "unit"), [
    ("PAR-X.force >= 826 N", ">=", 826.0, "N"),
    ("A.b < -1.5e-3 m/s", "<", -1.5e-3, "m/s"),
    ("A.b in [0.25, 0.65]", "in", (0.25, 0.65), ""),
    ("A.b in [3000,4500] N", "in", (3000.0, 4500.0), "N"),
    ("A.b == 1.3 ± 0.1 T", "==", 1.3, "T"),
])
def test_criteria_parse_into_value_comparator_threshold_and_unit(text, comparator, threshold, unit):
    criterion = parse_criterion(text)
    assert (criterion.comparator, criterion.threshold, criterion.unit) == (comparator, threshold, unit)


@pytest.mark.parametrize("text", ["A.b", "A.b >= N", "A.b in [2, 1]", "A.b => 3", "A.b == 3"])
def test_malformed_criteria_are_rejected(text):
    with pytest.raises(ValueError):
        parse_criterion(text)


def test_an_unknown_key_is_reported_with_its_line(tmp_path: Path):
    path = tmp_path / "r.yaml"
    path.write_text("level: system\nrequirements:\n  - id: R-1\n    text: t\n    critrion: 'A.b > 1'\n")
    with pytest.raises(LoadError) as err:
        load_requirements(path)
    assert err.value.line == 5 and "critrion" in str(err.value) and str(path) in str(err.value)
    assert "unknown key 'critrion' (did you mean 'criterion'?)" in str(err.value)


def test_a_key_of_another_level_is_not_suggested_as_itself(tmp_path: Path):
    path = tmp_path / "r.yaml"
    path.write_text("level: system\ncriterion: 'A.b > 1'\nrequirements:\n  - id: R-1\n    text: t\n")
    with pytest.raises(LoadError) as err:
        load_requirements(path)
    assert err.value.line == 2
    assert "unknown key 'criterion' here (it is a key at another level of the document)" in str(err.value)


@pytest.mark.parametrize(("text", "line", "where"), [
    ("level: system\nrequirements: [\n  {id: R-1\nnext: 1\n", 4, "flow mapping started at line 3, column 3"),
    ("level: system\nrequirements: [1, 2\nnext: 1\n", 3, "flow sequence started at line 2, column 15"),
])
def test_an_unclosed_bracket_names_the_line_it_opened_on(tmp_path: Path, text, line, where):
    path = tmp_path / "r.yaml"
    path.write_text(text)
    with pytest.raises(LoadError) as err:
        load_requirements(path)
    assert err.value.line == line and f"(while parsing a {where})" in str(err.value), str(err.value)


def test_a_problem_on_the_line_of_its_construct_names_no_other_line(tmp_path: Path):
    path = tmp_path / "r.yaml"
    path.write_text("level: system\nrequirements: [1, 2}\n")
    with pytest.raises(LoadError) as err:
        load_requirements(path)
    assert err.value.line == 2 and "started at" not in str(err.value), str(err.value)


def test_an_analysis_document_loads_constants_and_bindings(tmp_path: Path):
    path = tmp_path / "a.yaml"
    path.write_text("analyses:\n  - id: AN-1\n    type: C\n    constants: {road: step, duration: 10 s, n: 3}\n"
                    "    bindings: {x: B.x}\n    verifies: [R-1]\n")
    (case,), where = load_analyses(path)
    assert case.constants == {"road": "step", "duration": "10 s", "n": 3.0}
    assert case.bindings[0].value == "B.x" and where["AN-1"][1] == 2


_scalars = st.one_of(st.none(), st.booleans(), st.integers(), st.floats(allow_nan=True),
                     st.text(max_size=12))
_documents = st.recursive(
    _scalars,
    lambda children: st.one_of(st.lists(children, max_size=4),
                               st.dictionaries(st.sampled_from(["id", "text", "level", "requirements", "analyses",
                                                                "criterion", "type", "x", "document"]),
                                               children, max_size=4)),
    max_leaves=12,
)


@settings(max_examples=150, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(doc=_documents)
def test_random_yaml_documents_never_crash_the_loaders(tmp_path: Path, doc):
    import yaml

    path = tmp_path / "doc.yaml"
    path.write_text(yaml.safe_dump(doc))
    for loader in (load_requirements, load_analyses):
        try:
            loader(path)
        except LoadError as err:
            assert str(path) in str(err)


@settings(max_examples=150, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(text=st.text(max_size=60))
def test_random_text_never_crashes_the_loaders(tmp_path: Path, text):
    path = tmp_path / "doc.yaml"
    path.write_text(text, encoding="utf-8")
    try:
        load_requirements(path)
    except LoadError as err:
        assert str(path) in str(err)
