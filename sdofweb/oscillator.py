"""The single-degree-of-freedom oscillator m x'' + c x' + k x = P(t) and its derived quantities."""

from __future__ import annotations

import math
from dataclasses import dataclass

from sdofweb import _checks

__all__ = [
    "REGIMES",
    "Oscillator",
]

#: The four damping regimes, as returned by :attr:`Oscillator.regime`.
REGIMES = ("undamped", "underdamped", "critically damped", "overdamped")


@dataclass(frozen=True)
class Oscillator:
    """A mass on a linear spring with a viscous damper.

    Every input is limited to |value| <= 1e30 in SI units; m and k >= 1e-30.

    Parameters
    ----------
    m : float
        Mass in kg, > 0.
    c : float
        Viscous damping coefficient in N·s/m, >= 0.
    k : float
        Stiffness in N/m, > 0.

    Raises
    ------
    ValueError
        If a parameter is not finite or out of that range, m <= 0, k <= 0 or c < 0, naming the
        parameter and its value.

    Examples
    --------
    >>> osc = Oscillator(m=2.0, c=1.0, k=8.0)
    >>> osc.omega_n, osc.zeta, osc.regime
    (2.0, 0.125, 'underdamped')
    """

    m: float
    c: float
    k: float

    def __post_init__(self) -> None:
        object.__setattr__(self, "m", _checks.positive("m", self.m))
        object.__setattr__(self, "c", _checks.non_negative("c", self.c))
        object.__setattr__(self, "k", _checks.positive("k", self.k))
        # In range, ωn is in [1e-30, 1e30] rad/s and ζ <= 5e59: nothing derived can overflow.

    @classmethod
    def from_zeta(cls, *, m: float, k: float, zeta: float) -> Oscillator:
        """Build an oscillator from its damping ratio.

        Parameters
        ----------
        m : float
            Mass in kg, > 0.
        k : float
            Stiffness in N/m, > 0.
        zeta : float
            Damping ratio c / c_critical (dimensionless), >= 0.

        Returns
        -------
        Oscillator
            With c = zeta · 2√(k m) in N·s/m; ``zeta = 1`` gives exactly critical damping.
        """
        m = _checks.positive("m", m)
        k = _checks.positive("k", k)
        zeta = _checks.non_negative("zeta", zeta)
        return cls(m=m, c=zeta * 2.0 * math.sqrt(k * m), k=k)

    @property
    def omega_n(self) -> float:
        """Undamped natural circular frequency √(k/m), in rad/s."""
        return math.sqrt(self.k / self.m)

    @property
    def c_critical(self) -> float:
        """Critical damping coefficient 2√(k m), in N·s/m."""
        return 2.0 * math.sqrt(self.k * self.m)

    @property
    def zeta(self) -> float:
        """Damping ratio c / c_critical (dimensionless)."""
        return self.c / self.c_critical

    @property
    def sigma(self) -> float:
        """Decay rate ζ ωn = c / 2m of the free response envelope, in 1/s."""
        return self.zeta * self.omega_n

    @property
    def omega_d(self) -> float:
        """Damped natural frequency ωn √(1 − ζ²) in rad/s; 0.0 when ζ >= 1."""
        zeta = self.zeta
        if zeta >= 1.0:
            return 0.0
        return self.omega_n * math.sqrt((1.0 - zeta) * (1.0 + zeta))

    @property
    def regime(self) -> str:
        """``"undamped"``, ``"underdamped"``, ``"critically damped"`` or ``"overdamped"``."""
        if self.c == 0.0:
            return "undamped"
        if self.zeta < 1.0:
            return "underdamped"
        return "critically damped" if self.zeta == 1.0 else "overdamped"

    @property
    def roots(self) -> tuple[complex, complex]:
        """The roots s1, s2 of m s² + c s + k = 0, in 1/s.

        Underdamped: −σ ± iωd (s1 with the + sign). Overdamped: s1 is the slow root
        −ωn²/(σ + ω̂), computed without cancellation, s2 = −(σ + ω̂), with ω̂ = ωn√(ζ² − 1).
        Critically damped: both exactly −ωn.
        """
        zeta, omega_n = self.zeta, self.omega_n
        if zeta <= 1.0:
            return complex(-self.sigma, self.omega_d), complex(-self.sigma, -self.omega_d)
        spread = omega_n * math.sqrt((zeta - 1.0) * (zeta + 1.0))
        fast = -(self.sigma + spread)
        return complex(-omega_n * omega_n / (self.sigma + spread), 0.0), complex(fast, 0.0)

    @property
    def f_n(self) -> float:
        """Undamped natural frequency ωn / 2π, in Hz."""
        return self.omega_n / (2.0 * math.pi)

    @property
    def period_n(self) -> float:
        """Undamped natural period 2π / ωn, in s."""
        return 2.0 * math.pi / self.omega_n

    @property
    def period_d(self) -> float | None:
        """Damped natural period 2π / ωd in s; None when ζ >= 1 (the motion does not oscillate)."""
        omega_d = self.omega_d
        return 2.0 * math.pi / omega_d if omega_d > 0.0 else None

    @property
    def log_decrement(self) -> float | None:
        """Logarithmic decrement δ = ln(x_i / x_{i+1}) = 2πζ/√(1 − ζ²); None when ζ >= 1."""
        omega_d = self.omega_d
        return 2.0 * math.pi * self.sigma / omega_d if omega_d > 0.0 else None

    @property
    def quality_factor(self) -> float:
        """Quality factor Q = 1 / (2ζ) (dimensionless); ``math.inf`` when c = 0 or ζ underflows."""
        zeta = self.zeta
        return math.inf if zeta == 0.0 else 1.0 / (2.0 * zeta)

    def static_deflection(self, P0: float) -> float:
        """Static deflection under a constant force.

        Parameters
        ----------
        P0 : float
            Force in N (any sign).

        Returns
        -------
        float
            P0 / k, in m: the amplitude the force would produce if applied slowly.
        """
        return _checks.finite("P0", P0) / self.k

    def free_amplitude_phase(self, x0: float, v0: float) -> tuple[float, float] | None:
        """Amplitude X in m and phase φ in rad of x(t) = X e^{−σt} cos(ωd t − φ).

        Parameters
        ----------
        x0 : float
            Initial displacement in m.
        v0 : float
            Initial velocity in m/s.

        Returns
        -------
        tuple of float or None
            ``(X, phi)`` with X >= 0 and φ in (−π, π]; None when ζ >= 1 (no oscillation).
        """
        x0 = _checks.finite("x0", x0)
        v0 = _checks.finite("v0", v0)
        omega_d = self.omega_d
        if omega_d == 0.0:
            return None
        quadrature = (v0 + self.sigma * x0) / omega_d
        return math.hypot(x0, quadrature), math.atan2(quadrature, x0)
