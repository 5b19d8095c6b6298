"""What the forced-vibration pages show for a system and a forcing frequency, decided in one place.

Every decision rests on the core's predicates, :func:`sdofweb.frequency.undamped_resonance` and
:func:`sdofweb.frequency.in_tune`, which test k = mω² to the rounding of the inputs; no page or
app module compares frequencies or damping ratios for equality of its own.
"""

from __future__ import annotations

from sdofweb.frequency import in_tune, undamped_resonance
from sdofweb.oscillator import Oscillator

__all__ = [
    "BUILDUP_ZETA",
    "FORCED_STORIES",
    "forced_story",
    "has_steady_state",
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
