"""The chart sliders' frames: each step is the core's curve at that ζ or β, checked by hand."""

from __future__ import annotations

import json

import numpy as np
import pytest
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
    osc = sw.Oscillator(m=2.0, c=1.0, k=8.0)  # ζ = 0.125: the slider starts at 0.1
    spec = spec_of(charts.frequency_response_figure(osc, 1.5, swept=True))
    gain_trace, _ = spec["data"][-2:]
    assert gain_trace["name"].startswith("chart slider") and gain_trace["yaxis"] == "y"
    beta = decode(gain_trace["x"]).astype(float)
    slider = spec["layout"]["sliders"][0]
    assert [s["label"] for s in slider["steps"]] == [f"{z:g}" for z in charts.FRF_SWEEP_ZETAS]
    assert slider["active"] == charts.FRF_SWEEP_ZETAS.index(0.1)
    assert slider["currentvalue"]["suffix"] == "; sidebar ζ = 0.125 (in the link)"
    for i, zeta in enumerate(charts.FRF_SWEEP_ZETAS):
        frame = spec["frames"][i]
        assert frame["name"] == f"zeta {i}"
        assert frame["traces"] == [len(spec["data"]) - 2, len(spec["data"]) - 1]
        gain, lag = (decode(d["y"]).astype(float) for d in frame["data"])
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
    spec = spec_of(ct.regimes_figure(curves, swept=swept, zeta_now=1.0))
    slider = spec["layout"]["sliders"][0]
    assert slider["active"] == ct.REGIME_SWEEP_ZETAS.index(1.0)
    tt, _ = trace_xy(spec["data"][-1])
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
    tt, _ = trace_xy(spec["data"][-1])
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
