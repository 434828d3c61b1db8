"""The plain data of a robustness study (the ``--json`` contract and what every report renders).

Per requirement: nominal verdict, the number of samples that PASS, FAIL, ERROR or are
NOT-VERIFIED, P(PASS) with its 95 % Wilson interval (for a requirement with derived children
also the probability that its own criterion holds, children apart), the quantiles and a histogram of value and
margin (criterion units), the probability target and whether it is met (the Wilson lower bound
reaches it) with the fewest samples that could show it (all of them passing), and the input that
drives the requirement most. The statistics use the independent
samples (every sample, or the A and B rows of a Sobol' design); the Sobol' indices use every row.
The sensitivity is computed on the margin when it tells PASS from the rest (the requirement's
own criterion holds in exactly the evaluations that pass: not so for a parent whose derived
requirement fails under it) and every evaluation has one (finite on a Sobol' plan), otherwise on
the pass indicator (1 PASS, 0 otherwise), and the data say which. The input of the largest index is
``strongest``; it is the ``driver`` only when its ``rule`` holds: on rank correlations, the
permutation test of the largest |rho| over the inputs gives p below :data:`SIGNIFICANCE`; on
Sobol' indices, the largest total index's 95 % bootstrap interval lies above 0 (a check of that
one index: its selection among the inputs is not accounted for). Otherwise the driver is None, as
when the output does not vary (with a handful of samples the rank test rarely names one; a
Sobol' interval from a few rows means little). ``batch_fallbacks`` names
each node whose batch function failed as a whole on some batch, its first sample and why (those
samples ran one by one: the same verdicts, without the batching's saving). The summary counts the samples
with an ERROR verdict and gives the earliest ERROR message of any requirement (the root cause's,
not a parent's; a NOT-VERIFIED message is no error).
"""

from __future__ import annotations

import math
from pathlib import Path
from typing import Any

import numpy as np

from mrdamper.robust import estimators
from mrdamper.robust.batch import STATUS_CODES
from mrdamper.robust.study import StudyResult
from mrdamper.sysml import criteria
from mrdamper.sysml.elements import Requirement
from mrdamper.verify.verdicts import Status, Verdict

MET, MISSED, UNPROVEN = "met", "missed", "unproven"
#: The level at which the strongest input becomes the driver (the rank test's p must be below it).
SIGNIFICANCE = 0.05
_RANK_RULE = f"permutation test of the largest |rho| over the inputs: p < {SIGNIFICANCE:g}"
_SOBOL_RULE = "the largest total index's 95 % bootstrap interval lies above 0"
_PASS, _FAIL, _ERROR, _NOT_VERIFIED = (STATUS_CODES.index(s) for s in
                                       (Status.PASS, Status.FAIL, Status.ERROR, Status.NOT_VERIFIED))


def _clean(value: float | None) -> float | None:
    return None if value is None or not math.isfinite(value) else float(value)


def target_status(target: float | None, p_pass: float, lower: float) -> str | None:
    """``met`` when the Wilson lower bound reaches the target, ``missed`` when the estimate is
    below it, ``unproven`` when the estimate reaches it but its interval does not (more samples)."""
    if target is None:
        return None
    if lower >= target:
        return MET
    return MISSED if p_pass < target else UNPROVEN


def _margin_tells_pass(result: StudyResult, column: int, requirement: Requirement) -> bool:
    """Whether the requirement's own criterion holds in exactly the evaluations that PASS (each
    with a value): then its margin ranks the samples as its verdict does. A parent's margin is its
    own criterion's, which says nothing of a derived requirement failing under it."""
    values = result.values[:, column]
    if requirement.criterion is None or np.any(np.isnan(values)):
        return False
    met = np.array([criteria.meets(requirement.criterion, float(v)) for v in values], dtype=bool)
    return bool(np.array_equal(met, result.statuses[:, column] == _PASS))


def _sensitivity(result: StudyResult, column: int, margin_tells_pass: bool) -> dict[str, Any]:
    """The driver of one requirement and every input's index (module docstring). The margin is the
    output when it tells PASS from the rest and every evaluation has one (finite on a Sobol' plan,
    whose variances need it; a rank correlation puts +/-inf at its end), else the pass indicator."""
    rows = result.design.independent
    margin = result.margins[:, column]
    usable = np.isfinite(margin) if result.design.method == "sobol" else ~np.isnan(margin)
    use_margin = margin_tells_pass and bool(np.all(usable))
    output = margin if use_margin else (result.statuses[:, column] == _PASS).astype(float)
    on = "margin" if use_margin else "pass"
    paths = result.study.paths
    seed = result.study.plan.seed
    if result.design.method == "sobol":
        if not estimators.varies(output):
            return {"on": on, "method": "sobol", "rule": _SOBOL_RULE, "level": None, "driver": None,
                    "strongest": None, "indices": [], "why": _constant(output, on)}
        found = estimators.sobol_indices(output, len(paths), seed)
        indices = [{"input": p, "S1": found["S1"][i], "S1_conf": found["S1_conf"][i], "ST": found["ST"][i],
                    "ST_conf": found["ST_conf"][i]} for i, p in enumerate(paths)]
        best = max(range(len(paths)), key=lambda i: _finite_or(found["ST"][i], -math.inf))
        low = found["ST"][best] - found["ST_conf"][best]
        strongest = {"input": paths[best], "measure": "ST", "index": found["ST"][best], "low": low}
        return {"on": on, "method": "sobol", "rule": _SOBOL_RULE, "level": None,
                "driver": strongest if low > 0.0 else None, "strongest": strongest, "indices": indices}
    chosen = output[rows]
    if chosen.size < 3 or not estimators.varies(chosen):
        why = "fewer than 3 samples" if chosen.size < 3 else _constant(chosen, on)
        return {"on": on, "method": "spearman", "rule": _RANK_RULE, "level": SIGNIFICANCE, "driver": None,
                "strongest": None, "indices": [], "why": why}
    rho = estimators.rank_correlations(result.inputs[rows], chosen)
    indices = [{"input": p, "rho": rho[i]} for i, p in enumerate(paths)]
    best = max(range(len(paths)), key=lambda i: _finite_or(abs(rho[i]), -math.inf))
    p_value = estimators.strongest_rank_correlation_p(result.inputs[rows], chosen, seed)
    strongest = {"input": paths[best], "measure": "rho", "index": rho[best], "p": p_value}
    return {"on": on, "method": "spearman", "rule": _RANK_RULE, "level": SIGNIFICANCE,
            "driver": strongest if p_value < SIGNIFICANCE else None, "strongest": strongest, "indices": indices}


def _constant(output: np.ndarray, on: str) -> str:
    """Why an output that takes one value has no driver, in words (``on``: margin or pass)."""
    value = float(output.flat[0])
    if on == "pass":
        return "every sample passes" if value == 1.0 else "no sample passes"
    if math.isinf(value):
        return f"the margin is {value:+} in every sample"
    return "the margin is the same in every sample"


def _finite_or(value: float, fallback: float) -> float:
    return value if math.isfinite(value) else fallback


def _requirement(result: StudyResult, column: int, verdict: Verdict, requirement: Requirement) -> dict[str, Any]:
    rows = result.design.independent
    status = result.statuses[rows, column]
    n, passes = int(rows.size), int(np.sum(status == _PASS))
    lower, upper = estimators.wilson_interval(passes, n)
    p_pass = passes / n
    target = result.study.targets.get(verdict.id)
    values, margins = result.values[rows, column], result.margins[rows, column]
    message = result.messages.get(verdict.id)
    own = None  # a parent's own criterion, apart from its children (the samples with a value)
    if requirement.criterion is not None and verdict.children:
        met = int(sum(criteria.meets(requirement.criterion, float(v)) for v in values[~np.isnan(values)]))
        own = {"passes": met, "p_pass": met / n, "interval": list(estimators.wilson_interval(met, n))}
    return {
        "id": verdict.id, "name": verdict.name, "text": verdict.text, "level": verdict.level,
        "criterion": verdict.criterion,
        "unit": verdict.unit, "children": verdict.children,
        "thresholds": criteria.thresholds(requirement.criterion) if requirement.criterion else [],
        "nominal": {"status": str(verdict.status), "value": _clean(verdict.value), "margin": _clean(verdict.margin)},
        "samples": n, "passes": passes, "fails": int(np.sum(status == _FAIL)),
        "errors": int(np.sum(status == _ERROR)), "not_verified": int(np.sum(status == _NOT_VERIFIED)),
        "p_pass": p_pass, "interval": [lower, upper], "own_criterion": own,
        "target": target, "target_status": target_status(target, p_pass, lower),
        "samples_needed": None if target is None else estimators.samples_to_show(target),
        "value_quantiles": estimators.quantiles(values), "margin_quantiles": estimators.quantiles(margins),
        "infinite_values": {"negative": int(np.sum(values == -np.inf)), "positive": int(np.sum(values == np.inf))},
        "histogram": estimators.histogram(values),
        "sensitivity": _sensitivity(result, column, _margin_tells_pass(result, column, requirement)),
        "message": None if message is None else {"sample": message[0], "text": message[1]},
    }


def _inputs(result: StudyResult) -> list[dict[str, Any]]:
    rows = result.design.independent
    found = []
    for i, (spec, marginal) in enumerate(zip(result.study.inputs, result.marginals, strict=True)):
        drawn = result.inputs[rows, i]
        found.append({
            "path": spec.path, "unit": spec.unit, "distribution": spec.kind,
            "parameters": marginal.parameters(), "nominal": result.nominal_inputs[spec.path],
            "mean": marginal.mean(), "std": marginal.std(),
            "sample": {"mean": float(np.mean(drawn)), "std": float(np.std(drawn, ddof=1)) if drawn.size > 1 else 0.0,
                       **(estimators.quantiles(drawn) or {})},
            "source": spec.source,
        })
    return found


def _relative(file: str, root: Path) -> str:
    path = Path(file).resolve()
    return str(path.relative_to(root)) if path.is_relative_to(root) else str(path)


def _first_error(result: StudyResult) -> dict[str, Any] | None:
    """The earliest ERROR message of any requirement in any evaluation (on a Sobol' plan an AB row
    too, which a row's ``errors`` does not count), and whose: a requirement judged on its own value
    before one whose message only names its derived requirements. A NOT-VERIFIED message is no
    error, however early."""
    parents = {v.id for v in result.nominal.verdicts if v.children}
    found = [(sample, rid in parents, rid, text) for rid, (sample, text) in result.errors.items()]
    if not found:
        return None
    sample, _, rid, text = min(found)
    return {"sample": sample, "requirement": rid, "text": text}


def build(result: StudyResult) -> dict[str, Any]:
    """The study's plain data: plan, inputs, correlations, one row per requirement, summary."""
    project = result.nominal.project
    requirements = {r.id: r for r in project.requirements}
    rows = [_requirement(result, j, v, requirements[v.id]) for j, v in enumerate(result.nominal.verdicts)]
    plan = result.study.plan
    targeted = [r for r in rows if r["target"] is not None]
    return {
        "project": project.name, "variant": project.variant, "study": result.study.name,
        "study_file": _relative(result.study.file, project.root), "doc": result.study.doc,
        "plan": {"method": plan.method, "samples_asked": plan.samples, "evaluations": int(result.inputs.shape[0]),
                 "independent": int(result.design.independent.size), "sobol_base": result.design.base,
                 "seed": plan.seed, "batch": plan.batch},
        "sensitivity": "sobol" if plan.method == "sobol" else "spearman",
        "inputs": _inputs(result), "correlations": result.study.correlations, "held": list(result.study.held),
        "requirements": rows,
        "batch_fallbacks": [{"node": node, "sample": index, "reason": reason}
                            for node, (index, reason) in sorted(result.fallbacks.items())],
        "summary": {"requirements": len(rows), "targets": len(targeted),
                    "samples_with_errors": int(np.sum(np.any(result.statuses == _ERROR, axis=1))),
                    "first_error": _first_error(result),
                    "met": sum(r["target_status"] == MET for r in targeted),
                    "missed": sum(r["target_status"] == MISSED for r in targeted),
                    "unproven": sum(r["target_status"] == UNPROVEN for r in targeted)},
    }


def failed_targets(data: dict[str, Any]) -> list[dict[str, Any]]:
    """The requirements whose probability target is not met (missed or unproven)."""
    return [r for r in data["requirements"] if r["target_status"] in (MISSED, UNPROVEN)]


__all__ = ["MET", "MISSED", "SIGNIFICANCE", "UNPROVEN", "build", "failed_targets", "target_status"]
