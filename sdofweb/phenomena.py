"""The phenomena a course shows with the oscillator: damping regimes, the root locus, the
logarithmic decrement read off peaks, the fastest return without overshoot, beats and resonance
build-up.

Every number comes from the exact responses of :mod:`sdofweb.response`; peaks are the exact zeros of
the velocity, found by bisection on the exact velocity to the last bit.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from sdofweb import _checks
from sdofweb.energy import motion
from sdofweb.frequency import frequency_response, undamped_resonance
from sdofweb.oscillator import Oscillator
from sdofweb.response import Response, free_response, velocity_zero_time

__all__ = [
    "BISECTIONS",
    "CRITICAL_TOLERANCE",
    "REGIME_ZETAS",
    "SETTLING_BAND",
    "DecrementReading",
    "Extrema",
    "RegimeCurve",
    "ReturnScore",
    "RootLocus",
    "beat_envelope",
    "beat_period",
    "buildup_time",
    "damping_regimes",
    "extrema",
    "fastest_return_zeta",
    "log_decrement_reading",
    "resonance_envelope",
    "return_to_rest",
    "root_locus",
    "score_return",
    "steady_resonant_amplitude",
]

#: Damping ratios of the three regimes drawn side by side: under-, critically and overdamped.
REGIME_ZETAS = (0.2, 1.0, 2.0)
#: Halvings of each bracket in the bisections: enough to pin a root to the last bit of float64.
BISECTIONS = 64
#: Band of the settling time, as a fraction of the largest excursion.
SETTLING_BAND = 0.02
#: |ζ − ζ*| / ζ* within which the challenge counts the damping as the fastest without overshoot
#: (ζ* = 1, critical damping, for a release from rest; see :func:`fastest_return_zeta`).
CRITICAL_TOLERANCE = 0.02


def _bisect(function, low: np.ndarray, high: np.ndarray) -> np.ndarray:
    """Roots of ``function`` (vectorised over times in s) in the brackets [low, high], in s.

    ``function(low)`` and ``function(high)`` must differ in sign (or one be zero); each bracket is
    halved :data:`BISECTIONS` times, keeping the half where the sign changes.
    """
    low, high = np.array(low, dtype=float), np.array(high, dtype=float)
    if low.size == 0:
        return low
    low_sign = np.sign(function(low))
    for _ in range(BISECTIONS):
        middle = 0.5 * (low + high)
        same = np.sign(function(middle)) == low_sign
        low, high = np.where(same, middle, low), np.where(same, high, middle)
    return 0.5 * (low + high)


@dataclass(frozen=True)
class RegimeCurve:
    """One damping regime's free response.

    Attributes
    ----------
    oscillator : Oscillator
        The system with this damping.
    response : Response
        Its exact free response (x in m, v in m/s, a in m/s²).
    """

    oscillator: Oscillator
    response: Response

    @property
    def label(self) -> str:
        """Legend text naming the regime, ζ and c: ``"underdamped, ζ = 0.2 (c = 9.6 N·s/m)"``."""
        osc = self.oscillator
        return f"{osc.regime}, ζ = {osc.zeta:.3g} (c = {osc.c:.3g} N·s/m)"


def damping_regimes(
    m: float, k: float, *, x0: float, v0: float, t: np.ndarray, zetas=REGIME_ZETAS
) -> tuple[RegimeCurve, ...]:
    """Free responses of the same mass and spring with several damping ratios.

    Parameters
    ----------
    m : float
        Mass in kg.
    k : float
        Stiffness in N/m.
    x0 : float
        Initial displacement in m.
    v0 : float
        Initial velocity in m/s.
    t : array_like
        Times in s.
    zetas : sequence of float, optional
        Damping ratios (dimensionless); default :data:`REGIME_ZETAS`. The paper's Fig. 5.2
        (k = 288 N/m, m = 2 kg, c = 10, 48, 288 N·s/m) is ζ = 10/48, 1 and 6.

    Returns
    -------
    tuple of RegimeCurve
        One per ζ, in the given order; ζ = 1 gives exactly critical damping.
    """
    curves = []
    for zeta in zetas:
        osc = Oscillator.from_zeta(m=m, k=k, zeta=zeta)
        curves.append(RegimeCurve(osc, free_response(osc, x0=x0, v0=v0, t=t)))
    return tuple(curves)


@dataclass(frozen=True)
class RootLocus:
    """The roots of m s² + c s + k = 0 as c runs from 0 upwards, in 1/s.

    Attributes
    ----------
    c : numpy.ndarray
        Damping coefficients in N·s/m, increasing from 0; contains c_critical exactly.
    first : numpy.ndarray
        Complex root s1 for each c: −σ + iωd below c_critical, then the slow real root.
    second : numpy.ndarray
        Complex root s2 for each c: −σ − iωd below c_critical, then the fast real root.
    c_critical : float
        Critical damping 2√(k m) in N·s/m, where both roots meet at −ωn.
    omega_n : float
        Natural frequency in rad/s: the radius of the circle the roots follow below c_critical.
    """

    c: np.ndarray
    first: np.ndarray
    second: np.ndarray
    c_critical: float
    omega_n: float


def root_locus(osc: Oscillator, *, c_max: float | None = None, points: int = 241) -> RootLocus:
    """The root locus of the oscillator's characteristic equation as c runs from 0 to ``c_max``.

    Parameters
    ----------
    osc : Oscillator
        The system (its m and k are kept; c varies).
    c_max : float, optional
        Largest damping coefficient in N·s/m; default max(4 c_critical, 1.25 c).
    points : int, optional
        Number of damping values, spaced so that as many lie below c_critical as above;
        1 to :data:`sdofweb._checks.MAX_COUNT`.

    Returns
    -------
    RootLocus
        Roots from :attr:`Oscillator.roots` (exactly −ωn, twice, at c = c_critical).
    """
    critical = osc.c_critical
    c_max = max(4.0 * critical, 1.25 * osc.c) if c_max is None else _checks.positive("c_max", c_max)
    half = max(_checks.count("points", points, minimum=1) // 2, 2)
    below = critical * (1.0 - np.cos(np.linspace(0.0, 0.5 * math.pi, half)[:-1]))  # dense near c_c
    above = np.geomspace(critical, max(c_max, critical), half)[1:]
    c = np.concatenate((below, [critical], above))
    roots = np.array([Oscillator(m=osc.m, c=float(value), k=osc.k).roots for value in c])
    return RootLocus(c, roots[:, 0], roots[:, 1], critical, osc.omega_n)


@dataclass(frozen=True)
class Extrema:
    """Local extrema of a response's displacement: the exact zeros of its velocity.

    Attributes
    ----------
    t : numpy.ndarray
        Times of the extrema in s, increasing.
    x : numpy.ndarray
        Displacement at those times in m.
    maximum : numpy.ndarray
        True where the extremum is a local maximum (v goes from + to −).
    """

    t: np.ndarray
    x: np.ndarray
    maximum: np.ndarray


def extrema(
    osc: Oscillator,
    *,
    t: np.ndarray,
    x0: float,
    v0: float,
    P0: float = 0.0,
    omega: float = 0.0,
) -> Extrema:
    """The local extrema of x(t) inside the sampled window, refined on the exact velocity.

    Parameters
    ----------
    osc : Oscillator
        The system.
    t : array_like
        Increasing times in s; every sign change of the sampled velocity brackets one extremum, so
        sample at least a few points per period.
    x0, v0 : float
        Initial displacement in m and velocity in m/s.
    P0 : float, optional
        Force amplitude in N of P0 sin(ωt) (default 0).
    omega : float, optional
        Forcing frequency in rad/s (default 0).

    Returns
    -------
    Extrema
        Times in s, displacements in m and a maximum flag per extremum.
    """
    sampled = motion(osc, t=t, x0=x0, v0=v0, P0=P0, omega=omega)

    def velocity(times):
        return motion(osc, t=times, x0=x0, v0=v0, P0=P0, omega=omega).v

    v = sampled.v
    change = np.flatnonzero(np.sign(v[:-1]) * np.sign(v[1:]) < 0)
    times = _bisect(velocity, sampled.t[change], sampled.t[change + 1])
    x = motion(osc, t=times, x0=x0, v0=v0, P0=P0, omega=omega).x
    return Extrema(times, x, v[change] > 0)


@dataclass(frozen=True)
class DecrementReading:
    """The logarithmic decrement measured on successive positive peaks of a free response.

    Attributes
    ----------
    peak_t : numpy.ndarray
        Times of the positive maxima in s.
    peak_x : numpy.ndarray
        Their displacements in m (all > 0).
    measured : numpy.ndarray
        ln(x_i / x_{i+1}) for each pair of successive peaks (dimensionless).
    exact : float or None
        δ = 2πζ/√(1 − ζ²); None when ζ >= 1.
    """

    peak_t: np.ndarray
    peak_x: np.ndarray
    measured: np.ndarray
    exact: float | None


def log_decrement_reading(
    osc: Oscillator, *, t: np.ndarray, x0: float, v0: float
) -> DecrementReading:
    """Read δ = ln(x_i/x_{i+1}) off the successive positive peaks of the free response.

    Parameters
    ----------
    osc : Oscillator
        The system.
    t : array_like
        Increasing times in s of the plotted response (a few samples per period at least).
    x0, v0 : float
        Initial displacement in m and velocity in m/s.

    Returns
    -------
    DecrementReading
        Peaks refined to the exact zeros of v; since those are exactly one damped period apart,
        every measured δ equals the exact one to rounding.
    """
    found = extrema(osc, t=t, x0=x0, v0=v0)
    keep = found.maximum & (found.x > 0.0)
    peak_t, peak_x = found.t[keep], found.x[keep]
    return DecrementReading(peak_t, peak_x, np.log(peak_x[:-1] / peak_x[1:]), osc.log_decrement)


@dataclass(frozen=True)
class ReturnScore:
    """How well a damping returns the mass to rest (the challenge "fastest return, no overshoot").

    Attributes
    ----------
    zeta : float
        Damping ratio scored (dimensionless).
    overshoot : bool
        True when the mass passes the equilibrium to the side opposite its start.
    overshoot_fraction : float
        Largest excursion past equilibrium divided by the largest excursion (dimensionless).
    settling_time : float
        Last time in s at which |x| exceeds :data:`SETTLING_BAND` times the largest excursion
        max |x(t)| (= |x0| for v0 = 0); ``inf`` without damping.
    critical_settling_time : float
        The same for critical damping with the same m, k, x0, v0, in s.
    feedback : str
        A sentence for the student.
    target_zeta : float
        The damping ratio ζ* that returns fastest without overshoot from this start
        (:func:`fastest_return_zeta`): 1 from rest, above 1 when critical damping overshoots.
    on_target : bool
        True when |ζ − ζ*| <= :data:`CRITICAL_TOLERANCE` · ζ*.
    """

    zeta: float
    overshoot: bool
    overshoot_fraction: float
    settling_time: float
    critical_settling_time: float
    feedback: str
    target_zeta: float = 1.0
    on_target: bool = False


#: Extrema stepped over from the closed-form estimate before the settling search gives up.
_MAX_STEPS = 1000


def _walk(n: int, step: int, keep_going) -> int:
    """Step n by ``step`` while ``keep_going(n)``; a bounded search (ValueError past _MAX_STEPS)."""
    for _ in range(_MAX_STEPS):
        if not keep_going(n):
            return n
        n += step
    raise ValueError("this oscillator's settling time cannot be resolved in float64")


def _underdamped_return(osc: Oscillator, x0: float, v0: float, band: float):
    """(overshoot fraction, settling time in s) from the closed-form extremum times.

    x = X e^{−σt} cos(ωd t − φ) has v = −X ωn e^{−σt} sin(ωd t − φ + α) with α = atan2(σ, ωd):
    extrema at ωd t_n = φ − α + nπ, where |x(t_n)| = X (ωd/ωn) e^{−σ t_n}.
    """
    start = osc.free_amplitude_phase(x0, v0)
    assert start is not None, "called for an underdamped system only"
    amplitude, phi = start
    sigma, omega_d = osc.sigma, osc.omega_d
    alpha = math.atan2(sigma, omega_d)
    peak_scale = amplitude * omega_d / osc.omega_n

    def time(n):
        return (phi - alpha + n * math.pi) / omega_d

    def x_at(times):
        return free_response(osc, x0=x0, v0=v0, t=np.atleast_1d(times)).x

    first = math.floor((alpha - phi) / math.pi) + 1  # first extremum after t = 0
    first = _walk(first, 1, lambda n: time(n) <= 0.0)
    first_x, second_x = x_at([time(first), time(first + 1)])
    excursion = max(abs(x0), abs(first_x))
    reference = math.copysign(1.0, x0 if x0 != 0.0 else v0)
    overshoot = max(-reference * first_x, -reference * second_x, 0.0) / excursion
    level = band * excursion
    last = first - 1
    if peak_scale > level:
        limit = math.log(peak_scale / level) / sigma
        if not limit <= _checks.MAX_MAGNITUDE:  # beyond every time the core accepts
            return overshoot, math.inf
        last = max(first - 1, math.ceil((omega_d * limit - phi + alpha) / math.pi) - 1)
        last = _walk(last, -1, lambda n: n >= first and abs(x_at(time(n))[0]) <= level)
        last = _walk(last, 1, lambda n: abs(x_at(time(n + 1))[0]) > level)
    if last >= first:
        low, high = time(last), time(last + 1)
    elif abs(x0) > level:
        low, high = 0.0, time(first)
    else:
        return overshoot, 0.0
    side = math.copysign(1.0, x_at(low)[0])
    settle = _bisect(lambda s: side * x_at(s) - level, np.array([low]), np.array([high]))
    return overshoot, float(settle[0])


def _aperiodic_return(osc: Oscillator, x0: float, v0: float, band: float):
    """(overshoot fraction, settling time in s) for ζ >= 1: v has at most one zero for t > 0."""
    horizon = 60.0 / abs(osc.roots[0].real)

    def x_at(times):
        return free_response(osc, x0=x0, v0=v0, t=np.atleast_1d(times)).x

    turn_time = velocity_zero_time(osc, x0=x0, v0=v0)
    turn = None if math.isinf(turn_time) else turn_time
    turn_x = None if turn is None else float(x_at(turn)[0])
    excursion = max(abs(x0), 0.0 if turn_x is None else abs(turn_x))
    reference = math.copysign(1.0, x0 if x0 != 0.0 else v0)
    overshoot = 0.0 if turn_x is None else max(0.0, -reference * turn_x) / excursion
    level = band * excursion

    if turn_x is not None and abs(turn_x) > level:
        low, high = turn, horizon
    elif abs(x0) > level:
        low, high = 0.0, horizon if turn is None else turn
    else:
        return overshoot, 0.0
    side = math.copysign(1.0, x_at(low)[0])
    settle = _bisect(lambda s: side * x_at(s) - level, np.array([low]), np.array([high]))
    return overshoot, float(settle[0])


def return_to_rest(osc: Oscillator, *, x0: float, v0: float, band: float = SETTLING_BAND):
    """Overshoot and settling time of the free response from x0, v0.

    Parameters
    ----------
    osc : Oscillator
        The system.
    x0, v0 : float
        Initial displacement in m and velocity in m/s, not both 0.
    band : float, optional
        Settling band as a fraction of the largest excursion (default 2 %).

    Returns
    -------
    tuple of float
        ``(overshoot_fraction, settling_time)``: the largest excursion past equilibrium, away from
        the starting side (the side of x0, or of v0 when x0 = 0), over the largest excursion; and
        the last time in s at which |x| > band × the largest excursion (``inf`` when c = 0 or
        c/2m underflows to 0, or when that time passes 1e30 s, the largest time the core
        accepts). Both
        are exact: extrema are the exact zeros of v and the crossing is bisected on the exact x.

    Raises
    ------
    ValueError
        If x0 = v0 = 0 (nothing to return) or a value is not finite.
    """
    x0, v0 = _checks.finite("x0", x0), _checks.finite("v0", v0)
    band = _checks.positive("band", band)
    if x0 == 0.0 and v0 == 0.0:
        raise ValueError("x0 and v0 are both 0: the mass is already at rest")
    if osc.sigma == 0.0:  # c = 0, or c/2m below the smallest float64: the undamped limit
        return 1.0, math.inf
    # Both results are the same for (s x0, s v0), s > 0: scaled by a power of 2 (exactly) so that
    # the larger is about 1, a subnormal start does not underflow to x = 0.
    _, exponent = math.frexp(max(abs(x0), abs(v0)))
    x0, v0 = math.ldexp(x0, -exponent), math.ldexp(v0, -exponent)
    if osc.zeta < 1.0:
        return _underdamped_return(osc, x0, v0, band)
    return _aperiodic_return(osc, x0, v0, band)


def fastest_return_zeta(osc: Oscillator, *, x0: float, v0: float) -> float:
    """The damping ratio ζ* that returns the mass from x0, v0 fastest without overshoot.

    Below ζ = 1 every motion crosses equilibrium. From ζ = 1 up, x = C1 e^{p1 t} + C2 e^{p2 t}
    (slow root p1, fast p2 = −ωn(ζ + √(ζ² − 1)); critically damped, (x0 + (v0 + ωn x0) t)
    e^{−ωn t}) crosses it when the slow part has the sign opposite to x0, that is when
    v0/x0 < p2: a mass thrown towards equilibrium faster than ωn|x0| overshoots at critical
    damping. The least damping that does not, where the slow mode drops out (v0 = p2 x0), is
    ζ* = (r + 1/r)/2 with r = −v0/(ωn x0), and it is the fastest: above it the slow mode
    returns, with |p1| smaller the larger ζ.

    Parameters
    ----------
    osc : Oscillator
        The system (its ωn; its damping is not used).
    x0, v0 : float
        Initial displacement in m and velocity in m/s.

    Returns
    -------
    float
        ζ*, dimensionless: 1 unless r > 1 (then (r + 1/r)/2 > 1).

    Examples
    --------
    >>> fastest_return_zeta(Oscillator(m=2.0, c=8.0, k=8.0), x0=0.3, v0=-1.0)  # r = 5/3
    1.1333333333333333
    """
    x0, v0 = _checks.finite("x0", x0), _checks.finite("v0", v0)
    if x0 == 0.0:
        return 1.0
    ratio = -v0 / (osc.omega_n * x0)
    return 0.5 * (ratio + 1.0 / ratio) if ratio > 1.0 else 1.0


def score_return(osc: Oscillator, *, x0: float, v0: float) -> ReturnScore:
    """Score the challenge "set c so the mass returns fastest without overshoot".

    Parameters
    ----------
    osc : Oscillator
        The student's system.
    x0, v0 : float
        Initial displacement in m and velocity in m/s, not both 0.

    Returns
    -------
    ReturnScore
        Overshoot, settling time (see :func:`return_to_rest`), the settling time of critical
        damping for comparison and a feedback sentence on how far ζ is from 1.
    """
    overshoot, settling = return_to_rest(osc, x0=x0, v0=v0)
    critical = Oscillator.from_zeta(m=osc.m, k=osc.k, zeta=1.0)
    _, critical_settling = return_to_rest(critical, x0=x0, v0=v0)
    zeta, c_c = osc.zeta, osc.c_critical
    head = f"ζ = {zeta:.3g} (c = {osc.c:.3g} N·s/m, critical c_c = {c_c:.3g} N·s/m): "
    if math.isinf(settling):
        text = "without damping the mass swings for ever."
    elif overshoot > 0.0:
        text = (
            f"the mass overshoots, swinging past equilibrium by {100 * overshoot:.3g} % of its "
            f"largest excursion; it settles in {settling:.3g} s."
        )
    else:
        text = f"no overshoot; the mass settles in {settling:.3g} s."
    target = fastest_return_zeta(osc, x0=x0, v0=v0)
    on_target = abs(zeta - target) <= CRITICAL_TOLERANCE * target
    if target == 1.0:
        goal, aim, why = "critical damping", "c_c", ""
    else:
        goal, aim = f"ζ = {target:.3g}", f"{target * c_c:.3g} N·s/m"
        why = (
            " Thrown towards equilibrium faster than ωn|x₀|, the mass overshoots even at critical"
            f" damping: the fastest return without overshoot is at ζ = (r + 1/r)/2 = {target:.3g},"
            f" r = −v₀/(ωn x₀) = {-v0 / (osc.omega_n * x0):.3g}."
        )
    if on_target:
        advice = f" On target: {goal} returns fastest without overshoot from this start."
    elif zeta < target:
        advice = f"{why} Increase c towards {aim}."
    else:
        _, target_settling = return_to_rest(
            Oscillator.from_zeta(m=osc.m, k=osc.k, zeta=target), x0=x0, v0=v0
        )
        advice = (
            f"{why} It creeps back: {goal} settles in {target_settling:.3g} s."
            f" Decrease c towards {aim}."
        )
    return ReturnScore(
        zeta,
        overshoot > 0.0,
        overshoot,
        settling,
        critical_settling,
        head + text + advice,
        target,
        on_target,
    )


def _undamped_detuning(osc: Oscillator, omega: float) -> float:
    if osc.c != 0.0:
        raise ValueError(f"beats need c = 0, got c = {osc.c!r}")
    omega = _checks.non_negative("omega", omega)
    if undamped_resonance(osc, omega):
        raise ValueError(f"omega = {omega!r} equals omega_n: resonance, not beats")
    return osc.omega_n - omega


def beat_period(osc: Oscillator, omega: float) -> float:
    """Beat period 2π/|ωn − ω| in s: the time between two amplitude maxima of the beating response.

    Parameters
    ----------
    osc : Oscillator
        An undamped system (c = 0).
    omega : float
        Forcing frequency in rad/s, ≠ ωn.

    Returns
    -------
    float
        The beat period in s.

    Raises
    ------
    ValueError
        If c ≠ 0 or ω = ωn.
    """
    return 2.0 * math.pi / abs(_undamped_detuning(osc, omega))


def beat_envelope(osc: Oscillator, *, P0: float, omega: float, t: np.ndarray) -> np.ndarray:
    """Beat envelope |2P0/(m(ωn² − ω²))| |sin((ωn − ω)t/2)| of the response from rest, in m.

    From rest the undamped response is x = P0/(m(ωn² − ω²)) (sin ωt − (ω/ωn) sin ωn t). Writing
    ω/ωn = 1 − (ωn − ω)/ωn, x = P0/(m(ωn² − ω²)) (sin ωt − sin ωn t) + P0/(mωn(ωn + ω)) sin ωn t,
    and sin ωt − sin ωn t = −2 sin((ωn − ω)t/2) cos((ωn + ω)t/2): a fast carrier inside this
    envelope, plus a small term of amplitude P0/(mωn(ωn + ω)), negligible for ω near ωn.

    Parameters
    ----------
    osc : Oscillator
        An undamped system (c = 0).
    P0 : float
        Force amplitude in N.
    omega : float
        Forcing frequency in rad/s, ≠ ωn.
    t : array_like
        Times in s.

    Returns
    -------
    numpy.ndarray
        The envelope in m, shaped like ``t``; its maxima are one :func:`beat_period` apart.
    """
    detuning = _undamped_detuning(osc, omega)
    t = _checks.time_array(t)
    P0 = _checks.finite("P0", P0)
    scale = abs(2.0 * P0 / (osc.m * (osc.omega_n + omega) * detuning))
    return scale * np.abs(np.sin(0.5 * detuning * t))


def resonance_envelope(osc: Oscillator, *, P0: float, t: np.ndarray) -> np.ndarray:
    """Envelope (P0 t / 2mωn) (1 − e^{−σt})/(σt) of the response from rest driven at ω = ωn, in m.

    Equal to P0 |H(ωn)| (1 − e^{−σt}) = (P0/(c ωn)) (1 − e^{−σt}) when c > 0, and to the linear
    growth P0 t/(2mωn) when c = 0 (its limit σ → 0). From rest at ω = ωn the exact response is
    x = −P0|H| [cos ωn t − e^{−σt}(cos ωd t + (σ/ωd) sin ωd t)]; with ωd ≈ ωn for light damping this
    is −P0|H| (1 − e^{−σt}) cos ωn t, up to terms of relative size ζ.

    Parameters
    ----------
    osc : Oscillator
        The system.
    P0 : float
        Force amplitude in N.
    t : array_like
        Times in s.

    Returns
    -------
    numpy.ndarray
        Envelope in m, shaped like ``t``.
    """
    t = _checks.time_array(t)
    P0 = _checks.finite("P0", P0)
    u = osc.sigma * t
    with np.errstate(invalid="ignore", divide="ignore"):
        growth = np.where(u > 0.0, -np.expm1(-u) / u, 1.0)
    return abs(P0) * t / (2.0 * osc.m * osc.omega_n) * growth


def steady_resonant_amplitude(osc: Oscillator, *, P0: float) -> float:
    """Steady amplitude P0 |H(ωn)| = P0/(c ωn) at ω = ωn, in m.

    Parameters
    ----------
    osc : Oscillator
        The system.
    P0 : float
        Force amplitude in N.

    Returns
    -------
    float
        The amplitude in m: 0 when P0 = 0 (no force, whatever c); otherwise ``inf`` when c = 0
        (no steady state), and where c is so small that P0/(c ωn) passes float64, as
        :func:`sdofweb.frequency.frequency_response` is there.

    Raises
    ------
    ValueError
        If P0 is not finite.
    """
    force = abs(_checks.finite("P0", P0))
    if force == 0.0:  # 0 · inf is NaN at undamped resonance
        return 0.0
    return force * abs(complex(frequency_response(osc, osc.omega_n)))


def buildup_time(osc: Oscillator, fraction: float = 0.95) -> float:
    """Time −ln(1 − fraction)/σ in s for :func:`resonance_envelope` to reach ``fraction`` of P0|H|.

    Parameters
    ----------
    osc : Oscillator
        The system (c > 0).
    fraction : float, optional
        Fraction of the steady amplitude, in (0, 1); default 0.95, giving ln(20)/σ ≈ 3/σ.

    Returns
    -------
    float
        Build-up time in s; ``inf`` when c = 0, and where c is so small (subnormal σ) that the
        time passes float64.
    """
    fraction = _checks.positive("fraction", fraction)
    if fraction >= 1.0:
        raise ValueError(f"fraction must be < 1, got {fraction!r}")
    sigma = osc.sigma  # 0.0 when c = 0 or c/2m underflows
    return math.inf if sigma == 0.0 else -math.log1p(-fraction) / sigma
