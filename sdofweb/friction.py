"""Coulomb (dry-friction) damping: the exact free response of m x'' + c x' + k x = −F sign(x').

While the mass slides in one direction s = sign(x'), the friction force is the constant −sF, so the
motion is the free response of the linear oscillator about the shifted centre e = −sF/k: exactly
:func:`sdofweb.free_response` of y = x − e. Each such segment ends where the velocity vanishes; that
instant is found in closed form (half a damped period π/ωd from rest, an arctangent otherwise)
or, for ζ >= 1, by a bracketed root of the exact velocity to full precision. At a stop the mass
stays put when the spring force |k x| does not exceed the static friction force F_s; otherwise it
slides back. That test allows for rounding: a spring force within a few ulps of F_s (of the terms
that gave x) counts as the boundary k|x| = F_s, where the mass sticks; without viscous damping the
stops from rest are |x0| − 2jF/k in one step each, not an accumulating sum.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike

from sdofweb import _checks
from sdofweb.oscillator import Oscillator
from sdofweb.response import free_response, velocity_zero_time

__all__ = [
    "MAX_STOPS",
    "STICK_ULPS",
    "DecayComparison",
    "FrictionResponse",
    "coulomb_decay_comparison",
    "coulomb_equivalent_damping",
    "coulomb_free_response",
]

#: The most stops one response computes before refusing (the friction is then too small to matter).
MAX_STOPS = 100_000

#: A spring force k|x| at most this many ulps of k × (the terms that gave x) above the static
#: friction F_s counts as the boundary k|x| = F_s, where the mass sticks: rounding the inputs and
#: x itself puts an exact boundary (x0 = 3F/k) on either side of it.
STICK_ULPS = 4
_EPS = float(np.finfo(float).eps)


@dataclass(frozen=True)
class FrictionResponse:
    """Free response with dry friction.

    Attributes
    ----------
    t : numpy.ndarray
        Times in s.
    x : numpy.ndarray
        Displacement in m, shaped like ``t``.
    v : numpy.ndarray
        Velocity in m/s, shaped like ``t``.
    a : numpy.ndarray
        Acceleration in m/s² (the value just after a stop at a stop instant), shaped like ``t``.
    stop_times : numpy.ndarray
        Every instant after t = 0 at which the velocity vanishes, in s, whether the mass then sticks
        or slides back; the response is computed to the final rest, beyond the end of ``t``.
    stop_positions : numpy.ndarray
        Displacement at each stop, in m.
    final_position : float
        Where the mass comes to rest, in m, with |k x| <= F_s (within :data:`STICK_ULPS` ulps).
    rest_time : float
        When it comes to rest, in s: 0 if it never moves, ``math.inf`` if it only creeps towards
        its final position (ζ >= 1 from rest).
    """

    t: np.ndarray
    x: np.ndarray
    v: np.ndarray
    a: np.ndarray
    stop_times: np.ndarray
    stop_positions: np.ndarray
    final_position: float
    rest_time: float

    def __post_init__(self) -> None:
        for name in ("t", "x", "v", "a", "stop_times", "stop_positions"):
            getattr(self, name).flags.writeable = False


def coulomb_free_response(
    osc: Oscillator,
    *,
    friction: float,
    x0: float,
    v0: float,
    t: ArrayLike,
    static_friction: float | None = None,
) -> FrictionResponse:
    """Exact free response of m x'' + c x' + k x = −F sign(x'), with sticking.

    Parameters
    ----------
    osc : Oscillator
        Mass m, stiffness k and optional viscous damping c.
    friction : float
        Kinetic friction force F in N, > 0.
    x0 : float
        Initial displacement in m.
    v0 : float
        Initial velocity in m/s.
    t : array_like
        Times in s, one-dimensional, finite, >= 0.
    static_friction : float, optional
        Static friction force F_s in N, >= F (default F): at rest the mass stays put while
        |k x| <= F_s, and otherwise starts to slide against the kinetic friction F.

    Returns
    -------
    FrictionResponse
        Exact piecewise closed form; with c = 0 each half cycle lasts π/ωn and the amplitude falls
        by 2F/k per half cycle (4F/k per cycle).

    Raises
    ------
    ValueError
        If a parameter is not finite, F <= 0, F_s < F, ``t`` is invalid, or the mass would stop
        more than :data:`MAX_STOPS` times before resting.
    """
    friction = _checks.positive("friction", friction)
    static = (
        friction if static_friction is None else _checks.finite("static_friction", static_friction)
    )
    if static < friction:
        raise ValueError(f"static_friction must be >= friction = {friction!r}, got {static!r}")
    x = _checks.finite("x0", x0)
    v = _checks.finite("v0", v0)
    t = _checks.time_array(t)
    k = osc.k
    starts, centres, offsets, velocities = [], [], [], []
    stop_times, stop_positions = [], []
    time, rest_time = 0.0, 0.0
    decrement = osc.log_decrement  # None when ζ >= 1: no second half cycle
    half_decay = 0.0 if decrement is None else math.exp(-0.5 * decrement)
    # x's rounding is a few ulps of `scale`, the magnitude of the terms it was computed from.
    # Without damping, the j-th stop from rest at the anchor has |x| = |anchor| − 2jF/k (one step).
    scale = anchor_scale = abs(x)
    anchor, half_cycles = x, 0
    while True:
        if v == 0.0 and k * abs(x) <= static + STICK_ULPS * _EPS * k * scale:
            rest_time = time
            break
        direction = math.copysign(1.0, v) if v != 0.0 else -math.copysign(1.0, x)
        centre = -direction * friction / k
        offset = x - centre
        duration = velocity_zero_time(osc, x0=offset, v0=v)
        starts.append(time)
        centres.append(centre)
        offsets.append(offset)
        velocities.append(v)
        if math.isinf(duration):
            x, rest_time = centre, math.inf
            break
        if v == 0.0 and osc.c == 0.0:  # |x| falls by exactly 2F/k per half cycle from rest
            half_cycles += 1
            travel = half_cycles * (2.0 * friction / k)
            x = -math.copysign(1.0, x) * (abs(anchor) - travel)
            scale = anchor_scale + travel
            if travel > abs(anchor):  # it ended on the side it started from: count from here
                anchor, anchor_scale, half_cycles = x, scale, 0
        elif v == 0.0:  # half a damped cycle from rest: y → −y e^{−δ/2}
            x = centre - offset * half_decay
            scale = half_decay * scale + abs(centre) + abs(offset * half_decay)
        else:
            stop = float(free_response(osc, x0=offset, v0=v, t=np.array([duration])).x[0])
            x = centre + stop
            scale = anchor_scale = abs(centre) + abs(stop)
            anchor, half_cycles = x, 0
        time += duration
        v = 0.0
        stop_times.append(time)
        stop_positions.append(x)
        if len(stop_times) > MAX_STOPS:
            raise ValueError(
                f"friction = {friction!r} N is too small: "
                f"the mass stops more than {MAX_STOPS} times"
            )
    response = _sample(osc, t, starts, centres, offsets, velocities, x, rest_time)
    return FrictionResponse(
        t.copy(), *response, np.array(stop_times), np.array(stop_positions), x, rest_time
    )


def _sample(
    osc: Oscillator,
    t: np.ndarray,
    starts: list[float],
    centres: list[float],
    offsets: list[float],
    velocities: list[float],
    final: float,
    rest_time: float,
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """x, v, a on ``t`` from the segments: the free motion about each centre, then rest."""
    x, v, a = np.full_like(t, final), np.zeros_like(t), np.zeros_like(t)
    if not starts:
        return x, v, a
    moving = t < rest_time
    times = t[moving]
    segment = np.searchsorted(np.array(starts), times, side="right") - 1
    tau = times - np.array(starts)[segment]
    displaced = free_response(osc, x0=1.0, v0=0.0, t=tau)  # unit initial displacement
    launched = free_response(osc, x0=0.0, v0=1.0, t=tau)  # unit initial velocity
    offset, velocity = np.array(offsets)[segment], np.array(velocities)[segment]
    x[moving] = np.array(centres)[segment] + offset * displaced.x + velocity * launched.x
    v[moving] = offset * displaced.v + velocity * launched.v
    a[moving] = offset * displaced.a + velocity * launched.a
    return x, v, a


def coulomb_equivalent_damping(friction: float, omega: float, amplitude: float) -> float:
    """Viscous damping that dissipates as much per cycle as dry friction: c_eq = 4F / (π ω X).

    Parameters
    ----------
    friction : float
        Friction force F in N, >= 0.
    omega : float
        Circular frequency of the motion in rad/s, > 0 (ωn for free vibration).
    amplitude : float
        Amplitude X in m, > 0.

    Returns
    -------
    float
        c_eq in N·s/m: a cycle of amplitude X loses 4 F X to friction and π c ω X² to a damper.

    Raises
    ------
    ValueError
        If F is not finite and >= 0, or ω or X is not finite and > 0.
    """
    friction = _checks.non_negative("friction", friction)
    omega = _checks.positive("omega", omega)
    amplitude = _checks.positive("amplitude", amplitude)
    return 4.0 * friction / (math.pi * omega * amplitude)


@dataclass(frozen=True)
class DecayComparison:
    """Amplitude after each cycle: dry friction against its equivalent viscous damping.

    Attributes
    ----------
    cycles : numpy.ndarray
        Cycle numbers n = 0, 1, 2, ...
    coulomb : numpy.ndarray
        Amplitude of the dry-friction motion after n cycles, in m: x0 − 4nF/k until it sticks,
        then the distance of the resting position from the unstretched spring.
    viscous : numpy.ndarray
        Amplitude x0 e^{−nδ} with viscous damping c_eq, in m (δ its logarithmic decrement).
    c_equivalent : float
        c_eq = 4F / (π ωn x0) in N·s/m, matching the energy lost in the first cycle at amplitude x0.
    zeta_equivalent : float
        c_eq / c_critical, dimensionless.
    """

    cycles: np.ndarray
    coulomb: np.ndarray
    viscous: np.ndarray
    c_equivalent: float
    zeta_equivalent: float


def coulomb_decay_comparison(
    *, m: float, k: float, friction: float, x0: float, cycles: int
) -> DecayComparison:
    """Linear decay under dry friction against the exponential decay of equivalent viscous damping.

    Parameters
    ----------
    m : float
        Mass in kg, > 0.
    k : float
        Stiffness in N/m, > 0.
    friction : float
        Friction force F in N, > 0 (static friction equal to it).
    x0 : float
        Initial displacement in m, released from rest, > 0.
    cycles : int
        Number of cycles to compare, 1 to ``MAX_COUNT`` (100 000).

    Returns
    -------
    DecayComparison
        Both envelopes at n = 0 ... cycles.

    Raises
    ------
    ValueError
        If a parameter is out of range, or the equivalent damping reaches critical (no cycles).
    """
    osc = Oscillator(m=m, c=0.0, k=k)
    x0 = _checks.positive("x0", x0)
    cycles = _checks.count("cycles", cycles, minimum=1)
    motion = coulomb_free_response(osc, friction=friction, x0=x0, v0=0.0, t=np.array([]))
    troughs_and_peaks = np.abs(np.concatenate(([x0], motion.stop_positions)))
    counts = np.arange(cycles + 1)
    coulomb = np.where(
        2 * counts < troughs_and_peaks.size,
        troughs_and_peaks[np.minimum(2 * counts, troughs_and_peaks.size - 1)],
        abs(motion.final_position),
    )
    c_eq = coulomb_equivalent_damping(friction, osc.omega_n, x0)
    zeta = c_eq / osc.c_critical
    if zeta >= 1.0:
        raise ValueError(
            f"friction = {friction!r} N gives equivalent damping ratio {zeta!r} >= 1 at x0 = {x0!r}"
        )
    decrement = 2.0 * math.pi * zeta / math.sqrt((1.0 - zeta) * (1.0 + zeta))
    return DecayComparison(counts, coulomb, x0 * np.exp(-decrement * counts), c_eq, zeta)
