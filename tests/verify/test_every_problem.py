"""Three independent mistakes in three files of the built-in project are reported in one run,
each at its file and line, root causes before their consequences, with a "did you mean"."""

from __future__ import annotations

from pathlib import Path

from mrdamper.cli import main


def _break(path: Path, old: str, new: str) -> None:
    text = path.read_text()
    assert text.count(old) >= 1, old
    path.write_text(text.replace(old, new, 1))


def test_three_mistakes_in_three_files_are_all_reported_by_check(builtin_copy: Path, capsys):
    root = builtin_copy
    _break(root / "variants" / "thesis.yaml", "  MRDamper.Geometry.Piston.pole_length:",
           "  MRDamper.Geometry.Piston.pole_lenght:")
    _break(root / "analyses" / "closed_loop.yaml", "type: SemiActiveBenefit\n", "type: SemiActiveBenefits\n")
    _break(root / "requirements" / "component.yaml", '"PAR-ENVELOPE.outer_diameter <= 80 mm"',
           '"PAR-ENVELOP.outer_diameter <= 80 mm"')
    assert main(["check", "--project", str(root), "--variant", "thesis"]) == 2
    lines = [line for line in capsys.readouterr().err.splitlines() if line.startswith("error:")]

    def where(words: str) -> int:
        return next(i for i, line in enumerate(lines) if words in line)

    variant = where("variants/thesis.yaml:9: no value property 'MRDamper.Geometry.Piston.pole_lenght' "
                    "(did you mean 'MRDamper.Geometry.Piston.pole_length'?)")
    unknown_type = where("analyses/closed_loop.yaml:19: AN-SKY-STEP: MR-005: type 'SemiActiveBenefits'")
    typo = where("requirements/component.yaml:45: REQ-CMP-005: MR-002: criterion.value refers to unknown element "
                 "'PAR-ENVELOP.outer_diameter' (did you mean 'PAR-ENVELOPE.outer_diameter'?)")
    consequence = where("requirements/component.yaml:62: REQ-CMP-010")
    assert "a consequence: AN-SKY-STEP has an unknown type" in lines[consequence]
    assert variant < unknown_type < consequence and typo < consequence  # root causes first


def test_a_requirement_document_that_does_not_load_is_the_only_problem_named(builtin_copy: Path, tmp_path: Path,
                                                                             capsys):
    # the optimized design reads the package limit of REQ-CMP-005, and analyses verify the document's
    # requirements: the document's own error is the root cause, and what follows from it is not said
    # (a review found 14 such lines for one tab, with wrong "did you mean"s)
    _break(builtin_copy / "requirements" / "component.yaml", '"PAR-ENVELOPE.outer_diameter <= 80 mm"',
           '"PAR-ENVELOPE.outer_diameter <= 80 mmm"')
    assert main(["verify", "--project", str(builtin_copy), "--out", str(tmp_path / "out")]) == 2
    lines = [line for line in capsys.readouterr().err.splitlines() if line.startswith("error:")]
    assert len(lines) == 1, lines
    assert "requirements/component.yaml:45" in lines[0] and "unknown unit 'mmm'" in lines[0]


def test_a_threshold_in_the_wrong_unit_is_named_by_the_design_that_reads_it(builtin_copy: Path, tmp_path: Path,
                                                                          capsys):
    _break(builtin_copy / "requirements" / "component.yaml", '"PAR-ENVELOPE.outer_diameter <= 80 mm"',
           '"PAR-ENVELOPE.outer_diameter <= 80 N"')
    assert main(["verify", "--project", str(builtin_copy), "--out", str(tmp_path / "out")]) == 2
    assert not (tmp_path / "out").exists()
    err = capsys.readouterr().err
    assert "reads the threshold of REQ-CMP-005 (80 N), which is no quantity in m" in err
    assert "component.yaml:45: REQ-CMP-005: MR-008: criterion unit N is incompatible" in err


def test_check_runs_no_optimizer(tmp_path: Path, monkeypatch, capsys):
    from mrdamper.solvers import optimization  # noqa: PLC0415 - patched below

    def refuse(*args: object, **kwargs: object) -> None:
        raise AssertionError("the optimizer ran")

    monkeypatch.setenv("MRDAMPER_CACHE_DIR", str(tmp_path / "cache"))
    monkeypatch.setattr(optimization, "optimized_geometry", refuse)
    assert main(["check"]) == 0
    assert not (tmp_path / "cache").exists()
    assert main(["verify", "--out", str(tmp_path / "out")]) == 2  # verify computes the design, and the patch bites
    assert "the optimizer ran" in capsys.readouterr().err
