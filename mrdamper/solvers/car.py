"""The quarter-car parameter type, thesis Table 2.1 (SI), used by every solver that needs a car.

One type serves the simulation (:mod:`mrdamper.solvers.quarter_car`), the linearization
(:mod:`mrdamper.solvers.linearize`) and the controllers; its fields are declared with unit,
domain and doc (:func:`declared_parameters`).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, fields, replace

import numpy as np

from mrdamper.errors import ParameterError
from mrdamper.solvers.parameters import Parameter, check_fields, declare, declared_fields

CS_TABLE_2_1_NS_PER_M = 320.0  # Table 2.1 as printed
CS_IDENTIFIED_NS_PER_M = 350.0  # implied by (5.2): 0.14 = 350/2500, 48.03 = (350+15020)/320


@dataclass(frozen=True, kw_only=True)
class QuarterCarParams:
    """Quarter-car parameters, Table 2.1 (SI).

    ``suspension_damping_ns_per_m`` defaults to 350 N s/m, the value implied by the
    identified matrix (5.2) (and the CTMS bus model this set comes from); Table 2.1 prints
    320 (:data:`CS_TABLE_2_1_NS_PER_M`). The reproduction reports both; the difference in
    every table is below a few percent because cs is tiny next to the MR damper.
    """

    sprung_mass_kg: float = declare(2500.0, unit="kg", domain="positive", doc="sprung (body) mass ms")
    unsprung_mass_kg: float = declare(320.0, unit="kg", domain="positive", doc="unsprung (wheel) mass mu")
    spring_stiffness_n_per_m: float = declare(
        80000.0, unit="N/m", domain="positive", doc="suspension spring stiffness ks"
    )
    tire_stiffness_n_per_m: float = declare(500000.0, unit="N/m", domain="positive", doc="tire stiffness kt")
    suspension_damping_ns_per_m: float = declare(
        CS_IDENTIFIED_NS_PER_M, unit="N*s/m", domain="non-negative",
        doc="suspension damping cs in parallel with the MR damper (350 from (5.2); Table 2.1 prints 320)",
    )
    tire_damping_ns_per_m: float = declare(15020.0, unit="N*s/m", domain="non-negative", doc="tire damping ct")

    def __post_init__(self) -> None:
        check_fields(self)

    def vector(self) -> np.ndarray:
        """[ms, mu, ks, kt, cs, ct], the kernel's car vector (kg, kg, N/m, N/m, N s/m, N s/m)."""
        return np.array(
            [
                self.sprung_mass_kg,
                self.unsprung_mass_kg,
                self.spring_stiffness_n_per_m,
                self.tire_stiffness_n_per_m,
                self.suspension_damping_ns_per_m,
                self.tire_damping_ns_per_m,
            ]
        )

    def with_values(self, **values: float) -> QuarterCarParams:
        """A copy with some fields replaced (SI, validated again); unknown names are rejected."""
        names = {f.name for f in fields(self)}
        for name in values:
            if name not in names:
                raise ParameterError(
                    f"unknown quarter-car parameter; known: {', '.join(sorted(names))}", element=name
                )
        return replace(self, **values)


THESIS_CAR = QuarterCarParams()


def transmissibility_crossover_hz(car: QuarterCarParams) -> float:
    """sqrt(2) f_body in Hz, f_body = sqrt(ks / ms) / 2 pi: where the body's transmissibility on
    its suspension, |T| = sqrt((1 + (2 zeta r)^2) / ((1 - r^2)^2 + (2 zeta r)^2)), crosses 1 for
    every damping ratio zeta (r = sqrt(2)); above it, more damping transmits more (Karnopp, Crosby
    and Harwood 1974), so a damping force gains comfort only below it."""
    return math.sqrt(2.0 * car.spring_stiffness_n_per_m / car.sprung_mass_kg) / (2.0 * math.pi)


def declared_parameters() -> dict[str, Parameter]:
    """name -> (unit, default, domain, doc) of every quarter-car parameter."""
    return declared_fields(QuarterCarParams)
