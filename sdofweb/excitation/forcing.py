"""Forcing signals on a uniform time grid: steps, pulses, impulses, ramps, periodic waves, noise.

A :class:`Forcing` is the piecewise-linear interpolant of its samples: between two sample instants
the force varies linearly from the value just after the first to the value just before the second,
so a jump that falls on a sample instant is kept exactly (a jump between samples is spread linearly
over that one interval), and an impulse at a sample instant is kept as an exact velocity jump.
:func:`sdofweb.excitation.excitation_response` gives the exact response to it.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike

from sdofweb import _checks

#: Two times closer than this fraction of the sample interval count as the same instant.
_INSTANT = 1e-6

__all__ = [
    "Forcing",
    "RandomForcing",
    "harmonic_force",
    "impulse_force",
    "ramp_force",
    "random_force",
    "rectangular_pulse",
    "sawtooth_wave",
    "square_wave",
    "step_force",
]


@dataclass(frozen=True)
class Forcing:
    """A force sampled on a uniform time grid, with its jumps and impulses at sample instants.

    Attributes
    ----------
    t : numpy.ndarray
        Uniformly spaced times in s, increasing, one-dimensional.
    before : numpy.ndarray
        The force just before each instant, f(t_n⁻), in N.
    after : numpy.ndarray
        The force just after each instant, f(t_n⁺), in N (equal to ``before`` except at jumps).
    impulses : numpy.ndarray
        Impulses applied at each instant, in N·s (zero except for an exact impulse).
    """

    t: np.ndarray
    before: np.ndarray
    after: np.ndarray
    impulses: np.ndarray

    def __post_init__(self) -> None:
        for name in ("t", "before", "after", "impulses"):
            getattr(self, name).flags.writeable = False

    @property
    def step(self) -> float:
        """The sample interval Δt in s (0.0 for fewer than two samples)."""
        return _interval(self.t)


@dataclass(frozen=True)
class RandomForcing(Forcing):
    """Band-limited white noise (see :func:`random_force`).

    Attributes
    ----------
    rms : float
        Root-mean-square force of the realisation, in N.
    bandwidth : float
        Width of the flat band of the spectrum, 0 < f <= bandwidth, in Hz.
    seed : int
        The seed of the realisation.
    """

    rms: float
    bandwidth: float
    seed: int

    @property
    def psd_level(self) -> float:
        """One-sided power spectral density S_f = rms² / bandwidth of the force, in N²/Hz."""
        return self.rms**2 / self.bandwidth


def _interval(t: np.ndarray) -> float:
    return float((t[-1] - t[0]) / (t.size - 1)) if t.size > 1 else 0.0


def _uniform(t: ArrayLike) -> tuple[np.ndarray, float]:
    t = _checks.time_array(t)
    step = _interval(t)
    if t.size > 1:
        if step <= 0.0:
            raise ValueError(f"t must increase, got t[0] = {t[0]!r} and t[-1] = {t[-1]!r}")
        spacing = np.diff(t)
        worst = float(np.max(np.abs(spacing - step)))
        if worst > _INSTANT * step:
            raise ValueError(f"t must be uniformly spaced, got spacings differing by {worst!r} s")
    return t, step


def _tolerance(step: float, t: np.ndarray) -> float:
    return _INSTANT * step if step > 0.0 else _INSTANT * max(1.0, float(np.abs(t).max(initial=0)))


def _forcing(t: np.ndarray, before: np.ndarray, after: np.ndarray | None = None) -> Forcing:
    after = before if after is None else after
    return Forcing(t, np.array(before, dtype=float), np.array(after, dtype=float), np.zeros_like(t))


def step_force(t: ArrayLike, *, amplitude: float, start: float = 0.0) -> Forcing:
    """A step: 0 before ``start``, ``amplitude`` from then on.

    Parameters
    ----------
    t : array_like
        Uniformly spaced times in s, >= 0.
    amplitude : float
        Force after the step, in N.
    start : float, optional
        Time of the step in s (default 0: the step response from rest).

    Returns
    -------
    Forcing
        Exact when ``start`` is a sample instant (or before the first sample).

    Raises
    ------
    ValueError
        If ``t`` is not uniform or a parameter is not finite.
    """
    t, step = _uniform(t)
    amplitude = _checks.finite("amplitude", amplitude)
    start = _checks.finite("start", start)
    tol = _tolerance(step, t)
    return _forcing(t, amplitude * (t > start + tol), amplitude * (t >= start - tol))


def rectangular_pulse(t: ArrayLike, *, amplitude: float, start: float, duration: float) -> Forcing:
    """A rectangular pulse of height ``amplitude`` from ``start`` to ``start + duration``.

    Parameters
    ----------
    t : array_like
        Uniformly spaced times in s, >= 0.
    amplitude : float
        Height of the pulse in N.
    start : float
        Time the pulse begins, in s.
    duration : float
        Length of the pulse in s, > 0.

    Returns
    -------
    Forcing
        Exact when both edges are sample instants; its impulse is then amplitude × duration.

    Raises
    ------
    ValueError
        If ``t`` is not uniform, a parameter is not finite, or ``duration`` <= 0.
    """
    t, step = _uniform(t)
    amplitude = _checks.finite("amplitude", amplitude)
    start = _checks.finite("start", start)
    end = start + _checks.positive("duration", duration)
    tol = _tolerance(step, t)
    after = (t >= start - tol) & (t < end - tol)
    before = (t > start + tol) & (t <= end + tol)
    return _forcing(t, amplitude * before, amplitude * after)


def impulse_force(t: ArrayLike, *, area: float, time: float = 0.0, width: float = 0.0) -> Forcing:
    """An impulse of the given area, exact or as a short rectangular pulse.

    Parameters
    ----------
    t : array_like
        Uniformly spaced times in s, >= 0.
    area : float
        The impulse ∫ f dt in N·s.
    time : float, optional
        When it acts, in s (default 0); an exact impulse acts at the sample instant nearest it.
    width : float, optional
        0 (default) for an exact impulse, a velocity jump of area / m (the impulse response);
        > 0 for a rectangular pulse of height area / width lasting ``width`` seconds.

    Returns
    -------
    Forcing
        The force on ``t``: values in N before and after each sample, and the impulses in N·s.

    Raises
    ------
    ValueError
        If ``t`` is not uniform or empty, a parameter is not finite, ``width`` < 0, or ``time`` lies
        outside the grid.
    """
    area = _checks.finite("area", area)
    time = _checks.finite("time", time)
    width = _checks.non_negative("width", width)
    if width > 0.0:
        return rectangular_pulse(t, amplitude=area / width, start=time, duration=width)
    t, step = _uniform(t)
    if t.size == 0 or not (t[0] - 0.5 * step <= time <= t[-1] + 0.5 * step):
        raise ValueError(f"time must lie within the time grid, got {time!r}")
    index = round((time - t[0]) / step) if step > 0.0 else 0
    impulses = np.zeros_like(t)
    impulses[index] = area
    zero = np.zeros_like(t)
    return Forcing(t, zero, zero.copy(), impulses)


def ramp_force(
    t: ArrayLike, *, slope: float, start: float = 0.0, duration: float = math.inf
) -> Forcing:
    """A ramp: 0 until ``start``, then rising at ``slope`` for ``duration`` seconds, then held.

    Parameters
    ----------
    t : array_like
        Uniformly spaced times in s, >= 0.
    slope : float
        Rate of rise in N/s.
    start : float, optional
        Time the ramp begins, in s (default 0).
    duration : float, optional
        How long it rises, in s, > 0 (default: to the end of the record).

    Returns
    -------
    Forcing
        Exact (the force is piecewise linear) when its corners are sample instants.

    Raises
    ------
    ValueError
        If ``t`` is not uniform or a parameter is invalid.
    """
    t, _ = _uniform(t)
    slope = _checks.finite("slope", slope)
    start = _checks.finite("start", start)
    if not duration > 0.0:
        raise ValueError(f"duration must be > 0, got {duration!r}")
    return _forcing(t, slope * np.clip(t - start, 0.0, duration))


def _periodic(t: ArrayLike, period: float) -> tuple[np.ndarray, np.ndarray, np.ndarray, float]:
    """Cycle counts just before and just after each instant, and the phase t / period."""
    t, step = _uniform(t)
    period = _checks.positive("period", period)
    cycles = t / period
    tol = _tolerance(step, t) / period
    return np.ceil(cycles - tol) - 1.0, np.floor(cycles + tol), cycles, tol


def square_wave(t: ArrayLike, *, amplitude: float, period: float) -> Forcing:
    """A square wave: +amplitude for the first half of each period, −amplitude for the second.

    Parameters
    ----------
    t : array_like
        Uniformly spaced times in s, >= 0.
    amplitude : float
        Height in N.
    period : float
        Period T in s, > 0.

    Returns
    -------
    Forcing
        Exact when T/2 is a whole number of sample intervals; its Fourier series is
        :func:`square_wave_series`.

    Raises
    ------
    ValueError
        If ``t`` is not uniform or a parameter is invalid.
    """
    amplitude = _checks.finite("amplitude", amplitude)
    half_before, half_after, _, _ = _periodic(t, 0.5 * _checks.positive("period", period))
    t = _uniform(t)[0]
    sign = lambda halves: 1.0 - 2.0 * np.mod(halves, 2.0)  # noqa: E731
    return _forcing(t, amplitude * sign(half_before), amplitude * sign(half_after))


def sawtooth_wave(t: ArrayLike, *, amplitude: float, period: float) -> Forcing:
    """A sawtooth: rising linearly from −amplitude to +amplitude over each period, then dropping.

    Parameters
    ----------
    t : array_like
        Uniformly spaced times in s, >= 0.
    amplitude : float
        Peak force in N.
    period : float
        Period T in s, > 0.

    Returns
    -------
    Forcing
        Exact when T is a whole number of sample intervals; its Fourier series is
        :func:`sawtooth_series`.

    Raises
    ------
    ValueError
        If ``t`` is not uniform or a parameter is invalid.
    """
    amplitude = _checks.finite("amplitude", amplitude)
    count_before, count_after, cycles, _ = _periodic(t, period)
    fraction_before = np.clip(cycles - count_before, 0.0, 1.0)
    fraction_after = np.clip(cycles - count_after, 0.0, 1.0)
    t = _uniform(t)[0]
    return _forcing(
        t, amplitude * (2.0 * fraction_before - 1.0), amplitude * (2.0 * fraction_after - 1.0)
    )


def harmonic_force(t: ArrayLike, *, amplitude: float, omega: float) -> Forcing:
    """The harmonic force P0 sin(ωt), sampled.

    Parameters
    ----------
    t : array_like
        Uniformly spaced times in s, >= 0.
    amplitude : float
        P0 in N.
    omega : float
        Circular frequency ω in rad/s, >= 0.

    Returns
    -------
    Forcing
        Its response is that of the piecewise-linear interpolant, within O((ωΔt)²) of the exact
        harmonic response (which :func:`sdofweb.forced_response` gives in closed form).

    Raises
    ------
    ValueError
        If ``t`` is not uniform or a parameter is invalid.
    """
    t, _ = _uniform(t)
    amplitude = _checks.finite("amplitude", amplitude)
    omega = _checks.non_negative("omega", omega)
    return _forcing(t, amplitude * np.sin(omega * t))


def random_force(t: ArrayLike, *, rms: float, bandwidth: float, seed: int = 0) -> RandomForcing:
    """Band-limited Gaussian white noise, the same realisation for the same seed.

    The samples are independent standard normals from ``numpy.random.Generator(PCG64(seed))``,
    transformed by the real FFT, every frequency component outside 0 < f <= bandwidth set to zero
    (an ideal low-pass filter; the mean is removed), transformed back and scaled so that the
    realisation's root mean square is exactly ``rms``. Its one-sided power spectral density is then
    flat at rms² / bandwidth on the band, in expectation. The realisation is periodic over the
    record length n Δt.

    Parameters
    ----------
    t : array_like
        Uniformly spaced times in s, >= 0, at least 2 samples.
    rms : float
        Root-mean-square force in N, >= 0.
    bandwidth : float
        Upper frequency of the band in Hz, between 1 / (n Δt) (one frequency line) and the
        Nyquist frequency 1 / (2 Δt).
    seed : int, optional
        A whole number >= 0 (default 0).

    Returns
    -------
    RandomForcing
        The realisation on ``t`` in N, with the rms, bandwidth and seed that made it.

    Raises
    ------
    ValueError
        If ``t`` is not uniform or has fewer than 2 samples, or a parameter is out of range.
    """
    t, step = _uniform(t)
    rms = _checks.non_negative("rms", rms)
    bandwidth = _checks.positive("bandwidth", bandwidth)
    if isinstance(seed, bool) or not isinstance(seed, (int, np.integer)) or seed < 0:
        raise ValueError(f"seed must be a whole number >= 0, got {seed!r}")
    if t.size < 2:
        raise ValueError(f"t must have at least 2 samples for random forcing, got {t.size}")
    resolution, nyquist = 1.0 / (t.size * step), 0.5 / step
    if not resolution <= bandwidth <= nyquist * (1.0 + _INSTANT):
        raise ValueError(
            f"bandwidth must lie between {resolution!r} and {nyquist!r} Hz, got {bandwidth!r}"
        )
    white = np.random.Generator(np.random.PCG64(int(seed))).standard_normal(t.size)
    spectrum = np.fft.rfft(white)
    frequencies = np.fft.rfftfreq(t.size, step)
    spectrum[(frequencies <= 0.0) | (frequencies > bandwidth * (1.0 + _INSTANT))] = 0.0
    noise = np.fft.irfft(spectrum, n=t.size)
    noise *= rms / math.sqrt(np.mean(noise * noise))
    return RandomForcing(t, noise, noise.copy(), np.zeros_like(t), rms, bandwidth, int(seed))
