"""A road kind's declared parameter (:class:`Parameter`) and the declarations kinds share."""

from __future__ import annotations

from dataclasses import dataclass, field, fields
from typing import Any

from mrdamper.errors import ParameterError

from mrdamper.solvers.checks import choice, count, non_negative, positive

from .base import JUMP_TREATMENTS

POSITIVE = "positive"
NON_NEGATIVE = "non-negative"
COUNT = "count"  # a whole number >= 0; the domain words are those of solvers/parameters.py
CHOICE = "choice"
DOMAINS = (POSITIVE, NON_NEGATIVE, COUNT, CHOICE)

MPH_M_PER_S = 0.44704
ROAD_AMPLITUDE_M = 0.075  # 3.1.1-3.1.5: 75 mm
VEHICLE_SPEED_M_PER_S = 45.0 * MPH_M_PER_S  # 3.1.6: 45 mph


@dataclass(frozen=True, kw_only=True)
class Parameter:
    """One declared parameter of a road kind.

    ``unit`` is a pint unit string ("m", "s", "Hz", "m/s", "m^2/Hz", "1/m"), "" for counts,
    seeds, ratios and choices; ``default`` is in that unit; ``domain`` is one of
    :data:`DOMAINS` (``choices`` lists the allowed strings of a "choice"); ``doc`` is one line.
    """

    name: str
    unit: str
    default: float | int | str
    domain: str
    doc: str
    choices: tuple[str, ...] = ()

    def __post_init__(self) -> None:
        if self.domain not in DOMAINS:
            raise ParameterError(f"unknown domain {self.domain!r}; choose one of {', '.join(DOMAINS)}",
                                 element=self.name)
        if (self.domain == CHOICE) != bool(self.choices):
            raise ParameterError("choices go with the 'choice' domain, and only with it", element=self.name)
        self.check(self.default)

    def check(self, value: object, element: str | None = None) -> float | int | str:
        """``value`` (in :attr:`unit`) as the type the domain implies, or ParameterError naming
        ``element`` (default: the parameter) when it lies outside the domain."""
        name = element or self.name
        if self.domain == POSITIVE:
            return positive(name, value)
        if self.domain == NON_NEGATIVE:
            return non_negative(name, value)
        if self.domain == COUNT:
            return count(name, value)
        return choice(name, value, self.choices)


def declared(parameter: Parameter) -> Any:
    """A road dataclass field defaulting to ``parameter``'s default, checked by :func:`check_fields`."""
    return field(default=parameter.default, metadata={"parameter": parameter})


def check_fields(road: object) -> None:
    """Check (and normalise) every :func:`declared` field of the frozen dataclass ``road`` against
    its parameter's domain; a ParameterError names the field."""
    for item in fields(road):  # type: ignore[arg-type]
        parameter = item.metadata.get("parameter")
        if parameter is not None:
            object.__setattr__(road, item.name, parameter.check(getattr(road, item.name), element=item.name))


SEED = Parameter(name="seed", unit="", default=0, domain=COUNT,
                 doc="seed of the random draw (same seed, same road)")
JUMP_TREATMENT = Parameter(name="jump_treatment", unit="", default="impulse", domain=CHOICE, choices=JUMP_TREATMENTS,
                           doc="a jump of r: exact velocity impulse, linear ramp, or no impulse")
RAMP_RISE_TIME = Parameter(name="ramp_rise_time", unit="s", default=0.01, domain=POSITIVE,
                           doc="rise time of a jump under the 'ramp' treatment")
AMPLITUDE = Parameter(name="amplitude", unit="m", default=ROAD_AMPLITUDE_M, domain=POSITIVE,
                      doc="sine amplitude (3.1.2: 75 mm)")
ANGULAR_FREQUENCY = Parameter(name="angular_frequency", unit="rad/s", default=20.8, domain=POSITIVE,
                              doc="sine angular frequency (3.1.2: 20.8 rad/s)")
BOUND = Parameter(name="bound", unit="m", default=ROAD_AMPLITUDE_M, domain=POSITIVE,
                  doc="uniform levels lie in [-bound, bound] (3.1.4: 75 mm)")
SAMPLE_TIME = Parameter(name="sample_time", unit="s", default=0.1, domain=POSITIVE,
                        doc="time each uniform level is held (3.1.4: 0.1 s)")
SPEED = Parameter(name="speed", unit="m/s", default=VEHICLE_SPEED_M_PER_S, domain=POSITIVE,
                  doc="vehicle speed (3.1.6: 45 mph)")
