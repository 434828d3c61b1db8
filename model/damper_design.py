"""The MR damper's parametric chain, thesis (4.11)-(4.31), as constraint blocks and usages.

Link lengths and areas -> reluctance -> flux -> flux density (gap and steel) -> yield
stress; piston velocity -> flow -> viscous force; field force; total force. The chain is
evaluated at 0 A (off state) and at the maximum current (on state). The on-state force
with steel and fluid on their B-H curves (the nonlinear circuit) is what the force
requirement checks; the linear chain reproduces the thesis's own numbers. The unknown
constants (coil turns, coil width, viscosity, yield scale) come from the calibration node.
"""

from __future__ import annotations

from mrdamper.solvers import calibration, magnetic, optimization, valve
from mrdamper.solvers.fluid import CarlsonFluid
from mrdamper.solvers.magnetic_materials import FrohlichKennellySteel
from mrdamper.solvers.geometry import DamperGeometry
from mrdamper.sysml.elements import ConstraintBlock, ConstraintUsage

from .blocks import constraint, text_input, use
from .structure import GEOMETRY_PATHS

LINKS = range(1, 9)
GEOMETRY = {name: path for name, path in GEOMETRY_PATHS.items() if name != "rod_radius"}
GEOMETRY_UNITS = {name: "m" for name in GEOMETRY}


def _calibrate() -> dict[str, float]:
    fit = calibration.default_calibration()
    return {"coil_turns": fit.coil_turns, "coil_width": fit.coil_width_m, "viscosity": fit.viscosity_pa_s,
            "yield_scale": fit.yield_scale, "rms_relative_residual": fit.rms_relative_residual}


def _links(piston_radius: float, core_radius: float, pole_length: float, gap: float,
           cylinder_thickness: float, coil_width: float) -> dict[str, float]:
    args = (piston_radius, core_radius, pole_length, gap, cylinder_thickness)
    lengths = magnetic.link_lengths(*args, coil_width)  # (4.11)-(4.14)
    areas = magnetic.link_areas(*args)  # (4.15)-(4.22)
    return {**{f"length_{i}": lengths[i - 1] for i in LINKS}, **{f"area_{i}": areas[i - 1] for i in LINKS}}


def _reluctance(fluid_permeability: float, steel_permeability: float, **links: float) -> dict[str, float]:
    mu = {i: fluid_permeability if i - 1 in magnetic.GAP_LINKS else steel_permeability for i in LINKS}
    total = sum(magnetic.reluctance(links[f"length_{i}"], mu[i], links[f"area_{i}"]) for i in LINKS)
    return {"total": total}  # (4.23)


def _flux(turns: float, current: float, reluctance: float) -> dict[str, float]:
    return {"flux": magnetic.flux_from_mmf(turns, current, reluctance)}  # (4.24)


def _flux_densities(flux: float, saturation: float, **areas: float) -> dict[str, float]:
    steel = [abs(magnetic.flux_density(flux, areas[f"area_{i + 1}"])) for i in magnetic.STEEL_LINKS]
    return {"gap": magnetic.flux_density(flux, areas["area_2"]),  # (4.25) read as phi / A_gap
            "steel_max": max(steel), "saturated_links": float(sum(b > saturation for b in steel))}


def _yield_stress(flux_density: float, fluid_permeability: float, yield_scale: float,
                  volume_fraction: float) -> dict[str, float]:
    field = abs(flux_density) / (magnetic.MU0 * fluid_permeability)  # linear fluid, as (4.23)
    fluid = CarlsonFluid(volume_fraction=volume_fraction, yield_scale=yield_scale)
    return {"yield_stress": fluid.yield_stress_pa(field)}  # (4.28)


def _flow(piston_radius: float, rod_radius: float, velocity: float) -> dict[str, float]:
    area = valve.piston_area(piston_radius, rod_radius)  # (4.26)
    return {"piston_area": area, "flow_rate": valve.flow_rate(area, velocity)}  # (4.27)


def _viscous(viscosity: float, flow_rate: float, pole_length: float, coil_width: float, piston_area: float,
             piston_radius: float, gap: float) -> dict[str, float]:
    width = valve.gap_width(piston_radius, gap)
    return {"force": valve.viscous_force(viscosity, flow_rate, 2 * pole_length + coil_width, piston_area,
                                         width, gap)}  # (4.29)


def _field(flow_rate: float, viscosity: float, piston_radius: float, gap: float, yield_stress: float,
           pole_length: float, piston_area: float, velocity: float) -> dict[str, float]:
    width = valve.gap_width(piston_radius, gap)
    c = valve.field_coefficient(flow_rate, viscosity, width, gap, yield_stress)  # (4.30)
    return {"coefficient": c, "force": valve.field_force(c, yield_stress, pole_length, piston_area, gap, velocity)}


def _total(viscous: float, field: float) -> dict[str, float]:
    return {"force": viscous + field}  # (4.31)


def geometry_of(piston_radius: float, core_radius: float, pole_length: float, gap: float,
                cylinder_thickness: float, coil_width: float, turns: float, rod_radius: float | None = None
                ) -> DamperGeometry:
    """The solver's geometry from the model's values (m; turns a count)."""
    return DamperGeometry(piston_radius_m=piston_radius, core_radius_m=core_radius, pole_length_m=pole_length,
                          gap_m=gap, cylinder_thickness_m=cylinder_thickness, coil_width_m=coil_width,
                          coil_turns=turns, rod_radius_m=rod_radius)


# the materials of the B-H circuit: the steel's Frohlich-Kennelly curve (initial mu_r, J_s) and the
# fluid's iron volume fraction (Carlson's yield stress and B-H curve)
MATERIAL_UNITS = {"steel_permeability": "", "steel_polarization": "T", "volume_fraction": ""}
MATERIAL_BINDINGS = {"steel_permeability": "MRDamper.Electromagnet.Core.relative_permeability",
                     "steel_polarization": "MRDamper.Electromagnet.Core.saturation_polarization",
                     "volume_fraction": "MRDamper.Fluid.volume_fraction"}


def materials_of(viscosity: float, yield_scale: float, steel_permeability: float, steel_polarization: float,
                 volume_fraction: float) -> tuple[FrohlichKennellySteel, CarlsonFluid]:
    """The steel (initial relative permeability, saturation polarization J_s in T) and the MR fluid
    (viscosity in Pa s, yield scale, iron volume fraction) of the B-H circuit from the model's values."""
    steel = FrohlichKennellySteel(initial_relative_permeability=steel_permeability,
                                  saturation_polarization_t=steel_polarization)
    return steel, CarlsonFluid(volume_fraction=volume_fraction, viscosity_pa_s=viscosity, yield_scale=yield_scale)


# what the on-state force with saturation reads (PAR-FORCE-SAT-ON, and the designed damper's force law)
SATURATED_FORCE_BINDINGS = {**MATERIAL_BINDINGS,
    "turns": "MRDamper.Electromagnet.Coil.turns", "rod_radius": "MRDamper.Geometry.Piston.rod_radius",
    "viscosity": "MRDamper.Fluid.viscosity", "yield_scale": "MRDamper.Fluid.yield_scale",
    "current": "MRDamper.Electromagnet.Coil.max_current", "velocity": "MRDamper.design_velocity",
    "saturation": "MRDamper.Electromagnet.Core.saturation_flux_density",
    "magnetics": "MRDamper.Electromagnet.magnetics", **GEOMETRY}
MAGNETICS = ("reluctance", "fem")  # the B-H network (fast, default) or the axisymmetric field solution


def saturated_force(piston_radius: float, core_radius: float, pole_length: float, gap: float,
                     cylinder_thickness: float, coil_width: float, turns: float, rod_radius: float,
                     viscosity: float, yield_scale: float, current: float, velocity: float,
                     saturation: float, magnetics: str, steel_permeability: float, steel_polarization: float,
                     volume_fraction: float) -> dict[str, float]:
    """Total force (N) at a current (A) and velocity (m/s), gap flux density and largest steel flux
    density (T), and the number of steel links above ``saturation`` (T), by the B-H network or
    the FEM (``magnetics``), with the materials of :func:`materials_of`; lengths in m, viscosity
    in Pa s."""
    geometry = geometry_of(piston_radius, core_radius, pole_length, gap, cylinder_thickness, coil_width, turns,
                           rod_radius)
    steel, fluid = materials_of(viscosity, yield_scale, steel_permeability, steel_polarization, volume_fraction)
    if magnetics == "fem":
        from mrdamper.solvers.fem import solve_axisymmetric  # noqa: PLC0415 - scikit-fem only when chosen

        field = solve_axisymmetric(geometry, current, steel=steel, fluid=fluid, velocity_m_per_s=velocity,
                                   check_convergence=False)
        steel = field.steel_mean_flux_density_t.values()  # section means, as the network's links
        return {"force": field.force_on_n, "gap_flux_density": field.gap_flux_density_t,
                "steel_max": field.steel_section_max_t, "saturated_links": float(sum(b > saturation for b in steel))}
    result = valve.damper_force(geometry, current, velocity, fluid=fluid, magnetic_model="nonlinear", steel=steel)
    circuit = result.magnetic
    return {"force": result.total_n, "gap_flux_density": circuit.gap_flux_density_t,
            "steel_max": circuit.steel_max_flux_density_t,
            "saturated_links": float(sum(b > saturation for b in
                                         (abs(circuit.link_flux_density_t[i]) for i in magnetic.STEEL_LINKS)))}


# the design envelope of R, Rc, L, g and t: a model value at each end (model/structure.envelope_values)
ENVELOPE = {f"{name}_{end}": f"MRDamper.Geometry.{name}_{end}" for name in GEOMETRY if name != "coil_width"
            for end in ("min", "max")}


def _envelope(piston_radius: float, core_radius: float, pole_length: float, gap: float,
              cylinder_thickness: float, coil_width: float, turns: float, current: float,
              fill_factor: float, **envelope: float) -> dict[str, float]:
    geometry = geometry_of(piston_radius, core_radius, pole_length, gap, cylinder_thickness, coil_width, turns)
    design = {"piston_radius": piston_radius, "core_radius": core_radius, "pole_length": pole_length, "gap": gap,
              "cylinder_thickness": cylinder_thickness}
    margins = [min(x - envelope[f"{name}_min"], envelope[f"{name}_max"] - x) for name, x in design.items()]
    return {"min_margin": min(margins), "outer_diameter": optimization.outer_diameter(geometry),
            "coil_current_density": optimization.coil_current_density(geometry, current, fill_factor=fill_factor)}


def _margin(capacity: float, demand: float) -> dict[str, float]:
    return {"margin": capacity - abs(demand), "ratio": capacity / abs(demand)}


_LINK_OUT = {**{f"length_{i}": "m" for i in LINKS}, **{f"area_{i}": "m^2" for i in LINKS}}


def constraints() -> list[ConstraintBlock]:
    """The constraint blocks of the damper chain (4.11)-(4.31): calibration, links, reluctance, flux,
    flux densities, yield stress, flow, viscous, field and total force, the force with B-H
    saturation (reluctance network or FEM), the design envelope and the force capacity."""
    return [
        constraint("Calibration", _calibrate, name="Calibration of the unprinted constants",
                   inputs={}, outputs={"coil_turns": "", "coil_width": "m", "viscosity": "Pa*s",
                                       "yield_scale": "", "rms_relative_residual": ""},
                   equation="least squares of (4.29)-(4.31) to Tables 4.1/4.2 and B = 1.3039 T at 2 A"),
        constraint("MagneticLinks", _links, name="Magnetic link lengths and areas", inputs=GEOMETRY_UNITS,
                   outputs=_LINK_OUT, equation="(4.11)-(4.22); A4 as the annulus of the cylinder wall"),
        constraint("Reluctance", _reluctance, name="Total reluctance",
                   inputs={"fluid_permeability": "", "steel_permeability": "", **_LINK_OUT},
                   outputs={"total": "A/Wb"}, equation="M_t = sum L_i / (mu0 mu_i A_i)  (4.23)"),
        constraint("Flux", _flux, name="Magnetic flux", inputs={"turns": "", "current": "A", "reluctance": "A/Wb"},
                   outputs={"flux": "Wb"}, equation="phi = N I / M_t  (4.24)"),
        constraint("FluxDensity", _flux_densities, name="Flux density in gap and steel",
                   inputs={"flux": "Wb", "saturation": "T", **{f"area_{i}": "m^2" for i in LINKS}},
                   outputs={"gap": "T", "steel_max": "T", "saturated_links": ""},
                   equation="B_i = phi / A_i  (4.25, read as phi / A)"),
        constraint("YieldStress", _yield_stress, name="MR fluid yield stress",
                   inputs={"flux_density": "T", "fluid_permeability": "", "yield_scale": "", "volume_fraction": ""},
                   outputs={"yield_stress": "Pa"},
                   equation="tau_y = s 271700 phi^1.5239 tanh(6.33e-6 H)  (4.28, Carlson MRF-132DG fit)"),
        constraint("FlowRate", _flow, name="Piston area and flow rate",
                   inputs={"piston_radius": "m", "rod_radius": "m", "velocity": "m/s"},
                   outputs={"piston_area": "m^2", "flow_rate": "m^3/s"},
                   equation="A_p = pi (R^2 - r_rod^2); Q = A_p v  (4.26)-(4.27)"),
        constraint("ViscousForce", _viscous, name="Viscous damping force",
                   inputs={"viscosity": "Pa*s", "flow_rate": "m^3/s", "pole_length": "m", "coil_width": "m",
                           "piston_area": "m^2", "piston_radius": "m", "gap": "m"},
                   outputs={"force": "N"}, equation="F_eta = [1 + w g v / 2Q] 12 eta Q (2L + z) A_p / (w g^3)  (4.29)"),
        constraint("FieldForce", _field, name="Field-dependent damping force",
                   inputs={"flow_rate": "m^3/s", "viscosity": "Pa*s", "piston_radius": "m", "gap": "m",
                           "yield_stress": "Pa", "pole_length": "m", "piston_area": "m^2", "velocity": "m/s"},
                   outputs={"coefficient": "", "force": "N"},
                   equation="F_tau = [2.07 + 12 Q eta / (12 Q eta + 0.4 w g^2 tau_y)] tau_y L A_p / g  (4.30)"),
        constraint("TotalForce", _total, name="Total damping force", inputs={"viscous": "N", "field": "N"},
                   outputs={"force": "N"}, equation="F_mr = F_eta + F_tau  (4.31)"),
        constraint("SaturatedDamperForce", saturated_force, name="Damper force with B-H saturation",
                   inputs={**GEOMETRY_UNITS, "turns": "", "rod_radius": "m", "viscosity": "Pa*s", "yield_scale": "",
                           "current": "A", "velocity": "m/s", "saturation": "T",
                           "magnetics": text_input("magnetics", MAGNETICS), **MATERIAL_UNITS},
                   outputs={"force": "N", "gap_flux_density": "T", "steel_max": "T", "saturated_links": ""},
                   equation="(4.11)-(4.31) with steel and fluid on B-H curves: the reluctance network, or the "
                            "axisymmetric FEM (steel as section means)"),
        constraint("DesignEnvelope", _envelope, name="Design envelope and coil loading",
                   inputs={**GEOMETRY_UNITS, "turns": "", "current": "A", "fill_factor": "",
                           **{name: "m" for name in ENVELOPE}},
                   outputs={"min_margin": "m", "outer_diameter": "m", "coil_current_density": "A/m^2"},
                   equation="distance of R, Rc, L, g, t to the envelope; D = 2 (R + g + t); J = N I / (k (R - Rc) z)"),
        constraint("ForceCapacity", _margin, name="Force capacity against demand",
                   inputs={"capacity": "N", "demand": "N"}, outputs={"margin": "N", "ratio": ""},
                   equation="margin = F_capacity - |F_demand|"),
    ]


def _state_chain(state: str, current: dict[str, str]) -> list[ConstraintUsage]:
    """Flux -> flux densities -> yield stress -> field force -> total force at one current."""
    areas = {f"area_{i}": f"PAR-LINKS.area_{i}" for i in LINKS}
    s = state.upper()
    flux_current = current.get("binding")
    flux = (use(f"PAR-FLUX-{s}", "Flux", "MRDamper.Electromagnet", name=f"flux, {state} state",
                turns="MRDamper.Electromagnet.Coil.turns", current=flux_current, reluctance="PAR-RELUCTANCE.total")
            if flux_current else
            use(f"PAR-FLUX-{s}", "Flux", "MRDamper.Electromagnet", name=f"flux, {state} state",
                constants={"current": current["constant"]}, turns="MRDamper.Electromagnet.Coil.turns",
                reluctance="PAR-RELUCTANCE.total"))
    return [
        flux,
        use(f"PAR-B-{s}", "FluxDensity", "MRDamper.Geometry.Gap", name=f"flux densities, {state} state",
            flux=f"PAR-FLUX-{s}.flux", saturation="MRDamper.Electromagnet.Core.saturation_flux_density", **areas),
        use(f"PAR-YIELD-{s}", "YieldStress", "MRDamper.Fluid", name=f"yield stress, {state} state",
            flux_density=f"PAR-B-{s}.gap", fluid_permeability="MRDamper.Fluid.relative_permeability",
            yield_scale="MRDamper.Fluid.yield_scale", volume_fraction="MRDamper.Fluid.volume_fraction"),
        use(f"PAR-FIELD-{s}", "FieldForce", "MRDamper.Geometry.Gap", name=f"field force, {state} state",
            flow_rate="PAR-FLOW.flow_rate", viscosity="MRDamper.Fluid.viscosity",
            piston_radius=GEOMETRY["piston_radius"], gap=GEOMETRY["gap"], yield_stress=f"PAR-YIELD-{s}.yield_stress",
            pole_length=GEOMETRY["pole_length"], piston_area="PAR-FLOW.piston_area",
            velocity="MRDamper.design_velocity"),
        use(f"PAR-FORCE-{s}", "TotalForce", "MRDamper", name=f"total force, {state} state",
            viscous="PAR-VISCOUS.force", field=f"PAR-FIELD-{s}.force"),
    ]


def usages() -> list[ConstraintUsage]:
    """The usages of the damper chain on the damper's blocks: the links, reluctance, flow and viscous
    force once, the flux-to-force chain at 0 A and at the maximum current, the envelope and the
    on-state force with B-H saturation (its solver chosen by ``MRDamper.Electromagnet.magnetics``)."""
    return [
        use("PAR-CALIBRATION", "Calibration", "MRDamper", name="calibrated constants",
            coil_turns="MRDamper.Electromagnet.Coil.turns", viscosity="MRDamper.Fluid.viscosity",
            yield_scale="MRDamper.Fluid.yield_scale"),
        use("PAR-LINKS", "MagneticLinks", "MRDamper.Electromagnet", name="magnetic links", **GEOMETRY),
        use("PAR-RELUCTANCE", "Reluctance", "MRDamper.Electromagnet", name="total reluctance",
            fluid_permeability="MRDamper.Fluid.relative_permeability",
            steel_permeability="MRDamper.Electromagnet.Core.relative_permeability",
            **{f"length_{i}": f"PAR-LINKS.length_{i}" for i in LINKS},
            **{f"area_{i}": f"PAR-LINKS.area_{i}" for i in LINKS}),
        use("PAR-FLOW", "FlowRate", "MRDamper.Geometry.Piston", name="piston area and flow",
            piston_radius=GEOMETRY["piston_radius"], rod_radius="MRDamper.Geometry.Piston.rod_radius",
            velocity="MRDamper.design_velocity"),
        use("PAR-VISCOUS", "ViscousForce", "MRDamper.Geometry.Gap", name="viscous force",
            viscosity="MRDamper.Fluid.viscosity", flow_rate="PAR-FLOW.flow_rate",
            pole_length=GEOMETRY["pole_length"], coil_width=GEOMETRY["coil_width"],
            piston_area="PAR-FLOW.piston_area", piston_radius=GEOMETRY["piston_radius"], gap=GEOMETRY["gap"]),
        *_state_chain("off", {"constant": "0 A"}),
        *_state_chain("on", {"binding": "MRDamper.Electromagnet.Coil.max_current"}),
        use("PAR-ENVELOPE", "DesignEnvelope", "MRDamper.Geometry", name="design envelope",
            turns="MRDamper.Electromagnet.Coil.turns", current="MRDamper.Electromagnet.Coil.max_current",
            fill_factor="MRDamper.Electromagnet.Coil.fill_factor", **ENVELOPE, **GEOMETRY),
        use("PAR-FORCE-SAT-ON", "SaturatedDamperForce", "MRDamper", name="on-state force with saturation",
            **SATURATED_FORCE_BINDINGS),
    ]
