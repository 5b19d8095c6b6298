"""Frequency response of the oscillator to P0 sin(ωt): receptance, amplification and phase lag.

Near resonance everything hangs on the detuning k − mω², a difference of two nearly equal
numbers: it is computed here with error-free products (Dekker's), so that it is exact to the
rounding of its own value, and a detuning within the rounding of the inputs themselves
(:data:`RESONANCE_ULPS`) is resonance, k = mω² exactly: ω = ωn = √(k/m), rounded, is in tune.
"""

from __future__ import annotations

import math

import numpy as np
from numpy.typing import ArrayLike

from sdofweb import _checks
from sdofweb.oscillator import Oscillator

__all__ = [
    "RESONANCE_ULPS",
    "amplification",
    "amplification_peak",
    "frequency_response",
    "in_tune",
    "phase_lag",
    "undamped_resonance",
]

#: A detuning |k − mω²| of at most this many ulps of k is resonance, k = mω²: rounding m, k and
#: ω = √(k/m) to float64 detunes by up to 1.5 ulps of k (0.54 at m = 10, k = 100).
RESONANCE_ULPS = 4
_EPS = float(np.finfo(float).eps)
_SPLITTER = 134217729.0  # 2^27 + 1: Veltkamp's split of a float64 into two 26-bit halves


def _split(a):
    """Veltkamp: high + low = a exactly, each half with at most 26 significant bits."""
    scaled = _SPLITTER * a
    high = scaled - (scaled - a)
    return high, a - high


def _two_product(a, b):
    """p, e with p = fl(a b) and a b = p + e exactly (Dekker), for |a|, |b| below 1e290."""
    product = a * b
    a_high, a_low = _split(a)
    b_high, b_low = _split(b)
    error = ((a_high * b_high - product) + a_high * b_low + a_low * b_high) + a_low * b_low
    return product, error


def _stiffness_excess(osc: Oscillator, omega: np.ndarray) -> np.ndarray:
    """The detuning k − mω² in N/m, exact to its own rounding; 0.0 within RESONANCE_ULPS of k."""
    w = float(omega) if omega.ndim == 0 else omega  # a scalar in Python floats: 10x faster
    square, square_error = _two_product(w, w)  # ω² = square + square_error exactly
    inertia, inertia_error = _two_product(osc.m, square)
    # k − inertia is exact near resonance (Sterbenz); m · square_error is below ulp(mω²) / 2.
    excess = (osc.k - inertia) - (inertia_error + osc.m * square_error)
    return np.where(np.abs(excess) <= RESONANCE_ULPS * _EPS * osc.k, 0.0, excess)


def frequency_response(osc: Oscillator, omega: ArrayLike) -> np.ndarray:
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
        P0 |H| sin(ωt − ψ) with ψ = −arg H. At undamped resonance (c = 0 and k = mω² to within
        :data:`RESONANCE_ULPS` ulps of k, as at ω = ωn rounded) the response has no steady state
        and H is complex infinity there; so it is where c is so small (below about
        1e-300 N·s/m) that |H| at resonance exceeds the float64 range. Elsewhere H is exact to a
        few roundings of its own value, however close to resonance.

    Raises
    ------
    ValueError
        If any ω is negative or not finite.
    """
    omega = _checks.frequency_array(omega)
    denominator = _stiffness_excess(osc, omega) + 1j * (osc.c * omega)
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):
        receptance = 1.0 / denominator
    return np.where(np.isfinite(receptance), receptance, complex(np.inf, 0.0))


def in_tune(osc: Oscillator, omega: float) -> bool:
    """Whether P0 sin(ωt) drives the oscillator at resonance, ω = ωn, whatever its damping.

    Parameters
    ----------
    osc : Oscillator
        The system.
    omega : float
        Forcing circular frequency in rad/s, >= 0.

    Returns
    -------
    bool
        True where k = mω² to within :data:`RESONANCE_ULPS` ulps of k, the rounding of the
        inputs themselves (ω = √(k/m) rounded to float64 included): the same test
        :func:`frequency_response` and :func:`undamped_resonance` make. The peak of the
        amplitude, at ωn√(1 − 2ζ²) (:func:`amplification_peak`), is another frequency.

    Raises
    ------
    ValueError
        If ω is negative or not a finite number.
    """
    omega = _checks.non_negative("omega", omega)
    return bool(_stiffness_excess(osc, np.asarray(omega)) == 0.0)


def undamped_resonance(osc: Oscillator, omega: float) -> bool:
    """Whether P0 sin(ωt) drives the oscillator at undamped resonance, where no steady state exists.

    Parameters
    ----------
    osc : Oscillator
        The system.
    omega : float
        Forcing circular frequency in rad/s, >= 0.

    Returns
    -------
    bool
        True where H(ω) is complex infinity (:func:`frequency_response`): c = 0 and k = mω² to
        within :data:`RESONANCE_ULPS` ulps of k (ω = ωn rounded included), or c so small that
        |H| passes float64 there. The response then grows without bound.

    Raises
    ------
    ValueError
        If ω is negative or not a finite number.
    """
    omega = _checks.non_negative("omega", omega)
    return bool(np.isinf(frequency_response(osc, omega)))


def amplification(osc: Oscillator, omega: ArrayLike) -> np.ndarray:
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


def phase_lag(osc: Oscillator, omega: ArrayLike) -> np.ndarray:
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
        resonance (within :data:`RESONANCE_ULPS`, as for :func:`frequency_response`), where with
        c = 0 the particular solution −(P0 t / 2mω) cos(ωt) lags by a quarter period.
    """
    omega = _checks.frequency_array(omega)
    stiffness_excess = _stiffness_excess(osc, omega)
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
