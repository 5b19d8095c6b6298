"""What the forced-vibration pages show for a system and a forcing frequency, decided in one place.

Every decision rests on the core's predicates, :func:`sdofweb.frequency.undamped_resonance` and
:func:`sdofweb.frequency.in_tune`, which test k = mω² to the rounding of the inputs; no page or
app module compares frequencies or damping ratios for equality of its own.
"""

from __future__ import annotations

import math

import numpy as np

from sdofweb.app.parameters import Config
from sdofweb.frequency import in_tune, undamped_resonance
from sdofweb.friction import FrictionResponse
from sdofweb.oscillator import Oscillator

__all__ = [
    "BUILDUP_ZETA",
    "FORCED_STORIES",
    "STOP_ROUNDING_ULPS",
    "forced_story",
    "free_envelope",
    "has_steady_state",
    "rests_at_equilibrium",
]

#: Below this damping ratio the build-up at resonance, P0|H|(1 − e^(−σt)), is drawn: its
#: envelope is the response's own to within terms of relative size ζ.
BUILDUP_ZETA = 0.3

#: What :func:`forced_story` can return (besides None).
FORCED_STORIES = ("undamped resonance", "beats", "build-up")


def has_steady_state(osc: Oscillator, omega: float) -> bool:
    """Whether the response to P0 sin(ωt) has a steady state (everywhere but undamped resonance).

    Parameters
    ----------
    osc : Oscillator
        The system.
    omega : float
        Forcing circular frequency in rad/s, >= 0.

    Returns
    -------
    bool
        False exactly where :func:`sdofweb.frequency.undamped_resonance` is True.
    """
    return not undamped_resonance(osc, omega)


def forced_story(osc: Oscillator, omega: float) -> str | None:
    """The phenomenon the Forced page draws an envelope for, if any.

    Parameters
    ----------
    osc : Oscillator
        The system.
    omega : float
        Forcing circular frequency in rad/s, >= 0.

    Returns
    -------
    str or None
        ``"undamped resonance"`` (c = 0, ω = ωn: the amplitude grows linearly), ``"beats"``
        (c = 0 elsewhere), ``"build-up"`` (ω = ωn with 0 < ζ < :data:`BUILDUP_ZETA`: the
        amplitude climbs to P0|H|), or None.
    """
    if undamped_resonance(osc, omega):
        return "undamped resonance"
    if osc.c == 0.0:
        return "beats"
    if in_tune(osc, omega) and osc.zeta < BUILDUP_ZETA:
        return "build-up"
    return None


def free_envelope(config: Config) -> tuple[float, float] | None:
    """The decay envelope ±X e^{−σt} the Time page draws, if it touches the motion in the window.

    The envelope of x = X e^{−σt} cos(ωd t − φ) touches it where cos(ωd t − φ) = ±1, at
    t = (φ + nπ)/ωd. Near ζ = 1 the first of these comes long after the window (at ζ = 1 − 1e-9,
    m = k = 1, x0 = 0.3 m, v0 = 0.5 m/s: X = 1.8e4 m, first touched after 3.5e4 s, the motion
    no larger than 0.44 m): an envelope that never meets the curve is not drawn.

    Parameters
    ----------
    config : Config
        The configuration; only a free, damped, underdamped motion has an envelope.

    Returns
    -------
    tuple of float or None
        ``(X, sigma)``, X in m and σ in 1/s; None when a force acts, c = 0, the motion does not
        oscillate, starts at rest, or is not touched by its envelope within the duration.
    """
    osc = config.oscillator
    amplitude_phase = osc.free_amplitude_phase(config.x0, config.v0)
    if config.forced or osc.c == 0.0 or amplitude_phase is None or amplitude_phase[0] == 0.0:
        return None
    amplitude, phase = amplitude_phase
    first_touch = (phase + math.ceil(-phase / math.pi) * math.pi) / osc.omega_d
    return (amplitude, osc.sigma) if first_touch <= config.duration else None


#: Rounding, in units of float64's epsilon times the motion's size, that each stop of a dry
#: friction motion may add to its computed position.
STOP_ROUNDING_ULPS = 4


def rests_at_equilibrium(motion: FrictionResponse, size: float) -> bool:
    """Whether a dry friction motion stops at x = 0, to the rounding of its stops.

    With x0 = 0.3 m, v0 = 0, F = 0.2 N and k = 8 N/m each half cycle takes 2F/k = 0.05 m off
    the amplitude and the sixth stop is x = 0 exactly; float64 computes −5.6e-17 m.

    Parameters
    ----------
    motion : FrictionResponse
        The motion (:func:`sdofweb.friction.coulomb_free_response`).
    size : float
        The motion's size in m, e.g. its amplitude without friction √(x0² + (v0/ωn)²).

    Returns
    -------
    bool
        True when |final position| <= :data:`STOP_ROUNDING_ULPS` · ε · (stops + 1) · size.
    """
    stops = motion.stop_times.size
    rounding = STOP_ROUNDING_ULPS * float(np.finfo(float).eps) * (stops + 1) * abs(size)
    return abs(motion.final_position) <= rounding
