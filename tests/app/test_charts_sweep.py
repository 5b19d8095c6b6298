"""The chart sliders' frames: each step is the core's curve at that ζ or β, checked by hand."""

from __future__ import annotations

import json

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st
from numpy.testing import assert_allclose
from plotly_spec import decode, trace_xy

import sdofweb as sw
from sdofweb import energy, phenomena
from sdofweb.app import charts
from sdofweb.app.charts import sweep
from sdofweb.app.charts import teaching as ct


def spec_of(figure) -> dict:
    return json.loads(figure.to_json())


def frame_y(spec: dict, index: int) -> np.ndarray:
    (data,) = spec["frames"][index]["data"]
    return decode(data["y"])


def test_frequency_sweep_frames_are_the_textbook_amplification_and_lag():
    osc = sw.Oscillator(m=2.0, c=1.0, k=8.0)  # ζ = 1/(2√16) = 0.125: between the steps 0.1, 0.15
    spec = spec_of(charts.frequency_response_figure(osc, 1.5, swept=True))
    gain_trace, lag_trace = spec["data"][-2:]
    assert gain_trace["name"].startswith("chart slider") and gain_trace["yaxis"] == "y"
    beta = decode(gain_trace["x"]).astype(float)
    slider = spec["layout"]["sliders"][0]
    zetas = (0.0, 0.02, 0.05, 0.1, 0.125, 0.15, 0.2, 0.3, 0.4, 0.5, 0.6, 0.707, 0.8, 1.0, 1.5, 2.0)
    assert [s["label"] for s in slider["steps"]] == [f"{z:g}" for z in zetas]
    assert slider["active"] == 4  # opens on the sidebar's ζ
    assert slider["currentvalue"]["suffix"] == "; sidebar ζ = 0.125 (in the link)"
    # Opened on the system's own ζ, the dotted curves are empty: only the system's are drawn.
    for trace in (gain_trace, lag_trace):
        assert np.isnan(decode(trace["y"])).all()
    for i, zeta in enumerate(zetas):
        frame = spec["frames"][i]
        assert frame["name"] == f"zeta {i}"
        assert frame["traces"] == [len(spec["data"]) - 2, len(spec["data"]) - 1]
        gain, lag = (decode(d["y"]).astype(float) for d in frame["data"])
        if i == 4:
            assert np.isnan(gain).all() and np.isnan(lag).all()
            continue
        with np.errstate(divide="ignore"):  # ζ = 0 at β = 1: unbounded
            by_hand = 1.0 / np.hypot(1.0 - beta**2, 2.0 * zeta * beta)  # 1/√((1−β²)² + (2ζβ)²)
        finite = np.isfinite(by_hand)
        assert_allclose(gain[finite], by_hand[finite], rtol=2e-6)
        by_hand = np.degrees(np.arctan2(2 * zeta * beta, 1 - beta**2))  # undefined at ζ = 0, β = 1
        assert_allclose(lag[finite], by_hand[finite], atol=1e-4)
    # ζ = 0.02's peak k|H| ≈ 1/(2ζ) = 25 is resolved by the dense band about β = 1.
    assert np.nanmax(decode(spec["frames"][1]["data"][0]["y"])) > 0.97 * 25.0


def test_regimes_sweep_frames_by_hand():
    t = np.linspace(0.0, 1.4, 501)  # Fig. 5.2: m = 2 kg, k = 288 N/m, ωn = 12 rad/s
    curves = phenomena.damping_regimes(2.0, 288.0, x0=0.1, v0=0.0, t=t)
    swept = phenomena.damping_regimes(
        2.0, 288.0, x0=0.1, v0=0.0, t=sweep.sweep_times(t), zetas=ct.REGIME_SWEEP_ZETAS
    )
    spec = spec_of(ct.regimes_figure(curves, swept=swept, zeta_now=0.3))
    slider = spec["layout"]["sliders"][0]
    assert slider["active"] == ct.REGIME_SWEEP_ZETAS.index(0.3)  # opens on the sidebar's ζ
    tt, opened = trace_xy(spec["data"][-1])
    assert np.isnan(opened).all() and np.isnan(frame_y(spec, slider["active"])).all()
    critical = frame_y(spec, ct.REGIME_SWEEP_ZETAS.index(1.0))
    assert_allclose(
        critical, 0.1 * (1 + 12 * tt) * np.exp(-12 * tt), atol=1e-7
    )  # x0(1 + ωn t)e^−ωn t
    undamped = frame_y(spec, ct.REGIME_SWEEP_ZETAS.index(0.0))
    assert_allclose(undamped, 0.1 * np.cos(12 * tt), atol=1e-7)
    # The displacement axis holds every swept curve.
    assert spec["layout"]["yaxis"]["range"][1] >= 0.1


def test_forced_sweep_frames_by_hand_and_the_axis_follows_resonance():
    osc = sw.Oscillator(m=1.0, c=0.0, k=1.0)  # the beats preset: undamped, ωn = 1 rad/s
    t = np.linspace(0.0, 140.0, 1338)
    response = energy.motion(osc, t=t, x0=0.0, v0=0.0, P0=0.1, omega=0.9)
    t_swept = sweep.sweep_times(t, most=ct.FORCED_SWEEP_SAMPLES)
    swept = [energy.motion(osc, t=t_swept, x0=0.0, v0=0.0, P0=0.1, omega=b) for b in ct.SWEEP_BETAS]
    spec = spec_of(ct.forced_figure(response, P0=0.1, omega=0.9, swept=swept, beta_now=0.9))
    assert spec["layout"]["sliders"][0]["active"] == ct.SWEEP_BETAS.index(0.9)
    tt, opened = trace_xy(spec["data"][-1])
    assert np.isnan(opened).all()  # on the sidebar's β, the system's own curve alone
    assert tt.size == ct.FORCED_SWEEP_SAMPLES
    resonant = ct.SWEEP_BETAS.index(1.0)
    # From rest at ω = ωn: x = (P0/2k)(sin ωn t − ωn t cos ωn t), growing without bound.
    assert_allclose(frame_y(spec, resonant), 0.05 * (np.sin(tt) - tt * np.cos(tt)), atol=1e-5)
    beats = ct.SWEEP_BETAS.index(0.5 + 0.5) - 1  # β = 0.98
    beta = ct.SWEEP_BETAS[beats]
    by_hand = 0.1 / (1 - beta**2) * (np.sin(beta * tt) - beta * np.sin(tt))
    assert_allclose(frame_y(spec, beats), by_hand, atol=1e-5)
    top = spec["frames"][resonant]["layout"]["yaxis"]["range"][1]
    assert top == pytest.approx(
        1.15 * np.max(np.abs(0.05 * (np.sin(tt) - tt * np.cos(tt)))), rel=1e-3, abs=0
    )
    assert spec["frames"][0]["layout"]["yaxis"]["range"][1] < 0.2 * top


def test_sweep_times_keep_short_grids_and_thin_long_ones():
    short = np.linspace(0.0, 1.0, 300)
    assert sweep.sweep_times(short) is not None and np.array_equal(sweep.sweep_times(short), short)
    long = sweep.sweep_times(np.linspace(0.0, 10.0, 5000))
    assert long.size == sweep.SWEEP_SAMPLES and long[0] == 0.0 and long[-1] == 10.0
    assert sweep.nearest([0.0, 0.5, 1.0], 0.7) == 1


def test_the_slider_steps_hold_the_sidebars_value():
    assert sweep.steps_with((0.0, 0.1, 0.15, 2.0), 0.125) == ((0.0, 0.1, 0.125, 0.15, 2.0), 2)
    assert sweep.steps_with((0.2, 0.4), 0.75) == ((0.2, 0.4, 0.75), 2)  # β of the Forced page
    assert sweep.steps_with((0.2, 0.4), 0.1) == ((0.1, 0.2, 0.4), 0)
    # A step that reads the same to the 3 digits of its label stands for the value.
    assert sweep.steps_with((0.5, 0.707, 0.8), 0.7071068) == ((0.5, 0.707, 0.8), 1)


@given(
    st.lists(st.floats(0.0, 10.0), min_size=1, max_size=20, unique=True).map(sorted),
    st.floats(0.0, 10.0),
)
def test_steps_with_keeps_order_and_lands_on_the_value(values, value):
    steps, active = sweep.steps_with(values, value)
    assert list(steps) == sorted(steps)
    assert f"{steps[active]:.3g}" == f"{value:.3g}"
    assert len(steps) - len(values) in (0, 1) and set(values) <= set(steps)


def test_the_forced_page_opens_its_slider_on_the_sidebars_beta():
    """β = ω/ωₙ = 1.5/2 = 0.75 on the default system, not among the round steps."""
    osc = sw.Oscillator(m=2.0, c=1.0, k=8.0)
    t = np.linspace(0.0, 20.0, 400)
    response = energy.motion(osc, t=t, x0=0.3, v0=0.5, P0=1.2, omega=1.5)
    betas, active = sweep.steps_with(ct.SWEEP_BETAS, 0.75)
    swept = [energy.motion(osc, t=t, x0=0.3, v0=0.5, P0=1.2, omega=2 * b) for b in betas]
    spec = spec_of(
        ct.forced_figure(response, P0=1.2, omega=1.5, swept=swept, betas=betas, beta_now=0.75)
    )
    slider = spec["layout"]["sliders"][0]
    assert slider["active"] == active and slider["steps"][active]["label"] == "0.75"
    assert np.isnan(trace_xy(spec["data"][-1])[1]).all()
    with pytest.raises(ValueError, match="betas has 18 entries for 19 swept curves"):
        ct.forced_figure(response, P0=1.2, omega=1.5, swept=swept, beta_now=0.75)
