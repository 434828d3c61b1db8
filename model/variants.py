"""Values of the model that a variant computes instead of stating (``generate:`` in variants/).

``optimized-geometry``: the saturation-aware optimizer's design
(:func:`mrdamper.solvers.optimization.optimized_geometry`, deterministic), never typed in;
docs/reproduction-design.md explains why it lies outside the thesis's search box. Its force
targets come from the model's values (:func:`design_targets`), so a heavier corner or another
damping-ratio limit redesigns the damper; its limits come from the coil's current and the
requirements' thresholds (:func:`design_limits`), so a smaller package redesigns it too. The
search takes seconds, so its result is kept in the evaluation cache folder, content-addressed
by those targets and limits and the source of the solvers (any change of the optimizer or the
physics it calls reruns it). The variants themselves are data: ``variants/*.yaml``.
"""

from __future__ import annotations

import hashlib
from collections.abc import Callable
from pathlib import Path

from mrdamper.solvers import optimization, robust_design, spring
from mrdamper.solvers.design_limits import DesignLimits
from mrdamper.solvers.geometry import DESIGN_VARIABLES
from mrdamper.sysml.disk_cache import EvaluationCache, project_cache_folder, source_digest

from .damper_design import ENVELOPE
from .design_tolerances import study_tolerances
from .structure import GEOMETRY_PATHS

ModelValue = Callable[[str, str], float]  # read(value path, unit): what a generator is given

SOURCE = "computed by mrdamper.solvers.optimization.optimized_geometry (saturation-aware optimum)"


#: what the optimizer's force targets are made of: model value path and the unit it is read in
TARGET_VALUES = {"ride_frequency": ("QuarterCar.ride_frequency_target", "Hz"),
                 "corner_mass": ("QuarterCar.design_corner_mass", "kg"),
                 "motion_ratio": ("QuarterCar.motion_ratio", ""),
                 "ratio_min": ("QuarterCar.damping_ratio_min", ""),
                 "ratio_max": ("QuarterCar.damping_ratio_max", ""),
                 "velocity": ("MRDamper.design_velocity", "m/s")}


def design_targets(read: ModelValue) -> tuple[tuple[float, float], float]:
    """((off-state minimum, on-state minimum) in N, design velocity in m/s) from the model's
    values: the forces whose damping F / v gives the design corner the model's damping-ratio
    limits as c / c_crit (the reading PAR-REALISED-DAMPING checks, REQ-SYS-003/004)."""
    v = {name: read(path, unit) for name, (path, unit) in TARGET_VALUES.items()}
    forces = spring.realised_force_range(v["velocity"], ride_frequency_hz=v["ride_frequency"],
                                         mass_kg=v["corner_mass"], motion_ratio=v["motion_ratio"],
                                         damping_ratios=(v["ratio_min"], v["ratio_max"]))
    return forces, v["velocity"]


#: the envelope's variables in the order of DesignLimits.envelope_m (geometry.DESIGN_VARIABLES, without "_m")
ENVELOPE_ORDER = tuple(variable.removesuffix("_m") for variable in DESIGN_VARIABLES)
#: what a design must keep (a field of DesignLimits): the model value or requirement (its threshold) and the unit
LIMIT_VALUES = {"max_current_a": ("MRDamper.Electromagnet.Coil.max_current", "A"),
                "max_gap_flux_density_t": ("REQ-CMP-002", "T"),
                "max_steel_flux_density_t": ("REQ-CMP-003", "T"),
                "max_outer_diameter_m": ("REQ-CMP-005", "m"),
                "max_coil_current_density_a_per_m2": ("REQ-CMP-006", "A/m^2"),
                "coil_fill_factor": ("MRDamper.Electromagnet.Coil.fill_factor", ""),
                "steel_relative_permeability": ("MRDamper.Electromagnet.Core.relative_permeability", ""),
                "steel_polarization_t": ("MRDamper.Electromagnet.Core.saturation_polarization", "T"),
                "fluid_volume_fraction": ("MRDamper.Fluid.volume_fraction", "")}


def design_limits(read: ModelValue) -> DesignLimits:
    """The limits of the design: the coil's full current and the thresholds of the requirements
    on the gap and steel flux densities, the package diameter and the coil current density (with
    the coil's fill factor, which that density is computed with), the design envelope, and the
    steel and fluid values of the B-H circuit the design is computed with."""
    envelope = tuple((read(ENVELOPE[f"{name}_min"], "m"), read(ENVELOPE[f"{name}_max"], "m"))
                     for name in ENVELOPE_ORDER)
    return DesignLimits(**{name: read(path, unit) for name, (path, unit) in LIMIT_VALUES.items()},
                        envelope_m=envelope)


def _cached(name: str, inputs: object, compute: Callable[[], dict[str, float]]) -> dict[str, float]:
    cache = EvaluationCache(project_cache_folder(Path(__file__).resolve().parents[1]))
    text = f"generator:{name}:{inputs!r}:" + source_digest([Path(optimization.__file__).resolve().parent])
    key = f"generator-{name}-" + hashlib.sha256(text.encode()).hexdigest()  # a file name of bounded length
    hit = cache.get(key)
    if hit is not None:
        return dict(hit[0])
    values = compute()
    cache.put(key, (values, {}, {}))
    return values


def optimized_geometry(read: ModelValue) -> dict[str, tuple[float, str, str]]:
    """{value path: (metres, "m", source)} of the optimized design variables and rod radius,
    for the force targets of :func:`design_targets` and the limits of :func:`design_limits`."""
    forces, velocity = design_targets(read)
    limits = design_limits(read)
    values = _cached("optimized-geometry", (forces, velocity, limits),
                     lambda: optimization.optimized_geometry(forces, velocity, limits).design_lengths())
    return {GEOMETRY_PATHS[name]: (value, "m", SOURCE) for name, value in values.items()}


def robust_geometry(read: ModelValue) -> dict[str, tuple[float, str, str]]:
    """{value path: (metres, "m", source)} of the chance-constrained design
    (:func:`mrdamper.solvers.robust_design.robust_design`: every constraint kept with k-sigma
    margins under the tolerances of the project's default study, :func:`~model.design_tolerances.
    study_tolerances`, checked by sampling), for the force targets of :func:`design_targets` and
    the limits of :func:`design_limits`; the tolerances are part of the cache key."""
    forces, velocity = design_targets(read)
    limits = design_limits(read)
    tolerances = study_tolerances()

    def compute() -> dict[str, float]:
        generated = robust_design.generated_geometry(GEOMETRY_PATHS, tolerances, forces, velocity, limits)
        return {path: value for path, (value, _, _) in generated.items()}

    values = _cached("robust-geometry", (forces, velocity, limits, tolerances), compute)
    return {path: (value, "m", robust_design.SOURCE) for path, value in values.items()}


GENERATORS = {"optimized-geometry": optimized_geometry, "robust-geometry": robust_geometry}
