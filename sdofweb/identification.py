"""Identify an oscillator from a measured free decay: log decrement, then a least-squares fit.

A lightly damped free decay, with the time t measured from the start of the analysed window, is

    y(t) = A e^{−σt} cos(ωd t − φ) + y_off,      σ = ζ ωn,   ωd = ωn √(1 − ζ²).

The same form holds whether y is a displacement, a velocity or an acceleration: differentiating
it changes A and φ but not σ or ωd, so ζ and ωn come out the same from any of the three (an
accelerometer's gravity reading is the offset y_off).

Two estimates are made. The least-squares fit of the damped sinusoid with offset to every sample
uses all the data and needs no peaks: it starts from the strongest spectral line and the best of
a grid of decay rates, and gives standard errors from the Jacobian and the residual variance.
The classroom estimate finds the peaks (a cycle of the fit apart), takes the logarithmic
decrement over n cycles δ = (1/n) ln(x_0 / x_n), then ζ = δ / √(4π² + δ²), ωd = 2π / T_d from the
peak spacing and ωn = ωd / √(1 − ζ²); it needs two clear peaks.

The result is judged as a lab teacher would before it is shown. A record is refused when no
decay stands out of what the fit leaves (white noise), or when the residual is much larger
than its own white-noise level, i.e. smooth structure the model misses, and not small beside the
oscillation (filtered noise, the beats of two tones, a random or forced vibration). What is
accepted carries warnings where it is doubtful (a structured residual, an uncertain ζ) and one
line of advice on which estimate to trust. Measured by ``bench/noise_or_decay.py`` (100 seeded
records each): no record of seven kinds of noise accepted without a warning; no free decay with
noise under 5 % of its amplitude refused, and 1 % of those with 5 % to 20 %.

Both work on the window scaled to unit time and unit amplitude (by powers of two for the values,
which is exact), so a record in any units, from 1e-300 to 1e300, gives the same ζ and the same
relative standard errors, and nothing overflows on the way; frequencies in 1/s that float64
cannot hold (time steps below about 1e-308 s) are refused with a message.
"""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike
from scipy.optimize import OptimizeResult, least_squares
from scipy.signal import find_peaks

from sdofweb import _checks
from sdofweb.oscillator import Oscillator

__all__ = [
    "DETRENDS",
    "DISAGREEMENT_SE",
    "MAX_RESIDUAL_TO_NOISE",
    "MIN_AMPLITUDE_TO_RESIDUAL",
    "MIN_CYCLES",
    "MIN_OSCILLATION_TO_RESIDUAL",
    "MIN_WINDOW_SAMPLES",
    "NOISE_PROMINENCE",
    "SPAN_NOISE_RATIO",
    "UNCERTAIN_ZETA",
    "AddedMass",
    "DecayFit",
    "Decrement",
    "Identification",
    "added_mass_method",
    "identify_free_decay",
    "oscillator_from_mass",
]

#: Baselines the peaks are measured from: the equilibrium the fit settles to (the default, right
#: for a free decay, whose mean over a window is not its equilibrium), zero, the mean, or a
#: straight line (for a drifting sensor, removed before the fit too).
DETRENDS = ("equilibrium", "none", "mean", "linear")

#: The fewest samples an analysed window may have.
MIN_WINDOW_SAMPLES = 8

#: A peak must stand out of the noise by this many noise standard deviations (its prominence).
NOISE_PROMINENCE = 6.0

#: The fewest damped cycles an analysed window may hold: below, frequency, damping and offset
#: cannot be told apart.
MIN_CYCLES = 1.5

#: By default δ spans from the first clear peak to the last one standing this many noise
#: standard deviations above the baseline: lower peaks are raised by the noise they ride on.
SPAN_NOISE_RATIO = 10.0

#: A free decay starts at least this many times the fit's rms residual high; below, no decay
#: stands out of the noise (white noise, fitted, starts at about 0.2).
MIN_AMPLITUDE_TO_RESIDUAL = 5.0

#: A residual more than this many times its white-noise level is structure the model misses
#: (white noise gives 1, a sensor's coloured noise up to about 2.5) ...
MAX_RESIDUAL_TO_NOISE = 3.0

#: ... which refuses the record when the fitted oscillation's rms is less than this many times
#: the residual (filtered noise, beats of two tones and random vibration), and warns otherwise.
MIN_OSCILLATION_TO_RESIDUAL = 3.0

#: ζ is called uncertain (a warning) when its standard error exceeds this fraction of it.
UNCERTAIN_ZETA = 0.25

#: The two estimates disagree when further apart than this many combined standard errors.
DISAGREEMENT_SE = 3.0

#: A residual below this fraction of the amplitude is rounding: an exact record, not judged.
_EXACT_RESIDUAL = 1e-9
#: A crest's height is fitted to the samples within this fraction of a period either side.
_CREST_WIDTH = 0.1
#: A fitted ζ this far below zero is rounding, not growth.
_ROUNDING_ZETA = 1e-9
#: Samples used to choose the fit's starting values (every k-th of a longer window).
_START_SAMPLES = 20_000
#: A longer window is fitted first on every k-th sample, then polished on all of them (about
#: two iterations on all instead of six to ten).
_COARSE_FIT_SAMPLES = 100_000
#: Decay rates tried for the start, in 1/window: the amplitude falls by e^0 to e^−30 over it.
_START_DECAYS = (0.0, 0.3, 1.0, 3.0, 10.0, 30.0)
#: Points of the zero-padded spectrum at most (a 2**19-point FFT takes about 20 ms); the start
#: needs the strongest line only roughly, the fit finds it exactly.
_MAX_SPECTRUM = 2**19

_TWO_PI = 2.0 * math.pi
#: DecayFit's values in 1/s (divided by the window's duration) and in the record's unit.
_RATES = ("sigma", "sigma_se", "omega_d", "omega_d_se", "omega_n", "omega_n_se")
_SIZES = ("amplitude", "amplitude_se", "offset", "offset_se", "rms_residual")


def _read_only(*arrays: np.ndarray) -> None:
    for array in arrays:
        array.flags.writeable = False


@dataclass(frozen=True)
class Decrement:
    """The logarithmic-decrement estimate from the peaks.

    Attributes
    ----------
    peak_times : numpy.ndarray
        Times of the peaks used, in s (each the vertex of a parabola fitted to the crest).
    peak_heights : numpy.ndarray
        Their heights above the baseline, in the unit of the record.
    n_cycles : int
        Number of cycles n between the first and the last peak used.
    log_decrement : float
        δ = (1/n) ln(x_0 / x_n), dimensionless.
    zeta : float
        δ / √(4π² + δ²), dimensionless.
    zeta_se : float
        Its standard error from the noise on the two crests used (the fit's rms residual through
        the crest parabola), dimensionless.
    omega_d : float
        2π n / (t_n − t_0), in rad/s.
    omega_n : float
        ωd / √(1 − ζ²), in rad/s.
    """

    peak_times: np.ndarray
    peak_heights: np.ndarray
    n_cycles: int
    log_decrement: float
    zeta: float
    zeta_se: float
    omega_d: float
    omega_n: float

    def __post_init__(self) -> None:
        _read_only(self.peak_times, self.peak_heights)


@dataclass(frozen=True)
class DecayFit:
    """The least-squares fit y = A e^{−σt} cos(ωd t − φ) + y_off, t from the window's start.

    Every value has a standard error (``*_se``) from the covariance s² (JᵀJ)⁻¹, with J the
    Jacobian at the solution and s² the residual variance; they assume white, uncorrelated noise.

    Attributes
    ----------
    amplitude, amplitude_se : float
        A >= 0 and its standard error, in the unit of the record.
    sigma, sigma_se : float
        Decay rate σ = ζ ωn in 1/s.
    omega_d, omega_d_se : float
        Damped natural frequency in rad/s.
    phase, phase_se : float
        φ in rad, in (−π, π].
    offset, offset_se : float
        y_off, in the unit of the record: the equilibrium itself, or above the mean or the
        straight line when those were removed.
    zeta, zeta_se : float
        Damping ratio σ / √(σ² + ωd²), dimensionless.
    omega_n, omega_n_se : float
        Natural frequency √(σ² + ωd²) in rad/s.
    rms_residual : float
        Root-mean-square residual, in the unit of the record.
    """

    amplitude: float
    amplitude_se: float
    sigma: float
    sigma_se: float
    omega_d: float
    omega_d_se: float
    phase: float
    phase_se: float
    offset: float
    offset_se: float
    zeta: float
    zeta_se: float
    omega_n: float
    omega_n_se: float
    rms_residual: float

    @property
    def f_n(self) -> float:
        """Natural frequency ωn / 2π, in Hz."""
        return self.omega_n / _TWO_PI


@dataclass(frozen=True)
class Identification:
    """A free decay's data, the two estimates and the fit's curve and residuals.

    Attributes
    ----------
    t : numpy.ndarray
        Times of the analysed window, in s.
    y : numpy.ndarray
        The measured values there, in the record's unit.
    baseline : numpy.ndarray
        What the peaks were measured from (the fitted equilibrium, zero, the mean or a straight
        line, as the detrend option says), shaped like ``t``.
    fitted : numpy.ndarray
        The fitted curve including the baseline, directly comparable with ``y``.
    residuals : numpy.ndarray
        y − fitted.
    decrement : Decrement or None
        The peak / logarithmic-decrement estimate; None when the window has fewer than two clear
        peaks a cycle apart (the fit needs none).
    fit : DecayFit
        The least-squares estimate with standard errors.
    noise : float
        The white-noise level of the residuals, in the record's unit: the rms of their second
        differences over √6, which a residual that is only white noise makes equal to its rms
        and a smooth misfit makes much smaller.
    warnings : tuple of str
        What makes the result doubtful, one line each (empty for a clean free decay).
    advice : str
        One line saying which estimate to trust, and why.
    """

    t: np.ndarray
    y: np.ndarray
    baseline: np.ndarray
    fitted: np.ndarray
    residuals: np.ndarray
    decrement: Decrement | None
    fit: DecayFit
    noise: float
    warnings: tuple[str, ...]
    advice: str

    def __post_init__(self) -> None:
        _read_only(self.t, self.y, self.baseline, self.fitted, self.residuals)


def _signal(t: ArrayLike, y: ArrayLike) -> tuple[np.ndarray, np.ndarray]:
    try:
        times = np.asarray(t, dtype=np.float64)
        values = np.asarray(y, dtype=np.float64)
    except (TypeError, ValueError):
        raise ValueError("t and y must be arrays of numbers (s and the record's unit)") from None
    if times.ndim != 1 or values.shape != times.shape:
        raise ValueError(
            f"t and y must be 1-D and the same length, got {times.shape}, {values.shape}"
        )
    if times.size < MIN_WINDOW_SAMPLES:
        raise ValueError(
            f"the record holds {times.size} samples; a free decay needs at least "
            f"{MIN_WINDOW_SAMPLES} and two full cycles"
        )
    if not (np.all(np.isfinite(times)) and np.all(np.isfinite(values))):
        raise ValueError("t and y must be finite, got NaN or infinity")
    if times.size > 1 and not np.all(np.diff(times) > 0):
        raise ValueError("t must increase strictly")
    return times, values


def _window(t: np.ndarray, y: np.ndarray, t_start: float | None, t_end: float | None):
    start = t[0] if t_start is None else _checks.finite("t_start", t_start)
    end = t[-1] if t_end is None else _checks.finite("t_end", t_end)
    inside = (t >= start) & (t <= end)
    count = int(np.count_nonzero(inside))
    if count < MIN_WINDOW_SAMPLES:
        raise ValueError(
            f"the window {start:g} s to {end:g} s holds {count} samples; widen it to at least "
            f"{MIN_WINDOW_SAMPLES} samples and two full cycles"
        )
    return t[inside].copy(), y[inside].copy()


@dataclass(frozen=True)
class _Scale:
    """A window in scaled units: τ = (t − t0)/T in [0, 1] and y = y_centre + 2**exponent · z.

    The values are scaled by powers of two (exact) to about unit size around their mean, so the
    squares in the fit and its standard errors neither overflow nor underflow.
    """

    t0: float
    duration: float  # T in s
    exponent: int
    centre: float  # y_centre, in the record's unit
    zero: float  # where y = 0 lies in z
    tau: np.ndarray
    z: np.ndarray

    def value(self, z: float) -> float:
        """A size in z (an amplitude, a standard error) in the record's unit."""
        return math.ldexp(z, self.exponent)

    def values(self, z: np.ndarray) -> np.ndarray:
        """Levels in z (a curve) in the record's unit."""
        return self.centre + np.ldexp(z, self.exponent)


def _scale(times: np.ndarray, values: np.ndarray) -> _Scale:
    duration = float(times[-1] - times[0])
    step = duration / (times.size - 1)
    if not math.isfinite(duration):
        raise ValueError("t spans more than float64 can hold; check the time column and its unit")
    if not math.isfinite(_TWO_PI / step):
        raise ValueError(
            f"the time step of {step:.3g} s is too small: frequencies near 1/step are beyond "
            "float64's range; check the time column and its unit"
        )
    peak = float(np.max(np.abs(values)))
    first = math.frexp(peak)[1] if peak > 0.0 else 0
    scaled = np.ldexp(values, -first)  # |scaled| < 1, exact
    mean = float(scaled.mean())
    spread = float(np.max(np.abs(scaled - mean)))
    second = math.frexp(spread)[1] if spread > 0.0 else 0
    return _Scale(
        t0=float(times[0]),
        duration=duration,
        exponent=first + second,
        centre=math.ldexp(mean, first),
        zero=-math.ldexp(mean, -second),
        tau=(times - times[0]) / duration,
        z=np.ldexp(scaled - mean, -second),
    )


def _baseline(scale: _Scale, detrend: str) -> np.ndarray:
    """The baseline in z: zero of the record, the mean or a straight line."""
    if detrend not in DETRENDS:
        raise ValueError(f"detrend must be one of {', '.join(DETRENDS)}; got {detrend!r}")
    z = scale.z
    if detrend == "none":
        return np.full_like(z, scale.zero)
    if detrend == "mean":
        return np.full_like(z, z.mean())
    design = np.column_stack([np.ones_like(scale.tau), scale.tau])
    return design @ np.linalg.lstsq(design, z, rcond=None)[0]


def _dominant_frequency(t: np.ndarray, z: np.ndarray) -> float:
    """Circular frequency (in 1/unit of t) of the strongest spectral line, DC excluded.

    The FFT is zero-padded to eight times the record, at most :data:`_MAX_SPECTRUM` points.
    """
    step = (t[-1] - t[0]) / (t.size - 1)
    size = 2 ** math.ceil(math.log2(z.size))
    size = max(size, min(8 * size, _MAX_SPECTRUM))
    spectrum = np.abs(np.fft.rfft(z - z.mean(), size))
    spectrum[0] = 0.0
    line = int(np.argmax(spectrum))
    if line == 0:
        raise ValueError("the record does not oscillate; choose the column of the free decay")
    return _TWO_PI * line / (size * step)


def _start(tau: np.ndarray, z: np.ndarray) -> np.ndarray:
    """Starting values (a, b, σ, ω, off) for the fit, without peaks.

    ω from the spectrum; σ the best of a grid (the amplitude falling by e^0 to e^−30 over the
    window), each with its best linear (a, b, off), all on at most :data:`_START_SAMPLES` samples.
    """
    every = max(1, tau.size // _START_SAMPLES)
    tau_few, z_few = tau[::every], z[::every]
    omega = _dominant_frequency(tau, z)
    best = (math.inf, np.zeros(5))
    for factor in (0.9, 1.0, 1.1):
        for sigma in _START_DECAYS:
            envelope = np.exp(-sigma * tau_few)
            phase = factor * omega * tau_few
            design = np.column_stack(
                [envelope * np.cos(phase), envelope * np.sin(phase), np.ones_like(tau_few)]
            )
            linear, residual, *_ = np.linalg.lstsq(design, z_few, rcond=None)
            cost = float(residual[0]) if residual.size else math.inf
            if cost < best[0]:
                a, b, offset = linear
                best = (cost, np.array([a, b, sigma, factor * omega, offset]))
    return best[1]


def _peaks(
    t: np.ndarray, z: np.ndarray, period: float, noise: float
) -> tuple[np.ndarray, np.ndarray, float]:
    """Peak times and heights of z, one per cycle of ``period``, standing out of ``noise``, and
    the standard deviation of a height from that noise."""
    step = (t[-1] - t[0]) / (t.size - 1)
    prominence = max(NOISE_PROMINENCE * noise, 1e-3 * float(np.max(np.abs(z))))
    distance = max(1, int(0.6 * period / step))
    index, _ = find_peaks(z, prominence=prominence, distance=distance, height=3.0 * noise)
    # Each crest is the vertex of the least-squares parabola through the samples within a tenth
    # of a period of the highest one (at least three): the highest sample alone is raised by the
    # noise, the more so the more samples a cycle has. The parabola's shape error is the same at
    # every crest, so it cancels in the ratio x_0 / x_n.
    half = max(1, round(_CREST_WIDTH * period / step))
    index = index[(index >= half) & (index < z.size - half) & (z[index] > 0.0)]
    offsets = np.arange(-half, half + 1)
    design = np.column_stack([np.ones_like(offsets), offsets, offsets**2]).astype(float)
    solver = np.linalg.pinv(design)
    c0, c1, c2 = solver @ z[index[:, None] + offsets].T
    shift = np.divide(-c1, 2.0 * c2, out=np.full_like(c1, np.inf), where=c2 < 0.0)
    crest = np.abs(shift) <= half  # a vertex within the samples fitted, in steps
    shift = shift[crest]
    height_noise = noise * float(np.linalg.norm(solver[0]))  # of c0, the height near the vertex
    return t[index[crest]] + shift * step, c0[crest] + 0.5 * c1[crest] * shift, height_noise


def _check_cycles(n_cycles: object) -> None:
    if n_cycles is not None and (
        isinstance(n_cycles, bool) or not isinstance(n_cycles, (int, np.integer)) or n_cycles < 1
    ):
        raise ValueError(f"n_cycles must be a whole number >= 1, got {n_cycles!r}")


def _decrement(
    t: np.ndarray, z: np.ndarray, n_cycles: int | None, period: float, noise: float
) -> Decrement | None:
    """The decrement from the peaks, or None when there are fewer than two clear ones a cycle
    apart (unless ``n_cycles`` asks for a span, which then raises)."""
    times, heights, height_noise = _peaks(t, z, period, noise)
    cycle = np.rint((times - times[0]) / period).astype(int) if times.size else np.zeros(1, int)
    if n_cycles is None:
        if cycle.max() < 1:
            return None
        high = (heights >= SPAN_NOISE_RATIO * noise) & (cycle >= 1)
        last = int(np.flatnonzero(high)[-1]) if high.any() else int(np.argmax(cycle))
    else:
        matches = np.flatnonzero(cycle == n_cycles)
        if not matches.size:
            available = (
                f"choose n_cycles <= {cycle.max()}" if cycle.max() >= 1 else "leave it empty"
            )
            raise ValueError(f"no clear peak {n_cycles} cycles after the first; {available}")
        last = int(matches[0])
    n = int(cycle[last])
    delta = math.log(heights[0] / heights[last]) / n
    omega_d = _TWO_PI * n / (times[last] - times[0])
    zeta = delta / math.hypot(_TWO_PI, delta)
    delta_se = height_noise * math.hypot(1.0 / heights[0], 1.0 / heights[last]) / n
    zeta_se = delta_se * _TWO_PI**2 / math.hypot(_TWO_PI, delta) ** 3  # dζ/dδ · se(δ)
    omega_n = omega_d / math.sqrt((1.0 - zeta) * (1.0 + zeta)) if abs(zeta) < 1.0 else math.nan
    return Decrement(
        peak_times=times[: last + 1],
        peak_heights=heights[: last + 1],
        n_cycles=n,
        log_decrement=delta,
        zeta=zeta,
        zeta_se=zeta_se,
        omega_d=omega_d,
        omega_n=omega_n,
    )


def _model(p: np.ndarray, tau: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """e^{−στ}(a cos ωτ + b sin ωτ) + off and its Jacobian, p = (a, b, σ, ω, off).

    The Jacobian is built in Fortran order, the layout MINPACK works in (no copy per call).
    """
    a, b, sigma, omega, offset = p
    jacobian = np.empty((tau.size, 5), order="F")
    envelope = np.exp(-sigma * tau)
    phase = omega * tau
    np.multiply(envelope, np.cos(phase), out=jacobian[:, 0])
    np.multiply(envelope, np.sin(phase), out=jacobian[:, 1])
    oscillation = a * jacobian[:, 0] + b * jacobian[:, 1]
    np.multiply(-tau, oscillation, out=jacobian[:, 2])
    np.multiply(tau, b * jacobian[:, 0] - a * jacobian[:, 1], out=jacobian[:, 3])
    jacobian[:, 4] = 1.0
    return oscillation + offset, jacobian


def _least_squares(tau: np.ndarray, z: np.ndarray, start: np.ndarray) -> OptimizeResult:
    """Levenberg–Marquardt (MINPACK) of the model to z from ``start``."""
    last: dict[bytes, tuple[np.ndarray, np.ndarray]] = {}

    def model(p: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """_model(p), once for the residuals and the Jacobian MINPACK asks for at the same p."""
        key = p.tobytes()
        if key not in last:
            last.clear()
            last[key] = _model(p, tau)
        return last[key]

    with np.errstate(over="ignore", invalid="ignore"):
        return least_squares(
            lambda p: model(p)[0] - z,
            start,
            jac=lambda p: model(p)[1],
            method="lm",
            x_scale="jac",
        )


def _fit(tau: np.ndarray, z: np.ndarray) -> tuple[DecayFit, np.ndarray]:
    """The fit in τ and z with its standard errors, and the fitted curve."""
    start = _start(tau, z)
    if tau.size > _COARSE_FIT_SAMPLES:  # converge on every k-th sample, then polish on all
        every = -(-tau.size // _COARSE_FIT_SAMPLES)
        coarse = _least_squares(tau[::every], z[::every], start)
        if coarse.success and np.all(np.isfinite(coarse.x)):
            start = coarse.x
    solution = _least_squares(tau, z, start)
    p = solution.x
    if not (solution.success and np.all(np.isfinite(p))):
        raise ValueError(
            "the damped-sinusoid fit did not converge; crop the window to the free decay"
        )
    if p[3] < 0.0:  # (a, b, σ, −ω) is the same curve as (a, −b, σ, ω)
        p[1], p[3] = -p[1], -p[3]
    curve, jacobian = _model(p, tau)
    residuals = z - curve
    dof = tau.size - p.size
    variance = float(residuals @ residuals) / dof if dof > 0 else math.inf
    # J's singular values and vectors are R's, from J = QR: a 5 × 5 SVD instead of an N × 5 one.
    _, singular, vt = np.linalg.svd(np.linalg.qr(jacobian, mode="r"))
    keep = singular > np.finfo(float).eps * max(jacobian.shape) * singular[0]
    covariance = (vt[keep].T / singular[keep] ** 2) @ vt[keep] * variance
    a, b, sigma, omega_d, offset = p
    diagonal = np.sqrt(np.maximum(np.diag(covariance), 0.0))
    amplitude = math.hypot(a, b)
    omega_n = math.hypot(sigma, omega_d)
    gradients = {  # of each reported value with respect to (a, b, σ, ω, off)
        "amplitude": [a / amplitude, b / amplitude, 0, 0, 0],
        "phase": [-b / amplitude**2, a / amplitude**2, 0, 0, 0],
        "omega_n": [0, 0, sigma / omega_n, omega_d / omega_n, 0],
        "zeta": [0, 0, omega_d**2 / omega_n**3, -sigma * omega_d / omega_n**3, 0],
    }
    errors = {
        name: math.sqrt(max(float(np.array(g) @ covariance @ np.array(g)), 0.0))
        for name, g in gradients.items()
    }
    fit = DecayFit(
        amplitude=amplitude,
        amplitude_se=errors["amplitude"],
        sigma=float(sigma),
        sigma_se=float(diagonal[2]),
        omega_d=float(omega_d),
        omega_d_se=float(diagonal[3]),
        phase=math.atan2(b, a),
        phase_se=errors["phase"],
        offset=float(offset),
        offset_se=float(diagonal[4]),
        zeta=sigma / omega_n,
        zeta_se=errors["zeta"],
        omega_n=omega_n,
        omega_n_se=errors["omega_n"],
        rms_residual=math.sqrt(float(residuals @ residuals) / tau.size),
    )
    return fit, curve


def identify_free_decay(
    t: ArrayLike,
    y: ArrayLike,
    *,
    t_start: float | None = None,
    t_end: float | None = None,
    detrend: str = "equilibrium",
    n_cycles: int | None = None,
) -> Identification:
    """Identify ζ, ωd and ωn from a measured free decay, by decrement and by least squares.

    Parameters
    ----------
    t : array_like
        Times in s, one-dimensional, strictly increasing, uniformly sampled (as
        :func:`sdofweb.measurement.read_record` returns them).
    y : array_like
        Displacement, velocity or acceleration at those times, in any one unit.
    t_start, t_end : float, optional
        The time window to analyse, in s; the whole record by default. Crop off anything
        before the release (the hit or the hand) and the noise floor at the end.
    detrend : str
        Baseline the peaks are measured from: ``"equilibrium"`` (default: the level the fitted
        decay settles to), ``"none"`` (zero), ``"mean"`` or ``"linear"`` (a straight line, for a
        drifting sensor, which is removed before the fit too). The fit has its own offset.
    n_cycles : int, optional
        Cycles n for δ = (1/n) ln(x_0/x_n); by default from the first clear peak to the last one
        at least :data:`SPAN_NOISE_RATIO` times the fit's rms residual high.

    Returns
    -------
    Identification
        The window's data, both estimates, the fitted curve and the residuals.

    Raises
    ------
    ValueError
        With one line saying what to fix: bad arrays, a window with too few samples, no
        oscillation, fewer than :data:`MIN_CYCLES` cycles, no peak ``n_cycles`` after the first,
        a fit that does not converge, a record that is no free decay (no decay standing
        :data:`MIN_AMPLITUDE_TO_RESIDUAL` times above the residual, or a residual more than
        :data:`MAX_RESIDUAL_TO_NOISE` times its noise level where the oscillation is not
        :data:`MIN_OSCILLATION_TO_RESIDUAL` times the residual), or one that grows.
    """
    times, values = _signal(t, y)
    times, values = _window(times, values, t_start, t_end)
    _check_cycles(n_cycles)
    scale = _scale(times, values)
    removed = _baseline(scale, "none" if detrend == "equilibrium" else detrend)
    fit, curve = _fit(scale.tau, scale.z - removed)
    cycles = fit.omega_d / _TWO_PI  # τ spans one unit
    if cycles < 0.5:
        raise ValueError("the record does not oscillate; choose the column of the free decay")
    if cycles < MIN_CYCLES:
        raise ValueError(
            f"the window holds {cycles:.2g} cycles; a free decay needs at least two: widen the "
            "window or record for longer"
        )
    residual = scale.z - removed - curve
    noise = _white_noise_level(residual)
    exact = fit.rms_residual <= _EXACT_RESIDUAL * fit.amplitude
    if not exact:
        _refuse_noise(fit, noise, _rms(curve - fit.offset))
    if fit.sigma < -_ROUNDING_ZETA * fit.omega_d:  # an undamped record's σ rounds to ±1e-16 ω
        raise ValueError(
            f"the record grows instead of decaying (ζ = {fit.sigma / fit.omega_n:.3g}); crop "
            "the window to the free decay after release"
        )
    baseline = removed + fit.offset if detrend == "equilibrium" else removed
    decrement = _decrement(scale.tau, scale.z - baseline, n_cycles, 1.0 / cycles, fit.rms_residual)
    fitted = scale.values(removed + curve)
    structure = 0.0 if exact else _ratio(fit.rms_residual, noise)
    fit = _fit_in_units(fit, scale)
    decrement = None if decrement is None else _decrement_in_units(decrement, scale)
    return Identification(
        t=times,
        y=values,
        baseline=np.zeros_like(values) if detrend == "none" else scale.values(baseline),
        fitted=fitted,
        residuals=values - fitted,
        decrement=decrement,
        fit=fit,
        noise=scale.value(noise),
        warnings=_warnings(fit, structure),
        advice=_advice(fit, decrement, structure, times.size),
    )


def _rms(values: np.ndarray) -> float:
    return math.sqrt(float(values @ values) / values.size)


def _ratio(part: float, whole: float) -> float:
    """part / whole, infinite (or 0 for 0 / 0) when whole is 0."""
    if whole > 0.0:
        return part / whole
    return math.inf if part else 0.0


def _white_noise_level(residual: np.ndarray) -> float:
    """The rms of the residual's second differences over √6: its rms when it is white noise."""
    return _rms(np.diff(residual, 2)) / math.sqrt(6.0)


def _refuse_noise(fit: DecayFit, noise: float, oscillation: float) -> None:
    """Refuse, in one line, a record that is no free decay: judged as a lab teacher would, by
    the fitted decay against its residual and the residual against its noise."""
    residual = fit.rms_residual
    if fit.amplitude < MIN_AMPLITUDE_TO_RESIDUAL * residual:
        raise ValueError(
            f"no free decay stands out: the fitted decay starts only {fit.amplitude / residual:.2g}"
            f" times its rms residual high, where a free decay starts {MIN_AMPLITUDE_TO_RESIDUAL:g}"
            " times or more above it; choose the column of the free decay or crop the window to it"
        )
    if (
        residual > MAX_RESIDUAL_TO_NOISE * noise
        and oscillation < MIN_OSCILLATION_TO_RESIDUAL * residual
    ):
        raise ValueError(
            f"the record is not one damped oscillation: the fit leaves a residual "
            f"{_ratio(residual, noise):.1f} times its noise level and "
            f"{100 * _ratio(residual, oscillation):.0f} %"
            " of the oscillation (noise, two frequencies, a forced or random vibration, or a drift:"
            " try a straight-line baseline); crop the window to the free decay after release"
        )


def _warnings(fit: DecayFit, structure: float) -> tuple[str, ...]:
    """What makes an accepted result doubtful; ``structure`` is residual / noise (0: exact)."""
    found = []
    if structure > MAX_RESIDUAL_TO_NOISE:
        found.append(
            f"The fit leaves a residual {structure:.1f} times its noise level: the record holds "
            "more than one free decay (a second mode, a drift: try a straight-line baseline, or "
            "damping that is not viscous), and the standard errors, which assume white noise, "
            "are too small."
        )
    if fit.zeta_se > UNCERTAIN_ZETA * abs(fit.zeta):
        if abs(fit.zeta) < 2.0 * fit.zeta_se:
            found.append(
                f"ζ = {fit.zeta:.2g} ± {fit.zeta_se:.2g} cannot be told from zero over this "
                "window: the amplitude hardly falls; record for longer."
            )
        else:
            found.append(
                f"ζ is uncertain (± {100 * fit.zeta_se / abs(fit.zeta):.0f} %): record more "
                "cycles or crop the window to the decay."
            )
    return tuple(found)


def _advice(fit: DecayFit, decrement: Decrement | None, structure: float, samples: int) -> str:
    """Which estimate to trust, and why, in one line."""
    if decrement is None:
        return (
            "Only the least-squares fit is shown: the peak method needs two clear peaks a cycle "
            "apart, which this window does not have."
        )
    gap = abs(decrement.zeta - fit.zeta)
    apart = _ratio(gap, math.hypot(decrement.zeta_se, fit.zeta_se))
    if structure == 0.0 and apart > DISAGREEMENT_SE:
        # No noise: the standard errors are rounding, and the gap (7e-7 for 2001 samples of
        # m = 2, c = 1, k = 8 over 20 s, "8594095223 standard errors") is the peaks' own error.
        verdict = (
            f"The record holds no noise, so the standard errors are rounding and do not measure"
            f" the gap: the two estimates of ζ differ by {gap:.2g}, the error of the peak"
            f" method's crests (each a parabola through the samples near it)"
        )
    elif apart <= DISAGREEMENT_SE:
        verdict = "The two estimates agree within their standard errors"
    else:
        verdict = f"The two estimates of ζ are {apart:.0f} standard errors apart"
    spread = "" if structure == 0.0 else f" ± {decrement.zeta_se:.2g}"  # no noise: no spread
    peaks = (
        f"the peaks give ζ = {decrement.zeta:.4g}{spread} from two crests "
        f"{decrement.n_cycles} cycles apart"
    )
    if structure > MAX_RESIDUAL_TO_NOISE:
        return (
            f"{verdict}, but trust neither until the window holds one free decay: the fit's "
            f"residual is {structure:.1f} times the noise and {peaks}."
        )
    leaves = (
        "fits every sample to rounding"
        if structure == 0.0
        else f"leaves only noise (residual {structure:.1f} times the noise level)"
    )
    return (
        f"{verdict}. Trust the least-squares fit, ζ = {fit.zeta:.4g} ± {fit.zeta_se:.2g}: it "
        f"uses all {samples} samples and {leaves}, while {peaks}."
    )


def _decrement_in_units(decrement: Decrement, scale: _Scale) -> Decrement:
    """A decrement found in τ and z, in s, rad/s and the record's unit."""
    return dataclasses.replace(
        decrement,
        peak_times=scale.t0 + decrement.peak_times * scale.duration,
        peak_heights=np.ldexp(decrement.peak_heights, scale.exponent),
        omega_d=decrement.omega_d / scale.duration,
        omega_n=decrement.omega_n / scale.duration,
    )


def _fit_in_units(fit: DecayFit, scale: _Scale) -> DecayFit:
    """A fit made in τ and z, in s, rad/s and the record's unit."""
    rate = {name: getattr(fit, name) / scale.duration for name in _RATES}
    size = {name: scale.value(getattr(fit, name)) for name in _SIZES}
    return dataclasses.replace(fit, **rate, **size)


def oscillator_from_mass(m: float, omega_n: float, zeta: float) -> Oscillator:
    """The oscillator of a known mass with an identified natural frequency and damping ratio.

    Parameters
    ----------
    m : float
        Mass in kg, > 0.
    omega_n : float
        Natural frequency in rad/s, > 0.
    zeta : float
        Damping ratio (dimensionless), >= 0.

    Returns
    -------
    Oscillator
        With k = m ωn² in N/m and c = 2ζ√(k m) in N·s/m.
    """
    m = _checks.positive("m", m)
    omega_n = _checks.positive("omega_n", omega_n)
    return Oscillator.from_zeta(m=m, k=m * omega_n * omega_n, zeta=zeta)


@dataclass(frozen=True)
class AddedMass:
    """Mass and stiffness found by the added-mass method.

    Attributes
    ----------
    m : float
        The system's own (effective) mass in kg.
    k : float
        Its stiffness in N/m.
    """

    m: float
    k: float


def added_mass_method(f1: float, f2: float, delta_m: float) -> AddedMass:
    """Mass and stiffness from two natural frequencies, without and with an added mass.

    With f1² = k / (4π² m) and f2² = k / (4π² (m + Δm)), dividing gives f1²/f2² = (m + Δm)/m, so
    m = Δm f2² / (f1² − f2²) and k = 4π² f1² m.

    Parameters
    ----------
    f1 : float
        Natural frequency of the system as it is, in Hz, > f2.
    f2 : float
        Natural frequency with the mass Δm added, in Hz, > 0.
    delta_m : float
        The added mass Δm in kg, > 0.

    Returns
    -------
    AddedMass
        m in kg and k in N/m.

    Raises
    ------
    ValueError
        If a value is not finite and positive, or f2 >= f1 (adding mass must lower the frequency).
    """
    f1 = _checks.positive("f1", f1)
    f2 = _checks.positive("f2", f2)
    delta_m = _checks.positive("delta_m", delta_m)
    if f2 >= f1:
        raise ValueError(
            f"f2 = {f2!r} Hz must be below f1 = {f1!r} Hz: adding mass lowers the frequency"
        )
    ratio = (f2 / f1) ** 2
    m = delta_m * ratio / ((1.0 - f2 / f1) * (1.0 + f2 / f1))
    return AddedMass(m=m, k=(_TWO_PI * f1) ** 2 * m)
