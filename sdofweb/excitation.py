"""Any excitation: forcing signals on a uniform time grid and the exact sampled response to them.

A :class:`Forcing` is the piecewise-linear interpolant of its samples: between two sample instants
the force varies linearly from the value just after the first to the value just before the second,
so a jump that falls on a sample instant is kept exactly (a jump between samples is spread linearly
over that one interval), and an impulse at a sample instant is kept as an exact velocity jump.
For such a force the state equation d/dt [x, v] = A [x, v] + [0, f/m] has the exact discretisation
(a first-order hold)

    [x, v]_{n+1} = Φ [x, v]_n + Γ0 f(t_n⁺) + Γ1 f(t_{n+1}⁻),   Φ = e^{A Δt},

with Φ, Γ0, Γ1 from the matrix exponential of an augmented matrix (Van Loan's method), valid in
every regime including ζ = 1. The recurrence is summed with two first-order filters
(scipy.signal.lfilter, in C) through the Cayley–Hamilton identity Φ^j = λ2^j I + D_j (Φ − λ2 I),
with λ1,2 = e^{p1,2 Δt} the eigenvalues of Φ and D_j = Σ_{i<j} λ1^i λ2^{j−1−i}: no eigenvectors, so
no loss at a double root, and Φ − λ2 I = h(Δt)(A − p2 I) exactly, h being the impulse kernel.
Unlike a second-order direct-form filter, whose poles move by about ε/(ωnΔt) when its coefficients
are rounded, the poles λ1,2 here carry full relative precision, so the phase does not drift.
"""

from __future__ import annotations

import itertools
import math
from dataclasses import dataclass

import numpy as np

from sdofweb import _checks
from sdofweb.frequency import frequency_response
from sdofweb.oscillator import Oscillator
from sdofweb.response import Response, free_response

#: Two times closer than this fraction of the sample interval count as the same instant.
_INSTANT = 1e-6

#: The largest ωn Δt, in rad, of one sample interval :func:`discretise` accepts (160 000 periods).
MAX_STEP_PHASE = 1e6

#: The largest c Δt / m of one sample interval :func:`discretise` accepts.
MAX_STEP_DECAY = 1e30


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


def _uniform(t: object) -> tuple[np.ndarray, float]:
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


def step_force(t: object, *, amplitude: float, start: float = 0.0) -> Forcing:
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


def rectangular_pulse(t: object, *, amplitude: float, start: float, duration: float) -> Forcing:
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


def impulse_force(t: object, *, area: float, time: float = 0.0, width: float = 0.0) -> Forcing:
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
    t: object, *, slope: float, start: float = 0.0, duration: float = math.inf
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


def _periodic(t: object, period: float) -> tuple[np.ndarray, np.ndarray, np.ndarray, float]:
    """Cycle counts just before and just after each instant, and the phase t / period."""
    t, step = _uniform(t)
    period = _checks.positive("period", period)
    cycles = t / period
    tol = _tolerance(step, t) / period
    return np.ceil(cycles - tol) - 1.0, np.floor(cycles + tol), cycles, tol


def square_wave(t: object, *, amplitude: float, period: float) -> Forcing:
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


def sawtooth_wave(t: object, *, amplitude: float, period: float) -> Forcing:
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


def harmonic_force(t: object, *, amplitude: float, omega: float) -> Forcing:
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


def random_force(t: object, *, rms: float, bandwidth: float, seed: int = 0) -> RandomForcing:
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


@dataclass(frozen=True)
class Discretisation:
    """The exact first-order-hold discretisation of the oscillator over one sample interval.

    Attributes
    ----------
    step : float
        The sample interval Δt in s.
    transition : numpy.ndarray
        Φ = e^{AΔt}, 2×2 (rows x, v); dimensionless, s and 1/s entries.
    start_gain : numpy.ndarray
        Γ0, the state at Δt per newton of force at the start of the interval (m/N, m/(N·s)).
    end_gain : numpy.ndarray
        Γ1, the same per newton at the end of the interval.
    """

    step: float
    transition: np.ndarray
    start_gain: np.ndarray
    end_gain: np.ndarray


def discretise(osc: Oscillator, step: float) -> Discretisation:
    """Φ, Γ0 and Γ1 of the first-order hold, by Van Loan's augmented matrix exponential.

    Parameters
    ----------
    osc : Oscillator
        The system.
    step : float
        Sample interval Δt in s, > 0, with ωn Δt <= 1e6 rad and c Δt / m <= 1e30.

    Returns
    -------
    Discretisation
        exp of [[A, B, 0], [0, 0, 1], [0, 0, 0]] Δt holds Φ, the response to a constant unit force
        (Γ0 + Γ1) and to a unit-slope ramp ((Γ1 Δt)), so Γ1 = ramp / Δt and Γ0 = constant − Γ1.

    Raises
    ------
    ValueError
        If ``step`` is not finite and > 0, or spans more than ``MAX_STEP_PHASE`` radians of the
        natural frequency (the rounding of the exponential, about 1e-16 ωnΔt, then swamps the
        phase from one sample to the next), or more than ``MAX_STEP_DECAY`` of c/m (the
        exponential's scaling and squaring overflows).
    """
    from scipy import linalg  # deferred: importing scipy.linalg takes about 0.3 s

    step = _checks.positive("step", step)
    if osc.omega_n * step > MAX_STEP_PHASE:
        raise ValueError(
            f"step must be at most {MAX_STEP_PHASE:g}/ωn = {MAX_STEP_PHASE / osc.omega_n!r} s "
            f"(ωn = {osc.omega_n!r} rad/s), got {step!r}"
        )
    if 2.0 * osc.sigma * step > MAX_STEP_DECAY:
        raise ValueError(
            f"step must be at most {MAX_STEP_DECAY:g} m/c = {MAX_STEP_DECAY / (2.0 * osc.sigma)!r}"
            f" s (c/m = {2.0 * osc.sigma!r} 1/s), got {step!r}"
        )
    # In the balanced state (x, v/ωn) the system matrix is [[0, ωn], [−ωn, −2σ]] and the input
    # (0, 1/(m ωn)): no entry is ωn² or 1/m, whose spread (up to 1e60 in range) defeats expm.
    omega_n = osc.omega_n
    augmented = np.zeros((4, 4))
    augmented[0, 1] = omega_n
    augmented[1, 0] = -omega_n
    augmented[1, 1] = -2.0 * osc.sigma
    augmented[1, 2] = 1.0  # the input is linear in B: scaled by 1/(m ωn) below
    augmented[2, 3] = 1.0 / step  # the ramp in units of Δt: its column of the exponential / Δt
    exponential = linalg.expm(augmented * step)
    unbalance = np.array([1.0, omega_n])
    transition = exponential[:2, :2] * np.outer(unbalance, 1.0 / unbalance)
    input_gain = unbalance / (osc.m * omega_n)
    end_gain = exponential[:2, 3] * input_gain
    start_gain = exponential[:2, 2] * input_gain - end_gain
    return Discretisation(step, transition, start_gain, end_gain)


def excitation_response(
    osc: Oscillator, forcing: Forcing, *, x0: float = 0.0, v0: float = 0.0
) -> Response:
    """Exact sampled response of m x'' + c x' + k x = f(t) to a :class:`Forcing`.

    Parameters
    ----------
    osc : Oscillator
        The system.
    forcing : Forcing
        The force, piecewise linear between its sample instants (see the module notes).
    x0 : float, optional
        Displacement at the first sample, in m (default 0).
    v0 : float, optional
        Velocity at the first sample, in m/s, before any impulse there (default 0).

    Returns
    -------
    Response
        x in m and v in m/s just after each instant (after its impulse), exact for the
        piecewise-linear force up to rounding that grows about linearly with the number of samples;
        a = (f(t⁺) − c v − k x) / m in m/s² from the equation of motion, whose absolute error is
        about 1e-16 × (|f|/m + c|v|/m + k|x|/m).

    Raises
    ------
    ValueError
        If x0 or v0 is not finite, ``forcing`` is not a Forcing, or its sample interval is
        beyond the range of :func:`discretise`.
    """
    if not isinstance(forcing, Forcing):
        raise ValueError(f"forcing must be a Forcing, got {type(forcing).__name__}")
    x0 = _checks.finite("x0", x0)
    v0 = _checks.finite("v0", v0)
    t, n = forcing.t, forcing.t.size
    inputs = np.empty((2, n))
    if n:
        inputs[:, 0] = (x0, v0 + forcing.impulses[0] / osc.m)
    if n > 1:
        # w_0 is the initial state and w_j the input over (t_{j−1}, t_j]:
        # state_n = Σ_{j<=n} Φ^{n−j} w_j
        step = forcing.step
        hold = discretise(osc, step)
        start, end = forcing.after[:-1], forcing.before[1:]
        inputs[:, 1:] = hold.start_gain[:, None] * start + hold.end_gain[:, None] * end
        inputs[1, 1:] += forcing.impulses[1:] / osc.m
        state = _sum_powers(osc, step, inputs)
    else:
        state = inputs
    x, v = state[0], state[1]
    a = (forcing.after - osc.c * v - osc.k * x) / osc.m
    return Response(t.copy(), x, v, a)


def _sum_powers(osc: Oscillator, step: float, inputs: np.ndarray) -> np.ndarray:
    """Σ_{j<=n} Φ^{n−j} w_j for each n, by Φ^j = λ2^j I + D_j h(Δt)(A − p2 I), 2 × n."""
    from scipy import signal  # deferred: importing scipy.signal takes about 0.7 s

    p1, p2 = osc.roots
    if p1.imag == 0.0:
        p1, p2 = p1.real, p2.real
    lambda1, lambda2 = np.exp(p1 * step), np.exp(p2 * step)
    geometric = signal.lfilter([1.0], [1.0, -lambda2], inputs, axis=-1)
    divided = signal.lfilter([0.0, 1.0], [1.0, -lambda1], geometric, axis=-1)
    impulse_kernel = free_response(osc, x0=0.0, v0=1.0, t=np.array([step])).x[0]
    shifted = np.array([[-p2, 1.0], [-osc.k / osc.m, p1]])  # A − p2 I, since p1 + p2 = −c/m
    state = geometric + impulse_kernel * (shifted @ divided)
    return np.ascontiguousarray(state.real)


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

    def evaluate(self, t: object) -> np.ndarray:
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


def _time_harmonic_grid(t: object, orders: np.ndarray) -> np.ndarray:
    """``t`` checked, and refused if the (times × harmonics) grid passes MAX_SAMPLES values."""
    t = _checks.time_array(t)
    if t.size * orders.size > _checks.MAX_SAMPLES:
        raise ValueError(
            f"t and harmonics must give at most {_checks.MAX_SAMPLES} samples × harmonics, "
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


def periodic_steady_response(osc: Oscillator, series: FourierSeries, t: object) -> HarmonicResponse:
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
