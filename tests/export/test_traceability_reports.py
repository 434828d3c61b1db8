"""Renderers of the traceability matrix: HTML, JUnit XML (schema-checked), CSV, baseline."""

from __future__ import annotations

import copy
import csv
import io
from html.parser import HTMLParser
from pathlib import Path

import xmlschema

from mrdamper.export import traceability
from mrdamper.export.html import render_html
from mrdamper.export.junit import render_junit
from mrdamper.verify.baseline import regressions
from mrdamper.verify.run import verify

JUNIT_XSD = Path(__file__).parent / "junit.xsd"


def _data(springmass: Path) -> dict:
    run = verify(springmass)
    return traceability.matrix(run.project.name, run.project.variant, run.verdicts)


class _Collector(HTMLParser):
    def __init__(self) -> None:
        super().__init__()
        self.ids: set[str] = set()
        self.open: list[str] = []

    def handle_starttag(self, tag, attrs):
        self.ids |= {v for k, v in attrs if k == "id" and v}
        if tag not in ("meta", "br", "link"):
            self.open.append(tag)

    def handle_endtag(self, tag):
        assert self.open and self.open.pop() == tag, f"unbalanced </{tag}>"


def test_the_html_page_parses_and_holds_every_requirement_id(springmass: Path):
    data = _data(springmass)
    parser = _Collector()
    parser.feed(render_html(data, diagrams=["diagrams/bdd.svg"]))
    assert {r["id"] for r in data["requirements"]} <= parser.ids
    assert parser.open == []


def test_a_link_to_a_robustness_study_is_the_only_difference_it_makes(springmass: Path):
    # verify's page (no study) stays what it was: a study's paragraph leaves no trace when absent
    data = _data(springmass)
    alone = render_html(data, site="site/index.html")
    linked = render_html(data, site="site/index.html", study="robustness.html")
    paragraph = linked.split('<p>The <a href="robustness.html">', 1)[1].split("</p>", 1)[0]
    assert "\n\n" not in alone and "robustness" not in alone
    assert linked.replace(f'<p>The <a href="robustness.html">{paragraph}</p>\n', "") == alone


def test_the_junit_xml_validates_and_has_one_testcase_per_requirement(springmass: Path):
    data = _data(springmass)
    xml = render_junit(data)
    schema = xmlschema.XMLSchema(JUNIT_XSD)
    schema.validate(xml)
    decoded = schema.to_dict(xml)
    cases = decoded["testsuite"][0]["testcase"]
    assert sorted(c["@name"] for c in cases) == sorted(r["id"] for r in data["requirements"])
    failure = next(c for c in cases if c["@name"] == "REQ-T-002")["failure"][0]
    assert "value 6.13" in failure["@message"] and "<= 5 cm" in failure["@message"]


def test_the_csv_has_a_row_per_requirement(springmass: Path):
    data = _data(springmass)
    rows = list(csv.DictReader(io.StringIO(traceability.render_csv(data))))
    assert [r["id"] for r in rows] == [r["id"] for r in data["requirements"]]


def test_a_worse_status_or_a_smaller_margin_is_a_regression(springmass: Path):
    baseline = _data(springmass)
    assert regressions(baseline, baseline) == []
    current = copy.deepcopy(baseline)
    row = next(r for r in current["requirements"] if r["id"] == "REQ-T-001")
    row["margin"] -= 0.1
    worse = next(r for r in current["requirements"] if r["id"] == "REQ-T-002")
    worse["status"] = "ERROR"
    found = {r.id: r.what for r in regressions(baseline, current)}
    assert set(found) == {"REQ-T-001", "REQ-T-002"} and "FAIL -> ERROR" in found["REQ-T-002"]
