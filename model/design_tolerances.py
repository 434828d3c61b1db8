"""The tolerances the ``robust`` variant is designed for: those of the project's default study.

:func:`study_tolerances` reads ``robustness/default.yaml`` of the project this package belongs
to and turns the spreads of the damper's inputs into the solver's
:class:`~mrdamper.solvers.robust_design.Tolerances` (SI standard deviations), so that the robust
design is made for the tolerances the study then checks it under, and an edit of the study
redesigns it (the generator's cache key holds the tolerances). The study's own loader
(:mod:`mrdamper.robust.document`) checks a study against the assembled model, so it sits above
the model; this reads only what the design needs, in the forms that loader reads the same way
(a test compares the two on the default study):

- the five design lengths (R, Rc, L, g, t): a ``normal`` or ``truncated-normal`` spread, given
  as ``sigma`` or ``tolerance`` (+/- 3 sigma); a relative form would be relative to a design
  that is not made yet, and is refused. The design samples a plain normal of that sigma (a
  truncation only narrows the study's spread, so the design's margins are the more cautious);
- the fluid's viscosity and yield scale: the same kinds, relative (``relative_sigma`` or
  ``relative_tolerance``), since the calibration computes the values they apply to;
- the coil's current: ``coil-heating`` (``temperature_rise`` in K, ``coefficient`` in 1/K);
- none of them with a ``mean``: the design samples around itself (and the coil's full current
  is the model's), so a study that moves a centre is refused rather than read in part;
- the correlation of R with g and of the viscosity with the yield scale: their
  ``correlations`` entries, 0 when there is none.
"""

from __future__ import annotations

from collections.abc import Mapping
from pathlib import Path
from typing import Any

import yaml

from mrdamper.errors import LoadError, MrdamperError
from mrdamper.solvers.robust_design import Tolerances
from mrdamper.sysml.units import convert, difference_unit, has_offset, parse_quantity

from .structure import GEOMETRY_PATHS

STUDY = Path("robustness") / "default.yaml"
TOLERANCE_SIGMAS = 3.0  # a +/- tolerance band is +/- 3 sigma, as mrdamper.robust.document reads it
LENGTHS = ("piston_radius", "core_radius", "pole_length", "gap", "cylinder_thickness")
VISCOSITY, YIELD_SCALE = "MRDamper.Fluid.viscosity", "MRDamper.Fluid.yield_scale"
CURRENT = "MRDamper.Electromagnet.Coil.max_current"
NORMAL_KINDS = ("normal", "truncated-normal")


def default_study(root: Path | None = None) -> Path:
    """The default study of the project whose ``model/`` package this is (or of ``root``)."""
    return (root or Path(__file__).resolve().parents[1]) / STUDY


def study_tolerances(path: Path | None = None) -> Tolerances:
    """The tolerances of the study at ``path`` (default: :func:`default_study`). LoadError naming
    the file and the input when the study lacks a spread the design needs or gives it another way."""
    path = path or default_study()
    study = _document(path)
    inputs, pairs = study.get("inputs") or {}, _correlations(study, path)
    try:
        lengths = {f"{name}_m": _sigma(inputs, GEOMETRY_PATHS[name], path, "m") for name in LENGTHS}
        return Tolerances(
            **lengths,
            radius_gap_correlation=pairs.get(frozenset((GEOMETRY_PATHS["piston_radius"], GEOMETRY_PATHS["gap"])), 0.0),
            viscosity_relative=_sigma(inputs, VISCOSITY, path, None),
            yield_stress_relative=_sigma(inputs, YIELD_SCALE, path, None),
            fluid_correlation=pairs.get(frozenset((VISCOSITY, YIELD_SCALE)), 0.0),
            **_heating(inputs, path),
        )
    except MrdamperError as err:
        if isinstance(err, LoadError):
            raise
        raise LoadError(f"the robust design cannot use these tolerances: {err.element}: {err.message}",
                        file=path) from None


def _document(path: Path) -> Mapping[str, Any]:
    try:
        data = yaml.safe_load(path.read_text(encoding="utf-8"))
    except OSError as err:
        raise LoadError(f"the robust design reads its tolerances here: {err.strerror or err}", file=path) from None
    except yaml.YAMLError as err:
        raise LoadError(f"malformed YAML: {' '.join(str(err).split())}", file=path) from None
    if not isinstance(data, dict):
        raise LoadError("expected a mapping at the top of the document", file=path)
    return data


def _spec(inputs: Mapping[str, Any], value: str, path: Path, kinds: tuple[str, ...]) -> Mapping[str, Any]:
    spec = inputs.get(value)
    if not isinstance(spec, dict):
        raise LoadError(f"inputs: the robust design needs a spread of {value}", file=path)
    if spec.get("distribution") not in kinds:
        raise LoadError(f"inputs: {value}: the robust design takes a {' or '.join(kinds)} distribution of it, "
                        f"got {spec.get('distribution')!r}", file=path)
    if "mean" in spec:
        raise LoadError(f"inputs: {value}: the robust design samples around its own design and takes no mean",
                        file=path)
    return spec


def _sigma(inputs: Mapping[str, Any], value: str, path: Path, unit: str | None) -> float:
    """The standard deviation of ``value`` in ``unit``, given as ``sigma`` or ``tolerance``; with
    ``unit`` None as a fraction of the value, given as ``relative_sigma`` or ``relative_tolerance``
    (the fluid's: the calibration computes the values they apply to)."""
    spec = _spec(inputs, value, path, NORMAL_KINDS)
    forms = ({"sigma": 1.0, "tolerance": TOLERANCE_SIGMAS} if unit is not None
             else {"relative_sigma": 1.0, "relative_tolerance": TOLERANCE_SIGMAS})
    given = [key for key in ("sigma", "tolerance", "relative_sigma", "relative_tolerance") if key in spec]
    if len(given) != 1 or given[0] not in forms:
        raise LoadError(f"inputs: {value}: the robust design needs one of {', '.join(forms)}", file=path)
    return _quantity(spec[given[0]], unit or "", f"{value}.{given[0]}", path) / forms[given[0]]


def _heating(inputs: Mapping[str, Any], path: Path) -> dict[str, Any]:
    spec = _spec(inputs, CURRENT, path, ("coil-heating",))
    rise = spec.get("temperature_rise")
    if not isinstance(rise, list) or len(rise) != 2:
        raise LoadError(f"inputs: {CURRENT}: temperature_rise must be [low, high]", file=path)
    low, high = (_quantity(r, "K", f"{CURRENT}.temperature_rise", path, difference=True) for r in rise)
    return {"coil_temperature_rise_k": (low, high),
            "copper_coefficient_per_k": _quantity(spec.get("coefficient"), "1/K", f"{CURRENT}.coefficient", path)}


def _correlations(study: Mapping[str, Any], path: Path) -> dict[frozenset[str], float]:
    found = {}
    for entry in study.get("correlations") or []:
        pair, rho = entry.get("inputs") if isinstance(entry, dict) else None, None
        if isinstance(pair, list) and len(pair) == 2 and all(isinstance(p, str) for p in pair):
            rho = entry.get("rho")
        if not isinstance(rho, (int, float)) or isinstance(rho, bool):
            raise LoadError(f"correlations: each entry needs two inputs and a rho, got {entry!r}", file=path)
        found[frozenset(pair)] = float(rho)
    return found


def _quantity(raw: object, unit: str, where: str, path: Path, *, difference: bool = False) -> float:
    """A number as the study writes it in ``unit`` (a bare number only for a dimensionless one)."""
    try:
        if isinstance(raw, (int, float)) and not isinstance(raw, bool) and unit == "":
            return float(raw)
        if not isinstance(raw, str):
            raise LoadError(f"{where}: expected a quantity with a unit, got {raw!r}", file=path)
        q = parse_quantity(raw)
        written = f"{q.units:~}"
        if difference and has_offset(written):
            raise LoadError(f"{where}: {written} has an offset; a difference takes K or delta_degC", file=path)
        return convert(q.magnitude, written, difference_unit(unit) if difference else unit)
    except LoadError:
        raise
    except MrdamperError as err:
        raise LoadError(f"{where}: {err.message}", file=path) from None


__all__ = ["STUDY", "TOLERANCE_SIGMAS", "default_study", "study_tolerances"]
