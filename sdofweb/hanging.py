"""The hanging mass: the oscillator hung from a support under gravity (the paper's sections 2, 5).

Hung from a support, the spring stretches until k Δ = m g: the mass rests at the static deflection
Δ = m g / k below the spring's unstretched end. Measured from that rest position, the displacement x
obeys m x'' + c x' + k x = P(t) exactly as without gravity, because the spring's extra force k Δ
cancels the weight m g. Gravity therefore moves the equilibrium and changes nothing else: the
natural frequency is ωn = √(k/m) = √(g/Δ), read off the deflection alone.

Convention: x and the position are measured upward, and a positive force P pushes up.

The formulas Δ = m g / k and ωn = √(g/Δ) are :func:`sdofweb.elements.static_deflection` and
:func:`sdofweb.elements.natural_frequency_from_deflection`.

>>> import numpy as np
>>> import sdofweb as sw
>>> from sdofweb import hanging
>>> osc = sw.Oscillator(m=2.0, c=1.0, k=8.0)
>>> hung = hanging.hanging_response(osc, t=np.linspace(0.0, 10.0, 11), x0=0.1, v0=0.0)
>>> round(hung.deflection, 4)  # 2 kg · 9.80665 m/s² / 8 N/m, in m
2.4517
>>> round(float(hung.position[0]), 4)  # x0 − Δ, upward from the unstretched end
-2.3517
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike

from sdofweb.elements import STANDARD_GRAVITY, static_deflection
from sdofweb.energy import motion
from sdofweb.oscillator import Oscillator
from sdofweb.response import Response

__all__ = [
    "HangingResponse",
    "hanging_response",
]


@dataclass(frozen=True)
class HangingResponse:
    """The motion of the hanging mass, about its equilibrium and from the spring's unstretched end.

    Attributes
    ----------
    motion : Response
        Displacement x in m from the static equilibrium, upward, with its velocity in m/s and
        acceleration in m/s²: the same as the system's response without gravity.
    deflection : float
        Static deflection Δ = m g / k in m: the equilibrium lies Δ below the unstretched end.
    """

    motion: Response
    deflection: float

    @property
    def position(self) -> np.ndarray:
        """Position of the mass in m, upward from where the unstretched spring ends: x − Δ."""
        return self.motion.x - self.deflection


def hanging_response(
    osc: Oscillator,
    *,
    t: ArrayLike,
    x0: float,
    v0: float,
    P0: float = 0.0,
    omega: float = 0.0,
    g: float = STANDARD_GRAVITY,
) -> HangingResponse:
    """The exact motion of the mass hung under gravity, driven by P0 sin(ωt), from x0 and v0.

    The position p = x − Δ (upward from the spring's unstretched end) solves
    m p'' + c p' + k p = −m g + P0 sin(ωt) with p(0) = x0 − Δ and p'(0) = v0.

    Parameters
    ----------
    osc : Oscillator
        The system.
    t : array_like
        One-dimensional times in s, finite and >= 0.
    x0 : float
        Initial displacement in m, upward from the static equilibrium.
    v0 : float
        Initial velocity in m/s, upward.
    P0 : float, optional
        Force amplitude in N, positive upward (default 0: free vibration).
    omega : float, optional
        Forcing circular frequency in rad/s, >= 0 (default 0).
    g : float, optional
        Acceleration of gravity in m/s², >= 0 (default :data:`STANDARD_GRAVITY`).

    Returns
    -------
    HangingResponse
        The motion about the equilibrium and the deflection Δ.

    Raises
    ------
    ValueError
        If an argument is invalid, naming it.
    """
    deflection = static_deflection(osc.m, osc.k, g)
    return HangingResponse(motion(osc, t=t, x0=x0, v0=v0, P0=P0, omega=omega), deflection)
