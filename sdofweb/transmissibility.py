"""Base excitation, force transmitted to the base and rotating unbalance.

With β = ω/ωn and the complex denominator D(β) = 1 − β² + 2iζβ:

* base motion y = Y sin(ωt): the absolute displacement X/Y = (1 + 2iζβ)/D, so
  |X/Y| = √(1 + (2ζβ)²)/|D| (displacement transmissibility);
* harmonic force P0 sin(ωt) on the mass: the force the spring and damper pass to the base,
  k x + c x', has amplitude P0 (1 + 2iζβ)/D: the force transmissibility is the same ratio;
* the motion relative to the base, z = x − y, has Z/Y = β²/D;
* a rotating unbalance m0 at radius e drives the mass m (which includes m0) with m0 e ω² sin(ωt),
  so m X/(m0 e) = β²/|D|, the same curve as |Z/Y|. It tends to 0 as β → 0 and to 1 as β → ∞.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike

from sdofweb import _checks
from sdofweb.oscillator import Oscillator
from sdofweb.response import Response, forced_response, free_response

__all__ = [
    "FAMILY_ZETAS",
    "base_excitation_response",
    "transmissibility",
    "unbalance_force",
    "unbalance_ratio",
]

#: Damping ratios of the transmissibility family drawn against β.
FAMILY_ZETAS = (0.05, 0.1, 0.2, 0.3, 0.5, 0.7, 1.0)


def _ratios(zeta: ArrayLike, beta: ArrayLike) -> tuple[np.ndarray, np.ndarray]:
    return _checks.non_negative_array("zeta", zeta), _checks.non_negative_array("beta", beta)


def _denominator(zeta: np.ndarray, beta: np.ndarray) -> np.ndarray:
    """|1 − β² + 2iζβ| without cancellation: 1 − β² = (1 − β)(1 + β)."""
    return np.hypot((1.0 - beta) * (1.0 + beta), 2.0 * zeta * beta)


def transmissibility(zeta: ArrayLike, beta: ArrayLike) -> np.ndarray:
    """Displacement (and force) transmissibility √(1 + (2ζβ)²)/√((1 − β²)² + (2ζβ)²).

    Parameters
    ----------
    zeta : array_like
        Damping ratio(s), dimensionless, >= 0.
    beta : array_like
        Frequency ratio(s) ω/ωn, dimensionless, >= 0; broadcast against ``zeta``.

    Returns
    -------
    numpy.ndarray
        |X/Y| for base motion y = Y sin(ωt), which is also the ratio of the force amplitude
        passed to the base to P0 for a harmonic force on the mass. Equal to 1 at β = √2 for every
        ζ; ``inf`` at undamped resonance (ζ = 0, β = 1), where the response has no steady state,
        as :func:`sdofweb.frequency.amplification` is, and where ζ is so small (below about
        1e-308) that the peak 1/(2ζ) passes the float64 range.
    """
    zeta, beta = _ratios(zeta, beta)
    with np.errstate(divide="ignore", over="ignore"):
        return np.hypot(1.0, 2.0 * zeta * beta) / _denominator(zeta, beta)


def unbalance_ratio(zeta: ArrayLike, beta: ArrayLike) -> np.ndarray:
    """Rotating-unbalance response m X/(m0 e) = β²/|1 − β² + 2iζβ|, dimensionless.

    This is also |Z/Y|, the motion relative to a base moving as Y sin(ωt).

    Parameters
    ----------
    zeta : array_like
        Damping ratio(s), dimensionless, >= 0.
    beta : array_like
        Frequency ratio(s) ω/ωn, dimensionless, >= 0; broadcast against ``zeta``.

    Returns
    -------
    numpy.ndarray
        m X/(m0 e) with m the total mass (kg), m0 the unbalanced mass (kg) and e its eccentricity
        (m); 0 at β = 0, → 1 as β → ∞, peak 1/(2ζ√(1 − ζ²)) at β = 1/√(1 − 2ζ²) for ζ < 1/√2;
        ``inf`` at undamped resonance (ζ = 0, β = 1), like :func:`transmissibility`, and where ζ
        is so small (below about 1e-308) that the peak passes the float64 range.
    """
    zeta, beta = _ratios(zeta, beta)
    with np.errstate(divide="ignore", over="ignore"):
        return np.where(beta == 0.0, 0.0, beta * beta / _denominator(zeta, beta))


def unbalance_force(m0: float, e: float, omega: float) -> float:
    """Amplitude m0 e ω² in N of the force of an unbalanced mass m0 (kg) at radius e (m).

    Parameters
    ----------
    m0 : float
        Unbalanced mass in kg, > 0.
    e : float
        Eccentricity in m, > 0.
    omega : float
        Spin rate in rad/s, >= 0.

    Returns
    -------
    float
        P0 in N for :func:`~sdofweb.response.forced_response`.
    """
    m0, e = _checks.positive("m0", m0), _checks.positive("e", e)
    omega = _checks.non_negative("omega", omega)
    return m0 * e * omega * omega


def base_excitation_response(
    osc: Oscillator, *, Y: float, omega: float, t: np.ndarray, x0: float = 0.0, v0: float = 0.0
) -> Response:
    """Exact absolute motion of the mass when the base moves as y = Y sin(ωt).

    m x'' + c (x' − y') + k (x − y) = 0, i.e. m x'' + c x' + k x = kY sin(ωt) + cYω cos(ωt).
    The response from rest to a unit force sin(ωt), u, gives the response to cos(ωt) as u'/ω
    (u' starts from rest too), so x = free(x0, v0) + Y (k u + c u').

    Parameters
    ----------
    osc : Oscillator
        The system, its spring and damper attached to the moving base.
    Y : float
        Base displacement amplitude in m.
    omega : float
        Base circular frequency in rad/s, >= 0.
    t : array_like
        Times in s.
    x0, v0 : float, optional
        Initial displacement (m) and velocity (m/s) of the mass (default 0).

    Returns
    -------
    Response
        x in m, v in m/s, a in m/s² of the mass (absolute), shaped like ``t``.
    """
    Y = _checks.finite("Y", Y)
    unit = forced_response(osc, P0=1.0, omega=omega, t=t)
    free = free_response(osc, x0=x0, v0=v0, t=t)
    with _checks.float64_range(f"Y = {Y!r}, omega = {omega!r} and {osc}"):
        jerk = (-osc.c * unit.a - osc.k * unit.v + omega * np.cos(omega * unit.t)) / osc.m
        x = free.x + Y * (osc.k * unit.x + osc.c * unit.v)
        v = free.v + Y * (osc.k * unit.v + osc.c * unit.a)
        a = free.a + Y * (osc.k * unit.a + osc.c * jerk)
    return Response(unit.t, x, v, a)
