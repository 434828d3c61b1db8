"""Units at the edges: one shared pint registry, parsing and conversion helpers.

Inside solvers everything is an SI float; pint is used only where values enter or
leave the model (YAML, model declarations, reports).
"""

from __future__ import annotations

import math
from functools import lru_cache

import pint

from mrdamper.errors import UnitError

ureg = pint.UnitRegistry(autoconvert_offset_to_baseunit=True)
ureg.formatter.default_format = "~"
Quantity = ureg.Quantity

DIMENSIONLESS = ""


@lru_cache(maxsize=512)
def parse_unit(text: str) -> pint.Unit:
    """The pint unit named by ``text`` ('' or '1' is dimensionless); UnitError if unknown."""
    spec = text.strip()
    if spec in ("", "1", "-"):
        return ureg.dimensionless
    try:
        unit = ureg.Unit(spec)
    except (pint.UndefinedUnitError, pint.errors.DefinitionSyntaxError, ValueError, TypeError,
            AttributeError, AssertionError) as err:
        why = f" ({err})" if str(err).strip() else ""
        raise UnitError(f"unknown unit {text!r}{why}") from None
    return unit


def quantity(value: float, unit: str) -> pint.Quantity:
    """A pint quantity of ``value`` in ``unit``."""
    return Quantity(float(value), parse_unit(unit))


def parse_quantity(text: str) -> pint.Quantity:
    """Parse ``'2150 N'`` or ``'0.5 m/s'`` or ``'3'`` into a quantity; UnitError if it is not one."""
    spec = str(text).strip()
    number, _, unit = spec.partition(" ")
    try:
        value = float(number)
    except ValueError:
        raise UnitError(f"{text!r} is not a number followed by a unit") from None
    return quantity(value, unit)


def constant_value(raw: str | float, unit: str | None) -> float | str:
    """A constant as written (``'10 s'``, ``0.5``, ``'step'``) in ``unit``; a text when ``unit`` is None.

    A bare number is taken as is only for a dimensionless ``unit``, or when it is 0 in a unit
    without an offset (a unit is asked for otherwise:
    ``0.0013`` for a value in m was read as 1.3 mm, ``1.3`` as 1.3 m); UnitError, its message
    starting with the constant as written, for a bare number of a dimensional value, a text that
    is not a quantity or a unit of another dimension.
    """
    if unit is None:
        return str(raw)
    if isinstance(raw, int | float) and not isinstance(raw, bool):
        target = parse_unit(unit)
        zero_anywhere = raw == 0 and ureg.Quantity(0.0, target).to_base_units().magnitude == 0.0  # 0 degC is no 0 K
        if not (target.dimensionless or zero_anywhere):
            raise UnitError(f"{raw!r} has no unit; write it with one (e.g. '{raw:g} {unit}')")
        return float(raw)
    try:
        q = parse_quantity(str(raw))
    except UnitError as err:  # "'x' is not a number ..." quotes it already, "unknown unit 'u'" does not
        raise UnitError(err.message if err.message.startswith(repr(str(raw))) else f"{raw!r}: {err.message}") from None
    try:
        return convert(q.magnitude, f"{q.units:~}", unit)  # '5 %' into a ratio is 0.05
    except UnitError as err:
        raise UnitError(f"{raw!r}: {err.message}") from None


def compatible(a: str, b: str) -> bool:
    """Whether two unit strings measure the same dimension."""
    return parse_unit(a).dimensionality == parse_unit(b).dimensionality


def convert(value: float, from_unit: str, to_unit: str) -> float:
    """``value`` in ``from_unit`` expressed in ``to_unit``; UnitError if incompatible."""
    if from_unit == to_unit:
        return float(value)
    source = parse_unit(from_unit)
    target = parse_unit(to_unit)
    if source.dimensionality != target.dimensionality:
        raise UnitError(
            f"cannot convert {from_unit or 'dimensionless'} to {to_unit or 'dimensionless'}"
            f" ({source.dimensionality} vs {target.dimensionality})"
        )
    try:
        return float(Quantity(value, source).to(target).magnitude)
    except pint.errors.PintError as err:  # a difference (delta_degC) to a scale with an offset (degC)
        raise UnitError(f"cannot convert {from_unit} to {to_unit} ({' '.join(str(err).split())})") from None


def has_offset(unit: str) -> bool:
    """Whether ``unit`` is a temperature scale with an offset (degC, degF): 0 in it is not 0 K."""
    return parse_unit(unit).dimensionality == ureg.kelvin.dimensionality and convert(0.0, unit, "K") != 0.0


def difference_unit(unit: str) -> str:
    """The unit of a difference of two values in ``unit``: ``delta_degree_Celsius`` for degC (a
    scale with an offset), ``unit`` itself otherwise."""
    return f"delta_{parse_unit(unit):D}" if has_offset(unit) else unit


def format_unit(unit: str) -> str:
    """Short, stable rendering of a unit string for reports."""
    return unit.strip() or "1"


def is_finite_number(value: object) -> bool:
    """True for a real, finite int/float (bools excluded)."""
    return isinstance(value, (int, float)) and not isinstance(value, bool) and math.isfinite(value)
