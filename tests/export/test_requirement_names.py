"""Every report names each requirement (its ``name:``), and a leaf that nothing measures is
NOT-VERIFIED with "no criterion", not "(derived)"."""

from __future__ import annotations

import csv
import io
import json
from pathlib import Path

from mrdamper.cli import main


def test_names_and_an_unmeasured_leaf_appear_in_every_report(springmass: Path, tmp_path: Path, capsys):
    reqs = springmass / "requirements" / "reqs.yaml"
    text = reqs.read_text().replace("  - id: REQ-T-001\n", "  - id: REQ-T-001\n    name: Natural frequency\n", 1)
    reqs.write_text(text + """  - id: REQ-T-LEAF
    name: Unmeasured leaf
    text: The oscillator shall look tidy.
    derived_from: [REQ-T-000]
    satisfied_by: [Oscillator]
""")
    out = tmp_path / "out"
    main(["verify", "--project", str(springmass), "--out", str(out)])
    terminal = capsys.readouterr().out
    data = json.loads((out / "traceability.json").read_text())
    rows = {r["id"]: r for r in data["requirements"]}
    assert rows["REQ-T-001"]["name"] == "Natural frequency"
    assert rows["REQ-T-LEAF"]["status"] == "NOT-VERIFIED"
    table = {r["id"]: r for r in csv.DictReader(io.StringIO((out / "traceability.csv").read_text()))}
    assert table["REQ-T-001"]["name"] == "Natural frequency" and table["REQ-T-LEAF"]["name"] == "Unmeasured leaf"
    markdown = (out / "traceability.md").read_text()
    assert "| REQ-T-001 | Natural frequency |" in markdown
    leaf = next(line for line in markdown.splitlines() if line.startswith("| REQ-T-LEAF |"))
    assert "Unmeasured leaf" in leaf and "no criterion" in leaf and "(derived)" not in leaf
    parent = next(line for line in markdown.splitlines() if line.startswith("| REQ-T-000 |"))
    assert "(derived)" in parent
    html = (out / "traceability.html").read_text()
    assert "<td>Natural frequency</td>" in html and "<td>Unmeasured leaf</td>" in html and "no criterion" in html
    assert "Natural frequency" in terminal and "Unmeasured leaf" in terminal


def test_the_markdown_and_html_reports_list_the_coverage_findings(springmass: Path, tmp_path: Path):
    reqs = springmass / "requirements" / "reqs.yaml"
    reqs.write_text(reqs.read_text() + """  - id: REQ-T-VAC
    text: The stiffness shall be at least 1 kN/m.
    derived_from: [REQ-T-000]
    satisfied_by: [Oscillator]
    verified_by: [PAR-FREQ]
    criterion: "Oscillator.stiffness >= 1 kN/m"
""")
    out = tmp_path / "out"
    main(["verify", "--project", str(springmass), "--out", str(out)])
    finding = "MR-015 REQ-T-VAC: cannot fail: its criterion reads the declared input Oscillator.stiffness"
    markdown = (out / "traceability.md").read_text()
    assert "## Coverage findings" in markdown and finding in markdown
    assert finding in (out / "traceability.html").read_text()
