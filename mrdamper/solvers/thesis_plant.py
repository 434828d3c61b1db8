"""The thesis's identified Bouc-Wen quarter-car plant, (5.2)-(5.5), and its transfer function (5.11).

The thesis identifies a linear state-space model (5.2)-(5.5) of the Bouc-Wen MR suspension
with MATLAB's linearization and prints its transfer function (5.11). This module holds the
printed matrices verbatim and converts them with python-control, so the consistency of the
two printed results can be checked (it holds to 3-4 significant digits).

Reading of the matrices (checked by hand; the printed text does not name the states):

- states x = [z_s, zdot_s, zdot_u, z_u, y] (sprung displacement m, sprung velocity m/s,
  unsprung velocity m/s, unsprung displacement m, Bouc-Wen evolutionary variable y in m);
  row 2 is (2.6) with the Bouc-Wen force (2.14) at u = 0: -32.12 = -(k_s + K_0)/m_s,
  -1.9 = -(c_s + C_0a)/m_s with c_s = 350 N s/m, -4.349 = -alpha_0a/m_s;
- the input is the road displacement r (m): B_3 = 1563 = k_t/m_u (the tire damping
  c_t rdot term is not in B);
- the output C = [1 0 0 -1 0] is z_s - z_u, the suspension travel, although the text calls
  it the sprung-mass displacement;
- row 5, ydot = 1.5 zdot_s, is (2.13) linearised at y = 0 (A = 1.5) with the *absolute*
  sprung displacement as the Bouc-Wen input; the pole at the origin is this integrator. It is
  uncontrollable from the road (from rest, y = 1.5 z_s for ever), which is why both the
  numerator and the denominator of (5.11) end in a ~1e-10 constant: the origin pole is
  cancelled by an origin zero.
- row 3 cannot be derived from (2.7)-(2.8) with (2.14): the z_s and zdot_s coefficients
  2.031 and 12.66 would be (k_s + K_0)/m_u = 250.9 and (c_s + C_0a)/m_u = 14.84. It is what
  the thesis's identification printed; we keep it for the consistency check only and design
  the controllers on our own linearization (:mod:`mrdamper.solvers.linearize`).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np

if TYPE_CHECKING:
    import control

STATE_NAMES = ("z_s", "zdot_s", "zdot_u", "z_u", "y")

THESIS_A = np.array(  # (5.2)
    [
        [0.0, 1.0, 0.0, 0.0, 0.0],
        [-32.12, -1.9, 0.14, 32.0, -4.349],
        [2.031, 12.66, -48.03, -1813.0, 33.98],
        [0.0, 0.0, 1.0, 0.0, 0.0],
        [0.0, 1.5, 0.0, 0.0, 0.0],
    ]
)
THESIS_B = np.array([[0.0], [0.0], [1563.0], [0.0], [0.0]])  # (5.3)
THESIS_C = np.array([[1.0, 0.0, 0.0, -1.0, 0.0]])  # (5.4)
THESIS_D = np.array([[0.0]])  # (5.5)

# (5.11) as printed, highest power first; the ~1e-13 and ~1e-10 constants are round-off.
THESIS_TF_NUM = (-1563.0, -2750.0, -1.038e4, -5.192e-13)
THESIS_TF_DEN = (1.0, 49.93, 1941.0, 4887.0, 6.835e4, -1.566e-10)


@dataclass(frozen=True)
class PlantSummary:
    """The thesis plant converted: transfer-function coefficients, poles and zeros.

    ``num``/``den`` are highest power first with the numerically zero leading numerator
    coefficient (order 1e-14) dropped; ``poles``/``zeros`` in rad/s (complex);
    ``origin_pole`` is the pole closest to s = 0 and ``minimal_num``/``minimal_den`` the
    transfer function after cancelling the common factor s.
    """

    num: tuple[float, ...]
    den: tuple[float, ...]
    poles: tuple[complex, ...]
    zeros: tuple[complex, ...]
    origin_pole: complex
    minimal_num: tuple[float, ...]
    minimal_den: tuple[float, ...]


def thesis_state_space() -> control.StateSpace:
    """The identified plant (5.2)-(5.5): road displacement (m) -> suspension travel (m)."""
    import control  # noqa: PLC0415 - python-control (and scipy.signal) take about a second to import
    return control.ss(THESIS_A, THESIS_B, THESIS_C, THESIS_D)


def _trim(coefficients: np.ndarray, scale: float) -> np.ndarray:
    """Drop leading coefficients that are round-off relative to ``scale``."""
    c = np.asarray(coefficients, dtype=float)
    while c.size > 1 and abs(c[0]) < 1e-9 * scale:
        c = c[1:]
    return c


def thesis_transfer_function() -> PlantSummary:
    """ss2tf of (5.2)-(5.5), thesis (5.8)-(5.11), with poles, zeros and the origin pole."""
    import control  # noqa: PLC0415 - python-control (and scipy.signal) take about a second to import
    tf = control.ss2tf(thesis_state_space())  # (5.8)
    num = np.asarray(tf.num[0][0], dtype=float)
    den = np.asarray(tf.den[0][0], dtype=float)
    den = den / den[0]
    num = _trim(num / tf.den[0][0][0], float(np.max(np.abs(num))))
    poles = np.linalg.eigvals(THESIS_A)
    zeros = np.roots(num)
    origin = complex(poles[np.argmin(np.abs(poles))])
    # Cancel the common factor s: drop the numerically zero constant terms.
    minimal_num = num[:-1]
    minimal_den = den[:-1]
    return PlantSummary(
        num=tuple(float(x) for x in num),
        den=tuple(float(x) for x in den),
        poles=tuple(complex(p) for p in sorted(poles, key=lambda p: (p.real, p.imag))),
        zeros=tuple(complex(z) for z in sorted(zeros, key=lambda z: (z.real, z.imag))),
        origin_pole=origin,
        minimal_num=tuple(float(x) for x in minimal_num),
        minimal_den=tuple(float(x) for x in minimal_den),
    )


def significant(value: float, digits: int = 3) -> float:
    """``value`` rounded to ``digits`` significant digits, in the unit it came in (SI here); 0 and
    non-finite values are returned unchanged."""
    if value == 0.0 or not np.isfinite(value):
        return value
    return float(f"{value:.{digits - 1}e}")
