"""What the designed damper realises, as opposed to what the sizing asks of it.

The sizing chain (model/sizing.py) turns the damping-ratio limits into required forces; these
blocks go the other way and measure the design: the damping ratios its off- and on-state
forces give the quarter-car corner, the coil current it needs to reach the required
on-state force, and the force law of the designed damper that the closed-loop cases simulate
(``DesignedDamperLaw``: viscous damping and field force at half and full current). Requirements
on these values can fail when the geometry, the fluid or the car change.
"""

from __future__ import annotations

from mrdamper.solvers import spring, valve
from mrdamper.sysml.elements import ConstraintBlock, ConstraintUsage

from .blocks import constraint, text_input, use
from .damper_design import (GEOMETRY, GEOMETRY_UNITS, MAGNETICS, MATERIAL_BINDINGS, MATERIAL_UNITS,
                            SATURATED_FORCE_BINDINGS, geometry_of, materials_of, saturated_force)


def _realised_damping(force_off: float, force_on: float, velocity: float, stiffness: float,
                      sprung_mass: float, spring_force: float) -> dict[str, float]:
    return {
        "ratio_off": spring.realised_damping_ratio(force_off, velocity, stiffness, sprung_mass),
        "ratio_on": spring.realised_damping_ratio(force_on, velocity, stiffness, sprung_mass),
        # (4.6)-(4.7) read backwards: zeta = F / F_max, the thesis's own sizing relation
        "force_ratio_off": force_off / spring_force,
        "force_ratio_on": force_on / spring_force,
    }


def _current_for_force(required_force: float, velocity: float, viscosity: float, yield_scale: float,
                       rod_radius: float, steel_permeability: float, steel_polarization: float,
                       volume_fraction: float, magnetics: str, **geometry: float) -> dict[str, float]:
    steel, fluid = materials_of(viscosity, yield_scale, steel_permeability, steel_polarization, volume_fraction)
    design = geometry_of(**geometry, rod_radius=rod_radius)
    if magnetics != "fem":
        return {"current": valve.current_for_force(design, required_force, velocity, fluid=fluid, steel=steel)}
    from mrdamper.solvers.fem import MAX_CURRENT_A, solve_axisymmetric  # noqa: PLC0415 - scikit-fem only when chosen

    def total(current: float) -> float:
        return solve_axisymmetric(design, current, steel=steel, fluid=fluid, velocity_m_per_s=velocity,
                                  check_convergence=False).force_on_n

    # the field solution's range ends at its 2 A: a force it does not reach there is +inf, a FAIL of <= 2 A
    return {"current": valve.current_reaching(total, required_force, max_current_a=MAX_CURRENT_A)}


def _designed_damper_law(force_off: float, force_full: float, velocity: float, current: float,
                         **design: float | str) -> dict[str, float]:
    # (4.29) is linear in the flow rate: c = F_off / v exactly; F_tau at half current by the same magnetics as at full
    half = saturated_force(**design, current=current / 2.0, velocity=velocity)["force"]
    return {"viscous_damping": force_off / velocity, "field_force_half": half - force_off,
            "field_force_full": force_full - force_off}


def constraints() -> list[ConstraintBlock]:
    """The realised damping ratios, the current the required force takes and the designed damper's force law."""
    return [
        constraint("RealisedDamping", _realised_damping, name="Damping ratios the damper realises",
                   inputs={"force_off": "N", "force_on": "N", "velocity": "m/s", "stiffness": "N/m",
                           "sprung_mass": "kg", "spring_force": "N"},
                   outputs={"ratio_off": "", "ratio_on": "", "force_ratio_off": "", "force_ratio_on": ""},
                   equation="zeta = (F / v) / (2 sqrt(K_s M_s)); thesis reading zeta = F / F_max (4.6)-(4.7)"),
        constraint("CurrentForForce", _current_for_force, name="Coil current for the required force",
                   inputs={"required_force": "N", "velocity": "m/s", "viscosity": "Pa*s", "yield_scale": "",
                           "rod_radius": "m", **GEOMETRY_UNITS, "turns": "", **MATERIAL_UNITS,
                           "magnetics": text_input("magnetics", MAGNETICS)},
                   outputs={"current": "A"},
                   equation="smallest I with F_total(I, v) >= F_required, B-H circuit (4.11)-(4.31): the "
                            "reluctance network, or the axisymmetric FEM (up to its 2 A)"),
        constraint("DesignedDamperLaw", _designed_damper_law, name="Force law of the designed damper",
                   inputs={"force_off": "N", "force_full": "N", **GEOMETRY_UNITS, "turns": "", "rod_radius": "m",
                           "viscosity": "Pa*s", "yield_scale": "", "current": "A", "velocity": "m/s",
                           "saturation": "T", "magnetics": text_input("magnetics", MAGNETICS), **MATERIAL_UNITS},
                   outputs={"viscous_damping": "N*s/m", "field_force_half": "N", "field_force_full": "N"},
                   equation="F = c xdot + F_tau(I) tanh(xdot / w): c = F(0 A, v) / v (4.29); "
                            "F_tau(I) = F(I, v) - F(0 A, v) at I/2 and I (4.30)-(4.31)"),
    ]


def usages() -> list[ConstraintUsage]:
    """The realised damping of the design corner, the current for the on-state force and the
    designed damper's force law."""
    return [
        use("PAR-REALISED-DAMPING", "RealisedDamping", "MRDamper", name="realised damping ratios",
            force_off="PAR-FORCE-OFF.force", force_on="PAR-FORCE-SAT-ON.force", velocity="MRDamper.design_velocity",
            stiffness="PAR-SPRING-RATE.stiffness", sprung_mass="QuarterCar.design_corner_mass",
            spring_force="PAR-SPRING-FORCE.force"),
        use("PAR-CURRENT-FOR-FORCE", "CurrentForForce", "MRDamper.Electromagnet.Coil",
            name="coil current for the required on-state force", required_force="PAR-REQUIRED-FORCE.force_on",
            velocity="MRDamper.design_velocity", viscosity="MRDamper.Fluid.viscosity",
            yield_scale="MRDamper.Fluid.yield_scale", rod_radius="MRDamper.Geometry.Piston.rod_radius",
            turns="MRDamper.Electromagnet.Coil.turns", magnetics="MRDamper.Electromagnet.magnetics",
            **MATERIAL_BINDINGS, **GEOMETRY),
        use("PAR-DESIGNED-DAMPER", "DesignedDamperLaw", "MRDamper", name="force law of the designed damper",
            force_off="PAR-FORCE-OFF.force", force_full="PAR-FORCE-SAT-ON.force", **SATURATED_FORCE_BINDINGS),
    ]
