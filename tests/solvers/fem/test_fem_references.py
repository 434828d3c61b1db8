"""The field solver against closed-form fields: a solenoid, a gapped C-section core, and the cut
through an infinitely long solenoid (linear and nonlinear core), with the observed order of
convergence under uniform refinement."""

from __future__ import annotations

import math
from collections.abc import Callable

import numpy as np
import pytest
from scipy.optimize import brentq

from mrdamper.solvers.fem.layouts import (
    coaxial_layout,
    pot_core_layout,
    solenoid_layout,
    solve_layout,
)
from mrdamper.solvers.magnetic import (
    MU0,
    FrohlichKennellySteel,
    LinearMaterial,
    MagneticMaterial,
)

AIR = LinearMaterial(relative_permeability=1.0)


def thick_solenoid_centre_field(inner_m: float, outer_m: float, length_m: float, ampere_turns: float) -> float:
    """B_z (T) at the centre of a uniformly wound thick solenoid, Biot-Savart integrated over the
    winding: mu0 J (l/2) ln[(b + sqrt(b^2 + (l/2)^2)) / (a + sqrt(a^2 + (l/2)^2))]."""
    density = ampere_turns / ((outer_m - inner_m) * length_m)
    half = length_m / 2.0
    return MU0 * density * half * math.log((outer_m + math.hypot(outer_m, half))
                                           / (inner_m + math.hypot(inner_m, half)))


def test_the_field_inside_a_long_solenoid_is_mu0_n_i_over_l():
    a, b, length, ampere_turns = 0.010, 0.012, 0.200, 1000.0  # L / D = 10
    solution = solve_layout(solenoid_layout(a, b, length, box_m=0.5), {"air": AIR, "coil": AIR},
                            {"coil": ampere_turns}, refinement=2)
    probe = a / 10.0
    centre = solution.flux_through_circle(np.array([probe]), np.array([0.0]))[0] / (math.pi * probe**2)
    exact = thick_solenoid_centre_field(a, b, length, ampere_turns)
    ideal = MU0 * ampere_turns / length
    print(f"solenoid centre: FEM {centre:.6e} T, finite-length exact {exact:.6e} T "
          f"({centre / exact - 1:+.2e}), mu0 N I / L {ideal:.6e} T ({centre / ideal - 1:+.2e})")
    assert centre == pytest.approx(exact, rel=1e-3)  # the truncated box (A = 0 at 0.5 m) and the mesh
    assert centre == pytest.approx(ideal, rel=1e-2)  # L/D = 10: the finite-length factor is 0.994


def _c_core(relative_permeability: float) -> tuple[float, float]:
    """(B_z at r = a/5 in the gap, mu0 N I / g) of a C-section core, g = 0.5 mm, post radius 10 mm."""
    steel = LinearMaterial(relative_permeability=relative_permeability)
    gap, ampere_turns = 0.0005, 1000.0
    layout = pot_core_layout(post_radius_m=0.010, window_width_m=0.010, leg_width_m=0.008,
                             window_height_m=0.020, yoke_thickness_m=0.008, gap_m=gap, margin_m=0.020)
    materials = {"air": AIR, "coil": AIR, "gap": AIR, "post": steel, "leg": steel, "yoke": steel}
    solution = solve_layout(layout, materials, {"coil": ampere_turns}, refinement=2)
    _, bz = solution.flux_density_at(np.array([0.002]), np.array([0.0]))
    return float(bz[0]), MU0 * ampere_turns / gap


def test_a_high_permeability_c_core_puts_mu0_n_i_over_g_in_its_gap():
    field, limit = _c_core(1e6)
    print(f"C-core, mu_r 1e6: B {field:.6f} T, mu0 N I / g {limit:.6f} T ({field / limit - 1:+.2e})")
    assert field == pytest.approx(limit, rel=1e-3)  # g / a = 0.05: no fringing at the post's centre


def test_the_c_core_shortfall_is_a_steel_reluctance_in_series_with_the_gap():
    # B = mu0 N I / (g + l_eff / mu_r): the shortfall s = x / (1 + x), x = l_eff / (mu_r g), so the
    # shortfall at mu_r = 1e4 predicts the one at 1e3 (x ten times larger)
    shortfall = {mu: 1.0 - field / limit for mu, (field, limit) in ((mu, _c_core(mu)) for mu in (1e3, 1e4))}
    x = 10.0 * shortfall[1e4] / (1.0 - shortfall[1e4])
    predicted = x / (1.0 + x)
    print(f"C-core shortfall: mu_r 1e4 {shortfall[1e4]:.5f}, mu_r 1e3 {shortfall[1e3]:.5f} "
          f"(series reluctance predicts {predicted:.5f})")
    assert 0.0 < shortfall[1e4] < shortfall[1e3] < 0.2
    assert shortfall[1e3] == pytest.approx(predicted, rel=0.1)


def coaxial_exact(a: float, b: float, c: float, ampere_turns: float, height: float,
                  core_flux_density: Callable[[float], float]) -> Callable[[np.ndarray], np.ndarray]:
    """B_z(r) in T of an infinitely long solenoid (winding a < r < b of height ``height``
    carrying N I uniformly, core r < a of the given B(H) curve) whose flux returns through
    b < r < c. Ampere: H_z = H1 in the core, H1 - J (r - a) in the winding, H1 - J (b - a)
    outside; the flux through r < c is zero, which fixes H1 (Brent's method)."""
    density = ampere_turns / ((b - a) * height)

    def total_flux(h1: float) -> float:
        winding = MU0 * 2 * math.pi * ((h1 + density * a) * (b**2 - a**2) / 2 - density * (b**3 - a**3) / 3)
        outside = MU0 * (h1 - density * (b - a)) * math.pi * (c**2 - b**2)
        return core_flux_density(h1) * math.pi * a**2 + winding + outside

    h1 = brentq(total_flux, 0.0, 2.0 * density * (b - a), xtol=1e-14, rtol=1e-15)

    def field(r: np.ndarray) -> np.ndarray:
        winding = MU0 * (h1 - density * (np.clip(r, a, b) - a))
        return np.where(r < a, core_flux_density(h1), winding)

    return field


A_CORE, B_COIL, C_RETURN, HEIGHT = 0.010, 0.015, 0.030, 0.005


def _coaxial_errors(core: MagneticMaterial, core_curve: Callable[[float], float], ampere_turns: float,
                    levels: int = 4) -> tuple[list[float], list[float]]:
    """On refinements 0..levels-1: the relative error of the core flux density (the flux
    2 pi a A(a) over pi a^2) and the relative L2 error of B over the whole cross-section,
    (int |B - B_exact|^2 r dr dz / int |B_exact|^2 r dr dz)^(1/2)."""
    exact = coaxial_exact(A_CORE, B_COIL, C_RETURN, ampere_turns, HEIGHT, core_curve)
    exact_core = float(exact(np.array([0.0]))[0])
    flux_errors, field_errors = [], []
    for refinement in range(levels):
        solution = solve_layout(coaxial_layout(A_CORE, B_COIL, C_RETURN, HEIGHT),
                                {"core": core, "coil": AIR, "return": AIR}, {"coil": ampere_turns},
                                refinement=refinement, open_sides=("bottom", "top"))
        core_b = solution.flux_through_circle(np.array([A_CORE]), np.array([HEIGHT / 2]))[0] / (math.pi * A_CORE**2)
        flux_errors.append(abs(core_b / exact_core - 1.0))
        br, bz = solution.flux_density_at_quadrature()
        r = np.asarray(solution.basis.global_coordinates())[0]
        weight = solution.basis.dx * r
        reference = exact(r)
        field_errors.append(float(np.sqrt(((br**2 + (bz - reference) ** 2) * weight).sum()
                                          / (reference**2 * weight).sum())))
    return flux_errors, field_errors


def _orders(errors: list[float]) -> list[float]:
    return [math.log2(errors[k] / errors[k + 1]) for k in range(len(errors) - 1)]


def test_convergence_order_on_the_long_solenoid_with_a_known_answer():
    flux_errors, field_errors = _coaxial_errors(AIR, lambda h: MU0 * h, 1000.0)
    flux_orders, field_orders = _orders(flux_errors), _orders(field_errors)
    print("long solenoid, core flux: errors", [f"{e:.2e}" for e in flux_errors],
          "observed orders", [f"{p:.2f}" for p in flux_orders])
    print("long solenoid, L2 error of B: errors", [f"{e:.2e}" for e in field_errors],
          "observed orders", [f"{p:.2f}" for p in field_orders])
    assert flux_errors[-1] < 1e-7
    # quadratic quadrilaterals: B (a derivative of A) converges as h^2 in L2; the potential on
    # mesh lines, hence the flux 2 pi r A, super-converges as h^4 on these tensor meshes
    assert min(field_orders) > 1.8
    assert min(flux_orders) > 3.5


def test_newton_on_a_saturating_core_meets_the_exact_nonlinear_answer():
    steel = FrohlichKennellySteel()
    for ampere_turns in (1000.0, 20000.0):  # core at 1.8 T (the knee) and 5.9 T (deep saturation)
        flux_errors, field_errors = _coaxial_errors(steel, steel.flux_density_t, ampere_turns, levels=3)
        print(f"saturating core, N I {ampere_turns:g} A: core flux errors", [f"{e:.2e}" for e in flux_errors],
              "L2 errors of B", [f"{e:.2e}" for e in field_errors])
        assert flux_errors[-1] < 1e-6
        assert min(_orders(flux_errors)) > 3.5
        assert min(_orders(field_errors)) > 1.8
