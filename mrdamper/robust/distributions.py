"""Marginal distributions of sampled model values, as inverse CDFs of a unit sample.

Every distribution works in the unit of the model value it describes (floats); the study
document (:mod:`mrdamper.robust.document`) converts what the YAML says into that unit. A
distribution maps probabilities ``u`` in (0, 1) to values by its inverse CDF (``ppf``), so a
Monte Carlo, Latin hypercube or Sobol' design in the unit cube, correlated or not by a Gaussian
copula (:mod:`mrdamper.robust.sampling`), becomes a sample of the inputs.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Protocol

import numpy as np
from scipy import special, stats

from mrdamper.errors import ParameterError
from mrdamper.solvers.checks import finite, non_negative, positive

KINDS: tuple[str, ...] = ("normal", "uniform", "lognormal", "truncated-normal", "coil-heating")


class Distribution(Protocol):
    """What the study needs of a marginal: its inverse CDF, mean and standard deviation."""

    kind: str

    def ppf(self, u: np.ndarray) -> np.ndarray:
        """Values (in the model value's unit) at probabilities ``u`` in (0, 1)."""
        ...

    def mean(self) -> float:
        """Expected value, in the model value's unit."""
        ...

    def std(self) -> float:
        """Standard deviation, in the model value's unit."""
        ...

    def parameters(self) -> dict[str, float]:
        """The defining numbers by name (in the model value's unit, or as stated), for reports."""
        ...


@dataclass(frozen=True)
class Normal:
    """Normal distribution: ``mean`` and standard deviation ``sigma`` (value's unit, sigma > 0)."""

    mean_value: float
    sigma: float
    kind: str = "normal"

    def __post_init__(self) -> None:
        finite("mean", self.mean_value)
        positive("sigma", self.sigma)

    def ppf(self, u: np.ndarray) -> np.ndarray:
        """Inverse CDF mean + sigma Phi^-1(u), in the value's unit."""
        return self.mean_value + self.sigma * special.ndtri(u)

    def mean(self) -> float:
        """The mean, in the value's unit."""
        return self.mean_value

    def std(self) -> float:
        """The standard deviation sigma, in the value's unit."""
        return self.sigma

    def parameters(self) -> dict[str, float]:
        """``mean`` and ``sigma`` (value's unit)."""
        return {"mean": self.mean_value, "sigma": self.sigma}


@dataclass(frozen=True)
class Uniform:
    """Uniform distribution on [low, high] (value's unit, low < high)."""

    low: float
    high: float
    kind: str = "uniform"

    def __post_init__(self) -> None:
        finite("low", self.low)
        if not finite("high", self.high) > self.low:
            raise ParameterError(f"must exceed low ({self.low:.6g}), got {self.high:.6g}", element="high")

    def ppf(self, u: np.ndarray) -> np.ndarray:
        """Inverse CDF low + (high - low) u, in the value's unit."""
        return self.low + (self.high - self.low) * np.asarray(u, float)

    def mean(self) -> float:
        """(low + high) / 2, in the value's unit."""
        return 0.5 * (self.low + self.high)

    def std(self) -> float:
        """(high - low) / sqrt(12), in the value's unit."""
        return (self.high - self.low) / math.sqrt(12.0)

    def parameters(self) -> dict[str, float]:
        """``low`` and ``high`` (value's unit)."""
        return {"low": self.low, "high": self.high}


@dataclass(frozen=True)
class LogNormal:
    """Lognormal distribution given by the mean and standard deviation of the value itself
    (value's unit, mean > 0): log-scale s^2 = ln(1 + (sigma/mean)^2), mu = ln(mean) - s^2/2."""

    mean_value: float
    sigma: float
    kind: str = "lognormal"

    def __post_init__(self) -> None:
        positive("mean", self.mean_value)
        positive("sigma", self.sigma)

    @property
    def log_sigma(self) -> float:
        """Standard deviation of ln(value), dimensionless."""
        return math.sqrt(math.log1p((self.sigma / self.mean_value) ** 2))

    def ppf(self, u: np.ndarray) -> np.ndarray:
        """Inverse CDF exp(mu + s Phi^-1(u)) with mu = ln(mean) - s^2/2, in the value's unit."""
        s = self.log_sigma
        return np.exp(math.log(self.mean_value) - 0.5 * s * s + s * special.ndtri(u))

    def mean(self) -> float:
        """The mean of the value (not of its logarithm), in the value's unit."""
        return self.mean_value

    def std(self) -> float:
        """The standard deviation of the value (not of its logarithm), in the value's unit."""
        return self.sigma

    def parameters(self) -> dict[str, float]:
        """``mean``, ``sigma`` (value's unit) and ``log_sigma`` (dimensionless)."""
        return {"mean": self.mean_value, "sigma": self.sigma, "log_sigma": self.log_sigma}


@dataclass(frozen=True)
class TruncatedNormal:
    """A normal of location ``loc`` and scale ``sigma`` kept inside [low, high] (value's unit)."""

    loc: float
    sigma: float
    low: float
    high: float
    kind: str = "truncated-normal"

    def __post_init__(self) -> None:
        finite("mean", self.loc)
        positive("sigma", self.sigma)
        finite("low", self.low)
        finite("high", self.high)
        if not self.low < self.high:
            raise ParameterError(f"must be below high, got low {self.low:.6g} and high {self.high:.6g}",
                                 element="low")
        if not self.low < self.loc < self.high:
            raise ParameterError(f"the truncation [{self.low:.6g}, {self.high:.6g}] must contain the centre "
                                 f"{self.loc:.6g}", element="low")

    def _frozen(self):  # noqa: ANN202 - a scipy frozen distribution
        a, b = (self.low - self.loc) / self.sigma, (self.high - self.loc) / self.sigma
        return stats.truncnorm(a, b, loc=self.loc, scale=self.sigma)

    def ppf(self, u: np.ndarray) -> np.ndarray:
        """Inverse CDF of the truncated normal (scipy ``truncnorm``), in the value's unit."""
        return self._frozen().ppf(u)

    def mean(self) -> float:
        """The mean after truncation (not ``loc``), in the value's unit."""
        return float(self._frozen().mean())

    def std(self) -> float:
        """The standard deviation after truncation (less than ``sigma``), in the value's unit."""
        return float(self._frozen().std())

    def parameters(self) -> dict[str, float]:
        """``mean`` (the location), ``sigma``, ``low`` and ``high`` (value's unit)."""
        return {"mean": self.loc, "sigma": self.sigma, "low": self.low, "high": self.high}


@dataclass(frozen=True)
class CoilHeating:
    """The largest current a voltage-limited driver sends through a copper coil that is warmer
    than when the driver was sized: I = I_nom / (1 + alpha dT), dT uniform in [rise_low,
    rise_high] K, alpha in 1/K (0.00393 for copper). Value's unit is that of ``nominal``."""

    nominal: float
    coefficient_per_k: float
    rise_low_k: float
    rise_high_k: float
    kind: str = "coil-heating"

    def __post_init__(self) -> None:
        positive("nominal", self.nominal)
        positive("coefficient", self.coefficient_per_k)
        non_negative("temperature_rise", self.rise_low_k)
        if not finite("temperature_rise", self.rise_high_k) >= self.rise_low_k:
            raise ParameterError(f"must be [low, high] with low <= high, got [{self.rise_low_k:.6g}, "
                                 f"{self.rise_high_k:.6g}]", element="temperature_rise")

    def ppf(self, u: np.ndarray) -> np.ndarray:
        """Current I_nom / (1 + alpha dT) with dT = rise_high - (rise_high - rise_low) u (K), so
        increasing in u; in the unit of ``nominal``."""
        rise = self.rise_high_k - (self.rise_high_k - self.rise_low_k) * np.asarray(u, float)  # increasing in u
        return self.nominal / (1.0 + self.coefficient_per_k * rise)

    def _spread(self) -> tuple[float, float]:
        """(I_nom / (1 + alpha dT_low), r = alpha (dT_high - dT_low) / (1 + alpha dT_low)): the current
        is the first over 1 + r v with v uniform in [0, 1]."""
        a, lo, hi = self.coefficient_per_k, self.rise_low_k, self.rise_high_k
        base = 1.0 + a * lo
        return self.nominal / base, a * (hi - lo) / base

    def mean(self) -> float:
        """E[I] = I_nom ln((1 + alpha dT_high) / (1 + alpha dT_low)) / (alpha (dT_high - dT_low)),
        in the unit of ``nominal`` (I_nom / (1 + alpha dT) for a fixed rise), as log1p(r) / r, which
        keeps its digits for a narrow rise band."""
        coldest, r = self._spread()
        return coldest if r == 0.0 else coldest * math.log1p(r) / r

    def std(self) -> float:
        """Standard deviation of I over the uniform rise, in the unit of ``nominal`` (0 for a fixed
        rise): Var[1 / (1 + r v)] = 1 / (1 + r) - (log1p(r) / r)^2, or for r < 0.01, where that
        difference would lose the digits of a narrow band, r times 16-point Gauss-Legendre quadrature of
        the centred h = -v / (1 + r v) ((1 / (1 + r v) - 1) / r, exact to rounding there; dividing out r
        keeps its square from underflowing for r < 1e-154)."""
        coldest, r = self._spread()
        if r == 0.0:
            return 0.0
        if r >= 0.01:
            return coldest * math.sqrt(max(0.0, 1.0 / (1.0 + r) - (math.log1p(r) / r) ** 2))
        nodes, weights = np.polynomial.legendre.leggauss(16)
        v, w = 0.5 * (nodes + 1.0), 0.5 * weights
        h = -v / (1.0 + r * v)
        return coldest * r * math.sqrt(float(np.sum(w * (h - np.sum(w * h)) ** 2)))

    def parameters(self) -> dict[str, float]:
        """``nominal`` (its unit), ``coefficient_per_K`` (1/K) and the rise bounds in K."""
        return {"nominal": self.nominal, "coefficient_per_K": self.coefficient_per_k,
                "temperature_rise_low_K": self.rise_low_k, "temperature_rise_high_K": self.rise_high_k}


__all__ = ["KINDS", "CoilHeating", "Distribution", "LogNormal", "Normal", "TruncatedNormal", "Uniform"]
