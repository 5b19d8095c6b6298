"""Geometry of the drawn mass-spring-damper: parts follow x, the spring stretches, frames count."""

import math

import numpy as np
import pytest
from numpy.testing import assert_allclose

from sdofweb.app import mechanism as mech

X = np.array([-0.3, -0.1, 0.0, 0.2, 0.3])
LAYOUT = mech.layout_for(X)


def test_layout_scales_with_the_largest_displacement():
    assert LAYOUT.amplitude == 0.3
    assert LAYOUT.rest_length == pytest.approx(1.2)
    assert mech.layout_for(np.zeros(3)).amplitude == 1.0


def test_spring_endpoints_follow_x_and_coils_stretch():
    px, py = mech.spring(LAYOUT, X)
    assert px.shape == (5, 2 * mech.COILS + 3) and py.shape == (2 * mech.COILS + 3,)
    assert np.all(px[:, 0] == 0.0)
    assert_allclose(px[:, -1], 1.2 + X, rtol=1e-15)
    assert py[0] == py[-1] == LAYOUT.spring_y
    # Straight leads keep their length 0.12 m; the zigzag's axial extent stretches by exactly Δx.
    assert_allclose(px[:, 1], 0.12)
    assert_allclose(px[:, -1] - px[:, -2], 0.12, rtol=1e-12)
    extent = px[:, -2] - px[:, 1]
    assert_allclose(np.diff(extent), np.diff(X), rtol=1e-12)
    # The drawn wire length grows with x: √(axial² + transverse²) per segment.
    wire = np.hypot(np.diff(px, axis=1), np.diff(py)[None, :]).sum(axis=1)
    assert np.all(np.diff(wire) > 0.0)
    # Zigzag alternates up and down about the axis.
    offsets = py[2:-2] - LAYOUT.spring_y
    assert np.all(offsets[::2] > 0) and np.all(offsets[1::2] < 0)


def test_block_and_piston_move_with_x():
    bx, by = mech.block(LAYOUT, X)
    assert_allclose(bx[:, 0] - LAYOUT.rest_length, X, rtol=1e-15, atol=1e-16)
    assert_allclose(bx[:, 1] - bx[:, 0], LAYOUT.block_width)
    assert by.max() - by.min() == pytest.approx(LAYOUT.block_height)
    px, py = mech.damper_piston(LAYOUT, X)
    assert_allclose(px[:, 0], bx[:, 0])  # the rod starts on the block's face
    cx, _ = mech.damper_cylinder(LAYOUT)
    bottom, open_end = np.nanmin(cx[3:]), np.nanmax(cx[3:])
    assert np.all((px[:, 1] > bottom) & (px[:, 1] < open_end))  # plate stays inside
    assert np.all(bx[:, 0] > open_end)  # the block never hits the cylinder
    assert np.all(py[:2] == LAYOUT.damper_y)


def test_force_arrow_length_and_direction():
    fraction = np.array([-1.0, -0.5, 0.0, 0.5, 1.0])
    ax, ay = mech.force_arrow(LAYOUT, X, fraction)
    bx, _ = mech.block(LAYOUT, X)
    assert_allclose(ax[:, 0], bx[:, 1])  # tail on the right face
    assert_allclose(ax[:, 1] - ax[:, 0], fraction * LAYOUT.arrow_length, atol=1e-15)
    assert np.all(ax[2] == ax[2, 0]) and np.all(ay[2] == 0.0)  # no force: a point
    # The head points the way of the force: its strokes are behind the tip.
    assert np.all(np.sign(ax[:, 1] - ax[:, 2]) == np.sign(fraction))


def test_wall_is_at_zero():
    wx, _ = mech.wall(LAYOUT)
    assert wx[0] == wx[1] == 0.0 and np.nanmax(wx) == 0.0
    assert np.isnan(wx).sum() >= 4


@pytest.mark.parametrize(
    ("duration", "omega", "frames", "window"),
    [
        (29.98, 2.0, 120, 119 * math.pi / 16),  # 23.4 s of the 30 s shown
        (1.0, 1.0, 60, 1.0),
        (100.0, 10.0, 120, 119 * (2 * math.pi / 10.0) / 16),
    ],
)
def test_animation_times(duration, omega, frames, window):
    t = mech.animation_times(duration, omega)
    assert t.size == frames and t[0] == 0.0
    assert t[-1] == pytest.approx(window)
    period = 2 * math.pi / omega
    assert (t[1] - t[0]) <= period / mech.FRAMES_PER_PERIOD * (1 + 1e-12)
