"""The apparatus's numbers: values set by pointing land on the step, the drag's affine maps are
the drawing's, the mystery systems and other worlds are what they say."""

import math

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from sdofweb.app import _mechanism as mech
from sdofweb.app import inquiry
from sdofweb.app.charts import animation as charts_animation
from sdofweb.app.parameters import QUANTITIES
from sdofweb.oscillator import Oscillator

X0 = QUANTITIES["x0"]


def test_a_ruler_tick_lands_on_the_slider_step():
    tick = -0.5 + 0.05 * 14  # 0.20000000000000007, as np.linspace gives it
    assert tick != 0.2 and X0.on_step(tick) == 0.2
    assert X0.on_step(0.2134999) == 0.213 and X0.on_step(-0.0855) in (-0.085, -0.086)
    assert X0.on_step(3.0) == 1.0 and X0.on_step(-7.0) == -1.0  # the slider's range


@given(st.floats(-2.0, 2.0))
def test_on_step_is_a_multiple_of_the_step_written_as_a_short_decimal(value):
    stepped = X0.on_step(value)
    assert -1.0 <= stepped <= 1.0
    assert abs(stepped - min(max(value, -1.0), 1.0)) <= 0.0005 + 1e-12
    assert len(repr(stepped).lstrip("-").split(".")[-1]) <= 3  # 0.2, never 0.20000000000000007


def test_on_step_refuses_what_is_not_a_number():
    with pytest.raises(ValueError, match="x0"):
        X0.on_step(float("nan"))


@pytest.mark.parametrize("g", [None, 9.81])
def test_the_drag_maps_are_the_drawn_parts(g):
    animation = mech.animate(Oscillator(m=2, c=1, k=8), x0=0.3, v0=0.5, duration=20.0, g=g)
    figure = charts_animation.animation_figure(animation).to_plotly_json()
    app = figure["layout"]["meta"]["apparatus"]
    frames = figure["frames"]
    keys = animation.keyframes
    along = app["along"]
    for i in (0, 17, 93):
        x = keys.x[i]
        data = frames[i]["data"]
        # The frame's mass base and spring spacing, from the affine maps at that keyframe's x.
        assert app["face"][0] + app["face"][1] * x == pytest.approx(data[1]["base"], abs=2e-4)
        spacing = data[0][f"d{along}"]
        assert app["spacing"][0] + app["spacing"][1] * x == pytest.approx(spacing, abs=2e-4)
        assert app["centre"][0] + app["centre"][1] * x == pytest.approx(data[2][along][0], abs=2e-4)
    # Held at x, the potential energy bar is ½kx² in thousandths of the largest energy.
    scale_J = animation.balance.scale
    assert app["held_energy"] * 0.3**2 == pytest.approx(
        0.5 * 8 * 0.3**2 / scale_J * 1000, rel=1e-12, abs=0
    )
    assert app["x0"] == 0.3 and app["step"] == 0.1 and app["reach"] == 0.5


def test_other_worlds_gravity_moves_the_equilibrium_not_the_period():
    assert inquiry.BODIES["Moon"] == 1.62 and inquiry.BODIES["Jupiter"] == 24.79
    osc = Oscillator(m=2, c=1, k=8)
    for g in inquiry.BODIES.values():
        animation = mech.animate(osc, x0=0.3, v0=0.0, duration=10.0, g=g)
        assert animation.drawing.deflection == pytest.approx(2 * g / 8, rel=1e-12, abs=0)
        unhung = mech.animate(osc, x0=0.3, v0=0.0, duration=10.0)
        np.testing.assert_allclose(animation.keyframes.x, unhung.keyframes.x, rtol=0, atol=0)


@pytest.mark.parametrize("mystery", inquiry.MYSTERIES)
def test_a_mystery_hides_one_value_and_its_answer_gives_the_period(mystery):
    given_text = mystery.given()
    hidden = f"{mystery.hidden} = ? {mystery.hidden_unit}"
    assert (
        hidden in given_text and f"{mystery.hidden_value:g} {mystery.hidden_unit}" not in given_text
    )
    # The period by hand: Tn = 2π √(m/k); light damping keeps Td within 0.25 % of it.
    tn = 2 * math.pi * math.sqrt(mystery.m / mystery.k)
    assert f"Tn = 2π√(m/k) = {tn:.4g} s" in mystery.revealed()
    assert mystery.oscillator.zeta < 0.07
    assert 2 * math.pi / mystery.oscillator.omega_d / tn == pytest.approx(1.0, abs=0.0025)


def test_mystery_numbers_are_checked():
    assert inquiry.mystery(3).m == 0.8
    for bad in (0, 7, True, 2.0):
        with pytest.raises(ValueError, match="number"):
            inquiry.mystery(bad)


def test_the_compared_system_keeps_the_natural_frequency_and_so_the_keyframes():
    osc = Oscillator(m=2, c=1, k=8)
    other = inquiry.compared(osc, 0.5)
    assert other.omega_n == osc.omega_n and other.zeta == pytest.approx(0.5, rel=1e-12, abs=0)
    first = mech.animate(osc, x0=0.3, v0=0.5, duration=20.0).playback
    second = mech.animate(other, x0=0.3, v0=0.5, duration=20.0).playback
    assert first == second
