"""The reports of a robustness study: robustness.json, .csv, .html and a histogram per requirement.

Reads the plain data of :func:`mrdamper.robust.summary.build` (never computes physics or
statistics) and writes the whole set into a staging folder swapped into place
(:func:`mrdamper.atomic.atomic_folder`), so a failed run leaves the previous reports. Given the
study's nominal verification, the folder is the verification's report set too
(:func:`mrdamper.export.report_set.write_into`: the traceability matrix, evidence, diagrams and
site of the variant's nominal design), and the robustness page links to it. The PNGs
carry no software or time stamp, so the same data give the same bytes.
"""

from __future__ import annotations

import csv
import io
import json
import math
from html import escape
from pathlib import Path
from typing import Any

from mrdamper.atomic import ReportFolder, atomic_folder, write_bytes, write_text
from mrdamper.export import report_set
from mrdamper.export.html import COLOURS
from mrdamper.export.site.links import STUDY_PAGE
from mrdamper.export.traceability import criterion_label, format_number
from mrdamper.verify.run import VerificationRun

HISTOGRAM_FOLDER = "histograms"
MAIN_FILE = "robustness.json"  # what marks a folder as an earlier study's reports
#: The robustness files of a study's report folder, at its top level.
STUDY_FILES = frozenset({MAIN_FILE, "robustness.csv", STUDY_PAGE, HISTOGRAM_FOLDER})
#: A study's report folder: what :func:`write_report` writes at its top level (the nominal
#: verification's report set as well, when it is given).
REPORT_FOLDER = ReportFolder(MAIN_FILE, STUDY_FILES | report_set.REPORT_FOLDER.names)
TARGET_COLOURS = {"met": COLOURS["PASS"], "missed": COLOURS["FAIL"], "unproven": COLOURS["ERROR"]}
CSV_COLUMNS = ("id", "name", "level", "nominal_status", "samples", "passes", "fails", "errors", "not_verified",
               "p_pass", "p_low", "p_high", "target", "target_status", "unit", "value_p05", "value_p50", "value_p95",
               "margin_p05", "margin_p50", "margin_p95", "driver", "driver_measure", "driver_index", "strongest",
               "strongest_measure", "strongest_index", "strongest_p", "strongest_low", "sensitivity_on",
               "criterion", "own_p_pass", "own_p_low", "own_p_high")  # own_*: a parent's own criterion alone


def _finite(data: Any) -> Any:  # noqa: ANN401 - any JSON value
    """The data with every non-finite float as None (JSON has no NaN)."""
    if isinstance(data, float):
        return data if math.isfinite(data) else None
    if isinstance(data, dict):
        return {k: _finite(v) for k, v in data.items()}
    if isinstance(data, list | tuple):
        return [_finite(v) for v in data]
    return data


def render_json(data: dict[str, Any]) -> str:
    """The study's data as JSON (sorted keys, two-space indent, newline at the end)."""
    return json.dumps(_finite(data), indent=2, sort_keys=True, allow_nan=False) + "\n"


def _row(r: dict[str, Any]) -> list[Any]:
    value, margin = r["value_quantiles"] or {}, r["margin_quantiles"] or {}
    driver, strongest = r["sensitivity"]["driver"] or {}, r["sensitivity"].get("strongest") or {}
    own = r["own_criterion"] or {}
    return [r["id"], r["name"], r["level"], r["nominal"]["status"], r["samples"], r["passes"], r["fails"],
            r["errors"], r["not_verified"], r["p_pass"], *r["interval"], r["target"], r["target_status"], r["unit"],
            value.get("p05"), value.get("p50"), value.get("p95"), margin.get("p05"), margin.get("p50"),
            margin.get("p95"), driver.get("input"), driver.get("measure"), driver.get("index"), strongest.get("input"),
            strongest.get("measure"), strongest.get("index"), strongest.get("p"), strongest.get("low"),
            r["sensitivity"]["on"], r["criterion"], own.get("p_pass"), *own.get("interval", (None, None))]


def render_csv(data: dict[str, Any]) -> str:
    """One row per requirement (columns :data:`CSV_COLUMNS`; empty where there is no number)."""
    buffer = io.StringIO()
    writer = csv.writer(buffer, lineterminator="\n")
    writer.writerow(CSV_COLUMNS)
    for r in data["requirements"]:
        writer.writerow(["" if v is None else (repr(v) if isinstance(v, float) else v) for v in _row(r)])
    return buffer.getvalue()


def histogram_path(requirement_id: str) -> str:
    """Where the reports keep a requirement's histogram (relative to the report folder)."""
    return f"{HISTOGRAM_FOLDER}/{requirement_id}.png"


def histogram_bars(hist: dict[str, list[float]], marks: list[float]
                   ) -> tuple[list[float], list[int], list[float], str | None]:
    """The bars of a histogram drawn on an axis that also shows ``marks`` (thresholds, nominal):
    (left edges, heights, widths, legend label). Values spread over less than 1 % of that axis
    (a value the study does not move, next to distant thresholds) become one bar 1 % of the
    axis wide, labelled with their range, where their own bins would be too thin to see."""
    edges, counts = hist["edges"], hist["counts"]
    span = max([edges[-1], *marks]) - min([edges[0], *marks])
    if edges[-1] - edges[0] >= 0.01 * span:
        return edges[:-1], counts, [b - a for a, b in zip(edges[:-1], edges[1:], strict=True)], None
    middle = 0.5 * (edges[0] + edges[-1])
    return ([middle - 0.005 * span], [sum(counts)], [0.01 * span],
            f"{sum(counts)} samples in [{edges[0]:.6g}, {edges[-1]:.6g}]")


def render_histogram(row: dict[str, Any]) -> bytes:
    """PNG of a requirement's value histogram with its thresholds (red, dashed) and its nominal
    value (black, dotted)."""
    from matplotlib.backends.backend_agg import FigureCanvasAgg  # noqa: PLC0415 - heavy import
    from matplotlib.figure import Figure  # noqa: PLC0415

    hist = row["histogram"]
    figure = Figure(figsize=(4.8, 2.6), dpi=80)
    FigureCanvasAgg(figure)
    axes = figure.add_subplot()
    marks = [*row["thresholds"], *([] if row["nominal"]["value"] is None else [row["nominal"]["value"]])]
    left, heights, widths, label = histogram_bars(hist, marks)
    axes.bar(left, heights, width=widths, align="edge", color="#1f77b4", edgecolor="white", linewidth=0.4,
             label=label)
    if row["nominal"]["value"] is not None:
        axes.axvline(row["nominal"]["value"], color="black", linestyle=":", linewidth=1.4, label="nominal")
    for k, threshold in enumerate(row["thresholds"]):
        axes.axvline(threshold, color=COLOURS["FAIL"], linestyle="--", linewidth=1.2,
                     label="threshold" if k == 0 else "_threshold")  # one legend entry for a range's two
    if row["thresholds"] or row["nominal"]["value"] is not None:
        axes.legend(fontsize=6, loc="upper right", frameon=False)
    axes.set_xlabel(f"{row['criterion']}" if row["criterion"] else row["id"], fontsize=7)
    axes.set_ylabel("samples", fontsize=7)
    axes.tick_params(labelsize=7)
    own = row.get("own_criterion")
    alone = "" if own is None else f", its own criterion alone {own['p_pass']:.4f}"  # a parent: children apart
    axes.set_title(f"{row['id']}: P(PASS) = {row['p_pass']:.4f}{alone}", fontsize=8)
    figure.tight_layout()
    buffer = io.BytesIO()
    figure.savefig(buffer, format="png", metadata={"Software": None})
    return buffer.getvalue()


_STYLE = """
body{font-family:system-ui,sans-serif;margin:2em;color:#222}
table{border-collapse:collapse;font-size:0.9em;margin-bottom:1.5em}
th,td{border:1px solid #ccc;padding:4px 6px;text-align:left;vertical-align:top}
th{background:#f0f0f0} .num{text-align:right;font-variant-numeric:tabular-nums}
.tag{color:#fff;font-weight:bold;border-radius:3px;padding:1px 5px;white-space:nowrap}
figure{display:inline-block;margin:4px}
"""


def _tag(text: str | None, colours: dict[str, str]) -> str:
    if text is None:
        return "—"
    return f'<span class="tag" style="background:{colours.get(text, "#757575")}">{escape(text)}</span>'


def describe_driver(sensitivity: dict[str, Any]) -> str:
    """A requirement's sensitivity (its ``sensitivity`` data) in words: the driver with its index and
    test, or why there is none (the output does not vary; the strongest input fails the rule)."""
    strongest = sensitivity.get("strongest")
    if strongest is None:
        return f"none ({sensitivity.get('why', 'the output does not vary, or there are fewer than 3 samples')})"
    index = f"{strongest['measure']} {strongest['index']:+.2f}"
    if "low" in strongest:  # Sobol': the total index's 95 % interval
        test, failed = f"95 % interval from {strongest['low']:+.2f}", "its 95 % interval reaches 0"
    else:
        test = f"p {strongest['p']:.3g}"
        failed = f"{test} >= {sensitivity['level']:g}"
    if sensitivity["driver"] is None:
        return f"none (strongest {strongest['input']}, {index}, {failed})"
    return f"{strongest['input']} ({index}, {test})"


#: the column heads of the sensitivity table, for the keys whose name alone would not say it
_INDEX_HEADS = {"S1": "S1 (first order)", "ST": "ST (total)", "S1_conf": "S1 ± (95 %)", "ST_conf": "ST ± (95 %)",
                "rho": "Spearman rho"}


def _measured_on(sensitivity: dict[str, Any]) -> str:
    """What the sensitivity is computed on, in words."""
    return {"margin": "the margin", "pass": "the pass indicator"}.get(sensitivity["on"], sensitivity["on"])


def _num(value: Any) -> str:  # noqa: ANN401
    return f'<td class="num">{escape(format_number(value))}</td>'


def _requirement_row(r: dict[str, Any]) -> str:
    value = r["value_quantiles"] or {}
    margin = r["margin_quantiles"] or {}
    lo, hi = r["interval"]
    sensitivity = r["sensitivity"]
    drives = escape(describe_driver(sensitivity)) + ("" if sensitivity.get("strongest") is None
                                                      else f", on {escape(_measured_on(sensitivity))}")
    return (f'<tr><td><a href="#{escape(r["id"])}">{escape(r["id"])}</a></td><td>{escape(r["name"])}</td>'
            f'<td>{escape(r["level"])}</td>'
            f'<td>{_tag(r["nominal"]["status"], COLOURS)}</td>{_num(r["p_pass"])}'
            f'<td class="num">[{format_number(lo)}, {format_number(hi)}]</td>{_num(r["target"])}'
            f'<td>{_tag(r["target_status"], TARGET_COLOURS)}</td>'
            f'<td>{escape(criterion_label(r))}</td>{_num(value.get("p05"))}{_num(value.get("p50"))}'
            f'{_num(value.get("p95"))}{_num(margin.get("p05"))}{_num(margin.get("p50"))}{_num(margin.get("p95"))}'
            f'<td>{escape(r["unit"])}</td>'
            f'<td class="num">{r["errors"]}</td><td>{drives}</td></tr>')


def _inputs_table(data: dict[str, Any]) -> list[str]:
    out = ["<h2>Inputs</h2>", "<table><tr><th>value</th><th>distribution</th><th>nominal</th><th>mean</th>"
           "<th>std</th><th>unit</th><th>source</th></tr>"]
    for i in data["inputs"]:
        shape = ", ".join(f"{k} {format_number(v)}" for k, v in i["parameters"].items())
        out.append(f"<tr><td>{escape(i['path'])}</td><td>{escape(i['distribution'])} ({escape(shape)})</td>"
                   f"{_num(i['nominal'])}{_num(i['mean'])}{_num(i['std'])}<td>{escape(i['unit'])}</td>"
                   f"<td>{escape(i['source'])}</td></tr>")
    out.append("</table>")
    if data["correlations"]:
        out.append("<h3>Correlations (Gaussian copula)</h3><table><tr><th>inputs</th><th>rho</th><th>source</th></tr>")
        out += [f"<tr><td>{escape(' / '.join(c['inputs']))}</td>{_num(c['rho'])}<td>{escape(c['source'])}</td></tr>"
                for c in data["correlations"]]
        out.append("</table>")
    if data["held"]:
        out.append(f"<p>Held at their nominal outputs in every sample: {escape(', '.join(data['held']))}.</p>")
    return out


def _details(r: dict[str, Any], *, linked: bool) -> str:
    """A requirement's section: its text, histogram, sensitivity and problems; ``linked`` when the
    nominal verification's traceability.html lies beside (its row there is linked)."""
    nominal = (f' <a href="traceability.html#{escape(r["id"])}">Its nominal verdict and evidence.</a>' if linked
               else "")
    parts = [f'<h3 id="{escape(r["id"])}">{escape(r["id"])}</h3><p>{escape(r["text"])}{nominal}</p>']
    infinite = [f"{n} at {sign}inf" for sign, n in (("-", r["infinite_values"]["negative"]),
                                                    ("+", r["infinite_values"]["positive"])) if n]
    if infinite:
        parts.append(f"<p>Samples whose value is infinite (not reached within the run): {', '.join(infinite)}. "
                     "The quantiles count them; the histogram shows the finite values only.</p>")
    if r["histogram"] is not None:
        parts.append(f'<figure><img src="{escape(histogram_path(r["id"]))}" alt="histogram of {escape(r["id"])}">'
                     "</figure>")
    indices = r["sensitivity"]["indices"]
    if indices:
        keys = [k for k in indices[0] if k != "input"]
        head = "".join(f"<th>{escape(_INDEX_HEADS.get(k, k))}</th>" for k in keys)
        body = "".join(f"<tr><td>{escape(i['input'])}</td>{''.join(_num(i[k]) for k in keys)}</tr>" for i in indices)
        on = escape(_measured_on(r["sensitivity"]))
        parts.append(f"<table><tr><th>input (on {on})</th>{head}</tr>{body}</table>")
    if r["own_criterion"]:
        own = r["own_criterion"]
        parts.append(f"<p>Its own criterion, children apart: P = {format_number(own['p_pass'])} "
                     f"[{format_number(own['interval'][0])}, {format_number(own['interval'][1])}].</p>")
    if r["message"]:
        parts.append(f"<p>first problem, sample {r['message']['sample']}: {escape(r['message']['text'])}</p>")
    return "".join(parts)


def _errors(summary: dict[str, Any]) -> str:
    """A sentence on the samples with an ERROR verdict (empty when there are none)."""
    first = summary["first_error"]
    if not summary["samples_with_errors"] or first is None:
        return ""
    count = summary["samples_with_errors"]
    return (f" {count} sample{'s have' if count != 1 else ' has'} an ERROR verdict (never a PASS); the first, sample "
            f"{first['sample']} ({escape(first['requirement'])}): {escape(first['text'])}")


def _fallbacks(data: dict[str, Any]) -> list[str]:
    """A note for each node whose batch function failed (its samples ran one by one)."""
    if not data["batch_fallbacks"]:
        return []
    items = "".join(f"<li>{escape(f['node'])}: first in the batch of sample {f['sample']}: {escape(f['reason'])}</li>"
                    for f in data["batch_fallbacks"])
    note = ("<p>These nodes' batch functions failed as a whole; their samples ran one by one (the same "
            "verdicts, without the batching's saving):</p>")
    return ["<h2>Batch functions that failed</h2>", note, f"<ul>{items}</ul>"]


def render_html(data: dict[str, Any], *, verification: bool = False) -> str:
    """The robustness page: plan, P(PASS) table, inputs, and per requirement its histogram and
    indices; with ``verification``, a link to the nominal design's report set beside it."""
    plan, s = data["plan"], data["summary"]
    method = ("Sobol' indices (SALib; S1 Saltelli 2010, ST Jansen 1999)" if data["sensitivity"] == "sobol"
              else "Spearman rank correlation")
    body = [
        f"<h1>Robustness: {escape(data['project'])} ({escape(data['variant'])})</h1>",
        f"<p>Study {escape(data['study'])} ({escape(data['study_file'])}): {escape(data['doc'])}</p>",
        f"<p>Plan {escape(plan['method'])}, {plan['evaluations']} evaluations ({plan['independent']} independent), "
        f"seed {plan['seed']}. Driver: {escape(method)}. Targets: {s['targets']} ({s['met']} met, {s['missed']} "
        f"missed, {s['unproven']} unproven: the 95 % Wilson lower bound must reach the target)."
        f"{_errors(s)}</p>",
        *(["<p>The variant's nominal design, verified: <a href=\"traceability.html\">traceability.html</a> "
           f'and <a href="{report_set.SITE_FOLDER}/index.html">the site</a>.</p>'] if verification else []),
        "<h2>P(PASS)</h2>",
        "<table><tr><th>id</th><th>name</th><th>level</th><th>nominal</th><th>P(PASS)</th><th>95 % interval</th>"
        "<th>target</th><th>target status</th><th>criterion</th><th>value p05</th><th>p50</th><th>p95</th>"
        "<th>margin p05</th><th>p50</th><th>p95</th><th>unit</th><th>errors</th><th>driver</th></tr>",
        *(_requirement_row(r) for r in data["requirements"]), "</table>",
        *_inputs_table(data), *_fallbacks(data),
        "<h2>Requirements</h2>", *(_details(r, linked=verification) for r in data["requirements"]),
    ]
    title = f"Robustness: {data['project']} ({data['variant']})"
    return (f"<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\"><title>{escape(title)}</title>"
            f"<style>{_STYLE}</style></head><body>\n" + "\n".join(body) + "\n</body></html>\n")


def write_report(data: dict[str, Any], out: Path, nominal: VerificationRun | None = None) -> list[Path]:
    """Write robustness.json, .csv, .html and the histograms into ``out`` (replaced whole, when it
    is new, empty or an earlier study's reports), and with the ``nominal`` verification (the
    variant's nominal design) its report set too; the files written, relative to ``out``."""
    written: list[Path] = []
    with atomic_folder(out, REPORT_FOLDER) as staging:
        if nominal is not None:
            report_set.write_into(nominal, staging, study=True)
            written += sorted(p.relative_to(staging) for p in staging.rglob("*") if p.is_file())
        for name, text in ((MAIN_FILE, render_json(data)), ("robustness.csv", render_csv(data)),
                           (STUDY_PAGE, render_html(data, verification=nominal is not None))):
            write_text(staging / name, text)
            written.append(Path(name))
        for r in data["requirements"]:
            if r["histogram"] is not None:
                write_bytes(staging / histogram_path(r["id"]), render_histogram(r))
                written.append(Path(histogram_path(r["id"])))
    return written


__all__ = ["CSV_COLUMNS", "MAIN_FILE", "REPORT_FOLDER", "STUDY_FILES", "describe_driver", "histogram_bars",
           "histogram_path", "render_csv", "render_html", "render_histogram", "render_json", "write_report"]
