"""Geometry of a drawn mass-spring-damper that moves with x(t), for an animation.

The drawing is horizontal and in metres, true to scale in the direction of motion: the mass block's
left face sits at ``rest_length + x``. The other dimensions are set by the largest displacement A of
the animated motion, so that the motion fills a fixed share of the picture: rest length 4A, block
1.2A wide and A high. The spring is a zigzag whose coils stretch with x; the dashpot's cylinder is
fixed to the wall and its piston moves with the mass; the force arrow on the block's right face has
a length proportional to P(t).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from sdofweb import _checks

#: Zigzag coils of the drawn spring.
COILS = 6
#: Largest number of animation frames: keeps the figure's JSON small.
MAX_FRAMES = 120
#: Frames per period of the fastest motion; the animated window is shortened to keep this many.
FRAMES_PER_PERIOD = 16
#: Fewest frames of an animation, for a smooth picture of slow motions.
MIN_FRAMES = 60


@dataclass(frozen=True)
class Layout:
    """Dimensions of the drawing in m, scaled by the largest displacement ``amplitude``.

    Attributes
    ----------
    amplitude : float
        Largest |x| of the animated motion in m, in [1e-30, 1e30].
    """

    amplitude: float

    def __post_init__(self) -> None:
        object.__setattr__(self, "amplitude", _checks.positive("amplitude", self.amplitude))

    @property
    def rest_length(self) -> float:
        """Wall to block distance at x = 0, in m (4A)."""
        return 4.0 * self.amplitude

    @property
    def block_width(self) -> float:
        """Block width in m (1.2A)."""
        return 1.2 * self.amplitude

    @property
    def block_height(self) -> float:
        """Block height in m (A)."""
        return self.amplitude

    @property
    def spring_y(self) -> float:
        """Height of the spring's axis in m (a quarter block above the centre line)."""
        return 0.25 * self.block_height

    @property
    def damper_y(self) -> float:
        """Height of the dashpot's axis in m (a quarter block below the centre line)."""
        return -0.25 * self.block_height

    @property
    def arrow_length(self) -> float:
        """Length in m of the force arrow at the largest force."""
        return 1.2 * self.amplitude


def layout_for(x: np.ndarray) -> Layout:
    """The :class:`Layout` for a motion x (m): scaled by max |x|, or 1 m when x is all zero."""
    largest = float(np.max(np.abs(_checks.finite_array("x", x, "displacements in m")), initial=0.0))
    return Layout(largest if largest > 0.0 else 1.0)


def spring(layout: Layout, x: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Zigzag spring from the wall (0) to the block's left face (rest_length + x).

    Parameters
    ----------
    layout : Layout
        Dimensions.
    x : array_like
        Displacements in m, shape (n,).

    Returns
    -------
    tuple of numpy.ndarray
        ``(px, py)``: px of shape (n, 2·COILS + 3) in m, the same vertices for each x with the
        coils stretched uniformly between two straight leads of fixed length; py of shape
        (2·COILS + 3,) in m, the same for every frame.
    """
    x = np.atleast_1d(_checks.finite_array("x", x, "displacements in m"))
    lead = 0.1 * layout.rest_length
    end = layout.rest_length + x
    fractions = np.linspace(0.0, 1.0, 2 * COILS + 1)
    coils = lead + fractions[None, :] * (end - 2.0 * lead)[:, None]
    px = np.concatenate((np.zeros((x.size, 1)), coils, end[:, None]), axis=1)
    offsets = np.zeros(2 * COILS + 1)
    offsets[1:-1] = np.where(np.arange(1, 2 * COILS) % 2 == 1, 1.0, -1.0)
    width = 0.12 * layout.block_height
    py = layout.spring_y + np.concatenate(([0.0], width * offsets, [0.0]))
    return px, py


def damper_cylinder(layout: Layout) -> tuple[np.ndarray, np.ndarray]:
    """The dashpot's fixed part: a rod from the wall and an open cylinder, in m.

    Returns
    -------
    tuple of numpy.ndarray
        ``(px, py)`` of shape (7,) in m: one polyline whose two strokes a NaN separates.
    """
    length, y, half = layout.rest_length, layout.damper_y, 0.1 * layout.block_height
    open_end, bottom = 0.72 * length, 0.12 * length
    px = np.array([0.0, bottom, np.nan, open_end, bottom, bottom, open_end])
    py = np.array([y, y, np.nan, y + half, y + half, y - half, y - half])
    return px, py


def damper_piston(layout: Layout, x: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """The dashpot's moving part: a rod from the block's face to a piston plate inside the cylinder.

    Returns
    -------
    tuple of numpy.ndarray
        px of shape (n, 4) in m (block face, plate, plate top, plate bottom) and py of shape (4,).
        The plate sits at 0.45 rest_length + x, inside the cylinder for |x| <= A.
    """
    x = np.atleast_1d(_checks.finite_array("x", x, "displacements in m"))
    face = layout.rest_length + x
    plate = 0.45 * layout.rest_length + x
    px = np.stack((face, plate, plate, plate), axis=1)
    y, half = layout.damper_y, 0.08 * layout.block_height
    return px, np.array([y, y, y + half, y - half])


def block(layout: Layout, x: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """The mass block as a closed rectangle with its left face at rest_length + x.

    Returns
    -------
    tuple of numpy.ndarray
        px of shape (n, 5) in m and py of shape (5,) in m.
    """
    x = np.atleast_1d(_checks.finite_array("x", x, "displacements in m"))
    left = layout.rest_length + x
    right = left + layout.block_width
    px = np.stack((left, right, right, left, left), axis=1)
    half = 0.5 * layout.block_height
    return px, np.array([-half, -half, half, half, -half])


def force_arrow(
    layout: Layout, x: np.ndarray, force_fraction: np.ndarray
) -> tuple[np.ndarray, np.ndarray]:
    """Arrow on the block's right face for the force P(t), drawn as tail, tip and two head strokes.

    Parameters
    ----------
    layout : Layout
        Dimensions.
    x : array_like
        Displacements in m, shape (n,).
    force_fraction : array_like
        P(t)/max |P| (dimensionless, in [−1, 1]), shape (n,); positive pushes in +x.

    Returns
    -------
    tuple of numpy.ndarray
        px and py of shape (n, 5) in m: tail, tip, upper head, tip, lower head. The arrow's
        signed length is ``force_fraction × arrow_length``; it shrinks to a point when P = 0.
    """
    x = np.atleast_1d(_checks.finite_array("x", x, "displacements in m"))
    fraction = _checks.finite_array("force_fraction", force_fraction)
    length = np.atleast_1d(fraction) * layout.arrow_length
    tail = layout.rest_length + x + layout.block_width
    tip = tail + length
    back, spread = tip - 0.3 * length, 0.18 * np.abs(length)
    px = np.stack((tail, tip, back, tip, back), axis=1)
    zero = np.zeros_like(x)
    py = np.stack((zero, zero, spread, zero, -spread), axis=1)
    return px, py


def wall(layout: Layout) -> tuple[np.ndarray, np.ndarray]:
    """The fixed wall at 0 with hatching behind it, as one polyline with gaps (NaN), in m."""
    height = 0.75 * layout.block_height
    step = height / 3.0
    hatch = 0.12 * layout.amplitude
    xs, ys = [0.0, 0.0, np.nan], [-height, height, np.nan]
    for y in np.arange(-height, height, step):
        xs += [0.0, -hatch, np.nan]
        ys += [y + step, y + step - hatch, np.nan]
    return np.array(xs), np.array(ys)


def animation_times(duration: float, fastest_omega: float) -> np.ndarray:
    """Times in s of the animation frames: evenly spaced from 0.

    Parameters
    ----------
    duration : float
        Span of the computed response in s, > 0.
    fastest_omega : float
        The fastest circular frequency of the motion in rad/s (max of ωn and ω), > 0.

    Returns
    -------
    numpy.ndarray
        Between :data:`MIN_FRAMES` and :data:`MAX_FRAMES` times; the window is shortened from
        ``duration`` when needed to keep :data:`FRAMES_PER_PERIOD` frames per period.
    """
    duration = _checks.positive("duration", duration)
    period = 2.0 * math.pi / _checks.positive("fastest_omega", fastest_omega)
    needed = math.ceil(duration / period * FRAMES_PER_PERIOD) + 1
    frames = min(max(needed, MIN_FRAMES), MAX_FRAMES)
    window = min(duration, (MAX_FRAMES - 1) * period / FRAMES_PER_PERIOD)
    return np.linspace(0.0, window, frames)
