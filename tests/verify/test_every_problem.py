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
    typo = where("requirements/component.yaml:44: REQ-CMP-005: MR-002: criterion.value refers to unknown element "
                 "'PAR-ENVELOP.outer_diameter' (did you mean 'PAR-ENVELOPE.outer_diameter'?)")
    consequence = where("requirements/component.yaml:61: REQ-CMP-010")
    assert "a consequence: AN-SKY-STEP has an unknown type" in lines[consequence]
    assert variant < unknown_type < consequence and typo < consequence  # root causes first
