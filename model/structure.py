"""BDD (thesis 7.3.2): the blocks of the MR suspension, their parts and value properties.

Quarter-car values are thesis Table 2.1 (cs = 350 N s/m, the value the identified
matrix (5.2) implies; Table 2.1 prints 320). The design-sizing corner mass and motion
ratio of section 4.3 are not printed in the thesis; only Ms*MR^2 enters (4.3), and
Ms*MR^2 = 508.8 kg reproduces the printed 3306 N. We take MR = 1 (the chapter-2 quarter
car mounts the damper at the wheel) and Ms = 508.8 kg, a back-solved assumption stated
in docs/reproduction-design.md, not a measurement.
"""

from __future__ import annotations

from mrdamper.solvers import semi_active
from mrdamper.solvers.geometry import DEFAULT_BOUNDS_M, MM, SYMBOLS
from mrdamper.solvers import calibration
from mrdamper.solvers.fluid import CarlsonFluid
from mrdamper.solvers.magnetic_materials import STEEL_RELATIVE_PERMEABILITY, FrohlichKennellySteel
from mrdamper.solvers.design_limits import COIL_FILL_FACTOR
from mrdamper.solvers.optimization import COIL_WIDTH_ENVELOPE_M, DESIGN_ENVELOPE_M
from mrdamper.sysml.elements import Block, Part, ValueProperty

from .blocks import value
from .damper_models import damper_model_blocks, damper_model_parts
from .interconnection import CONNECTORS, PORTS
from .scenario import road_blocks, road_parts

INCH = 0.0254


def _block(id: str, name: str, doc: str, parts: dict[str, str] | None = None, values=()) -> Block:
    return Block(
        id=id, name=name, doc=doc,
        parts=[Part(name=n, type=t) for n, t in (parts or {}).items()],
        ports=PORTS.get(id, []), connectors=CONNECTORS.get(id, []), values=list(values),
    )


def _design_value(name: str, variable: str) -> ValueProperty:
    """A geometric design variable: its symbol and envelope are the solver's (one declaration)."""
    symbol = SYMBOLS[variable]
    low, high = DESIGN_ENVELOPE_M[variable]
    box_low, box_high = DEFAULT_BOUNDS_M[variable]
    return value(name, "m", None, f"{symbol}; envelope {low / MM:g}-{high / MM:g} mm (thesis box "
                 f"{box_low / MM:g}-{box_high / MM:g}): a value outside it fails REQ-CMP-004",
                 domain="positive")


def envelope_values() -> list[ValueProperty]:
    """The design envelope of R, Rc, L, g and t (``<variable>_min``, ``<variable>_max``, m): what
    REQ-CMP-004 judges the geometry against and the optimizer searches in."""
    found = []
    for variable, (low, high) in DESIGN_ENVELOPE_M.items():
        name = variable.removesuffix("_m")
        found += [value(f"{name}_{end}", "m", bound, f"{which} end of the design envelope of {SYMBOLS[variable]} "
                        "(docs/reproduction-design.md)", domain="positive")
                  for end, which, bound in (("min", "lower", low), ("max", "upper", high))]
    return found


GEOMETRY_PATHS = {"piston_radius": "MRDamper.Geometry.Piston.radius",
                  "core_radius": "MRDamper.Geometry.Piston.core_radius",
                  "pole_length": "MRDamper.Geometry.Piston.pole_length",
                  "gap": "MRDamper.Geometry.Gap.thickness",
                  "cylinder_thickness": "MRDamper.Geometry.Cylinder.thickness",
                  "coil_width": "MRDamper.Electromagnet.Coil.width",
                  "rod_radius": "MRDamper.Geometry.Piston.rod_radius"}


def blocks() -> list[Block]:
    """Every block of the model; the design variables are set by a variant (variants/*.yaml)."""
    return [
        _block("MRSuspension", "MR suspension", "Quarter-car suspension with a magnetorheological damper.",
               {"quarter_car": "QuarterCar", "road": "Road", "controller": "Controller", "damper": "MRDamper",
                "damper_model": "DamperModel"}),
        _block("QuarterCar", "Quarter car", "Two-mass quarter-car plant, thesis (2.1)-(2.8), Table 2.1.",
               {"sprung_mass": "QuarterCar.SprungMass", "unsprung_mass": "QuarterCar.UnsprungMass",
                "spring": "QuarterCar.Spring", "tire": "QuarterCar.Tire"},
               [value("suspension_damping", "N*s/m", 350.0, "passive suspension damping cs (5.2) reading",
                      domain="non-negative"),
                value("design_corner_mass", "kg", 508.8, "corner mass for spring sizing (4.3), back-solved"),
                value("motion_ratio", "", 1.0, "damper-to-wheel motion ratio MR (4.2)"),
                value("ride_frequency_target", "Hz", 1.2, "design ride frequency, thesis 4.3"),
                value("damping_ratio_min", "", 0.25, "minimum damping ratio (4.6)"),
                value("damping_ratio_max", "", 0.65, "maximum damping ratio (4.7)"),
                value("settling_band", "percent", 2.0, "the band a step response is counted settled within, "
                      "of the step's height: the 2 % settling time of thesis 8.1 (REQ-SYS-011, REQ-SYS-019)",
                      domain="positive")]),
        _block("QuarterCar.SprungMass", "Sprung mass", "Vehicle body share of one corner.",
               values=[value("mass", "kg", 2500.0, "ms, Table 2.1", domain="positive")]),
        _block("QuarterCar.UnsprungMass", "Unsprung mass", "Wheel, hub and axle share.",
               values=[value("mass", "kg", 320.0, "mu, Table 2.1", domain="positive")]),
        _block("QuarterCar.Spring", "Suspension spring", "Coil spring between body and wheel.",
               values=[value("stiffness", "N/m", 80000.0, "ks, Table 2.1", domain="positive"),
                       value("free_length", "m", 15 * INCH, "free length 15 in, thesis 4.3"),
                       value("deflected_length", "m", 10.5 * INCH, "length at 4.5 in deflection")]),
        _block("QuarterCar.Tire", "Tire", "Tire as a spring and damper to the road.",
               values=[value("stiffness", "N/m", 500000.0, "kt, Table 2.1", domain="positive"),
                       value("damping", "N*s/m", 15020.0, "ct, Table 2.1", domain="non-negative")]),
        _block("Road", "Road", "Road profile input, thesis 3.1: one part per road the analyses drive over.",
               road_parts(),
               [value("bump_amplitude", "m", 0.07, "design bump amplitude, thesis 4.3 (5-10 cm)"),
                value("bump_frequency", "Hz", 1.2, "design bump frequency, thesis 4.3")]),
        *road_blocks(),
        _block("DamperModel", "Damper models", "Dynamic force laws of the damper, thesis chapter 2: one part per "
               "named parameter set the analyses can simulate.", damper_model_parts()),
        *damper_model_blocks(),
        _block("Controller", "Controller", "Suspension controller commanding the coil current.",
               values=[value("max_current", "A", semi_active.MAX_CURRENT_A, "current range 0-2 A, thesis 4.3",
                             domain="positive"),
                       value("volts_per_amp", "V/A", semi_active.VOLTS_PER_AMP, "driver command mapping "
                             "0-2 A <-> 0-5 V (the Bouc-Wen model's v of Table 2.4)", domain="positive"),
                       value("lag", "s", semi_active.DEFAULT_LAG_S, "MR damper response time, thesis 2.3 "
                             "(below 5 ms): the command filter eta = 1 / lag", domain="positive"),
                       value("skyhook_damping", "N*s/m", semi_active.DEFAULT_SKYHOOK_NS_PER_M, "continuous "
                             "skyhook gain c_sky: the K_d of the PID designed for the thesis car and its 2184 N "
                             "damper (pid.design_pid()'s defaults), not of PAR-PID-DESIGN (12080 for the "
                             "optimized damper)", domain="non-negative"),
                       value("groundhook_damping", "N*s/m", semi_active.DEFAULT_GROUNDHOOK_NS_PER_M,
                             "continuous groundhook gain c_ground: C0a of Table 2.4", domain="non-negative")]),
        _block("MRDamper", "MR damper", "Monotube magnetorheological damper, thesis chapter 4.",
               {"electromagnet": "MRDamper.Electromagnet", "fluid": "MRDamper.Fluid",
                "geometry": "MRDamper.Geometry", "motion": "MRDamper.MotionModule"},
               [value("design_velocity", "m/s", 0.5, "piston velocity for the force range, thesis 4.4"),
                value("pre_yield_velocity", "m/s", 0.02, "velocity w of the pre-yield region of the damper's force "
                      "law F_tau tanh(xdot / w) (the bi-viscous model's pre-yield region, Stanway et al. 1996; "
                      "Wereley et al. 1998): pre-yield damping F_tau / w", domain="positive")]),
        _block("MRDamper.Electromagnet", "Electromagnet", "Coil around a steel core driving flux across the gap.",
               {"coil": "MRDamper.Electromagnet.Coil", "core": "MRDamper.Electromagnet.Core"},
               [ValueProperty(name="magnetics", default="reluctance", choices=("reluctance", "fem"),
                              doc="solver of the on-state circuit: the B-H reluctance network (fast) or the "
                                  "axisymmetric nonlinear FEM (docs/fem.md); a variant may choose")]),
        _block("MRDamper.Electromagnet.Coil", "Coil", "Excitation coil; turns calibrated (THESIS-NOTES).",
               values=[value("max_current", "A", 2.0, "full excitation current, thesis 4.2"),
                       value("turns", "", None, "N, calibrated (PAR-CALIBRATION)"),
                       value("fill_factor", "", COIL_FILL_FACTOR, "k, the copper's share of the coil window's "
                             "cross-section (R - Rc) z: the current density is N I / (k (R - Rc) z)",
                             (0.0, 1.0), domain="positive"),
                       value("width", "m", calibration.DEFAULT_COIL_WIDTH_M,
                             "z, the coil window's axial width: the calibration's coil of the thesis piston "
                             "(calibration.DEFAULT_COIL_WIDTH_M); the optimized and robust variants choose "
                             f"it within {COIL_WIDTH_ENVELOPE_M[0] / MM:g}-{COIL_WIDTH_ENVELOPE_M[1] / MM:g} mm",
                             (COIL_WIDTH_ENVELOPE_M[0], COIL_WIDTH_ENVELOPE_M[1]))]),
        _block("MRDamper.Electromagnet.Core", "Core", "Low-carbon steel magnetic links.",
               values=[value("relative_permeability", "", STEEL_RELATIVE_PERMEABILITY, "mu_s, thesis 4.3: the "
                             "linear circuit's, and the initial permeability of the B-H curve", domain="positive"),
                       value("saturation_polarization", "T", FrohlichKennellySteel.saturation_polarization_t,
                             "J_s of the steel's Frohlich-Kennelly B-H curve: AISI 1010/1018 low-carbon steel "
                             "(pure iron 2.15 T, Bozorth 1951)", domain="positive"),
                       value("saturation_flux_density", "T", 1.5, "low-carbon steel knee: a link above it "
                             "counts as saturated (saturated_links)")]),
        _block("MRDamper.Fluid", "MR fluid", "Lord MRF-132DG magnetorheological fluid.",
               values=[value("relative_permeability", "", 5.5, "mu_mr, thesis 4.3"),
                       value("viscosity", "Pa*s", None, "effective viscosity, calibrated (datasheet 0.112)"),
                       value("yield_scale", "", None, "scale on Carlson's yield-stress fit, calibrated"),
                       value("volume_fraction", "", CarlsonFluid.volume_fraction, "iron volume fraction phi of "
                             "Carlson's yield stress (4.28) and B-H curve: MRF-132DG (LORD DS7015)",
                             domain="positive"),
                       value("max_flux_density", "T", 1.5, "Bmax of (4.34): MRF-132DG near saturation")]),
        _block("MRDamper.Geometry", "Damper geometry", "Piston, cylinder and the annular gap, Figure 4.1.",
               {"piston": "MRDamper.Geometry.Piston", "cylinder": "MRDamper.Geometry.Cylinder",
                "gap": "MRDamper.Geometry.Gap"}, envelope_values()),
        _block("MRDamper.Geometry.Piston", "Piston", "Piston with the coil in its core.",
               values=[_design_value("radius", "piston_radius_m"),
                       _design_value("core_radius", "core_radius_m"),
                       _design_value("pole_length", "pole_length_m"),
                       value("rod_radius", "m", None, "piston rod, Rc / 2: read from Rc^2/4 of (4.26)")]),
        _block("MRDamper.Geometry.Cylinder", "Cylinder", "Damper tube, the outer flux return.",
               values=[_design_value("thickness", "cylinder_thickness_m")]),
        _block("MRDamper.Geometry.Gap", "Annular gap", "MR valve between piston and cylinder.",
               values=[_design_value("thickness", "gap_m")]),
        _block("MRDamper.MotionModule", "Piston displacement and velocity module",
               "Relates suspension motion to piston stroke and velocity, thesis (4.8)-(4.10)."),
    ]
