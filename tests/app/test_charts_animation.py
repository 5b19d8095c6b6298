"""The animated mechanism's figure: frames carry the exact motion, arrows and energies, tersely."""

from __future__ import annotations

import json
import math

import numpy as np
import plotly.graph_objects as go
import pytest
from numpy.testing import assert_allclose
from plotly_spec import decode

import sdofweb as sw
from sdofweb.app import _mechanism as mech
from sdofweb.app.charts import animation as ca
from sdofweb.app.parameters import PRESETS

FIG_411 = sw.Oscillator(m=2.0, c=1.0, k=8.0)
SIGMA, WD = 0.25, math.sqrt(4 - 0.0625)  # Fig. 4.1.1: σ = c/2m, ωd = √(k/m − σ²)
AMPLITUDE = math.hypot(0.3, (0.5 + SIGMA * 0.3) / WD)
PHASE = math.atan2((0.5 + SIGMA * 0.3) / WD, 0.3)


def fig_411_x(t):
    """Fig. 4.1.1's free response written out by hand: x = X e^{−σt} cos(ωd t − φ), in m."""
    return AMPLITUDE * np.exp(-SIGMA * t) * np.cos(WD * t - PHASE)


def fig_411_v(t):
    """Its derivative, by hand, in m/s."""
    return (
        -AMPLITUDE
        * np.exp(-SIGMA * t)
        * (SIGMA * np.cos(WD * t - PHASE) + WD * np.sin(WD * t - PHASE))
    )


def spec_of(figure: go.Figure) -> dict:
    return json.loads(figure.to_json())


def validated(spec: dict) -> dict:
    """Rebuild with Plotly's validation on; frames get each trace's type (they leave it out)."""
    types = [trace["type"] for trace in spec["data"]]
    frames = [
        {"name": f"frame {i}", "data": [{"type": types[j], **d} for j, d in enumerate(f["data"])]}
        for i, f in enumerate(spec["frames"])
    ]
    return go.Figure({**spec, "frames": frames}).to_dict()


def traces_by_name(spec: dict) -> dict[str, int]:
    return {trace["name"]: i for i, trace in enumerate(spec["data"])}


@pytest.fixture(scope="module")
def free():
    animation = mech.animate(FIG_411, x0=0.3, v0=0.5, duration=29.98)
    return animation, spec_of(ca.animation_figure(animation))


def test_figure_is_valid_and_moving_traces_come_first(free):
    animation, spec = free
    validated(spec)
    names = [trace["name"] for trace in spec["data"]]
    assert names[:6] == ["spring", "mass", "velocity arrow", "energy", "clock", "playhead"]
    assert len(spec["frames"]) == animation.playback.count == 300
    assert all(len(frame["data"]) == 6 for frame in spec["frames"])


def test_frames_draw_the_exact_motion(free):
    animation, spec = free
    drawing = animation.drawing
    for i in (0, 37, 150, 299):
        t = 0.1 * i
        spring, mass, arrow, _energies, clock, playhead = spec["frames"][i]["data"]
        x = (mass["base"] - drawing.equilibrium) * drawing.scale  # the mass's face, back in m
        assert x == pytest.approx(fig_411_x(t), rel=0, abs=1e-4 * drawing.scale)
        # The spring ends on the face; the velocity arrow starts at the mass's centre.
        assert mech.SPRING_LEAD + 2 * mech.COILS * spring["dx"] == pytest.approx(
            mass["base"], rel=0, abs=1e-3
        )
        assert arrow["x"][0] == pytest.approx(mass["base"] + 0.5 * mech.BLOCK_LENGTH, abs=2e-4)
        largest_v = np.max(np.abs(fig_411_v(animation.playback.times)))
        v = (arrow["x"][1] - arrow["x"][0]) / mech.ARROW_LENGTH * largest_v
        assert v == pytest.approx(fig_411_v(t), rel=0, abs=2e-4 * largest_v)
        assert clock["text"] == f"t = {t:.1f} s" and playhead["x"] == [round(t, 1)] * 2


def test_energy_bars_are_the_energies_of_the_exact_motion(free):
    animation, spec = free
    scale = animation.balance.scale
    E0 = 0.5 * 2.0 * 0.5**2 + 0.5 * 8.0 * 0.3**2  # ½ m v0² + ½ k x0² = 0.61 J
    assert scale == pytest.approx(E0, rel=1e-12, abs=0)
    for i in (0, 60, 299):
        t = 0.1 * i
        kinetic, potential, dissipated, work = (
            np.array(spec["frames"][i]["data"][3]["y"]) / ca.ENERGY_UNITS * scale
        )
        assert kinetic == pytest.approx(0.5 * 2.0 * fig_411_v(t) ** 2, abs=1e-3 * scale)
        assert potential == pytest.approx(0.5 * 8.0 * fig_411_x(t) ** 2, abs=1e-3 * scale)
        assert kinetic + potential + dissipated - work == pytest.approx(E0, abs=2e-3 * scale)
        assert work == 0.0


def test_force_arrow_when_forced_and_every_arrow_clear_of_the_mass():
    osc = sw.Oscillator.from_zeta(m=1.0, k=1.0, zeta=0.02)
    animation = mech.animate(osc, x0=0.0, v0=0.0, P0=0.1, omega=1.0, duration=60.0)
    spec = spec_of(ca.animation_figure(animation))
    index = traces_by_name(spec)
    assert index["force arrow"] == 3
    mass = spec["data"][index["mass"]]
    top_of_mass = 0.5 * decode(mass["width"])[0] + decode(mass["y"])[0]
    for name in ("velocity arrow", "force arrow"):  # lying down, the arrows' lanes are above it
        assert np.all(decode(spec["data"][index[name]]["y"]) > top_of_mass + 0.25)
    frame = spec["frames"][200]["data"]  # t = 20 s: P = 0.1 sin 20 N
    arrow = frame[3]["x"]
    assert (arrow[1] - arrow[0]) / mech.ARROW_LENGTH == pytest.approx(math.sin(20.0), abs=2e-3)


def test_hung_figure_turns_the_mechanism_and_marks_the_deflection():
    animation = mech.animate(FIG_411, x0=0.3, v0=0.5, duration=29.98, g=9.80665)
    spec = spec_of(ca.animation_figure(animation))
    validated(spec)
    index = traces_by_name(spec)
    assert spec["data"][index["mass"]]["orientation"] == "v"
    deflection = spec["data"][index["static deflection"]]
    assert deflection["line"]["dash"] == "dash"
    assert "Δ" in [a["text"] for a in spec["layout"]["annotations"]]
    assert "Δ = mg/k = 2.45 m (drawn shorter)" in deflection["hovertemplate"]
    # Hung, the frames move the mass up and down: base = −(equilibrium − x/scale), x upward.
    drawing = animation.drawing
    base = spec["frames"][37]["data"][1]["base"]
    x = (drawing.equilibrium + base) * drawing.scale
    assert x == pytest.approx(fig_411_x(3.7), rel=0, abs=1e-4 * drawing.scale)
    assert "dy" in spec["frames"][37]["data"][0]


def test_ruler_ticks_carry_their_displacement_for_a_click(free):
    _, spec = free
    ruler = spec["data"][traces_by_name(spec)[ca.RULER_NAME]]
    assert_allclose(decode(ruler["customdata"]), np.linspace(-0.5, 0.5, mech.RULER_TICKS + 1))
    assert "click" in ruler["hovertemplate"]
    assert all("customdata" not in t for t in spec["data"] if t["name"] != ca.RULER_NAME)


def test_slider_labels_are_round_numbers(free):
    # Issue 18: the old slider read 1.57, 3.14, … (every π/16 s).
    _, spec = free
    labels = [step["label"] for step in spec["layout"]["sliders"][0]["steps"]]
    assert labels[:4] == ["0", "1", "2", "3"] and len(labels) <= ca.MAX_SLIDER_STEPS + 1
    for preset in PRESETS:
        config = preset.config
        plan = mech.playback(config.duration, config.oscillator.omega_n)
        times, indices = ca.slider_times(plan)
        spacing = times[1] - times[0]
        mantissa = spacing / 10 ** math.floor(math.log10(spacing))
        assert any(math.isclose(mantissa, m, rel_tol=1e-9) for m in (1, 2, 4, 5)), spacing
        assert_allclose(times, indices * plan.step, rtol=1e-12)


def test_play_buttons_blend_keyframes_at_the_playback_speed(free):
    _, spec = free
    play, slower, pause, restart = spec["layout"]["updatemenus"][0]["buttons"]
    options = play["args"][1]
    assert options["transition"] == {"duration": 100.0, "easing": "linear"}  # 0.1 s keyframes
    assert options["frame"] == {"duration": 92.0, "redraw": False}
    assert slower["args"][1]["transition"]["duration"] == 400.0
    assert pause["args"][0] == [None] and restart["args"][0] == ["frame 0"]
    assert "1×" in play["label"] and "0.25×" in slower["label"]


@pytest.mark.parametrize("hung", [False, True])
@pytest.mark.parametrize("preset", PRESETS, ids=[p.key for p in PRESETS])
def test_figure_stays_under_150_kB(preset, hung):
    config = preset.config
    P0, omega = (config.P0, config.omega) if config.forced else (0.0, 0.0)
    animation = mech.animate(
        config.oscillator,
        x0=config.x0,
        v0=config.v0,
        P0=P0,
        omega=omega,
        duration=config.duration,
        g=9.80665 if hung else None,
    )
    assert len(ca.animation_figure(animation).to_json()) < 150_000
