"""Periodic forcing as a Fourier series, and its steady response harmonic by harmonic."""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike

from sdofweb import _checks
from sdofweb.frequency import frequency_response
from sdofweb.oscillator import Oscillator

__all__ = [
    "FourierSeries",
    "HarmonicResponse",
    "periodic_steady_response",
    "sawtooth_series",
    "square_wave_series",
]


@dataclass(frozen=True)
class FourierSeries:
    """A periodic force mean + Σ_j (a_j cos(jωt) + b_j sin(jωt)).

    Attributes
    ----------
    omega : float
        Fundamental circular frequency ω = 2π / T in rad/s.
    orders : numpy.ndarray
        Harmonic numbers j (integers >= 1).
    mean : float
        Mean force in N.
    cosine : numpy.ndarray
        a_j in N.
    sine : numpy.ndarray
        b_j in N.
    """

    omega: float
    orders: np.ndarray
    mean: float
    cosine: np.ndarray
    sine: np.ndarray

    @property
    def amplitudes(self) -> np.ndarray:
        """Amplitude √(a_j² + b_j²) of each harmonic, in N."""
        return np.hypot(self.cosine, self.sine)

    def evaluate(self, t: ArrayLike) -> np.ndarray:
        """The partial sum of the series.

        Parameters
        ----------
        t : array_like
            Times in s, one-dimensional, >= 0.

        Returns
        -------
        numpy.ndarray
            The force in N, shaped like ``t``.
        """
        phase = np.multiply.outer(_time_harmonic_grid(t, self.orders), self.omega * self.orders)
        return self.mean + np.cos(phase) @ self.cosine + np.sin(phase) @ self.sine


def _harmonics(period: float, harmonics: int) -> tuple[float, np.ndarray]:
    period = _checks.positive("period", period)
    harmonics = _checks.count("harmonics", harmonics, minimum=1)
    return 2.0 * math.pi / period, np.arange(1, harmonics + 1)


def _time_harmonic_grid(t: ArrayLike, orders: np.ndarray) -> np.ndarray:
    """``t`` checked, and refused if the (times × harmonics) grid passes MAX_VALUES values."""
    t = _checks.time_array(t)
    if t.size * orders.size > _checks.MAX_VALUES:
        raise ValueError(
            f"t and harmonics must give at most {_checks.MAX_VALUES} samples × harmonics, "
            f"got {t.size} × {orders.size}"
        )
    return t


def square_wave_series(*, amplitude: float, period: float, harmonics: int) -> FourierSeries:
    """Fourier series of :func:`square_wave`: (4F/π) Σ_{j odd} sin(jωt) / j.

    Parameters
    ----------
    amplitude : float
        Height F in N.
    period : float
        Period T in s, > 0.
    harmonics : int
        Number of harmonics j = 1 ... harmonics kept (the even ones are zero).

    Returns
    -------
    FourierSeries
        The series: fundamental ω in rad/s, coefficients in N of orders 1 … harmonics (even: 0).

    Raises
    ------
    ValueError
        If a parameter is out of range.
    """
    amplitude = _checks.finite("amplitude", amplitude)
    omega, orders = _harmonics(period, harmonics)
    sine = np.where(orders % 2 == 1, 4.0 * amplitude / (math.pi * orders), 0.0)
    return FourierSeries(omega, orders, 0.0, np.zeros(orders.size), sine)


def sawtooth_series(*, amplitude: float, period: float, harmonics: int) -> FourierSeries:
    """Fourier series of :func:`sawtooth_wave`: −(2F/π) Σ_j sin(jωt) / j.

    Parameters
    ----------
    amplitude : float
        Peak force F in N.
    period : float
        Period T in s, > 0.
    harmonics : int
        Number of harmonics kept, >= 1.

    Returns
    -------
    FourierSeries
        The series: fundamental ω in rad/s and its coefficients in N of orders 1 … harmonics.

    Raises
    ------
    ValueError
        If a parameter is out of range.
    """
    amplitude = _checks.finite("amplitude", amplitude)
    omega, orders = _harmonics(period, harmonics)
    return FourierSeries(
        omega, orders, 0.0, np.zeros(orders.size), -2.0 * amplitude / (math.pi * orders)
    )


@dataclass(frozen=True)
class HarmonicResponse:
    """The steady response to a periodic force, built harmonic by harmonic.

    Attributes
    ----------
    t : numpy.ndarray
        Times in s.
    x : numpy.ndarray
        Steady displacement in m, shaped like ``t``.
    v : numpy.ndarray
        Steady velocity in m/s, shaped like ``t``.
    orders : numpy.ndarray
        Harmonic numbers j.
    omegas : numpy.ndarray
        Harmonic circular frequencies jω in rad/s.
    force_amplitudes : numpy.ndarray
        Force amplitude of each harmonic, in N.
    amplitudes : numpy.ndarray
        Displacement amplitude of each harmonic, |H(jω)| × force amplitude, in m.
    phase_lags : numpy.ndarray
        Lag ψ_j = −arg H(jω) of each harmonic of x behind its harmonic of force, in rad, in [0, π].
    static : float
        The mean displacement, mean force / k, in m.
    """

    t: np.ndarray
    x: np.ndarray
    v: np.ndarray
    orders: np.ndarray
    omegas: np.ndarray
    force_amplitudes: np.ndarray
    amplitudes: np.ndarray
    phase_lags: np.ndarray
    static: float


def periodic_steady_response(
    osc: Oscillator, series: FourierSeries, t: ArrayLike
) -> HarmonicResponse:
    """Steady response Σ_j H(jω) × (harmonic j of the force), H from :func:`frequency_response`.

    Parameters
    ----------
    osc : Oscillator
        The system.
    series : FourierSeries
        The periodic force.
    t : array_like
        Times in s, one-dimensional, >= 0.

    Returns
    -------
    HarmonicResponse
        The partial sum over the harmonics of ``series``; for the square and sawtooth waves the
        neglected tail is below (2F/π) Σ_{j>J} 1/(j |k − m j²ω²|), about F/(π m ω² J²).

    Raises
    ------
    ValueError
        If ``t`` is invalid, or a harmonic falls exactly on the natural frequency of an undamped
        oscillator (no steady state exists), or the steady state leaves float64 (a harmonic
        within a subnormal damping of resonance).
    """
    t = _time_harmonic_grid(t, series.orders)
    omegas = series.omega * series.orders
    receptance = frequency_response(osc, omegas)
    if np.any(np.isinf(receptance)):
        order = int(series.orders[np.isinf(receptance)][0])
        raise ValueError(f"harmonic {order} is at the undamped natural frequency: no steady state")
    with _checks.float64_range(f"this forcing series and {osc}"):
        phasors = (series.sine + 1j * series.cosine) * receptance  # x_j = Im(phasor e^{ijωt})
        phase = np.multiply.outer(t, omegas)
        cosine, sine = np.cos(phase), np.sin(phase)
        static = series.mean / osc.k
        x = static + sine @ phasors.real + cosine @ phasors.imag
        v = cosine @ (omegas * phasors.real) - sine @ (omegas * phasors.imag)
        _checks.in_float64(f"this forcing series and {osc}", x, v)
    return HarmonicResponse(
        t.copy(),
        x,
        v,
        series.orders.copy(),
        omegas,
        series.amplitudes,
        np.abs(receptance) * series.amplitudes,
        -np.angle(receptance),
        static,
    )
