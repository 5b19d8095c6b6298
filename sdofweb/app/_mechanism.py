"""Geometry and timing of the drawn mass-spring-damper that moves with x(t), for an animation.

**Drawing.** Lengths are in drawing units of :attr:`Drawing.scale` metres, a round length of at
least the motion's largest |x|, so that the motion fills most of ±1 unit. The picture is described
*along* (from the support towards the mass) and *across*. Drawn lying down, along is the plot's x
(x to the right, away from the wall); hung from a ceiling, along runs down the plot and across to
the right, and x is measured upward. The displacement is to scale: the mass's near face sits at
``REST_LENGTH + deflection + sign · x / scale`` along (sign +1 lying down, −1 hung). Hung, the
static deflection Δ = mg/k is drawn to scale up to :data:`MAX_DRAWN_DEFLECTION` units and
shortened beyond (the ruler says so).

Every moving part follows the mass's face alone: the spring is a zigzag from the support to the
face, its coils spaced evenly; the dashpot's cylinder rides on the mass while its piston is fixed
to the support; the velocity and force arrows start at the mass's centre and lie beside it (above
it lying down, right of it hung), so the mass never covers them whichever way they point.

**Timing.** An animation is a sequence of keyframes, exact samples of the motion every
:attr:`Playback.step` seconds, which the browser plays at :attr:`Playback.speed` (simulated seconds
per second of wall time) and blends linearly in between, at the display's own frame rate. With at
least :data:`KEYFRAMES_PER_PERIOD` keyframes per period of the fastest motion, the blend is within
A (1 − cos(π/24)) < 0.86 % of the amplitude A of the exact curve.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from sdofweb import elements, energy, validation
from sdofweb.energy import EnergyBalance
from sdofweb.oscillator import Oscillator
from sdofweb.response import Response

__all__ = [
    "ARROW_LENGTH",
    "COILS",
    "CURVE_SAMPLES",
    "KEYFRAMES_PER_PERIOD",
    "MAX_DRAWN_DEFLECTION",
    "MAX_KEYFRAMES",
    "NARROW_RULER_TICKS",
    "REST_LENGTH",
    "RULER_ACROSS",
    "RULER_TICKS",
    "SPRING_LEAD",
    "Animation",
    "Drawing",
    "Playback",
    "animate",
    "arrow_lengths",
    "drawing_for",
    "playback",
    "round_scale",
    "spring_offsets",
]

#: Zigzag coils of the drawn spring.
COILS = 6
#: Support to the mass's near face at x = 0 without gravity, in drawing units.
REST_LENGTH = 4.0
#: The spring's straight lead from the support, in drawing units.
SPRING_LEAD = 0.4
#: The mass's length along and width across, in drawing units.
BLOCK_LENGTH, BLOCK_WIDTH = 1.2, 1.0
#: Across offsets of the spring's and the dashpot's axes from the mass's centre line, in units.
SPRING_ACROSS, DAMPER_ACROSS = 0.25, -0.25
#: The dashpot cylinder's length (it rides on the mass's near face) and half width, in units.
CYLINDER_LENGTH, CYLINDER_HALF_WIDTH = 2.4, 0.11
#: How far the fixed piston plate sits behind the near face's rest position, and its half width.
PLATE_SETBACK, PLATE_HALF_WIDTH = 1.2, 0.08
#: Arrow length at the largest |v| or |P|, and the arrows' across offsets, in drawing units.
ARROW_LENGTH = 1.4
VELOCITY_ACROSS, FORCE_ACROSS = 0.8, 1.2
#: Across offset of the ruler (below the mass lying down, left of it hung), in drawing units.
RULER_ACROSS = -0.9
#: Ruler ticks between x = −scale and x = +scale (the ends and the middle labelled), and on a
#: phone, where 20 would lie about 3 px apart.
RULER_TICKS, NARROW_RULER_TICKS = 20, 10
#: The longest static deflection drawn to scale, in drawing units; a longer one is shortened.
MAX_DRAWN_DEFLECTION = 2.0

#: Fewest keyframes per period of the fastest motion (the linear blend between them is then within
#: 0.86 % of the amplitude).
KEYFRAMES_PER_PERIOD = 24
#: Keyframes per second of wall time wanted (the clock's rate), and the most a browser is asked for.
WANTED_RATE, MAX_RATE = 10.0, 20.0
#: Most keyframes of one animation: keeps the figure's JSON under 150 kB.
MAX_KEYFRAMES = 720
#: Round numbers of a 1-2-5 sequence, and the playback speeds (2.5 gives ¼×).
_ROUND = (1.0, 2.0, 5.0)
_SPEEDS = (1.0, 2.0, 2.5, 5.0)


def _round_down(value: float, mantissas: tuple[float, ...] = _ROUND) -> float:
    """The largest m · 10^e <= value with m in ``mantissas`` (value > 0)."""
    exponent = math.floor(math.log10(value))
    for mantissa in sorted(mantissas, reverse=True):
        candidate = mantissa * 10.0**exponent
        if candidate <= value * (1.0 + 1e-12):
            return candidate
    return max(mantissas) * 10.0 ** (exponent - 1)


def _round_up(value: float) -> float:
    """The smallest m · 10^e >= value with m in 1, 2, 5 (value > 0)."""
    exponent = math.floor(math.log10(value))
    for mantissa in (1.0, 2.0, 5.0, 10.0):
        candidate = mantissa * 10.0**exponent
        if candidate >= value * (1.0 - 1e-12):
            return candidate
    return 10.0 ** (exponent + 1)


def round_scale(largest: float) -> float:
    """The drawing scale in m for a motion whose largest |x| is ``largest`` m.

    Parameters
    ----------
    largest : float
        Largest |x| of the motion in m, >= 0.

    Returns
    -------
    float
        The smallest of 1, 2, 5 × 10^e m that is >= ``largest`` (1 m when the motion is nil).
    """
    largest = validation.non_negative("largest", largest)
    if largest < validation.MIN_POSITIVE:
        return 1.0
    return _round_up(largest)


@dataclass(frozen=True)
class Drawing:
    """Where the parts of the drawn mechanism are, in drawing units of ``scale`` metres.

    Attributes
    ----------
    scale : float
        Metres per drawing unit, in [1e-30, 1e30].
    deflection : float
        Static deflection Δ = mg/k in m, >= 0 (0 without gravity).
    hung : bool
        Hung from a ceiling under gravity (x upward) rather than lying down (x to the right).
    """

    scale: float
    deflection: float = 0.0
    hung: bool = False

    def __post_init__(self) -> None:
        object.__setattr__(self, "scale", validation.positive("scale", self.scale))
        object.__setattr__(
            self, "deflection", validation.non_negative("deflection", self.deflection)
        )

    @property
    def sign(self) -> float:
        """+1 lying down (x away from the wall), −1 hung (x up, towards the ceiling)."""
        return -1.0 if self.hung else 1.0

    @property
    def drawn_deflection(self) -> float:
        """The static deflection as drawn, in units: to scale up to MAX_DRAWN_DEFLECTION."""
        return min(self.deflection / self.scale, MAX_DRAWN_DEFLECTION)

    @property
    def deflection_to_scale(self) -> bool:
        """Whether the static deflection is drawn to scale (else it is shortened)."""
        return self.deflection / self.scale <= MAX_DRAWN_DEFLECTION

    @property
    def equilibrium(self) -> float:
        """Along position of the near face at x = 0 (static equilibrium), in units."""
        return REST_LENGTH + self.drawn_deflection

    @property
    def plate(self) -> float:
        """Along position in units of the fixed piston plate (in the cylinder for |x| <= scale)."""
        return self.equilibrium - PLATE_SETBACK

    def face(self, x: np.ndarray) -> np.ndarray:
        """Along position in units of the mass's near face at displacements x (m) from rest.

        Parameters
        ----------
        x : array_like
            Displacements in m from static equilibrium, any shape.

        Returns
        -------
        numpy.ndarray
            :attr:`equilibrium` + :attr:`sign` · x / :attr:`scale`, in drawing units, the shape
            of ``x``.

        Raises
        ------
        ValueError
            If a displacement is not a finite number.
        """
        x = validation.finite_array("x", x, "displacements in m")
        return self.equilibrium + self.sign * (x / self.scale)

    def spring_spacing(self, x: np.ndarray) -> np.ndarray:
        """Along distance in units between successive zigzag vertices, for displacements x (m).

        The 2·COILS + 1 vertices run evenly from SPRING_LEAD to the near face.

        Parameters
        ----------
        x : array_like
            Displacements in m from static equilibrium, any shape.

        Returns
        -------
        numpy.ndarray
            (:meth:`face` − SPRING_LEAD) / (2·COILS), in drawing units, the shape of ``x``.
        """
        return (self.face(x) - SPRING_LEAD) / (2 * COILS)

    def centre(self, x: np.ndarray) -> np.ndarray:
        """Along position in units of the mass's centre (where the arrows start).

        Parameters
        ----------
        x : array_like
            Displacements in m from static equilibrium, any shape.

        Returns
        -------
        numpy.ndarray
            :meth:`face` + BLOCK_LENGTH / 2, in drawing units, the shape of ``x``.
        """
        return self.face(x) + 0.5 * BLOCK_LENGTH

    def ruler(self, ticks: int = RULER_TICKS) -> tuple[np.ndarray, np.ndarray]:
        """The ruler's ticks: displacements in m from −scale to +scale, and where the face is then.

        Parameters
        ----------
        ticks : int
            Intervals between the end ticks (:data:`RULER_TICKS`, or on a phone
            :data:`NARROW_RULER_TICKS`), at least 1.

        Returns
        -------
        tuple of numpy.ndarray
            ``(x, along)``, each of shape (ticks + 1,): x in m, along in units.

        Raises
        ------
        ValueError
            If ``ticks`` is not an integer >= 1.
        """
        if isinstance(ticks, bool) or not isinstance(ticks, int) or ticks < 1:
            raise ValueError(f"ticks must be an integer >= 1, got {ticks!r}")
        x = np.linspace(-self.scale, self.scale, ticks + 1)
        return x, self.face(x)


def spring_offsets() -> np.ndarray:
    """Across offsets in units of the spring's zigzag vertices from its axis, shape (2·COILS + 1,).

    Returns
    -------
    numpy.ndarray
        The offsets in drawing units: the first and last vertex lie on the axis (0); the others
        alternate above and below it, +0.12 and −0.12, starting above.
    """
    offsets = np.zeros(2 * COILS + 1)
    offsets[1:-1] = np.where(np.arange(1, 2 * COILS) % 2 == 1, 0.12, -0.12)
    return offsets


def arrow_lengths(values: np.ndarray) -> np.ndarray:
    """Signed arrow lengths in units: ``values`` scaled so that the largest |value| is ARROW_LENGTH.

    Parameters
    ----------
    values : array_like
        Velocities (m/s) or forces (N) at the keyframes.

    Returns
    -------
    numpy.ndarray
        Lengths in drawing units, zero everywhere when every value is zero.
    """
    values = validation.finite_array("values", values)
    largest = float(np.max(np.abs(values), initial=0.0))
    if largest == 0.0:
        return np.zeros_like(values)
    return values * (ARROW_LENGTH / largest)


def drawing_for(x: np.ndarray, deflection: float | None = None) -> Drawing:
    """The :class:`Drawing` of a motion x (m): lying down, or hung with static deflection Δ (m).

    Parameters
    ----------
    x : array_like
        The displacements drawn, in m.
    deflection : float, optional
        The static deflection mg/k in m of a hung mass; None (default) draws it lying down.

    Returns
    -------
    Drawing
        Scaled by :func:`round_scale` of max |x|.
    """
    largest = float(
        np.max(np.abs(validation.finite_array("x", x, "displacements in m")), initial=0.0)
    )
    if deflection is None:
        return Drawing(round_scale(largest))
    return Drawing(round_scale(largest), deflection=deflection, hung=True)


@dataclass(frozen=True)
class Playback:
    """When the keyframes of an animation are and how fast the browser plays them.

    Attributes
    ----------
    step : float
        Simulated time between keyframes in s (a 1-2-5 number), > 0.
    speed : float
        Simulated seconds per second of wall time (1 is real time, below 1 slow motion), > 0.
    count : int
        Number of keyframes, from t = 0 every ``step`` s.
    """

    step: float
    speed: float
    count: int

    @property
    def times(self) -> np.ndarray:
        """Keyframe times in s: ``step · i`` for i = 0 … count − 1."""
        return self.step * np.arange(self.count)

    @property
    def end(self) -> float:
        """The last keyframe's time in s."""
        return self.step * (self.count - 1)

    @property
    def interval_ms(self) -> float:
        """Wall time in ms from one keyframe to the next at :attr:`speed`."""
        return 1000.0 * self.step / self.speed


def playback(duration: float, fastest_omega: float) -> Playback:
    """Keyframes over ``duration`` that move smoothly, at real time unless the motion is fast.

    The step is the longest of 1, 2, 5 × 10^e s that gives the fastest motion
    :data:`KEYFRAMES_PER_PERIOD` keyframes per period ("coarsest"). Real time is kept if it needs no
    more than :data:`MAX_RATE` keyframes per second at that step; otherwise the speed drops to the
    largest of 1, 2, 2.5, 5 × 10^e below 1 that does (slow motion). The step is then refined
    towards :data:`WANTED_RATE` keyframes per second, as far as :data:`MAX_KEYFRAMES` keyframes
    still cover the whole duration; a duration that even the coarsest step cannot cover in
    MAX_KEYFRAMES keyframes is cut short.

    Parameters
    ----------
    duration : float
        Span of the motion in s, > 0.
    fastest_omega : float
        The fastest circular frequency of the motion in rad/s (max of ωn and ω), > 0.

    Returns
    -------
    Playback
        The keyframe step, the speed and the keyframe count (2 to MAX_KEYFRAMES).
    """
    duration = validation.positive("duration", duration)
    period = 2.0 * math.pi / validation.positive("fastest_omega", fastest_omega)
    coarsest = _round_down(period / KEYFRAMES_PER_PERIOD)
    speed = min(1.0, _round_down(MAX_RATE * coarsest, _SPEEDS))
    wanted = _round_down(speed / WANTED_RATE)
    covering = _round_up(duration / (MAX_KEYFRAMES - 1))
    step = min(max(wanted, covering), coarsest)
    intervals = math.floor(duration / step * (1.0 + 1e-12))
    count = max(2, min(MAX_KEYFRAMES, intervals + 1))
    return Playback(step=step, speed=speed, count=count)


@dataclass(frozen=True)
class Animation:
    """Everything an animation draws, from the exact solution.

    Attributes
    ----------
    playback : Playback
        Keyframe times and speed.
    keyframes : Response
        The motion at the keyframe times (x in m, v in m/s, a in m/s²).
    balance : EnergyBalance
        Kinetic, potential, dissipated and input energy at the keyframe times, in J.
    force : numpy.ndarray
        The force P(t) = P0 sin(ωt) at the keyframe times, in N.
    curve : Response
        A finer sampling of the same motion over the animated window, for the x(t) plot.
    drawing : Drawing
        Scale and posture of the drawn mechanism.
    held_energy : float
        Potential energy in J of the mass held still at x = 1 m (the energy bars while the mass
        is dragged show this times x²).
    """

    playback: Playback
    keyframes: Response
    balance: EnergyBalance
    force: np.ndarray
    curve: Response
    drawing: Drawing
    held_energy: float


#: Samples of the x(t) curve drawn under the animation.
CURVE_SAMPLES = 1001


def animate(
    osc: Oscillator,
    *,
    x0: float,
    v0: float,
    P0: float = 0.0,
    omega: float = 0.0,
    duration: float,
    g: float | None = None,
) -> Animation:
    """The keyframes, energies, curve and drawing of the motion from x0, v0 under P0 sin(ωt).

    Parameters
    ----------
    osc : Oscillator
        The system.
    x0 : float
        Initial displacement in m (from the static equilibrium when hung).
    v0 : float
        Initial velocity in m/s.
    P0 : float, optional
        Force amplitude in N (default 0: free vibration).
    omega : float, optional
        Forcing circular frequency in rad/s, >= 0 (default 0).
    duration : float
        Span of the motion in s, > 0.
    g : float, optional
        Acceleration of gravity in m/s²: the mass hangs from a ceiling, its equilibrium lowered
        by mg/k. None (default) draws it lying down, without gravity.

    Returns
    -------
    Animation
        From :func:`playback`, :func:`sdofweb.energy.motion` and
        :func:`sdofweb.energy.energy_balance`.
    """
    fastest = max(osc.omega_n, validation.non_negative("omega", omega))
    plan = playback(duration, fastest)
    kwargs = {"x0": x0, "v0": v0, "P0": P0, "omega": omega}
    keyframes = energy.motion(osc, t=plan.times, **kwargs)
    balance = energy.energy_balance(osc, t=plan.times, **kwargs)
    curve = energy.motion(osc, t=np.linspace(0.0, plan.end, CURVE_SAMPLES), **kwargs)
    deflection = None if g is None else elements.static_deflection(osc.m, osc.k, g)
    force = P0 * np.sin(omega * plan.times)
    drawing = drawing_for(curve.x, deflection)
    held = energy.energy_balance(osc, t=np.zeros(1), x0=1.0, v0=0.0).potential[0]
    return Animation(plan, keyframes, balance, force, curve, drawing, float(held))
