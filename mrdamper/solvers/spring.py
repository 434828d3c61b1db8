"""Quasi-static spring and damping-force sizing, thesis section 4.3, (4.2)-(4.10).

Pure functions, SI floats in and out.
"""

from __future__ import annotations

import math

from mrdamper.errors import ParameterError
from mrdamper.solvers.checks import non_negative, positive

INCH_M = 0.0254


def spring_rate(ride_frequency_hz: float, sprung_mass_kg: float, motion_ratio: float) -> float:
    """Spring rate Ks in N/m giving the ride frequency f_s (Hz), thesis (4.3).

    (4.2) f_s = 1/(2 pi M_R) sqrt(K_s / M_s)  =>  K_s = 4 pi^2 f_s^2 M_s M_R^2.
    """
    for name, value in (
        ("ride_frequency_hz", ride_frequency_hz),
        ("sprung_mass_kg", sprung_mass_kg),
        ("motion_ratio", motion_ratio),
    ):
        positive(name, value)
    return 4.0 * math.pi**2 * ride_frequency_hz**2 * sprung_mass_kg * motion_ratio**2  # (4.3)


def ride_frequency(spring_rate_n_per_m: float, sprung_mass_kg: float, motion_ratio: float) -> float:
    """Ride frequency in Hz of a spring rate (N/m) on a sprung mass (kg), thesis (4.2)."""
    for name, value in (
        ("spring_rate_n_per_m", spring_rate_n_per_m),
        ("sprung_mass_kg", sprung_mass_kg),
        ("motion_ratio", motion_ratio),
    ):
        positive(name, value)
    return math.sqrt(spring_rate_n_per_m / sprung_mass_kg) / (2.0 * math.pi * motion_ratio)  # (4.2)


def max_spring_force(spring_rate_n_per_m: float, max_deflection_m: float) -> float:
    """Maximum spring force in N at the allowed deflection (m), thesis (4.4)-(4.5)."""
    positive("spring_rate_n_per_m", spring_rate_n_per_m)
    positive("max_deflection_m", max_deflection_m)
    return spring_rate_n_per_m * max_deflection_m  # (4.5)


def max_deflection(free_length_m: float, deflected_length_m: float) -> float:
    """Allowed deflection in m: free length minus the length at full deflection, (4.4)."""
    positive("free_length_m", free_length_m)
    positive("deflected_length_m", deflected_length_m)
    if deflected_length_m >= free_length_m:
        raise ParameterError(
            f"deflected length {deflected_length_m} m must be shorter than the free length "
            f"{free_length_m} m",
            element="deflected_length_m",
        )
    return free_length_m - deflected_length_m  # (4.4)


def damping_force_range(
    max_spring_force_n: float, damping_ratio_min: float, damping_ratio_max: float
) -> tuple[float, float]:
    """Minimum and maximum damping force in N from the damping-ratio limits, (4.6)-(4.7)."""
    positive("max_spring_force_n", max_spring_force_n)
    positive("damping_ratio_min", damping_ratio_min)
    positive("damping_ratio_max", damping_ratio_max)
    if damping_ratio_min > damping_ratio_max:
        raise ParameterError(
            f"minimum damping ratio {damping_ratio_min} exceeds the maximum {damping_ratio_max}",
            element="damping_ratio_min",
        )
    return (
        damping_ratio_min * max_spring_force_n,  # (4.6)
        damping_ratio_max * max_spring_force_n,  # (4.7)
    )


def max_piston_velocity(road_amplitude_m: float, road_frequency_hz: float) -> float:
    """Peak piston velocity |x'|max = A 2 pi f_r in m/s of a harmonic road, (4.8)-(4.10)."""
    positive("road_amplitude_m", road_amplitude_m)
    positive("road_frequency_hz", road_frequency_hz)
    return road_amplitude_m * 2.0 * math.pi * road_frequency_hz  # (4.10)


# Quarter-car sizing inputs of thesis section 4.3. The corner mass and motion ratio are not
# printed: only Ms * MR^2 enters (4.3), and 508.8 kg with MR = 1 gives the printed 3306 N
# (a back-solved assumption, stated in docs/reproduction-design.md).
RIDE_FREQUENCY_HZ = 1.2
SPRUNG_MASS_KG = 508.8
MOTION_RATIO = 1.0
FREE_LENGTH_M = 15 * INCH_M
DEFLECTION_M = 4.5 * INCH_M
DAMPING_RATIOS = (0.25, 0.65)
ROAD_AMPLITUDE_M = 0.07
ROAD_FREQUENCY_HZ = 1.2


def thesis_sizing() -> dict:
    """Spring rate (N/m), max spring force (N), damping-force range (N) and peak piston
    velocity (m/s) of the section 4.3 inputs, (4.2)-(4.10)."""
    k = spring_rate(RIDE_FREQUENCY_HZ, SPRUNG_MASS_KG, MOTION_RATIO)  # (4.3)
    f = max_spring_force(k, max_deflection(FREE_LENGTH_M, FREE_LENGTH_M - DEFLECTION_M))  # (4.4)-(4.5)
    lo, hi = damping_force_range(f, *DAMPING_RATIOS)  # (4.6)-(4.7)
    v = max_piston_velocity(ROAD_AMPLITUDE_M, ROAD_FREQUENCY_HZ)  # (4.10)
    return {"stiffness_N_per_m": k, "max_force_N": f, "force_range_N": [lo, hi], "velocity_m_per_s": v}


def critical_damping(stiffness_n_per_m: float, mass_kg: float) -> float:
    """Critical damping 2 sqrt(k m) in N s/m of a mass on a spring."""
    positive("stiffness_n_per_m", stiffness_n_per_m)
    positive("mass_kg", mass_kg)
    return 2.0 * math.sqrt(stiffness_n_per_m * mass_kg)


def realised_damping_ratio(force_n: float, velocity_m_per_s: float, stiffness_n_per_m: float,
                           mass_kg: float) -> float:
    """Damping ratio a damper realises: its force at the design velocity as an equivalent
    linear damping F/v (N s/m) over the critical damping 2 sqrt(k m) of the corner.

    (4.6)-(4.7) size the force as zeta x F_max (F_max the spring force, N); this is the
    physically consistent check of what the designed force gives (c/c_crit).
    """
    non_negative("force_n", force_n)
    positive("velocity_m_per_s", velocity_m_per_s)
    return force_n / velocity_m_per_s / critical_damping(stiffness_n_per_m, mass_kg)


def damping_force_for_ratio(ratio: float, velocity_m_per_s: float, stiffness_n_per_m: float,
                            mass_kg: float) -> float:
    """Force in N at the velocity (m/s) whose equivalent damping F/v gives the corner the damping
    ratio: zeta 2 sqrt(k m) v, the inverse of :func:`realised_damping_ratio`.

    This is the physically consistent reading of (4.6)-(4.7); the thesis sizes the force as
    zeta x F_max instead (:func:`damping_force_range`: 826/2150 N for the section 4.3 corner,
    against 959/2494 N here at 0.5 m/s).
    """
    non_negative("ratio", ratio)
    positive("velocity_m_per_s", velocity_m_per_s)
    return ratio * critical_damping(stiffness_n_per_m, mass_kg) * velocity_m_per_s


def realised_force_range(
    velocity_m_per_s: float,
    *,
    ride_frequency_hz: float = RIDE_FREQUENCY_HZ,
    mass_kg: float = SPRUNG_MASS_KG,
    motion_ratio: float = MOTION_RATIO,
    damping_ratios: tuple[float, float] = DAMPING_RATIOS,
) -> tuple[float, float]:
    """(off-state minimum, on-state minimum) force in N at the velocity (m/s) that give a corner
    of ``mass_kg`` (kg) on the spring of its ride frequency (Hz, (4.3)) the damping ratios
    ``damping_ratios`` as c / c_crit (see :func:`damping_force_for_ratio`); by default the
    section 4.3 corner and the ratios 0.25 and 0.65."""
    k = spring_rate(ride_frequency_hz, mass_kg, motion_ratio)  # (4.3)
    low, high = damping_ratios
    return (damping_force_for_ratio(low, velocity_m_per_s, k, mass_kg),
            damping_force_for_ratio(high, velocity_m_per_s, k, mass_kg))
