"""The static traceability site that ``verify`` writes: pages, links, layout, baseline, offline."""

from __future__ import annotations

import copy
import re
from html.parser import HTMLParser
from pathlib import Path

import pytest

from mrdamper.export import traceability
from mrdamper.export.mermaid import candidates
from mrdamper.export.report_set import write_all
from mrdamper.export.site import markdown, tree
from mrdamper.export.site.svg_links import SvgError, linked_svg
from mrdamper.export.views import Results, build_view
from mrdamper.verify.run import VerificationRun, verify


class _Page(HTMLParser):
    """The ids, links, resources and text of one page, and whether its tags balance."""

    VOID = frozenset({"meta", "br", "link", "img", "input", "path", "polygon", "ellipse", "polyline", "circle", "rect"})

    def __init__(self) -> None:
        super().__init__()
        self.ids: set[str] = set()
        self.hrefs: list[str] = []
        self.sources: list[str] = []
        self.id_classes: list[str] = []  # the text of every element with class "id"
        self.open: list[str] = []
        self.text: list[str] = []
        self._capture = 0

    def handle_starttag(self, tag, attrs):
        attributes = dict(attrs)
        if attributes.get("id"):
            self.ids.add(attributes["id"])
        if tag == "a" and attributes.get("href"):
            self.hrefs.append(attributes["href"])
        if attributes.get("src"):
            self.sources.append(attributes["src"])
        if tag == "link" and attributes.get("rel") == "stylesheet":
            self.sources.append(attributes.get("href", ""))
        if "id" in (attributes.get("class") or "").split():
            self._capture = len(self.open) + 1
            self.id_classes.append("")
        if tag not in self.VOID:
            self.open.append(tag)

    def handle_startendtag(self, tag, attrs):
        self.handle_starttag(tag, attrs)
        if tag not in self.VOID:
            self.open.pop()

    def handle_endtag(self, tag):
        assert self.open and self.open.pop() == tag, f"unbalanced </{tag}>"
        if self._capture > len(self.open):
            self._capture = 0

    def handle_data(self, data):
        self.text.append(data)
        if self._capture:
            self.id_classes[-1] += data


def _parse(path: Path) -> _Page:
    page = _Page()
    page.feed(path.read_text(encoding="utf-8"))
    assert page.open == [], f"{path.name}: unclosed {page.open}"
    return page


def _site(run: VerificationRun, out: Path, baseline: dict | None = None) -> Path:
    write_all(run, out, baseline)
    return out / "site"


@pytest.fixture
def springmass_run(springmass: Path) -> VerificationRun:
    return verify(springmass)


@pytest.fixture
def springmass_site(springmass_run: VerificationRun, tmp_path: Path) -> Path:
    return _site(springmass_run, tmp_path / "out")


@pytest.fixture(scope="module")
def builtin_site(builtin_run: VerificationRun, tmp_path_factory: pytest.TempPathFactory) -> Path:
    return _site(builtin_run, tmp_path_factory.mktemp("builtin") / "out")


def _row(html: str, rid: str) -> str:
    """The row of the index's tree that holds a requirement's link."""
    table = html.split('<table id="tree"', 1)[1]
    return next(r for r in table.split("<tr>") if f'href="requirement-{rid}.html"' in r)


def test_verify_writes_a_page_per_requirement_block_case_and_view(springmass_site: Path):
    names = {p.name for p in springmass_site.iterdir()}
    assert {"index.html", "elements.html", "diagrams.html", "coverage.html"} <= names
    assert {f"requirement-REQ-T-00{i}.html" for i in range(4)} <= names
    assert {"block-Oscillator.html", "case-PAR-FREQ.html", "case-PAR-SAG.html", "case-AN-BROKEN.html"} <= names
    assert {f"diagram-{v}.html" for v in ("fast", "boundary", "vsm", "req", "bdd", "ibd", "par", "trace")} <= names
    assert "reproduction.html" not in names  # the fixture has no docs/reproduction-*.md


def test_every_page_parses_and_every_local_link_and_image_resolves(springmass_site: Path):
    for path in springmass_site.glob("*.html"):
        page = _parse(path)
        for target in page.hrefs + page.sources:
            file, _, fragment = target.partition("#")
            assert not re.match(r"^[a-z]+://", file), f"{path.name} links out to {target}"
            linked = springmass_site / file if file else path
            assert linked.is_file(), f"{path.name}: {target} does not exist"
            if fragment and linked.suffix == ".html":
                assert fragment in _parse(linked).ids, f"{path.name}: no #{fragment} in {linked.name}"


def test_the_index_is_the_requirement_tree_with_names_verdicts_values_and_margins(springmass_site: Path):
    html = (springmass_site / "index.html").read_text()
    parent, child = _row(html, "REQ-T-000"), _row(html, "REQ-T-001")
    depth = [float(re.search(r"padding-left:([\d.]+)em", r).group(1)) for r in (parent, child)]
    assert depth[1] > depth[0]
    assert ">PASS<" in child and "2.01317 Hz" in child and "&gt;= 1.5 Hz" in child and "+0.513168 Hz (+34.2 %)" in child
    failing = _row(html, "REQ-T-002")
    assert ">FAIL<" in failing and '<span class="short">-1.13125 cm (-22.6 %)</span>' in failing
    assert ">ERROR<" in parent and "worst of derived" in parent


def test_ids_never_wrap(springmass_site: Path):
    page = _parse(springmass_site / "index.html")
    assert re.search(r"\.id\{white-space:nowrap", (springmass_site / "index.html").read_text())
    assert {f"REQ-T-00{i}" for i in range(4)} <= set(page.id_classes)


def test_a_requirement_page_holds_its_facts_relations_and_the_values_it_depends_on(springmass_site: Path):
    html = (springmass_site / "requirement-REQ-T-002.html").read_text()
    for fact in ("The static deflection shall be at most 5 cm.", "<code>PAR-SAG.deflection &lt;= 5 cm</code>",
                 "6.13125 cm", "-1.13125 cm (-22.6 %)", 'href="requirement-REQ-T-000.html"',
                 'href="block-Oscillator.html"', 'href="case-PAR-SAG.html"'):
        assert fact in html, fact
    depends = html.split("Values it depends on", 1)[1]
    for value in ("Oscillator.stiffness", "Oscillator.mass", "Oscillator.gravity"):
        assert f'href="block-Oscillator.html#v-{value}"' in depends
    assert "computed by" in depends and 'href="case-PAR-SAG.html#v-PAR-SAG.deflection"' in depends
    assert "Oscillator.frequency" not in depends  # not upstream of the deflection


def test_a_block_page_lists_its_values_now_and_the_requirements_depending_on_it(springmass_site: Path):
    page = _parse(springmass_site / "block-Oscillator.html")
    assert {"v-Oscillator.stiffness", "v-Oscillator.mass", "v-Oscillator.gravity"} <= page.ids
    html = (springmass_site / "block-Oscillator.html").read_text()
    assert "40 kN/m" in html
    affected = html.split("Requirements depending on it", 1)[1]
    assert all(f"requirement-REQ-T-00{i}.html" in affected for i in range(4))


def test_an_erroring_case_page_says_why(springmass_site: Path):
    html = (springmass_site / "case-AN-BROKEN.html").read_text()
    assert "this solver always fails" in html and 'href="case-PAR-FREQ.html#v-PAR-FREQ.frequency"' in html


def test_the_baseline_change_is_shown_and_a_regression_in_red(springmass_run: VerificationRun, tmp_path: Path):
    data = traceability.matrix(springmass_run.project.name, springmass_run.project.variant, springmass_run.verdicts)
    baseline = copy.deepcopy(data)
    rows = {r["id"]: r for r in baseline["requirements"]}
    rows["REQ-T-001"]["margin"] += 0.25
    baseline["requirements"].remove(rows["REQ-T-003"])
    site = _site(springmass_run, tmp_path / "out", baseline)
    index = (site / "index.html").read_text()
    assert "since the baseline" in index and "1 got worse" in index
    assert '<span class="regression">margin 0.763168 -&gt; 0.513168 Hz</span>' in _row(index, "REQ-T-001")
    assert "new since the baseline" in _row(index, "REQ-T-003")
    assert "unchanged" in _row(index, "REQ-T-002")
    assert "regression" in (site / "requirement-REQ-T-001.html").read_text()


def test_the_site_is_offline_and_the_same_bytes_run_to_run(springmass_run: VerificationRun, tmp_path: Path):
    first, second = _site(springmass_run, tmp_path / "a"), _site(springmass_run, tmp_path / "b")
    files = sorted(p.relative_to(first) for p in first.rglob("*") if p.is_file())
    assert files == sorted(p.relative_to(second) for p in second.rglob("*") if p.is_file())
    for name in files:
        text = (first / name).read_bytes()
        assert text == (second / name).read_bytes(), name
        if name.suffix == ".html":
            html = text.decode()
            assert not re.search(r"""(src|href)=["']?(https?:)?//""", html), name
            assert "@import" not in html and "<script src" not in html and "url(" not in html


def test_diagram_boxes_link_to_their_requirement_block_and_case_pages(springmass_site: Path):
    req = (springmass_site / "diagram-req.html").read_text()
    assert ("<svg" in req and '<a href="requirement-REQ-T-001.html">' in req
            and '<a href="block-Oscillator.html">' in req)
    par = (springmass_site / "diagram-par.html").read_text()
    assert '<a href="case-PAR-FREQ.html">' in par and '<a href="block-Oscillator.html#v-Oscillator.mass">' in par


def test_a_coverage_finding_is_listed_with_its_rule(springmass: Path, tmp_path: Path):
    model = springmass / "model" / "__init__.py"
    model.write_text(model.read_text().replace("    return [\n", '    return [\n        Block(id="Spare"),\n', 1))
    html = (_site(verify(springmass), tmp_path / "out") / "coverage.html").read_text()
    assert "1 finding(s)" in html and 'href="block-Spare.html"' in html and "MR-011" in html


def _svg_sizes(html: str) -> list[tuple[float, float]]:
    return [(float(w), float(h)) for w, h in re.findall(r'<svg[^>]*? width="([\d.]+)pt" height="([\d.]+)pt"', html)]


def test_the_requirement_diagram_is_a_tree_in_parts_far_narrower_than_the_whole_strip(
        builtin_site: Path, builtin_run: VerificationRun):
    strip = _svg_sizes((builtin_site.parent / "diagrams" / "req.svg").read_text())[0]
    html = (builtin_site / "diagram-req.html").read_text()
    parts = _svg_sizes(html)
    assert "Derivation tree" in html and len(parts) > 2
    assert max(w for w, _ in parts) < strip[0] / 5
    every = {v.id for v in builtin_run.verdicts}
    assert all(f'<a href="requirement-{rid}.html">' in html for rid in every)


def test_the_parametric_diagram_is_one_part_per_constraint_chain(builtin_site: Path, builtin_run: VerificationRun):
    whole = _svg_sizes((builtin_site.parent / "diagrams" / "par.svg").read_text())[0]
    parts = _svg_sizes((builtin_site / "diagram-par.html").read_text())
    model = builtin_run.project.model
    assert len(parts) == len(candidates(build_view("par", model, Results())))
    assert all(w * h < whole[0] * whole[1] / 5 for w, h in parts)


def test_requirement_pages_show_the_evidence_plots_they_rest_on(builtin_site: Path, builtin_run: VerificationRun):
    with_evidence = [v for v in builtin_run.verdicts if v.evidence]
    assert with_evidence
    for verdict in with_evidence:
        page = _parse(builtin_site / f"requirement-{verdict.id}.html")
        assert set(verdict.evidence) <= set(page.sources)
        assert all((builtin_site / src).is_file() for src in page.sources)


def test_the_reproduction_page_renders_the_reports_of_docs(builtin_site: Path):
    html = (builtin_site / "reproduction.html").read_text()
    assert "<h2>Reproduction: quarter-car dynamics" in html and "<table>" in html
    assert 'href="reproduction.html"' in (builtin_site / "index.html").read_text()


def test_markdown_tables_code_emphasis_and_figures(tmp_path: Path):
    (tmp_path / "fig").mkdir()
    (tmp_path / "fig" / "loop.png").write_bytes(b"\x89PNG")
    found: dict[str, str] = {}

    def image(src: str) -> str | None:
        if (tmp_path / src).is_file():
            found[src] = f"figures/{src}"
            return found[src]
        return None

    text = ("# Title\n\nSome **bold** and `a*b*c` with [a link](other.md).\n\n| a | b |\n|---|---|\n| 1 | 2 |\n\n"
            "- one\n  continued\n- two\n\n![the loop](fig/loop.png)\n\n![gone](fig/none.png)\n")
    html = markdown.to_html(text, image)
    assert "<h2>Title</h2>" in html and "<strong>bold</strong>" in html and "<code>a*b*c</code>" in html
    assert "a link (<code>other.md</code>)" in html and "<a " not in html
    assert "<thead><tr><th>a</th><th>b</th></tr></thead><tbody><tr><td>1</td><td>2</td></tr>" in html
    assert "<li>one continued</li><li>two</li>" in html
    assert '<figure><img src="figures/fig/loop.png" alt="the loop"' in html and "<p><figure>" not in html
    assert "figure not found: fig/none.png" in html and found == {"fig/loop.png": "figures/fig/loop.png"}


def test_the_tree_puts_a_requirement_with_two_parents_under_both():
    children = {"A": ["B", "C"], "B": ["D"], "C": ["D"], "D": [], "E": []}
    assert list(tree.walk(children)) == [(0, "A"), (1, "B"), (2, "D"), (1, "C"), (2, "D"), (0, "E")]


def test_linked_svg_keeps_plain_svg_tags_whatever_default_namespace_another_library_registered(monkeypatch):
    import xml.etree.ElementTree as ET

    monkeypatch.setattr(ET, "_namespace_map", dict(ET._namespace_map))  # the registry is global: undone after
    ET.register_namespace("", "http://graphml.graphdrawing.org/xmlns")
    svg = (b'<svg xmlns="http://www.w3.org/2000/svg" width="10pt" height="10pt"><g class="node"><title>REQ-1'
           b'</title><polygon points="0,0 1,1"/></g></svg>')
    html = linked_svg(svg, lambda node: f"requirement-{node}.html", "req-1")
    assert html.startswith('<svg role="img" aria-label="req-1" xmlns="http://www.w3.org/2000/svg"')
    assert "ns0:" not in html
    assert '<a href="requirement-REQ-1.html"><g class="node"><title>REQ-1</title>' in html


def test_an_svg_that_does_not_parse_is_a_clear_error():
    with pytest.raises(SvgError, match="req-1: the renderer wrote an SVG that does not parse"):
        linked_svg(b"<svg><g>", lambda node: None, "req-1")
