"""Random vibration: the response to band-limited white noise, against |H|² and its RMS."""

from __future__ import annotations

import itertools
import math
from dataclasses import dataclass

import numpy as np

from sdofweb.excitation.forcing import RandomForcing
from sdofweb.frequency import frequency_response
from sdofweb.oscillator import Oscillator
from sdofweb.response import Response

__all__ = [
    "RandomResponseSpectra",
    "random_response_spectra",
]


@dataclass(frozen=True)
class RandomResponseSpectra:
    """The response to random forcing next to its prediction from the frequency response.

    Attributes
    ----------
    frequency : numpy.ndarray
        Frequencies f in Hz.
    force_psd : numpy.ndarray
        Welch estimate of the force's one-sided PSD, in N²/Hz.
    response_psd : numpy.ndarray
        Welch estimate of the displacement's one-sided PSD, in m²/Hz.
    predicted_psd : numpy.ndarray
        |H(2πf)|² sinc⁴(fΔt) × ``force_psd``, in m²/Hz: the sinc⁴ factor (sinc x = sin πx / πx) is
        the linear interpolation between samples, whose transfer function is sinc²(fΔt).
    rms : float
        Root mean square of the displacement over the record, in m.
    rms_theory : float
        √(∫_0^bandwidth |H(2πf)|² sinc⁴(fΔt) S_f df) with the nominal flat
        S_f = rms_force² / bandwidth, in m; ``inf`` when c = 0 and f_n lies in the band.
    rms_error : float
        rms / rms_theory − 1, dimensionless.
    psd_error : float
        Root mean square of log10(response_psd / predicted_psd) over 0 < f <= bandwidth, in decades.
    """

    frequency: np.ndarray
    force_psd: np.ndarray
    response_psd: np.ndarray
    predicted_psd: np.ndarray
    rms: float
    rms_theory: float
    rms_error: float
    psd_error: float


def random_response_spectra(
    osc: Oscillator, forcing: RandomForcing, response: Response, *, segment: int = 1024
) -> RandomResponseSpectra:
    """Compare the response to random forcing with |H|² × force PSD and with the theoretical RMS.

    Parameters
    ----------
    osc : Oscillator
        The system that gave ``response``.
    forcing : RandomForcing
        The force, from :func:`random_force`.
    response : Response
        The response to it, from :func:`excitation_response`.
    segment : int, optional
        Welch segment length in samples (Hann window, half overlap), >= 8; capped at the record
        length (default 1024; its frequency resolution is 1 / (segment Δt)).

    Returns
    -------
    RandomResponseSpectra
        The record includes the start-up transient from the initial conditions; over a record many
        decay times 1/(ζωn) long its share is small. The theory treats the force as ideal
        band-limited white noise, interpolated linearly between samples.

    Raises
    ------
    ValueError
        If the arguments do not belong together or ``segment`` is out of range.
    """
    from scipy import signal  # deferred: importing scipy.signal takes about 0.7 s

    if not isinstance(forcing, RandomForcing):
        raise ValueError(f"forcing must be a RandomForcing, got {type(forcing).__name__}")
    if response.t.shape != forcing.t.shape:
        raise ValueError(f"response has {response.t.size} samples but forcing has {forcing.t.size}")
    if isinstance(segment, bool) or not isinstance(segment, (int, np.integer)) or segment < 8:
        raise ValueError(f"segment must be a whole number >= 8, got {segment!r}")
    rate = 1.0 / forcing.step
    length = min(int(segment), forcing.t.size)
    frequency, force_psd = signal.welch(forcing.after, fs=rate, nperseg=length)
    _, response_psd = signal.welch(response.x, fs=rate, nperseg=length)
    gain = np.abs(frequency_response(osc, 2.0 * math.pi * frequency)) ** 2
    predicted = gain * _hold_power(frequency, forcing.step) * force_psd
    band = (frequency > 0.0) & (frequency <= forcing.bandwidth)
    if not np.any(band):
        shortest = math.ceil(rate / forcing.bandwidth)
        raise ValueError(
            f"segment = {segment!r} samples resolves {rate / length:g} Hz, coarser than the "
            f"bandwidth {forcing.bandwidth:g} Hz; use segment >= {shortest}"
        )
    psd_error = float(np.sqrt(np.mean(np.log10(response_psd[band] / predicted[band]) ** 2)))
    rms = float(np.sqrt(np.mean(response.x**2)))
    variance = _band_variance(osc, forcing.psd_level, forcing.bandwidth, forcing.step)
    rms_theory = math.sqrt(variance)
    return RandomResponseSpectra(
        frequency,
        force_psd,
        response_psd,
        predicted,
        rms,
        rms_theory,
        rms / rms_theory - 1.0,
        psd_error,
    )


def _hold_power(frequency: np.ndarray | float, step: float) -> np.ndarray | float:
    """|sinc(fΔt)|⁴, the power transfer of linear interpolation between samples Δt apart."""
    return np.sinc(np.multiply(frequency, step)) ** 4


def _band_variance(osc: Oscillator, psd_level: float, bandwidth: float, step: float) -> float:
    """∫_0^bandwidth |H(2πf)|² sinc⁴(fΔt) S df in m², by quadrature split around the peak."""
    from scipy import integrate  # deferred, like scipy.signal

    def density(frequency: float) -> float:
        receptance = complex(frequency_response(osc, 2.0 * math.pi * frequency))
        return psd_level * abs(receptance) ** 2 * float(_hold_power(frequency, step))

    if osc.c == 0.0 and osc.f_n <= bandwidth:
        return math.inf  # undamped resonance inside the band: the variance grows without bound
    half_width = max(osc.zeta, 1e-8) * osc.f_n  # half the half-power bandwidth, in Hz
    candidates = [osc.f_n + j * half_width for j in (-8, -2, -1, 0, 1, 2, 8)]
    candidates += [osc.f_n * 10.0**j for j in range(1, 8)]
    edges = sorted({0.0, bandwidth, *(f for f in candidates if 0.0 < f < bandwidth)})
    pieces = [
        integrate.quad(density, low, high, limit=200, epsabs=0.0, epsrel=1e-11)[0]
        for low, high in itertools.pairwise(edges)
    ]
    return math.fsum(pieces)
