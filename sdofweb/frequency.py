"""Frequency response of the oscillator to P0 sin(ωt): receptance, amplification and phase lag."""

from __future__ import annotations

import math

import numpy as np

from sdofweb import _checks
from sdofweb.oscillator import Oscillator


def frequency_response(osc: Oscillator, omega: object) -> np.ndarray:
    """Complex receptance H(ω) = X/P0 = 1 / (k − mω² + icω), in m/N.

    Parameters
    ----------
    osc : Oscillator
        The system.
    omega : array_like
        Forcing circular frequencies in rad/s, >= 0, any shape (a scalar gives a 0-d array).

    Returns
    -------
    numpy.ndarray
        Complex, shaped like ``omega``. The steady response to P0 sin(ωt) is
        P0 |H| sin(ωt − ψ) with ψ = −arg H. Exactly at undamped resonance (c = 0 and k = mω²)
        the response has no steady state and H is complex infinity there; so it is where c is so
        small (below about 1e-300 N·s/m) that |H| at resonance exceeds the float64 range.

    Raises
    ------
    ValueError
        If any ω is negative or not finite.
    """
    omega = _checks.frequency_array(omega)
    denominator = (osc.k - osc.m * omega * omega) + 1j * (osc.c * omega)
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):
        receptance = 1.0 / denominator
    return np.where(np.isfinite(receptance), receptance, complex(np.inf, 0.0))


def amplification(osc: Oscillator, omega: object) -> np.ndarray:
    """Dynamic amplification factor k|H(ω)| = 1/√((1 − β²)² + (2ζβ)²), dimensionless.

    Parameters
    ----------
    osc : Oscillator
        The system.
    omega : array_like
        Forcing circular frequencies in rad/s, >= 0, any shape.

    Returns
    -------
    numpy.ndarray
        Float, shaped like ``omega``; 1 at ω = 0, ``inf`` exactly at undamped resonance, and
        where ζ is so small (below about 1e-308) that k|H| near resonance, about 1/(2ζ), passes
        float64.
    """
    receptance = np.abs(frequency_response(osc, omega))
    with np.errstate(over="ignore"):  # k |H| beyond float64 is inf, as |H| itself is
        return osc.k * receptance


def phase_lag(osc: Oscillator, omega: object) -> np.ndarray:
    """Phase lag ψ = −arg H(ω) of the steady displacement behind the force, in rad, in [0, π].

    Parameters
    ----------
    osc : Oscillator
        The system.
    omega : array_like
        Forcing circular frequencies in rad/s, >= 0, any shape.

    Returns
    -------
    numpy.ndarray
        Float, shaped like ``omega``: 0 below and π above resonance when c = 0, and π/2 at
        undamped resonance, where the particular solution −(P0 t / 2mω) cos(ωt) lags by a quarter
        period.
    """
    omega = _checks.frequency_array(omega)
    stiffness_excess = osc.k - osc.m * omega * omega
    lag = np.arctan2(osc.c * omega, stiffness_excess)
    return np.where((stiffness_excess == 0) & (osc.c * omega == 0), math.pi / 2, lag)


def amplification_peak(osc: Oscillator) -> tuple[float, float]:
    """Frequency and height of the largest dynamic amplification k|H(ω)| over ω >= 0.

    Parameters
    ----------
    osc : Oscillator
        The system.

    Returns
    -------
    tuple of float
        ``(omega_peak, peak)``: ω in rad/s where k|H| is largest and that largest value
        (dimensionless). For ζ < 1/√2 the peak is at ωn√(1 − 2ζ²) with height 1/(2ζ√(1 − ζ²));
        for ζ >= 1/√2 it is at ω = 0 with height 1; undamped, it is ``(ωn, inf)``, and the height
        is ``inf`` too where ζ is so small (below about 1e-308) that it passes float64.
    """
    zeta = osc.zeta
    if zeta == 0.0:  # c = 0, or subnormal beside c_critical
        return osc.omega_n, math.inf
    if 2.0 * zeta * zeta >= 1.0:
        return 0.0, 1.0
    omega_peak = osc.omega_n * math.sqrt(1.0 - 2.0 * zeta * zeta)
    return omega_peak, 1.0 / (2.0 * zeta * math.sqrt((1.0 - zeta) * (1.0 + zeta)))
