"""Loading a project: ``model/`` (Python), ``variants/``, ``requirements/`` and ``analyses/`` (YAML).

The model package must define ``build() -> list[Element]`` and may define ``NAME`` and
``GENERATORS`` (see :mod:`mrdamper.verify.variants`). Loading collects every problem in one
pass and reports them together, root causes first, each with the file and line of the field
that is wrong (or the element id) and a "did you mean" for unknown ids.
"""

from __future__ import annotations

import hashlib
import importlib.util
import sys
from collections.abc import Mapping
from dataclasses import dataclass, field
from pathlib import Path
from types import ModuleType

import mrdamper
from mrdamper.errors import LoadError, MrdamperError, raise_all
from mrdamper.sysml.elements import AnalysisCase, Element, Requirement
from mrdamper.sysml.assembly import assemble
from mrdamper.sysml.disk_cache import shipped_project
from mrdamper.sysml.graph import SystemModel
from mrdamper.sysml.rules import RULES, Finding, order_by_cause, validate
from mrdamper.verify.documents import Located, load_analyses, load_requirements
from mrdamper.verify.variants import BASE_VARIANT, apply, default_variant, load_variants, resolve, thresholds


@dataclass
class Project:
    """A loaded, validated project."""

    root: Path
    name: str
    variant: str
    model: SystemModel
    where: Located
    findings: list[Finding] = field(default_factory=list)  # coverage findings of the full rule set

    @property
    def coverage(self) -> list[Finding]:
        """The findings of the rules outside the default set (coverage, listed by ``mrdamper check``)."""
        return [f for f in self.findings if not RULES.rule(f.rule).in_default_set]

    @property
    def requirements(self) -> list[Requirement]:
        """Every requirement of the model, in id order."""
        return list(self.model.elements(Requirement))

    @property
    def analyses(self) -> list[AnalysisCase]:
        """Every analysis case of the model, in id order."""
        return list(self.model.elements(AnalysisCase))


def builtin_project() -> Path:
    """The built-in MR damper project: the copy a wheel carries in the package
    (:func:`~mrdamper.sysml.disk_cache.shipped_project`, ``mrdamper/_project``) where there is
    one, else the checkout beside the package (a source or editable install)."""
    shipped = shipped_project()
    return shipped if shipped.is_dir() else Path(mrdamper.__file__).resolve().parent.parent


def _import_model(root: Path) -> ModuleType:
    init = root / "model" / "__init__.py"
    if not init.is_file():
        raise LoadError("no model package (model/__init__.py) in the project", file=root)
    digest = hashlib.sha256(str(init.resolve()).encode()).hexdigest()[:12]
    name = f"mrdamper_project_{digest}"
    if name in sys.modules:
        return sys.modules[name]
    spec = importlib.util.spec_from_file_location(name, init, submodule_search_locations=[str(init.parent)])
    if spec is None or spec.loader is None:
        raise LoadError("cannot import the model package", file=init)
    module = importlib.util.module_from_spec(spec)
    sys.modules[name] = module
    try:
        spec.loader.exec_module(module)
    except MrdamperError:
        del sys.modules[name]
        raise
    except SyntaxError as err:  # at the file and line of the mistake, whichever module of the package holds it
        del sys.modules[name]
        raise LoadError(f"importing the model failed: {type(err).__name__}: {err.msg}", file=err.filename or init,
                        line=err.lineno) from None
    except Exception as err:
        del sys.modules[name]
        raise LoadError(f"importing the model failed: {type(err).__name__}: {err}", file=init) from None
    if not callable(getattr(module, "build", None)):
        raise LoadError("the model package does not define build()", file=init)
    return module


def _yaml_files(folder: Path) -> list[Path]:
    return sorted(folder.glob("*.yaml")) + sorted(folder.glob("*.yml")) if folder.is_dir() else []


def _place(finding: Finding, where: Located) -> tuple[str | None, int | None]:
    """The file and line of a finding: its field's own line when known, else its element's."""
    if finding.field and f"{finding.element}.{finding.field}" in where:
        return where[f"{finding.element}.{finding.field}"]
    head = finding.field.split(".", 1)[0] if finding.field else ""
    if head and f"{finding.element}.{head}" in where:
        return where[f"{finding.element}.{head}"]
    element = finding.element
    while element:
        if element in where:
            return where[element]
        element = element.rpartition(".")[0]
    return None, None


MAX_PROBLEMS = 25


def _documents(root: Path) -> tuple[list[Element], Located, list[MrdamperError]]:
    elements: list[Element] = []
    where: Located = {}
    problems: list[MrdamperError] = []
    requirements_dir = root / "requirements"
    if not _yaml_files(requirements_dir):
        problems.append(LoadError("no requirement documents (requirements/*.yaml)", file=root))
    loaders = [(p, load_requirements) for p in _yaml_files(requirements_dir)]
    loaders += [(p, load_analyses) for p in _yaml_files(root / "analyses")]
    for path, loader in loaders:
        try:
            found, located = loader(path)
        except MrdamperError as err:
            problems.extend(getattr(err, "problems", [err]))
            continue
        elements += found
        where |= located
    return elements, where, problems


def _problems(err: MrdamperError) -> list[MrdamperError]:
    return list(getattr(err, "problems", [err]))


def _build(module: ModuleType, root: Path, variant: str | None, limits: Mapping[str, tuple[float, str]],
           generate: bool) -> tuple[list[Element], str, list[MrdamperError]]:
    """The model's elements with the variant chain applied (its generators run when ``generate``),
    its name, and the variants' problems: a variant that cannot be read or applied is reported,
    and the model is still checked with what could be set. Only a model that cannot be built at
    all stops here."""
    problems: list[MrdamperError] = []
    name, chain = variant or BASE_VARIANT, []
    try:
        variants = load_variants(root / "variants")
        name = variant or default_variant(variants)
        chain = resolve(variants, name, where=root / "variants")
    except MrdamperError as err:
        problems += _problems(err)
    try:
        elements: list[Element] = list(module.build())
    except MrdamperError:
        raise
    except Exception as err:
        raise LoadError(f"building the model failed: {type(err).__name__}: {err}", file=root / "model") from None
    try:
        apply(elements, chain, getattr(module, "GENERATORS", {}), limits, generate=generate)
    except MrdamperError as err:
        problems += _problems(err)
    return elements, name, problems


def load_project(root: Path | None = None, variant: str | None = None, *, full_rules: bool = False,
                 generate: bool = True) -> Project:
    """Load and validate a project; every error found is raised at once (:mod:`mrdamper.errors`),
    except what follows from a requirement or analysis document that does not load: then its
    problems and the variants' own are raised, and neither the generators (which read the
    requirements' thresholds) nor the graph's checks (whose references into it would dangle) run.
    ``generate`` false leaves the values a variant computes (the optimizer's design) unset: for a
    check of the documents and the graph that runs no solver."""
    root = (root or builtin_project()).resolve()
    if not root.is_dir():
        raise LoadError("is not a folder: a project is a folder" if root.exists() else "project folder does not exist",
                        file=root)
    module = _import_model(root)
    # a document that does not load leaves every reference to what it holds dangling, and those
    # findings (with a wrong "did you mean") would bury its line: then only the variants, which do
    # not depend on the documents, are checked beside it
    documents, where, problems = _documents(root)
    try:  # without a model every reference would dangle
        elements, variant, applied = _build(module, root, variant, thresholds(documents), generate and not problems)
    except MrdamperError as err:
        raise_all([*problems, *_problems(err)])
        raise
    if problems:
        raise_all([*problems, *applied][:MAX_PROBLEMS])
    problems += applied
    model, issues = assemble(getattr(module, "NAME", root.name), elements + documents)
    findings = validate(model, issues, full=True)
    errors = [f for f in findings if f.severity == "error" and (full_rules or RULES.rule(f.rule).in_default_set)]
    for finding in order_by_cause(errors, model)[:MAX_PROBLEMS]:
        file, line = _place(finding, where)
        problems.append(LoadError(f"{finding.rule}: {finding.message}", file=file, line=line,
                                  element=finding.element))
    raise_all(problems[:MAX_PROBLEMS])
    return Project(root=root, name=model.name, variant=variant, model=model, where=where, findings=findings)
