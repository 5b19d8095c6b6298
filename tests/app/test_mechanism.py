"""The drawn mechanism and its timing: parts follow x, arrows stay clear, keyframes suffice."""

import math

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st
from numpy.testing import assert_allclose

import sdofweb as sw
from sdofweb import energy
from sdofweb.app import _mechanism as mech
from sdofweb.app.parameters import PRESETS

X = np.array([-0.37, -0.1, 0.0, 0.2, 0.37])
LYING = mech.drawing_for(X)
HUNG = mech.Drawing(0.5, deflection=0.2, hung=True)


@pytest.mark.parametrize(
    ("largest", "scale"),
    [(0.37, 0.5), (0.5, 0.5), (0.51, 1.0), (3e-3, 5e-3), (1.2, 2.0), (19.0, 20.0), (0.0, 1.0)],
)
def test_scale_is_the_next_round_length(largest, scale):
    assert mech.round_scale(largest) == pytest.approx(scale, rel=1e-12, abs=0)


def test_the_face_moves_with_x_to_scale():
    assert LYING.scale == 0.5 and LYING.sign == 1.0
    assert_allclose(LYING.face(X), mech.REST_LENGTH + X / 0.5, rtol=1e-15)
    # Hung, x is upward: towards the ceiling, i.e. less far along from it.
    assert_allclose(HUNG.face(X), mech.REST_LENGTH + 0.4 - X / 0.5, rtol=1e-15)


def test_static_deflection_to_scale_then_shortened():
    assert (
        HUNG.drawn_deflection == pytest.approx(0.4, rel=1e-15, abs=0) and HUNG.deflection_to_scale
    )
    long = mech.Drawing(0.5, deflection=2.45, hung=True)  # Fig. 4.1.1 hung: Δ = 4.9 units
    assert long.drawn_deflection == mech.MAX_DRAWN_DEFLECTION and not long.deflection_to_scale
    assert mech.drawing_for(X, deflection=2.45) == long


@pytest.mark.parametrize("drawing", [LYING, HUNG])
def test_spring_reaches_the_face_and_the_piston_stays_in_the_riding_cylinder(drawing):
    x = np.linspace(-drawing.scale, drawing.scale, 41)
    face = drawing.face(x)
    assert_allclose(mech.SPRING_LEAD + 2 * mech.COILS * drawing.spring_spacing(x), face)
    cylinder_far_end = face - mech.CYLINDER_LENGTH
    assert np.all(cylinder_far_end + 0.1 < drawing.plate) and np.all(drawing.plate < face - 0.1)
    assert np.all(cylinder_far_end > mech.SPRING_LEAD)  # clear of the support
    offsets = mech.spring_offsets()
    assert offsets[0] == offsets[-1] == 0.0
    assert np.all(offsets[1:-1:2] > 0) and np.all(offsets[2:-1:2] < 0)


def test_arrows_ride_beside_the_mass_never_over_it():
    # The mass spans ±BLOCK_WIDTH/2 across; each arrow's lane, with its 18 px head (≤ 0.25 unit
    # on a phone), lies outside that, whichever way the arrow points.
    for lane in (mech.VELOCITY_ACROSS, mech.FORCE_ACROSS):
        assert lane - 0.25 > 0.5 * mech.BLOCK_WIDTH
    assert mech.FORCE_ACROSS - mech.VELOCITY_ACROSS > 0.3  # and clear of each other
    lengths = mech.arrow_lengths(np.array([-2.0, 0.5, 1.0]))
    assert_allclose(
        lengths, [-mech.ARROW_LENGTH, 0.25 * mech.ARROW_LENGTH, 0.5 * mech.ARROW_LENGTH]
    )
    assert np.all(mech.arrow_lengths(np.zeros(3)) == 0.0)


def test_ruler_spans_the_scale_about_the_equilibrium():
    x, along = LYING.ruler()
    assert x.size == mech.RULER_TICKS + 1 and x[0] == -0.5 and x[-1] == 0.5
    assert along[mech.RULER_TICKS // 2] == pytest.approx(LYING.equilibrium, rel=1e-15, abs=0)


def _covers(plan: mech.Playback, duration: float) -> bool:
    return plan.end > duration - plan.step - 1e-9


@pytest.mark.parametrize("preset", PRESETS, ids=[p.key for p in PRESETS])
def test_every_preset_is_animated_whole_and_smooth(preset):
    config = preset.config
    fastest = max(config.oscillator.omega_n, config.omega if config.forced else 0.0)
    plan = mech.playback(config.duration, fastest)
    assert _covers(plan, config.duration)
    assert plan.step <= 2 * math.pi / fastest / mech.KEYFRAMES_PER_PERIOD
    assert plan.speed / plan.step <= mech.MAX_RATE + 1e-9
    # Linear blending between the keyframes stays within 1 % of the amplitude of the exact curve.
    kwargs = {"x0": config.x0, "v0": config.v0}
    if config.forced:
        kwargs.update(P0=config.P0, omega=config.omega)
    fine = np.linspace(0.0, plan.end, 20 * plan.count)
    exact = energy.motion(config.oscillator, t=fine, **kwargs).x
    keys = energy.motion(config.oscillator, t=plan.times, **kwargs).x
    blended = np.interp(fine, plan.times, keys)
    assert np.max(np.abs(blended - exact)) <= 0.01 * np.max(np.abs(exact))


@pytest.mark.parametrize(
    ("duration", "omega", "step", "speed"),
    [
        (29.98, 2.0, 0.1, 1.0),  # Fig. 4.1.1: real time, 10 keyframes a second
        (1.4, 12.0, 0.02, 0.25),  # Fig. 5.2: ωn = 12 rad/s in ¼× slow motion
        (60.0, 1.0, 0.1, 1.0),  # the resonance build-up, all 60 s
        (140.0, 1.0, 0.2, 1.0),  # the beats, all 140 s with a coarser step
        (1.0, 3000.0, 5e-5, 1e-3),  # k = 1e5 N/m, m = 0.01 kg: 1/1000× slow motion
    ],
)
def test_playback_by_hand(duration, omega, step, speed):
    plan = mech.playback(duration, omega)
    assert plan.step == pytest.approx(step, rel=1e-12, abs=0)
    assert plan.speed == pytest.approx(speed, rel=1e-12, abs=0)
    assert plan.interval_ms == pytest.approx(1000 * step / speed, rel=1e-12, abs=0)
    assert_allclose(plan.times, step * np.arange(plan.count), rtol=1e-15)


def test_too_long_a_duration_is_cut_at_the_keyframe_budget():
    plan = mech.playback(10_000.0, 2.0)
    assert plan.count == mech.MAX_KEYFRAMES and not _covers(plan, 10_000.0)


@given(st.floats(1e-3, 1e4), st.floats(1e-3, 1e4))
def test_playback_invariants(duration, omega):
    plan = mech.playback(duration, omega)
    assert 2 <= plan.count <= mech.MAX_KEYFRAMES
    assert plan.end <= duration * (1 + 1e-9) or plan.count == 2
    assert plan.step <= 2 * math.pi / omega / mech.KEYFRAMES_PER_PERIOD * (1 + 1e-12)
    assert 0.0 < plan.speed <= 1.0 and plan.speed / plan.step <= mech.MAX_RATE * (1 + 1e-9)


def test_animate_bundles_the_exact_solution():
    osc = sw.Oscillator(m=2.0, c=1.0, k=8.0)
    animation = mech.animate(osc, x0=0.3, v0=0.5, duration=29.98, g=9.81)
    t = animation.playback.times
    # Fig. 4.1.1 by hand: x = X e^{−σt} cos(ωd t − φ), σ = 0.25 1/s, ωd = √(4 − 1/16) rad/s.
    sigma, wd = 0.25, math.sqrt(4 - 0.0625)
    X, phi = math.hypot(0.3, (0.5 + sigma * 0.3) / wd), math.atan2((0.5 + sigma * 0.3) / wd, 0.3)
    assert_allclose(
        animation.keyframes.x, X * np.exp(-sigma * t) * np.cos(wd * t - phi), atol=1e-12
    )
    assert animation.drawing.hung and animation.drawing.deflection == pytest.approx(
        2.0 * 9.81 / 8.0, rel=1e-15, abs=0
    )
    assert animation.curve.t[-1] == animation.playback.end
    assert np.all(animation.force == 0.0)
    assert not mech.animate(osc, x0=0.3, v0=0.5, duration=10.0).drawing.hung
