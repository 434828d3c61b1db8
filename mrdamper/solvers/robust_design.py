"""Chance-constrained design: the saturation-aware optimizer rerun with k-sigma margins.

The deterministic optimum (:func:`mrdamper.solvers.optimization.optimized_design`) sits on its
constraints (outer diameter, coil current density, off-state force cap), so any machining
tolerance or fluid batch spread flips about half of them. Here each constraint of
:func:`~mrdamper.solvers.optimization.saturation_aware_problem` is met with a margin of k
standard deviations of that constraint's margin under given :class:`Tolerances`, estimated by
sampling (not by linearization):

1. sample the tolerances at the current design and take, per constraint, the shift
   ``max(0, m_nominal - mean(m)) + k std(m)`` (the first term is the bias of one-sided inputs:
   a warm coil only lowers the current); a margin the warm coil raises (flux densities, current
   density) is sampled with a cold coil, its worst end (:func:`margin_shifts`);
2. rerun :func:`~mrdamper.solvers.optimization.optimize` on the problem with each limit moved
   inward by its shift: F_off >= F_min + s, F_on >= F_on,min + s, B_gap and B_steel <= B_max - s,
   J <= J_max - s, D <= D_max - s (the :class:`~mrdamper.solvers.design_limits.DesignLimits`; by
   default 1.5 T, 12 A/mm^2, 80 mm), every design variable k sigma inside the envelope. The
   off-state cap (the 5 % window of section 4.2, a ride-comfort preference, no requirement)
   follows the raised floor: cap = 1.05 x (F_min + s);
3. repeat from 1 at the new design, each shift the larger of its old and new values (so the
   shifts only grow and the loop cannot cycle; the off-state cap follows the floor), until no
   shift of the new design exceeds those it was optimized for by more than ``rtol`` (the
   spreads depend on the design); then check the final design by a fresh sample: the fraction
   of samples meeting each constraint.

The tolerances are SI numbers here (solvers know no YAML) and have no default: the project's
``robust`` variant reads them from its default study, ``robustness/default.yaml``, where they
are stated with their sources (``model/design_tolerances.py``). This module's sampler is
deliberately plain (normal geometry and fluid, the two correlated pairs by their 2 x 2 Cholesky
factors, uniform coil temperature rise); ``mrdamper robust`` checks the design again through the
whole model with the study's exact distributions.
"""

from __future__ import annotations

import dataclasses
import functools
import math
from collections.abc import Mapping
from dataclasses import dataclass

import numpy as np

from mrdamper.errors import ParameterError, SolverError
from mrdamper.solvers import optimization, valve
from mrdamper.solvers.checks import count, in_range, non_negative, positive
from mrdamper.solvers.calibration import default_calibration
from mrdamper.solvers.design_limits import DEFAULT_LIMITS, DesignLimits
from mrdamper.solvers.fluid import CarlsonFluid
from mrdamper.solvers.geometry import DESIGN_VARIABLES, DamperGeometry

UM = 1e-6


@dataclass(frozen=True, kw_only=True)
class Tolerances:
    """Standard deviations of manufacturing and material spread (SI; sigma = tolerance / 3).

    Geometry: sigma of R, Rc, L, g, t in m and the correlation of R and g (both contain the
    piston diameter). Fluid: sigma of the viscosity and the yield stress as fractions of their
    values, and their correlation (both follow the particle fraction). Coil: the temperature
    rise in K, uniform in [low, high], and copper's resistance coefficient in 1/K; the current
    a voltage-limited driver gives falls as I_max / (1 + alpha dT).
    """

    piston_radius_m: float
    core_radius_m: float
    pole_length_m: float
    gap_m: float
    cylinder_thickness_m: float
    radius_gap_correlation: float
    viscosity_relative: float
    yield_stress_relative: float
    fluid_correlation: float
    coil_temperature_rise_k: tuple[float, float]
    copper_coefficient_per_k: float

    def __post_init__(self) -> None:
        for name in DESIGN_VARIABLES:
            positive(name, getattr(self, name))
        positive("viscosity_relative", self.viscosity_relative)
        positive("yield_stress_relative", self.yield_stress_relative)
        in_range("radius_gap_correlation", self.radius_gap_correlation, -0.999, 0.999)
        in_range("fluid_correlation", self.fluid_correlation, -0.999, 0.999)
        low, high = self.coil_temperature_rise_k
        if non_negative("coil_temperature_rise_k", low) > non_negative("coil_temperature_rise_k", high):
            raise ParameterError(f"must be (low, high) with low <= high, got {self.coil_temperature_rise_k!r}",
                                 element="coil_temperature_rise_k")
        positive("copper_coefficient_per_k", self.copper_coefficient_per_k)


#: Constraints the check leaves out: the off-state cap moves with the raised floor (step 2), so the
#: original cap (5 % above the nominal floor) is not a limit of the robust design.
UNCHECKED = ("off_state_force_cap_N",)
DEFAULT_SIGMAS = 3.0  # k: P(margin >= 0) = 0.99865 for a normal margin
DEFAULT_SAMPLES = 400
DEFAULT_SEED = 20240613


@dataclass(frozen=True)
class Spread:
    """Samples of the tolerances: design-variable offsets (n, 5) in m, fluid factors and currents."""

    offsets_m: np.ndarray
    viscosity_factor: np.ndarray
    yield_factor: np.ndarray
    current_a: np.ndarray
    cold_current_a: float  # the current at the low end of the coil's temperature rise (A)

    def cold(self) -> Spread:
        """The same samples with the coil at the low end of its rise (the most current)."""
        return dataclasses.replace(self, current_a=np.full_like(self.current_a, self.cold_current_a))


def sample_spread(tolerances: Tolerances, samples: int, seed: int, max_current_a: float) -> Spread:
    """``samples`` draws of the tolerances (seeded): normal offsets of (R, Rc, L, g, t) with R and g
    correlated, normal fluid factors 1 + sigma z correlated with each other, and the current a
    warm coil takes from a driver sized for ``max_current_a`` A cold."""
    n = count("samples", samples)
    if n < 2:
        raise ParameterError("needs at least 2 samples", element="samples")
    rng = np.random.default_rng(count("seed", seed))
    z = rng.standard_normal((n, 7))
    sigma = np.array([getattr(tolerances, name) for name in DESIGN_VARIABLES])
    offsets = z[:, :5] * sigma
    rho = tolerances.radius_gap_correlation
    offsets[:, 3] = sigma[3] * (rho * z[:, 0] + math.sqrt(1.0 - rho * rho) * z[:, 3])  # g with R
    c = tolerances.fluid_correlation
    viscosity = 1.0 + tolerances.viscosity_relative * z[:, 5]
    yield_factor = 1.0 + tolerances.yield_stress_relative * (c * z[:, 5] + math.sqrt(1.0 - c * c) * z[:, 6])
    low, high = tolerances.coil_temperature_rise_k
    rise = rng.uniform(low, high, n) if high > low else np.full(n, low)
    current = max_current_a / (1.0 + tolerances.copper_coefficient_per_k * rise)
    cold = max_current_a / (1.0 + tolerances.copper_coefficient_per_k * low)
    return Spread(offsets, viscosity, yield_factor, current, cold)


def sampled_margins(geometry: DamperGeometry, problem: optimization.DesignProblem, spread: Spread, *,
                    fluid: CarlsonFluid | None = None) -> dict[str, np.ndarray]:
    """Every constraint margin of ``problem`` (positive = met; units of
    :func:`~mrdamper.solvers.optimization.evaluate`) at each sample of ``spread`` around ``geometry``.
    The rod keeps its nominal radius (it is machined apart from the core). A sample that is not a
    geometry (Rc >= R) gets -inf margins."""
    base_fluid = default_calibration().fluid if fluid is None else fluid
    rod = geometry.effective_rod_radius_m
    nominal = np.array(geometry.design_vector())
    found: dict[str, list[float]] = {name: [] for name in optimization.evaluate(geometry, problem, fluid=fluid).margins}
    for i in range(spread.offsets_m.shape[0]):
        sample_fluid = dataclasses.replace(base_fluid, viscosity_pa_s=base_fluid.viscosity_pa_s
                                           * spread.viscosity_factor[i],
                                           yield_scale=base_fluid.yield_scale * spread.yield_factor[i])
        sample_problem = dataclasses.replace(problem, max_current_a=float(spread.current_a[i]))
        try:
            sample = geometry.with_design_vector(list(nominal + spread.offsets_m[i])).replace(rod_radius_m=rod)
            margins = optimization.evaluate(sample, sample_problem, fluid=sample_fluid).margins
        except ParameterError:
            margins = {name: -math.inf for name in found}
        for name, value in margins.items():
            found.setdefault(name, []).append(value)
    return {name: np.array(values) for name, values in found.items()}


def margin_shifts(geometry: DamperGeometry, problem: optimization.DesignProblem, spread: Spread, sigmas: float, *,
                  fluid: CarlsonFluid | None = None) -> dict[str, float]:
    """Per constraint: how far to move its limit inward, max(0, nominal - mean) + k std of its
    sampled margin, k = ``sigmas`` (dimensionless); in the margin's unit (N, T, A/mm^2 or m, as
    the margin's name says). The coil's heating is one-sided: a margin it lowers (the forces) is
    taken over the sampled rise; a margin it raises (flux densities, current density) over the
    same samples with a cold coil, its worst end for them, so that the heating's spread is not
    counted against it: per sample, the smaller of the two margins (until 2026-12-25 the heating
    was counted against every margin, which moved the steel's limit to 1.374 T where about
    1.475 T kept P near 1: a review's finding). Samples without a finite margin (not a
    geometry) are left out of the mean and std; SolverError when they are more than a tenth, or
    the nominal margin is not finite."""
    nominal = optimization.evaluate(geometry, problem, fluid=fluid).margins
    warm = sampled_margins(geometry, problem, spread, fluid=fluid)
    cold = sampled_margins(geometry, problem, spread.cold(), fluid=fluid)
    shifts = {}
    for name in warm:
        values = np.minimum(warm[name], cold[name])  # per sample the worse of the sampled rise and a cold coil
        finite = values[np.isfinite(values)]
        if finite.size < 0.9 * values.size or not math.isfinite(nominal[name]):
            raise SolverError(f"{name}: the margin is not finite at the design or in more than a tenth of the "
                              f"{values.size} samples ({values.size - finite.size}), so its spread is unknown")
        shifts[name] = max(0.0, nominal[name] - float(np.mean(finite))) + sigmas * float(np.std(finite, ddof=1))
    return shifts


def tightened(problem: optimization.DesignProblem, shifts: Mapping[str, float]) -> optimization.DesignProblem:
    """``problem`` with every limit moved inward by its shift (module docstring, step 2)."""
    floor = problem.min_off_state_force_n + shifts["off_state_force_N"]
    bounds = {name: (low + shifts[f"{name}_bound"], high - shifts[f"{name}_bound"])
              for name, (low, high) in problem.bounds.items()}
    if any(low >= high for low, high in bounds.values()):
        raise ParameterError("the tolerances leave no room inside the design envelope", element="bounds")
    changes: dict[str, object] = {
        "min_off_state_force_n": floor,
        "max_off_state_force_n": floor * (1.0 + optimization.OFF_STATE_TOLERANCE),
        "min_on_state_force_n": problem.min_on_state_force_n + shifts["on_state_force_N"],
        "max_gap_flux_density_t": problem.max_gap_flux_density_t - shifts["gap_flux_density_T"],
        "bounds": bounds,
    }
    if problem.max_steel_flux_density_t is not None:
        changes["max_steel_flux_density_t"] = problem.max_steel_flux_density_t - shifts["steel_flux_density_T"]
    if problem.max_coil_current_density_a_per_m2 is not None:
        changes["max_coil_current_density_a_per_m2"] = (
            problem.max_coil_current_density_a_per_m2 - 1e6 * shifts["coil_current_density_A_per_mm2"])
    if problem.max_outer_diameter_m is not None:
        changes["max_outer_diameter_m"] = problem.max_outer_diameter_m - shifts["outer_diameter_m"]
    return dataclasses.replace(problem, **changes)


@dataclass(frozen=True)
class RobustDesign:
    """The chance-constrained design: its geometry, the optimization on the tightened problem,
    the shifts used, the iterations taken, the fraction of check samples meeting each
    constraint of the original problem but :data:`UNCHECKED` (``pass_fraction``) out of
    ``check_samples``, and whether the shifts settled (False: the iterations ran out first)."""

    geometry: DamperGeometry
    result: optimization.OptimizationResult
    sigmas: float
    shifts: dict[str, float]
    iterations: int
    pass_fraction: dict[str, float]
    check_samples: int
    settled: bool  # no shift of the final design exceeds those it was optimized for by more than rtol


def chance_constrained_design(*, tolerances: Tolerances, sigmas: float = DEFAULT_SIGMAS,
                              samples: int = DEFAULT_SAMPLES, seed: int = DEFAULT_SEED, iterations: int = 8,
                              rtol: float = 0.05, fluid: CarlsonFluid | None = None,
                              force_range_n: tuple[float, float] | None = None,
                              velocity_m_per_s: float = valve.DESIGN_VELOCITY_M_PER_S,
                              limits: DesignLimits = DEFAULT_LIMITS) -> RobustDesign:
    """Rerun the saturation-aware optimizer with k-sigma margins (module docstring), starting at
    the deterministic optimum; the check draws ``4 x samples`` fresh samples (seed + 1).
    k = ``sigmas`` and ``rtol`` (the relative change of the shifts that ends the iteration) are
    dimensionless; ``force_range_n`` (N, at ``velocity_m_per_s`` in m/s) are the force targets of
    :func:`~mrdamper.solvers.optimization.saturation_aware_problem`, ``limits`` what it must keep;
    lengths in the result are in m."""
    positive("sigmas", sigmas)
    problem = optimization.saturation_aware_problem(force_range_n=force_range_n, velocity_m_per_s=velocity_m_per_s,
                                                    limits=limits)
    spread = sample_spread(tolerances, samples, seed, problem.max_current_a)
    geometry = optimization.optimized_geometry(force_range_n, velocity_m_per_s, limits)
    shifts = margin_shifts(geometry, problem, spread, sigmas, fluid=fluid)
    result, settled = None, False
    for iteration in range(1, count("iterations", iterations) + 1):  # noqa: B007 - the count taken is returned
        result = optimization.optimize(problem=tightened(problem, shifts), min_step=1e-4, fluid=fluid)
        geometry = result.geometry
        new = margin_shifts(geometry, problem, spread, sigmas, fluid=fluid)
        settled = all(new[k] <= shifts[k] + rtol * max(abs(shifts[k]), 1e-12)
                      for k in shifts if k not in UNCHECKED)
        if settled or iteration == iterations:
            break  # ``shifts`` are those the design was optimized for
        shifts = {k: max(shifts[k], new[k]) for k in shifts}  # the shifts only grow: the loop cannot cycle
    if result is None:
        raise ParameterError("needs at least one iteration", element="iterations")
    check = sample_spread(tolerances, 4 * samples, seed + 1, problem.max_current_a)
    margins = sampled_margins(geometry, problem, check, fluid=fluid)
    fraction = {name: float(np.mean(values >= 0.0)) for name, values in margins.items() if name not in UNCHECKED}
    return RobustDesign(geometry, result, sigmas, shifts, iteration, fraction, 4 * samples, settled)


@functools.lru_cache(maxsize=8)
def robust_design(tolerances: Tolerances, force_range_n: tuple[float, float] | None = None,
                  velocity_m_per_s: float = valve.DESIGN_VELOCITY_M_PER_S,
                  limits: DesignLimits = DEFAULT_LIMITS) -> RobustDesign:
    """The design of the project's ``robust`` variant: :func:`chance_constrained_design` with its
    defaults (3 sigma; deterministic, cached) under ``tolerances`` (the project's default study's)
    for these force targets (N, at ``velocity_m_per_s`` in m/s; default the section 4.3
    corner's) and ``limits``."""
    return chance_constrained_design(tolerances=tolerances, force_range_n=force_range_n,
                                     velocity_m_per_s=velocity_m_per_s, limits=limits)


SOURCE = ("computed by mrdamper.solvers.robust_design.robust_design (saturation-aware optimum with 3-sigma "
          "margins under the tolerances of the project's robustness/default.yaml, every constraint met in at "
          "least 99 % of the check samples)")
#: The share of the check samples every constraint of a generated robust design must meet.
GENERATED_PASS_FRACTION = 0.99


def generated_geometry(paths: Mapping[str, str], tolerances: Tolerances,
                       force_range_n: tuple[float, float] | None = None,
                       velocity_m_per_s: float = valve.DESIGN_VELOCITY_M_PER_S,
                       limits: DesignLimits = DEFAULT_LIMITS) -> dict[str, tuple[float, str, str]]:
    """What a variant generator returns for the robust design: {paths[name]: (metres, "m", source)}
    for ``piston_radius``, ``core_radius``, ``pole_length``, ``gap``, ``cylinder_thickness`` and
    ``rod_radius`` (Rc / 2, as the optimized variant), ``paths`` naming the model value of each;
    the tolerances, force targets and limits as for :func:`robust_design`. SolverError when the
    design did not settle, violates a tightened limit, or meets a constraint in fewer than
    :data:`GENERATED_PASS_FRACTION` of its check samples: a variant is never a design that only
    comes close."""
    design = robust_design(tolerances, force_range_n, velocity_m_per_s, limits)
    problems = [f"its margins did not settle in {design.iterations} iterations"] * (not design.settled)
    problems += [f"{name} violated by {-margin:.3g}" for name, margin in design.result.best.margins.items()
                 if margin < -1e-9 and name not in UNCHECKED]
    problems += [f"{name} met in {fraction:.2%} of {design.check_samples} check samples"
                 for name, fraction in design.pass_fraction.items() if fraction < GENERATED_PASS_FRACTION]
    if problems:
        raise SolverError(f"no 3-sigma design under these tolerances: {'; '.join(problems)}", element="robust-geometry")
    values = design.geometry.design_lengths()
    missing = sorted(set(values) - set(paths))
    if missing:
        raise ParameterError(f"needs a value path for {', '.join(missing)}", element="paths")
    return {paths[name]: (value, "m", SOURCE) for name, value in values.items()}


__all__ = ["DEFAULT_SAMPLES", "DEFAULT_SIGMAS", "RobustDesign", "SOURCE", "Spread",
           "Tolerances", "chance_constrained_design", "generated_geometry", "margin_shifts", "robust_design",
           "sample_spread", "sampled_margins", "tightened"]
