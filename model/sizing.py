"""Spring and damping-force sizing, thesis 4.3, (4.2)-(4.10): constraint blocks and usages.

Constraint blocks are thin adapters from named, unit-carrying parameters to one solver call.
"""

from __future__ import annotations

from mrdamper.solvers import spring
from mrdamper.sysml.elements import ConstraintBlock, ConstraintUsage

from .blocks import constraint, use


def _spring_rate(ride_frequency: float, sprung_mass: float, motion_ratio: float) -> dict[str, float]:
    return {"stiffness": spring.spring_rate(ride_frequency, sprung_mass, motion_ratio)}


def _ride_frequency(stiffness: float, sprung_mass: float, motion_ratio: float) -> dict[str, float]:
    return {"frequency": spring.ride_frequency(stiffness, sprung_mass, motion_ratio)}


def _max_spring_force(stiffness: float, free_length: float, deflected_length: float) -> dict[str, float]:
    deflection = spring.max_deflection(free_length, deflected_length)
    return {"deflection": deflection, "force": spring.max_spring_force(stiffness, deflection)}


def _damping_range(spring_force: float, ratio_min: float, ratio_max: float) -> dict[str, float]:
    low, high = spring.damping_force_range(spring_force, ratio_min, ratio_max)
    return {"force_min": low, "force_max": high}


def _required_damping(ratio_min: float, ratio_max: float, velocity: float, stiffness: float,
                      sprung_mass: float) -> dict[str, float]:
    return {"force_off": spring.damping_force_for_ratio(ratio_min, velocity, stiffness, sprung_mass),
            "force_on": spring.damping_force_for_ratio(ratio_max, velocity, stiffness, sprung_mass)}


def _piston_velocity(amplitude: float, frequency: float) -> dict[str, float]:
    return {"velocity": spring.max_piston_velocity(amplitude, frequency)}


def constraints() -> list[ConstraintBlock]:
    """Thesis section 4.3, (4.2)-(4.10)."""
    return [
        constraint("SpringRate", _spring_rate, name="Spring rate",
                   inputs={"ride_frequency": "Hz", "sprung_mass": "kg", "motion_ratio": ""},
                   outputs={"stiffness": "N/m"}, equation="K_s = 4 pi^2 f_s^2 M_s M_R^2  (4.3)"),
        constraint("RideFrequency", _ride_frequency, name="Ride frequency",
                   inputs={"stiffness": "N/m", "sprung_mass": "kg", "motion_ratio": ""},
                   outputs={"frequency": "Hz"}, equation="f_s = sqrt(K_s / M_s) / (2 pi M_R)  (4.2)"),
        constraint("MaxSpringForce", _max_spring_force, name="Maximum spring force",
                   inputs={"stiffness": "N/m", "free_length": "m", "deflected_length": "m"},
                   outputs={"deflection": "m", "force": "N"},
                   equation="F_max = K_s (L_free - L_deflected)  (4.4)-(4.5)"),
        constraint("DampingForceRange", _damping_range, name="Damping force range",
                   inputs={"spring_force": "N", "ratio_min": "", "ratio_max": ""},
                   outputs={"force_min": "N", "force_max": "N"},
                   equation="F_min = zeta_min F_max; F_max,d = zeta_max F_max  (4.6)-(4.7)"),
        constraint("RequiredDampingForce", _required_damping, name="Damping force for the damping-ratio limits",
                   inputs={"ratio_min": "", "ratio_max": "", "velocity": "m/s", "stiffness": "N/m",
                           "sprung_mass": "kg"},
                   outputs={"force_off": "N", "force_on": "N"},
                   equation="F = zeta 2 sqrt(K_s M_s) v: (4.6)-(4.7) read as c / c_crit (the thesis: zeta F_max)"),
        constraint("PistonVelocity", _piston_velocity, name="Maximum piston velocity",
                   inputs={"amplitude": "m", "frequency": "Hz"}, outputs={"velocity": "m/s"},
                   equation="|v|max = A 2 pi f_r  (4.8)-(4.10)"),
    ]


def usages() -> list[ConstraintUsage]:
    """Spring and damping-force sizing, thesis 4.3."""
    return [
        use("PAR-SPRING-RATE", "SpringRate", "QuarterCar", name="design spring rate",
            ride_frequency="QuarterCar.ride_frequency_target", sprung_mass="QuarterCar.design_corner_mass",
            motion_ratio="QuarterCar.motion_ratio"),
        use("PAR-SPRING-FORCE", "MaxSpringForce", "QuarterCar.Spring", name="maximum spring force",
            stiffness="PAR-SPRING-RATE.stiffness", free_length="QuarterCar.Spring.free_length",
            deflected_length="QuarterCar.Spring.deflected_length"),
        use("PAR-DAMPING-RANGE", "DampingForceRange", "MRDamper", name="required damping force range",
            spring_force="PAR-SPRING-FORCE.force", ratio_min="QuarterCar.damping_ratio_min",
            ratio_max="QuarterCar.damping_ratio_max"),
        use("PAR-REQUIRED-FORCE", "RequiredDampingForce", "MRDamper", name="damping force the ratio limits ask for",
            ratio_min="QuarterCar.damping_ratio_min", ratio_max="QuarterCar.damping_ratio_max",
            velocity="MRDamper.design_velocity", stiffness="PAR-SPRING-RATE.stiffness",
            sprung_mass="QuarterCar.design_corner_mass"),
        use("PAR-PISTON-VELOCITY", "PistonVelocity", "MRDamper.MotionModule", name="maximum piston velocity",
            amplitude="Road.bump_amplitude", frequency="Road.bump_frequency"),
        use("PAR-RIDE-FREQUENCY", "RideFrequency", "QuarterCar", name="ride frequency of the plant",
            stiffness="QuarterCar.Spring.stiffness", sprung_mass="QuarterCar.SprungMass.mass",
            motion_ratio="QuarterCar.motion_ratio"),
    ]
