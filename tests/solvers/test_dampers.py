"""Damper force models: parameter sets, validation, force laws."""

from __future__ import annotations

import numpy as np
import pytest

from mrdamper.errors import ParameterError
from mrdamper.solvers import dampers, integrators


def test_thesis_parameter_sets_carry_the_table_values() -> None:
    assert dampers.BINGHAM_THESIS.friction_force_n == 100.0  # Table 2.2
    assert dampers.DAHL_THESIS.dahl_force_n == 800.0  # Table 2.3
    bw = dampers.BOUC_WEN_THESIS  # Table 2.4
    assert (bw.c0a_ns_per_m, bw.alpha_a_n_per_m, bw.eta_per_s, bw.initial_filter_v) == (4400.0, 10872.0, 0.0, 0.0)
    assert dampers.SPENCER_1997.initial_filter_v == dampers.SPENCER_1997.voltage_v


def test_every_cli_damper_name_resolves_to_a_parameter_set() -> None:
    for name in dampers.DAMPER_NAMES:
        assert dampers.parameter_set(name) is dampers.PARAMETER_SETS[dampers.DAMPER_NAMES[name]]


@pytest.mark.parametrize(
    ("make", "field"),
    [
        (lambda: dampers.BinghamDamper(sign_width_m_per_s=0.0), "sign_width_m_per_s"),
        (lambda: dampers.DahlDamper(rho_per_m=float("nan")), "rho_per_m"),
        (lambda: dampers.BoucWenDamper(n=0.5), "n"),
        (lambda: dampers.BoucWenDamper(c0a_ns_per_m=-1.0), "c0a_ns_per_m"),
        (lambda: dampers.SpencerDamper(c1a_ns_per_m=0.0), "c1a_ns_per_m"),
        (lambda: dampers.PassiveDamper(extra_damping_ns_per_m=float("inf")), "extra_damping_ns_per_m"),
        (lambda: dampers.BOUC_WEN_THESIS.with_values(stiffness=1.0), "stiffness"),
        (lambda: dampers.parameter_set("magic"), "magic"),
    ],
)
def test_bad_damper_parameters_raise_an_error_naming_the_parameter(make, field: str) -> None:  # noqa: ANN001
    with pytest.raises(ParameterError) as caught:
        make()
    assert caught.value.element == field


def test_bouc_wen_force_is_c_xdot_plus_k0_x_plus_alpha_y_at_the_filter_voltage() -> None:
    bw = dampers.BoucWenDamper(initial_filter_v=2.0)
    force = dampers.damper_force(bw, np.array([0.01]), np.array([0.2]), np.array([[0.003], [2.0]]))
    c = 4400 + 442 * 2.0  # (2.15)
    alpha = 10872 + 49616 * 2.0  # (2.16)
    assert force[0] == pytest.approx(c * 0.2 + 300 * 0.01 + alpha * 0.003)


def test_bouc_wen_evolution_uses_beta_times_xdot() -> None:
    bw = dampers.BoucWenDamper(gamma=2.0, beta=3.0, a=1.5, n=2.0)
    x = np.zeros(integrators.STATE_SIZE)
    x[1], x[4] = -0.3, 0.1  # vs = -0.3 -> xdot = -0.3, y = 0.1
    out = np.zeros(integrators.STATE_SIZE)
    integrators.derivative(x, 0.0, 0.0, 0.0, 0.0, np.array([2500.0, 320, 8e4, 5e5, 350, 15020]),
                           bw.kind, bw.vector(), out)
    xd, y = -0.3, 0.1
    assert out[4] == pytest.approx(-2.0 * abs(xd) * y * abs(y) - 3.0 * xd * y**2 + 1.5 * xd)  # (2.13)


@pytest.mark.parametrize("name", sorted(dampers.PARAMETER_SETS))
def test_compiled_and_numpy_damper_forces_agree(name: str) -> None:
    damper = dampers.PARAMETER_SETS[name]
    rng = np.random.default_rng(0)
    car = np.array([2500.0, 320, 8e4, 5e5, 350, 15020])
    for _ in range(5):
        x = np.zeros(integrators.STATE_SIZE)
        x[:4] = rng.normal(0, 0.05, 4)
        internal = rng.normal(0, 0.002, len(damper.internal_names))
        x[4 : 4 + internal.size] = internal
        out = np.zeros(integrators.STATE_SIZE)
        _, compiled = integrators.derivative(x, 0.0, 0.0, 0.0, damper.command_v, car, damper.kind, damper.vector(), out)
        numpy_force = dampers.damper_force(damper, x[0] - x[2], x[1] - x[3], internal[:, None])
        assert compiled == pytest.approx(float(np.ravel(numpy_force)[0]), rel=1e-12, abs=1e-9)


def test_dahl_state_saturates_at_one_under_steady_motion() -> None:
    dahl = dampers.DAHL_THESIS
    w, dt = 0.0, 1e-4
    for _ in range(20000):  # 2 s at 0.1 m/s: 0.2 m of travel, rho * 0.2 = 5 decay lengths
        w += dt * dahl.rho_per_m * (0.1 - abs(0.1) * w)  # (2.12)
    assert w == pytest.approx(1.0, abs=0.01)
