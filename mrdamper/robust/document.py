"""Robustness study documents (``robustness/*.yaml``): distributions over model values.

A study names model values by path and gives each a distribution with units and a source; the
plan says how to sample; targets are optional probabilities per requirement::

    study: default
    plan: {method: latin-hypercube, samples: 512, seed: 13, batch: 8}
    inputs:
      MRDamper.Geometry.Gap.thickness:
        distribution: normal          # normal | uniform | lognormal | truncated-normal | coil-heating
        tolerance: 13.7 um            # +/- band read as 3 sigma (or sigma, relative_sigma, relative_tolerance)
        source: ISO 286-2, bore H8 and piston f7
    correlations:
      - {inputs: [MRDamper.Geometry.Piston.radius, MRDamper.Geometry.Gap.thickness], rho: -0.55, source: ...}
    targets: {REQ-DMP-002: 0.99}

Every distribution is centred on the variant's value (``mean:`` moves it). Spreads are
quantities in the value's dimension (``sigma``, ``tolerance``, ``half_width``, ``low``,
``high``) or fractions of the centre (``relative_sigma``, ``relative_tolerance``,
``relative_half_width``, written ``6 %``); a bare number is accepted only for a dimensionless
value. A value the model computes (a calibrated constant) may be sampled: the study cuts it from
its producer and samples around the computed value. ``hold:`` lists usages whose outputs keep
their nominal values in every sample: decisions made once at design time, such as the PID gains
tuned on the nominal car (:mod:`mrdamper.robust.adapt`). Every problem is reported with its file
and line, all at once.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import Annotated, Literal

import numpy as np
from pydantic import Field, PlainValidator

from mrdamper.errors import (
    LoadError,
    MrdamperError,
    ParameterError,
    UnitError,
    raise_all,
)
from mrdamper.robust import distributions as dist
from mrdamper.robust.sampling import PLANS, correlation_factor, sobol_base
from mrdamper.sysml.names import did_you_mean
from mrdamper.sysml.elements import Requirement, Strict, ValueProperty
from mrdamper.sysml.graph import SystemModel
from mrdamper.sysml.units import convert, difference_unit, has_offset, is_finite_number, parse_quantity
from mrdamper.verify.documents import load_document
from mrdamper.verify.yamlio import LineIndex

STUDY_FOLDER = "robustness"
DEFAULT_STUDY = "default.yaml"


def _raw(value: object) -> str | float:
    """A number or a quantity as YAML writes it: a string, or an int or float (not a bool)."""
    if isinstance(value, str) or (isinstance(value, (int, float)) and not isinstance(value, bool)):
        return value  # type: ignore[return-value]
    raise ValueError(f"must be a number or a quantity such as '7.5 um', got {value!r}")


#: One number of an input as written: checked here, converted by :func:`load_study` (one error a key).
Raw = Annotated[str | float, PlainValidator(_raw)]
ABSOLUTE = ("mean", "sigma", "tolerance", "low", "high", "half_width")
RELATIVE = ("relative_sigma", "relative_tolerance", "relative_half_width")
SPREADS = ("sigma", "tolerance", "relative_sigma", "relative_tolerance")
#: Keys whose numbers are differences of the value, not values: no offset unit (degC) for them.
DIFFERENCES = ("sigma", "tolerance", "half_width")
#: The keys each distribution takes besides ``distribution`` and ``source`` (``mean`` is optional).
KEYS = {
    "normal": ("mean", *SPREADS),
    "lognormal": ("mean", *SPREADS),
    "truncated-normal": ("mean", *SPREADS, "low", "high", "within"),
    "uniform": ("mean", "low", "high", "half_width", "relative_half_width"),
    "coil-heating": ("mean", "temperature_rise", "coefficient"),
}
#: Ways to give the shape: exactly one of these groups, complete (ParameterError otherwise).
SHAPES = {
    "normal": (("sigma",), ("tolerance",), ("relative_sigma",), ("relative_tolerance",)),
    "lognormal": (("sigma",), ("tolerance",), ("relative_sigma",), ("relative_tolerance",)),
    "uniform": (("low", "high"), ("half_width",), ("relative_half_width",)),
    "coil-heating": (("temperature_rise", "coefficient"),),
}
TOLERANCE_SIGMAS = 3.0  # a +/- tolerance band is read as +/- 3 sigma


class InputSpec(Strict):
    """One sampled input as written in the YAML: a distribution kind, a source and its numbers
    (quantity strings or numbers, checked and converted by :func:`load_study`)."""
    distribution: Literal["normal", "uniform", "lognormal", "truncated-normal", "coil-heating"]
    source: str = Field(min_length=1)
    mean: Raw | None = None
    sigma: Raw | None = None
    tolerance: Raw | None = None
    relative_sigma: Raw | None = None
    relative_tolerance: Raw | None = None
    low: Raw | None = None
    high: Raw | None = None
    half_width: Raw | None = None
    relative_half_width: Raw | None = None
    within: Annotated[float, Field(strict=True)] | None = Field(default=None, gt=0, allow_inf_nan=False)
    temperature_rise: list[Raw] | None = Field(default=None, min_length=2, max_length=2)
    coefficient: Raw | None = None


#: A number as YAML writes one: '8' (a string) and true (a bool) are refused, an integer is a float.
Count = Annotated[int, Field(strict=True)]
Number = Annotated[float, Field(strict=True)]


class PlanSpec(Strict):
    """The ``plan:`` section as written: sampling method, sample count, seed, samples per task."""
    method: Literal["monte-carlo", "latin-hypercube", "sobol"] = "latin-hypercube"
    samples: Count = Field(gt=0)
    seed: Count = Field(ge=0)
    batch: Count = Field(default=8, gt=0)


class CorrelationSpec(Strict):
    """One ``correlations:`` entry as written: two input paths, the correlation rho in [-1, 1]
    of their Gaussian copula (dimensionless) and its source."""
    inputs: list[str] = Field(min_length=2, max_length=2)
    rho: Number = Field(ge=-1.0, le=1.0, allow_inf_nan=False)
    source: str = Field(min_length=1)


class StudyDocument(Strict):
    """A whole ``robustness/*.yaml`` document as written, before its paths and units are checked."""
    study: str = Field(pattern=r"^[A-Za-z0-9][A-Za-z0-9_\-]*$")
    doc: str = ""
    plan: PlanSpec
    inputs: dict[str, InputSpec] = Field(min_length=1)
    correlations: list[CorrelationSpec] = Field(default_factory=list)
    hold: list[str] = Field(default_factory=list)
    targets: dict[str, Number] = Field(default_factory=dict)


@dataclass(frozen=True)
class Plan:
    """How to sample: ``method`` of :data:`~mrdamper.robust.sampling.PLANS`, model evaluations
    asked for, seed, samples per Dask task, and the study file's line of the sample count."""

    method: str
    samples: int
    seed: int
    batch: int
    samples_line: int | None = None  # where the study file gives ``samples``


@dataclass(frozen=True)
class StudyInput:
    """One sampled value: its path, unit, distribution kind and the numbers the YAML gives,
    absolute ones in the value's unit, relative ones as fractions, the temperature rise in K and
    the coefficient in 1/K."""

    path: str
    unit: str
    kind: str
    numbers: dict[str, float | tuple[float, float]]
    source: str
    file: str
    line: int | None
    key_lines: dict[str, int | None] = field(default_factory=dict, compare=False)  # where each key is written
    domain: str = "real"  # the model value's declared domain: real, positive or non-negative

    def marginal(self, nominal: float) -> dist.Distribution:
        """The distribution centred on ``mean`` if given, else on ``nominal`` (the variant's
        value in :attr:`unit`); LoadError at the line of the key at fault (else the input's)
        if it is impossible, its numbers in :attr:`unit`, or if it reaches outside the value's
        domain (a negative mass) with a probability above :data:`OUTSIDE_DOMAIN`."""
        try:
            law = _marginal(self, nominal)
            _check_domain(law, self.domain, "low" if "low" in self.numbers else "sigma")
            return law
        except ParameterError as err:
            raise self._located(err) from None

    def early_problem(self) -> LoadError | None:
        """An impossibility of the numbers that does not depend on the centre (a band whose low is
        not below its high; with ``mean`` given, any), found before the nominal evaluation."""
        n = self.numbers
        try:
            if "mean" in n or (self.kind == "uniform" and "low" in n):
                _marginal(self, math.nan)  # the nominal centre is not used
            elif "low" in n and "high" in n:  # a truncated normal's band: low < high (a centre inside it)
                low, high = float(n["low"]), float(n["high"])  # type: ignore[arg-type]
                dist.TruncatedNormal(0.5 * (low + high), 1.0, low, high)
        except ParameterError as err:
            return self._located(err)
        return None

    def _located(self, err: ParameterError) -> LoadError:
        """A distribution's ParameterError as a LoadError at the line of the key at fault."""
        centred = err.element in ("mean", "sigma", "low", "high")  # numbers in the value's unit
        unit = f" (in {self.unit})" if centred and self.unit.strip() not in ("", "1") else ""
        return LoadError(f"{self.path}: {err.element}: {err.message}{unit}", file=self.file,
                         line=self._line_of(err.element))

    def _line_of(self, element: str | None) -> int | None:
        """The line of the key a distribution's parameter ``element`` comes from."""
        written = {"sigma": SPREADS, "low": ("low", "within"), "high": ("high", "within")}.get(element or "",
                                                                                          (element,))
        return next((self.key_lines[k] for k in written if self.key_lines.get(k) is not None), self.line)


@dataclass(frozen=True)
class Study:
    """A loaded, checked robustness study."""

    name: str
    doc: str
    file: str
    plan: Plan
    inputs: list[StudyInput]
    correlation: np.ndarray  # (d, d), inputs in document order
    correlations: list[dict[str, object]] = field(default_factory=list)  # as written, for reports
    targets: dict[str, float] = field(default_factory=dict)
    held: tuple[str, ...] = ()  # usages at their nominal outputs in every sample

    @property
    def paths(self) -> tuple[str, ...]:
        """The model value paths of the sampled inputs, in document order."""
        return tuple(i.path for i in self.inputs)

    def marginals(self, nominal_inputs: dict[str, float]) -> list[dist.Distribution]:
        """Every input's distribution, centred on its nominal value (in its unit) unless it states
        its mean; every impossible one reported at once, each at its line."""
        found: list[dist.Distribution] = []
        problems: list[MrdamperError] = []
        for spec in self.inputs:
            try:
                found.append(spec.marginal(nominal_inputs[spec.path]))
            except LoadError as err:
                problems.append(err)
        raise_all(problems)
        return found

    def with_plan(self, *, samples: int | None = None, seed: int | None = None, method: str | None = None) -> Study:
        """The study with the command line's sample count, seed or sampling method."""
        plan = replace(self.plan, samples=self.plan.samples if samples is None else samples,
                       seed=self.plan.seed if seed is None else seed,
                       method=self.plan.method if method is None else method)
        if plan.samples <= 0:
            raise LoadError(f"--samples must be positive, got {plan.samples}")
        if plan.seed < 0:
            raise LoadError(f"--seed must be non-negative, got {plan.seed}")
        if plan.method not in PLANS:
            raise LoadError(f"unknown sampling method {plan.method!r}; choose one of {', '.join(PLANS)}")
        if plan.method == "sobol":  # a Sobol' design too small for its inputs: here, where the numbers came from
            given = [f"--samples {samples}"] * (samples is not None) + ["--plan sobol"] * (method is not None)
            try:
                sobol_base(plan.samples, len(self.inputs))
            except ParameterError as err:
                if given:
                    raise LoadError(f"{' with '.join(given)}: {err.message}") from None
                raise LoadError(f"plan.samples: {err.message}", file=self.file, line=self.plan.samples_line) from None
        return replace(self, plan=plan)


def study_path(root: Path) -> Path:
    """The default study of a project: ``robustness/default.yaml``."""
    return root / STUDY_FOLDER / DEFAULT_STUDY


def load_study(path: Path, model: SystemModel) -> Study:
    """Load and check a study against the model; every problem at once, each with file:line."""
    if not path.is_file():
        given = path.name != DEFAULT_STUDY or path.parent.name != STUDY_FOLDER  # --study named it
        raise LoadError(("is a folder, not a study file" if path.is_dir() else "no such study file") if given else
                        "no robustness study here (write robustness/default.yaml or pass --study)", file=path)
    doc, lines = load_document(path, StudyDocument)
    problems: list[MrdamperError] = []
    inputs = []
    for name, spec in doc.inputs.items():
        try:
            inputs.append(_input(name, spec, model, path, lines))
        except MrdamperError as err:
            problems.append(err)
            continue
        early = inputs[-1].early_problem()
        if early is not None:
            problems.append(early)
    known = [i.path for i in inputs]
    matrix = _correlation(doc, known, path, lines, problems) if len(inputs) == len(doc.inputs) else np.eye(0)
    _check_targets(doc, model, path, lines, problems)
    _check_held(doc, model, known, path, lines, problems)
    raise_all(problems)
    plan = Plan(doc.plan.method, doc.plan.samples, doc.plan.seed, doc.plan.batch, lines.line_of(("plan", "samples")))
    written = [{"inputs": list(c.inputs), "rho": c.rho, "source": c.source} for c in doc.correlations]
    return Study(doc.study, doc.doc, str(path), plan, inputs, matrix, written, dict(doc.targets),
                 tuple(sorted(doc.hold)))


def _input(path: str, spec: InputSpec, model: SystemModel, file: Path, lines: LineIndex) -> StudyInput:
    line = lines.line_of(("inputs", path))
    values = set(model.ids("value"))
    if path not in values:
        raise LoadError(f"inputs: no model value {path!r}{did_you_mean(path, sorted(values))}", file=file, line=line)
    prop = model.element(path)
    if not isinstance(prop, ValueProperty) or prop.is_text:
        raise LoadError(f"inputs: {path} is a text value; only numbers can be sampled", file=file, line=line)
    if prop.domain == "count":
        raise LoadError(f"inputs: {path} is a count (a whole number); a continuous distribution cannot sample it",
                        file=file, line=line)
    given = {k for k in KEYS[spec.distribution] if getattr(spec, k) is not None}
    stray = sorted(k for k in InputSpec.model_fields if k not in (*KEYS[spec.distribution], "distribution", "source")
                   and getattr(spec, k) is not None)
    if stray:
        raise LoadError(f"inputs: {path}: a {spec.distribution} distribution does not take {', '.join(stray)} "
                        f"(it takes {', '.join(KEYS[spec.distribution])})", file=file, line=lines.line_of(
                            ("inputs", path, stray[0])))
    _check_shape(path, spec.distribution, given, file, line)
    numbers: dict[str, float | tuple[float, float]] = {}
    key_lines = {key: lines.line_of(("inputs", path, key)) for key in sorted(given)}
    for key in sorted(given):
        try:
            numbers[key] = _number(key, getattr(spec, key), prop.unit)
        except (UnitError, ParameterError) as err:
            raise LoadError(f"inputs: {path}: {key}: {err.message}", file=file, line=key_lines[key]) from None
    return StudyInput(path, prop.unit, spec.distribution, numbers, spec.source, str(file), line, key_lines,
                      domain=prop.domain)


def _check_shape(path: str, kind: str, given: set[str], file: Path, line: int | None) -> None:
    if kind == "truncated-normal":
        spread = [k for k in SPREADS if k in given]
        bounds = "within" in given or {"low", "high"} <= given
        if len(spread) != 1 or not bounds or ("within" in given and {"low", "high"} & given):
            raise LoadError(f"inputs: {path}: a truncated-normal needs one of {', '.join(SPREADS)} and either "
                            "'within' (sigmas) or both 'low' and 'high'", file=file, line=line)
        return
    shapes = [s for s in SHAPES[kind] if set(s) & given]
    if len(shapes) != 1 or not set(shapes[0]) <= given:
        ways = " or ".join("+".join(s) for s in SHAPES[kind])
        raise LoadError(f"inputs: {path}: a {kind} distribution needs exactly one of: {ways}", file=file, line=line)
    if kind == "uniform" and "mean" in given and "low" in given:
        raise LoadError(f"inputs: {path}: a uniform given by low and high takes no mean", file=file, line=line)


def _number(key: str, raw: Raw | list[Raw], unit: str) -> float | tuple[float, float]:
    """A YAML number of an input in the unit its key asks for (UnitError/ParameterError if not)."""
    if key == "within":
        if not is_finite_number(raw) or not float(raw) > 0.0:  # type: ignore[arg-type]
            raise ParameterError(f"must be a finite, positive number of sigmas, got {raw!r}")
        return float(raw)  # type: ignore[arg-type]
    if key == "temperature_rise":
        low, high = (_quantity(r, "K", key, difference=True) for r in raw)  # type: ignore[union-attr]
        return low, high
    if key == "coefficient":
        value = _quantity(raw, "1/K", key, difference=True)  # type: ignore[arg-type]
    elif key in RELATIVE:
        value = _quantity(raw, "", key, bare=True)  # type: ignore[arg-type]
    else:
        value = _quantity(raw, unit, key, bare=unit.strip() in ("", "1"),  # type: ignore[arg-type]
                          difference=key in DIFFERENCES)
    if key in (*SPREADS, "half_width", "relative_half_width", "coefficient") and not value > 0.0:
        raise ParameterError(f"must be positive, got {raw!r}")
    return value


def _quantity(raw: Raw, unit: str, key: str, *, bare: bool = False, difference: bool = False) -> float:
    """``raw`` in ``unit``; a ``difference`` (a spread, a rise) refuses a unit with an offset
    (degC, degF), which pint would convert as an absolute temperature."""
    if is_finite_number(raw):
        if not bare:
            raise UnitError(f"{raw!r} has no unit; write it with one, e.g. '{raw} {unit or '%'}'")
        return float(raw)
    if isinstance(raw, bool) or not isinstance(raw, str):
        raise UnitError(f"{raw!r} is not a quantity")
    q = parse_quantity(raw)
    written = f"{q.units:~}"
    if difference and has_offset(written):
        raise UnitError(f"{raw!r}: {written} is a temperature scale with an offset, and this is a difference; "
                        "write it in K or delta_degC")
    # by the unit's name: '6 %' is 0.06, not 6; a difference of degC values is in delta_degC
    value = convert(q.magnitude, written, difference_unit(unit) if difference else unit)
    if not math.isfinite(value):
        raise ParameterError(f"must be finite, got {raw!r}")
    return value


def _correlation(doc: StudyDocument, paths: list[str], file: Path, lines: LineIndex,
                 problems: list[MrdamperError]) -> np.ndarray:
    matrix = np.eye(len(paths))
    index = {p: i for i, p in enumerate(paths)}
    seen: set[frozenset[int]] = set()
    for n, corr in enumerate(doc.correlations):
        line = lines.line_of(("correlations", n))
        unknown = [p for p in corr.inputs if p not in index]
        if unknown:
            problems.append(LoadError(f"correlations: {unknown[0]!r} is not one of the study's inputs",
                                      file=file, line=line))
            continue
        i, j = (index[p] for p in corr.inputs)
        if i == j or frozenset((i, j)) in seen:
            problems.append(LoadError("correlations: " + ("an input with itself" if i == j else
                                      f"{corr.inputs[0]} and {corr.inputs[1]} are correlated twice"),
                                      file=file, line=line))
            continue
        seen.add(frozenset((i, j)))
        matrix[i, j] = matrix[j, i] = corr.rho
    try:
        correlation_factor(matrix)
    except ParameterError as err:
        problems.append(LoadError(f"correlations: {err.message}", file=file, line=lines.line_of(("correlations",))))
    return matrix


def _check_targets(doc: StudyDocument, model: SystemModel, file: Path, lines: LineIndex,
                   problems: list[MrdamperError]) -> None:
    ids = sorted(r.id for r in model.elements(Requirement))
    for rid, target in doc.targets.items():
        line = lines.line_of(("targets", rid))
        if rid not in ids:
            problems.append(LoadError(f"targets: no requirement {rid!r}{did_you_mean(rid, ids)}", file=file,
                                      line=line))
        elif not 0.0 < target < 1.0:
            # a Wilson lower bound is below 1 for any count (n / (n + z^2) at n of n): 1 is never shown
            problems.append(LoadError(f"targets: {rid}: a probability in (0, 1), got {target!r} (no number of "
                                      "samples shows P = 1; ask for 0.999 or the like)", file=file, line=line))


def _check_held(doc: StudyDocument, model: SystemModel, sampled: list[str], file: Path, lines: LineIndex,
                problems: list[MrdamperError]) -> None:
    usages = sorted(set(model.ids("usage")) | set(model.ids("analysis")))
    producers = {model.producer(p): p for p in sampled}
    for n, usage in enumerate(doc.hold):
        line = lines.line_of(("hold", n))
        if usage in doc.hold[:n]:
            problems.append(LoadError(f"hold: {usage} is listed twice", file=file, line=line))
        elif usage not in usages:
            problems.append(LoadError(f"hold: no constraint usage or analysis {usage!r}{did_you_mean(usage, usages)}",
                                      file=file, line=line))
        elif usage in producers:
            problems.append(LoadError(f"hold: {usage} computes the sampled input {producers[usage]}", file=file,
                                      line=line))


def _spread(spec: StudyInput, centre: float) -> float:
    n = spec.numbers
    if "sigma" in n:
        return float(n["sigma"])  # type: ignore[arg-type]
    if "tolerance" in n:
        return float(n["tolerance"]) / TOLERANCE_SIGMAS  # type: ignore[arg-type]
    if "relative_sigma" in n:
        return float(n["relative_sigma"]) * abs(centre)  # type: ignore[arg-type]
    return float(n["relative_tolerance"]) * abs(centre) / TOLERANCE_SIGMAS  # type: ignore[arg-type]


#: the probability of a value outside its domain that a study may not give (a normal's 6 sigma)
OUTSIDE_DOMAIN = 1e-9


def _check_domain(law: dist.Distribution, domain: str, element: str) -> None:
    """ParameterError naming ``element`` when ``law`` puts more than :data:`OUTSIDE_DOMAIN` of its
    probability below 0 for a positive or non-negative value: a sample there is no design."""
    if domain not in ("positive", "non-negative"):
        return
    lowest = float(law.ppf(np.array([OUTSIDE_DOMAIN]))[0])
    if lowest < 0.0 or (domain == "positive" and lowest == 0.0):
        raise ParameterError(f"the distribution reaches {lowest:.6g} (its {OUTSIDE_DOMAIN:g} quantile), but the "
                             f"value must be {domain}", element=element)


def _marginal(spec: StudyInput, nominal: float) -> dist.Distribution:
    n = spec.numbers
    centre = float(n.get("mean", nominal))  # type: ignore[arg-type]
    match spec.kind:
        case "normal":
            return dist.Normal(centre, _spread(spec, centre))
        case "lognormal":
            return dist.LogNormal(centre, _spread(spec, centre))
        case "truncated-normal":
            sigma = _spread(spec, centre)
            within = n.get("within")
            low = centre - within * sigma if within else n["low"]  # type: ignore[operator]
            high = centre + within * sigma if within else n["high"]  # type: ignore[operator]
            return dist.TruncatedNormal(centre, sigma, float(low), float(high))  # type: ignore[arg-type]
        case "uniform":
            if "low" in n:
                band = dist.Uniform(float(n["low"]), float(n["high"]))  # type: ignore[arg-type]
                if not math.isnan(centre) and not band.low <= centre <= band.high:  # NaN: the centre not known yet
                    raise ParameterError(f"the band [{band.low:.6g}, {band.high:.6g}] must contain the centre "
                                         f"{centre:.6g}", element="low")
                return band
            half = float(n["half_width"]) if "half_width" in n else (
                float(n["relative_half_width"]) * abs(centre))  # type: ignore[arg-type]
            return dist.Uniform(centre - half, centre + half)
        case _:
            low, high = n["temperature_rise"]  # type: ignore[misc]
            return dist.CoilHeating(centre, float(n["coefficient"]), float(low), float(high))  # type: ignore[arg-type]


__all__ = ["DEFAULT_STUDY", "PLANS", "STUDY_FOLDER", "Plan", "Study", "StudyInput", "load_study", "study_path"]
