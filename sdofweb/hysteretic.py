"""Hysteretic (structural) damping: complex stiffness k(1 + iη), and the loops of damping elements.

In steady harmonic motion a hysteretic element acts like a spring k plus a damper whose coefficient
falls with frequency, c_eq = ηk/ω, so the energy lost per cycle, π η k X², does not depend on ω.
The steady response to P0 sin(ωt) is P0 |H| sin(ωt − ψ) with H the receptance below, ψ = −arg H.
(Complex stiffness describes steady harmonic motion only; it is not a model for transients.)
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike

from sdofweb import _checks

__all__ = [
    "DampingLoop",
    "damping_loop",
    "hysteretic_equivalent_damping",
    "hysteretic_receptance",
]


def hysteretic_receptance(*, m: float, k: float, eta: float, omega: ArrayLike) -> np.ndarray:
    """Receptance H(ω) = 1 / (k(1 + iη) − mω²) with hysteretic damping, in m/N.

    Parameters
    ----------
    m : float
        Mass in kg, > 0.
    k : float
        Stiffness in N/m, > 0.
    eta : float
        Loss factor η (dimensionless), >= 0.
    omega : array_like
        Forcing circular frequencies in rad/s, >= 0, any shape.

    Returns
    -------
    numpy.ndarray
        Complex, shaped like ``omega``. |H| = 1/(ηk) at ω = √(k/m), where the phase lag is π/2;
        unlike viscous damping the lag tends to atan η, not 0, as ω → 0. With η = 0 exactly at
        ω = √(k/m), H is complex infinity.

    Raises
    ------
    ValueError
        If m or k is not finite and > 0, η not finite and >= 0, or an ω negative or not finite.
    """
    m = _checks.positive("m", m)
    k = _checks.positive("k", k)
    eta = _checks.non_negative("eta", eta)
    omega = _checks.frequency_array(omega)
    denominator = (k - m * omega * omega) + 1j * (eta * k)
    with np.errstate(divide="ignore", invalid="ignore"):
        receptance = 1.0 / denominator
    return np.where(denominator == 0, complex(np.inf, 0.0), receptance)


def hysteretic_equivalent_damping(*, k: float, eta: float, omega: ArrayLike) -> np.ndarray:
    """Viscous coefficient c_eq = ηk/ω that loses the same energy per cycle at ω, in N·s/m.

    Parameters
    ----------
    k : float
        Stiffness in N/m, > 0.
    eta : float
        Loss factor η (dimensionless), >= 0.
    omega : array_like
        Circular frequencies in rad/s, in [1e-30, 1e30], any shape.

    Returns
    -------
    numpy.ndarray
        c_eq shaped like ``omega``; a viscous oscillator with c = c_eq has the same receptance
        as the hysteretic one at that one frequency.

    Raises
    ------
    ValueError
        If k is not finite and > 0, η not finite and >= 0, or an ω is outside [1e-30, 1e30].
    """
    k = _checks.positive("k", k)
    eta = _checks.non_negative("eta", eta)
    omega = _checks.frequency_array(omega)
    if omega.size and omega.min() < _checks.MIN_POSITIVE:
        raise ValueError(
            f"omega must be >= {_checks.MIN_POSITIVE:g} rad/s for an equivalent viscous damping "
            f"(it divides), got omega = {float(omega.min())!r}"
        )
    return eta * k / omega


@dataclass(frozen=True)
class DampingLoop:
    """Force in a spring-damper element against its displacement over one period of x = X sin(ωt).

    Attributes
    ----------
    t : numpy.ndarray
        Times over one period, 0 <= t <= 2π/ω, in s (the last point closes the loop).
    x : numpy.ndarray
        Displacement X sin(ωt) in m.
    elastic_force : numpy.ndarray
        Spring force k x in N.
    damping_force : numpy.ndarray
        Dissipative force (ηk + cω) X cos(ωt) in N: the hysteretic part ηk/ω · x' and the
        viscous part c x'.
    force : numpy.ndarray
        Total element force, elastic + damping, in N.
    energy_per_cycle : float
        Area of the loop, ∮ force dx = π (ηk + cω) X², in J.
    """

    t: np.ndarray
    x: np.ndarray
    elastic_force: np.ndarray
    damping_force: np.ndarray
    force: np.ndarray
    energy_per_cycle: float


def damping_loop(
    *,
    k: float,
    amplitude: float,
    omega: float,
    eta: float = 0.0,
    c: float = 0.0,
    samples: int = 401,
) -> DampingLoop:
    """The steady-state loop (an ellipse) of a spring with hysteretic and/or viscous damping.

    Parameters
    ----------
    k : float
        Stiffness in N/m, > 0.
    amplitude : float
        Displacement amplitude X in m, >= 0 (for a driven mass, P0 |H(ω)|).
    omega : float
        Circular frequency in rad/s, > 0.
    eta : float, optional
        Hysteretic loss factor η, >= 0 (default 0).
    c : float, optional
        Viscous coefficient in N·s/m, >= 0 (default 0).
    samples : int, optional
        Points on the loop, 3 to ``MAX_COUNT`` (100 000) (default 401).

    Returns
    -------
    DampingLoop
        Energy lost per cycle π η k X² (hysteretic, independent of ω) plus π c ω X² (viscous).

    Raises
    ------
    ValueError
        If a parameter is not finite or out of range.
    """
    k = _checks.positive("k", k)
    amplitude = _checks.non_negative("amplitude", amplitude)
    omega = _checks.positive("omega", omega)
    eta = _checks.non_negative("eta", eta)
    c = _checks.non_negative("c", c)
    samples = _checks.count("samples", samples, minimum=3)
    phase = np.linspace(0.0, 2.0 * math.pi, samples)
    x = amplitude * np.sin(phase)
    loss_stiffness = eta * k + c * omega  # N/m: the damping force per unit of X cos(ωt)
    elastic = k * x
    damping = loss_stiffness * amplitude * np.cos(phase)
    return DampingLoop(
        phase / omega,
        x,
        elastic,
        damping,
        elastic + damping,
        math.pi * loss_stiffness * amplitude**2,
    )
