"""The traceability matrix: a plain data structure first, renderers second.

:func:`matrix` turns verdicts into JSON-ready data (the contract of ``--json`` and
``traceability.json``); the ``render_*`` functions turn that data into Markdown, CSV,
HTML and JUnit XML. Nothing here computes physics. Numbers are rounded to 10
significant digits so that reports are byte-identical run to run.
"""

from __future__ import annotations

import csv
import io
import json
from collections.abc import Sequence
from dataclasses import asdict
from typing import Any

from mrdamper.sysml.rules import Finding
from mrdamper.verify.verdicts import Verdict, summary

SIGNIFICANT = 10


def _round(value: Any) -> Any:
    if isinstance(value, float):
        return float(f"{value:.{SIGNIFICANT}g}")
    if isinstance(value, list):
        return [_round(v) for v in value]
    return value


def matrix(project: str, variant: str, verdicts: list[Verdict]) -> dict[str, Any]:
    """The traceability data: project, variant, summary and one row per requirement."""
    rows = []
    for verdict in verdicts:
        row = asdict(verdict)
        row["status"] = verdict.status.value
        rows.append({k: _round(v) for k, v in row.items()})
    return {"project": project, "variant": variant, "summary": summary(verdicts), "requirements": rows}


def render_json(data: dict[str, Any]) -> str:
    """The traceability data as indented JSON (keys in their order, non-ASCII characters kept, a final newline)."""
    return json.dumps(data, indent=2, sort_keys=False, ensure_ascii=False) + "\n"


def format_number(value: Any) -> str:
    """Six significant digits; lists as [a, b]; a dash for no value."""
    if value is None:
        return "—"
    if isinstance(value, list):
        return "[" + ", ".join(format_number(v) for v in value) + "]"
    return f"{value:.6g}"


def _pct(value: float | None) -> str:
    return "—" if value is None else f"{100 * value:+.1f} %"


def criterion_label(row: dict[str, Any]) -> str:
    """What a row's criterion cell says: the criterion, "(derived)" for a requirement judged by its
    derived ones, or "no criterion" for a leaf that nothing measures (it is NOT-VERIFIED)."""
    if row["criterion"]:
        return str(row["criterion"])
    return "(derived)" if row["children"] else "no criterion"


def coverage_lines(coverage: Sequence[Finding]) -> list[str]:
    """The coverage findings of the full rule set (vacuous or unverified requirements, idle
    blocks), one line each, or a line saying there is none."""
    if not coverage:
        return ["No coverage finding: every leaf requirement can fail and is verified, every block and case is used."]
    return [f"{f.rule} {f.element}: {f.message}" for f in coverage]


def render_markdown(data: dict[str, Any], coverage: Sequence[Finding] = ()) -> str:
    """The traceability data as Markdown: a summary, the matrix table, the coverage findings
    (``coverage``: vacuous or unverified requirements, idle blocks), then one section per requirement."""
    s = data["summary"]
    lines = [
        f"# Traceability matrix: {data['project']} ({data['variant']})",
        "",
        f"{s['total']} requirements: {s['pass']} pass, {s['fail']} fail, {s['error']} error, "
        f"{s['not_verified']} not verified.",
        "",
        "| id | name | level | status | value | criterion | margin | rel. margin | satisfied by | verified by |",
        "|---|---|---|---|---|---|---|---|---|---|",
    ]
    for r in data["requirements"]:
        value = format_number(r["value"]) + (f" {r['unit']}" if r["value"] is not None and r["unit"] else "")
        lines.append(
            f"| {r['id']} | {r['name']} | {r['level']} | **{r['status']}** | {value} | {criterion_label(r)} | "
            f"{format_number(r['margin'])} | {_pct(r['relative_margin'])} | {', '.join(r['satisfied_by']) or '—'} | "
            f"{', '.join(r['verified_by']) or '—'} |"
        )
    lines += ["", "## Coverage findings", "", *(f"- {line}" for line in coverage_lines(coverage))]
    lines += ["", "## Requirements", ""]
    for r in data["requirements"]:
        title = f"{r['id']} — {r['name']}" if r["name"] else r["id"]
        lines.append(f"### {title} — {r['status']}")
        lines.append("")
        lines.append(f"{r['text']}")
        lines.append("")
        if r["source"]:
            lines.append(f"- source: {r['source']}")
        if r["rationale"]:
            lines.append(f"- rationale: {r['rationale']}")
        if r["derived_from"]:
            lines.append(f"- derived from: {', '.join(r['derived_from'])}")
        if r["children"]:
            lines.append(f"- derived requirements: {', '.join(r['children'])}")
        if r["message"]:
            lines.append(f"- note: {r['message']}")
        for step in r["chain"]:
            lines.append(f"- derivation: `{step}`")
        for evidence in r["evidence"]:
            lines.append(f"- evidence: [{evidence}]({evidence})")
        lines.append("")
    return "\n".join(lines).rstrip() + "\n"


CSV_COLUMNS = ("id", "name", "level", "status", "value", "unit", "comparator", "threshold", "margin",
               "relative_margin", "derived_from", "satisfied_by", "verified_by", "evidence", "message")


def render_csv(data: dict[str, Any]) -> str:
    """The traceability data as CSV, one row per requirement (columns :data:`CSV_COLUMNS`, lists joined by ``;``)."""
    out = io.StringIO()
    writer = csv.writer(out, lineterminator="\n")
    writer.writerow(CSV_COLUMNS)
    for r in data["requirements"]:
        writer.writerow([
            ";".join(map(str, v)) if isinstance(v, list) else ("" if v is None else v)
            for v in (r[c] for c in CSV_COLUMNS)
        ])
    return out.getvalue()
