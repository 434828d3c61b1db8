"""Argument checks every solver shares: each returns the value (as float or int) or raises
:class:`~mrdamper.errors.ParameterError` naming the parameter. One home, so every solver says
the same thing about the same mistake."""

from __future__ import annotations

import math

import numpy as np

from mrdamper.errors import ParameterError


def finite(name: str, value: float) -> float:
    """``value`` as a float; ParameterError naming ``name`` unless it is a finite number (any unit:
    the solvers pass SI)."""
    if (isinstance(value, bool) or not isinstance(value, (int, float, np.integer, np.floating))
            or not math.isfinite(value)):
        raise ParameterError(f"must be a finite number, got {value!r}", element=name)
    return float(value)


def positive(name: str, value: float) -> float:
    """``value`` as a float; ParameterError naming ``name`` unless finite and > 0 (any unit, SI in the
    solvers)."""
    value = finite(name, value)
    if value <= 0.0:
        raise ParameterError(f"must be positive, got {value!r}", element=name)
    return value


def non_negative(name: str, value: float) -> float:
    """``value`` as a float; ParameterError naming ``name`` unless finite and >= 0 (any unit, SI in the
    solvers)."""
    value = finite(name, value)
    if value < 0.0:
        raise ParameterError(f"must not be negative, got {value!r}", element=name)
    return value


def count(name: str, value: float) -> int:
    """``value`` as an int; ParameterError naming ``name`` unless an integer >= 0 (a dimensionless
    count; a float such as 3.0, as a unit conversion gives, counts as the integer it equals)."""
    integral = isinstance(value, (int, np.integer)) or (
        isinstance(value, (float, np.floating)) and math.isfinite(value) and float(value).is_integer()
    )
    if isinstance(value, bool) or not integral or value < 0:
        raise ParameterError(f"must be a non-negative integer, got {value!r}", element=name)
    return int(value)


def choice(name: str, value: str, choices: tuple[str, ...]) -> str:
    """``value`` if it is one of ``choices``; else ParameterError naming ``name``."""
    if not isinstance(value, str) or value not in choices:
        raise ParameterError(f"unknown value {value!r}; choose one of {', '.join(choices)}", element=name)
    return value


def exceeds(name: str, value: float, other_name: str, other: float) -> None:
    """ParameterError naming ``name`` unless value > other (both in one unit, SI in the solvers)."""
    if value <= other:
        raise ParameterError(f"must exceed {other_name} ({other!r}), got {value!r}", element=name)



def in_range(name: str, value: float, low: float, high: float, unit: str = "") -> float:
    """``value`` as a float; ParameterError naming ``name`` unless finite and in [low, high] (all in one
    unit, SI in the solvers; ``unit`` only names it in the message)."""
    value = finite(name, value)
    if not low <= value <= high:
        raise ParameterError(f"must be between {low:g} and {high:g} {unit}".rstrip() + f", got {value!r}",
                             element=name)
    return value
