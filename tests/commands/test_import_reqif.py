"""``mrdamper import reqif FILE``: requirement YAML from a ReqIF file, and refusals that write nothing."""

from __future__ import annotations

import shutil
from pathlib import Path

import pytest

from mrdamper.cli import main
from mrdamper.export import reqif
from mrdamper.sysml.elements import Requirement
from mrdamper.verify.documents import load_requirements
from mrdamper.verify.project import load_project

FIELDS = ("text", "name", "level", "source", "rationale")
RELATION_FIELDS = ("derived_from", "satisfied_by", "verified_by")

# A ReqIF as a DOORS-like tool writes it: XHTML texts, no level, numbers as identifiers,
# the id in ReqIF.ForeignID, relation types named Parent and Satisfies.
FOREIGN = """<?xml version="1.0" encoding="UTF-8"?>
<REQ-IF xmlns="http://www.omg.org/spec/ReqIF/20110401/reqif.xsd" xmlns:xhtml="http://www.w3.org/1999/xhtml">
 <CORE-CONTENT><REQ-IF-CONTENT>
  <SPEC-TYPES>
   <SPEC-OBJECT-TYPE IDENTIFIER="T1" LONG-NAME="Requirement Type"><SPEC-ATTRIBUTES>
    <ATTRIBUTE-DEFINITION-STRING IDENTIFIER="A-ID" LONG-NAME="ReqIF.ForeignID"/>
    <ATTRIBUTE-DEFINITION-XHTML IDENTIFIER="A-TEXT" LONG-NAME="Object Text"/>
   </SPEC-ATTRIBUTES></SPEC-OBJECT-TYPE>
   <SPEC-RELATION-TYPE IDENTIFIER="R-PARENT" LONG-NAME="Parent"/>
   <SPEC-RELATION-TYPE IDENTIFIER="R-SAT" LONG-NAME="Satisfies"/>
  </SPEC-TYPES>
  <SPEC-OBJECTS>
   <SPEC-OBJECT IDENTIFIER="_101"><VALUES>
    <ATTRIBUTE-VALUE-STRING THE-VALUE="SR-1"><DEFINITION><ATTRIBUTE-DEFINITION-STRING-REF>A-ID\
</ATTRIBUTE-DEFINITION-STRING-REF></DEFINITION></ATTRIBUTE-VALUE-STRING>
    <ATTRIBUTE-VALUE-XHTML><DEFINITION><ATTRIBUTE-DEFINITION-XHTML-REF>A-TEXT\
</ATTRIBUTE-DEFINITION-XHTML-REF></DEFINITION>
     <THE-VALUE><xhtml:div>The car <xhtml:b>shall</xhtml:b> ride smoothly.</xhtml:div></THE-VALUE>\
</ATTRIBUTE-VALUE-XHTML>
   </VALUES><TYPE><SPEC-OBJECT-TYPE-REF>T1</SPEC-OBJECT-TYPE-REF></TYPE></SPEC-OBJECT>
   <SPEC-OBJECT IDENTIFIER="_102"><VALUES>
    <ATTRIBUTE-VALUE-STRING THE-VALUE="SR-2"><DEFINITION><ATTRIBUTE-DEFINITION-STRING-REF>A-ID\
</ATTRIBUTE-DEFINITION-STRING-REF></DEFINITION></ATTRIBUTE-VALUE-STRING>
    <ATTRIBUTE-VALUE-XHTML><DEFINITION><ATTRIBUTE-DEFINITION-XHTML-REF>A-TEXT\
</ATTRIBUTE-DEFINITION-XHTML-REF></DEFINITION>
     <THE-VALUE><xhtml:div>The damper shall damp.</xhtml:div></THE-VALUE></ATTRIBUTE-VALUE-XHTML>
   </VALUES><TYPE><SPEC-OBJECT-TYPE-REF>T1</SPEC-OBJECT-TYPE-REF></TYPE></SPEC-OBJECT>
   <SPEC-OBJECT IDENTIFIER="_103"><VALUES>
    <ATTRIBUTE-VALUE-STRING THE-VALUE="Damper"><DEFINITION><ATTRIBUTE-DEFINITION-STRING-REF>A-ID\
</ATTRIBUTE-DEFINITION-STRING-REF></DEFINITION></ATTRIBUTE-VALUE-STRING>
   </VALUES><TYPE><SPEC-OBJECT-TYPE-REF>T1</SPEC-OBJECT-TYPE-REF></TYPE></SPEC-OBJECT>
  </SPEC-OBJECTS>
  <SPEC-RELATIONS>
   <SPEC-RELATION IDENTIFIER="L1"><SOURCE><SPEC-OBJECT-REF>_102</SPEC-OBJECT-REF></SOURCE>
    <TARGET><SPEC-OBJECT-REF>_101</SPEC-OBJECT-REF></TARGET>\
<TYPE><SPEC-RELATION-TYPE-REF>R-PARENT</SPEC-RELATION-TYPE-REF></TYPE></SPEC-RELATION>
   <SPEC-RELATION IDENTIFIER="L2"><SOURCE><SPEC-OBJECT-REF>_103</SPEC-OBJECT-REF></SOURCE>
    <TARGET><SPEC-OBJECT-REF>_102</SPEC-OBJECT-REF></TARGET>\
<TYPE><SPEC-RELATION-TYPE-REF>R-SAT</SPEC-RELATION-TYPE-REF></TYPE></SPEC-RELATION>
  </SPEC-RELATIONS>
  <SPECIFICATIONS><SPECIFICATION IDENTIFIER="S1" LONG-NAME="Ride Spec"><CHILDREN>
   <SPEC-HIERARCHY IDENTIFIER="H1"><OBJECT><SPEC-OBJECT-REF>_101</SPEC-OBJECT-REF></OBJECT><CHILDREN>
    <SPEC-HIERARCHY IDENTIFIER="H2"><OBJECT><SPEC-OBJECT-REF>_102</SPEC-OBJECT-REF></OBJECT></SPEC-HIERARCHY>
   </CHILDREN></SPEC-HIERARCHY>
  </CHILDREN></SPECIFICATION></SPECIFICATIONS>
 </REQ-IF-CONTENT></CORE-CONTENT>
</REQ-IF>
"""


@pytest.fixture(scope="module")
def builtin_model():
    return load_project().model


@pytest.fixture
def exported(builtin_model, tmp_path: Path) -> Path:
    path = tmp_path / "requirements.reqif"
    path.write_text(reqif.render(builtin_model), encoding="utf-8")
    return path


def _loaded(folder: Path) -> dict[str, Requirement]:
    return {r.id: r for path in sorted(folder.glob("*.yaml")) for r in load_requirements(path)[0]}


def test_our_export_imports_to_the_same_ids_texts_and_relations(builtin_model, exported, tmp_path, capsys):
    assert main(["import", "reqif", str(exported), "--out", str(tmp_path / "req")]) == 0
    imported = _loaded(tmp_path / "req")
    originals = {r.id: r for r in builtin_model.elements(Requirement)}
    assert set(imported) == set(originals)
    for rid, req in originals.items():
        for key in FIELDS:
            assert getattr(imported[rid], key) == getattr(req, key), (rid, key)
        assert imported[rid].criterion == req.criterion, rid
    read = {(rid, key, other) for rid, r in imported.items() for key in RELATION_FIELDS for other in getattr(r, key)}
    assert read == reqif.requirement_links(builtin_model)
    assert "requirements" in capsys.readouterr().out


def test_the_imported_documents_load_as_the_project_requirements(builtin_copy, exported, capsys):
    shutil.rmtree(builtin_copy / "requirements")
    assert main(["import", "reqif", str(exported), "--out", str(builtin_copy / "requirements")]) == 0
    project = load_project(builtin_copy)
    assert {r.id for r in project.requirements} == {r.id for r in load_project().requirements}


def test_a_foreign_reqif_gives_derivation_satisfaction_and_levels_by_depth(tmp_path, capsys):
    source = tmp_path / "doors.reqif"
    source.write_text(FOREIGN, encoding="utf-8")
    assert main(["import", "reqif", str(source), "--out", str(tmp_path / "req")]) == 0
    assert [p.name for p in (tmp_path / "req").glob("*.yaml")] == ["ride-spec.yaml"]
    imported = _loaded(tmp_path / "req")
    assert imported["SR-1"].text == "The car shall ride smoothly."
    assert (imported["SR-1"].level, imported["SR-2"].level) == ("stakeholder", "system")
    assert imported["SR-2"].derived_from == ["SR-1"]
    assert imported["SR-2"].satisfied_by == ["Damper"]
    assert "Damper" not in imported  # an object without text is a model element, not a requirement
    assert "derivation depth" in (tmp_path / "req" / "ride-spec.yaml").read_text().splitlines()[0]


def _refused(args: list[str], capsys) -> str:
    assert main(args) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert err[0].startswith("error: ")
    return err[0]


def test_malformed_xml_is_one_error_naming_the_file_and_line_and_writes_nothing(tmp_path, capsys):
    source = tmp_path / "broken.reqif"
    source.write_text(FOREIGN.replace("</SPEC-OBJECTS>", "</SPEC-OBJECT>", 1), encoding="utf-8")
    message = _refused(["import", "reqif", str(source), "--out", str(tmp_path / "req")], capsys)
    assert f"{source}:" in message and "malformed XML" in message
    assert not (tmp_path / "req").exists()


def test_a_dangling_relation_is_one_error_naming_the_relation_and_writes_nothing(tmp_path, capsys):
    source = tmp_path / "dangling.reqif"
    source.write_text(FOREIGN.replace("<SPEC-OBJECT-REF>_103</SPEC-OBJECT-REF>",
                                      "<SPEC-OBJECT-REF>_999</SPEC-OBJECT-REF>"),
                      encoding="utf-8")
    message = _refused(["import", "reqif", str(source), "--out", str(tmp_path / "req")], capsys)
    assert str(source) in message and "SPEC-RELATION L2" in message and "_999" in message
    assert not (tmp_path / "req").exists()


def test_a_requirement_id_the_project_refuses_names_its_spec_object(tmp_path, capsys):
    source = tmp_path / "bad-id.reqif"
    source.write_text(FOREIGN.replace('THE-VALUE="SR-2"', 'THE-VALUE="2 bad"'), encoding="utf-8")
    message = _refused(["import", "reqif", str(source), "--out", str(tmp_path / "req")], capsys)
    assert "SPEC-OBJECT _102" in message and "id" in message
    assert not (tmp_path / "req").exists()


def test_an_existing_document_is_kept_unless_forced(tmp_path, capsys):
    source = tmp_path / "doors.reqif"
    source.write_text(FOREIGN, encoding="utf-8")
    target = tmp_path / "req" / "ride-spec.yaml"
    target.parent.mkdir()
    target.write_text("keep me\n")
    assert "exists" in _refused(["import", "reqif", str(source), "--out", str(target.parent)], capsys)
    assert target.read_text() == "keep me\n"
    assert main(["import", "reqif", str(source), "--out", str(target.parent), "--force"]) == 0
    assert "SR-1" in target.read_text()


def test_a_folder_named_as_a_document_is_refused_before_any_document_is_written(builtin_model, exported, tmp_path,
                                                                                capsys):
    # a review found stakeholder.yaml written before system.yaml, a folder, failed as an internal error
    out = tmp_path / "req"
    (out / "system.yaml").mkdir(parents=True)
    message = _refused(["import", "reqif", str(exported), "--out", str(out), "--force"], capsys)
    assert message == f"error: {out / 'system.yaml'}: is a folder; the document of that name cannot be written there"
    assert [p.name for p in out.iterdir()] == ["system.yaml"]
