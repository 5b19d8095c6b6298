"""Plotly figures: the data drawn is the core's, the figures validate, and they stay small."""

from __future__ import annotations

import dataclasses
import math

import numpy as np
import plotly.graph_objects as go
import pytest
from plotly_spec import figure, trace_xy

from sdofweb.app import charts
from sdofweb.app.parameters import PRESETS, QUANTITIES, Config
from sdofweb.frequency import amplification, phase_lag
from sdofweb.oscillator import Oscillator
from sdofweb.response import free_response

MAX_JSON_BYTES = 150_000


def _time_figure(config: Config, comparison_c=()) -> go.Figure:
    osc = config.oscillator
    amplitude = osc.free_amplitude_phase(config.x0, config.v0)
    envelope = (amplitude[0], osc.sigma) if amplitude and osc.c > 0 and not config.forced else None
    comparisons = [
        (f"c = {c}", dataclasses.replace(config, damping_mode="c", damping=c).response())
        for c in comparison_c
    ]
    return charts.time_response_figure(
        config.response(), envelope=envelope, parts=True, comparisons=comparisons
    )


def test_time_figure_draws_the_responses_arrays():
    config = Config(P0=2.0, omega=3.0)
    response = config.response()
    data = figure(charts.time_response_figure(response, parts=True).to_json())["data"]
    for trace, name in zip(data[:3], ("x", "v", "a"), strict=True):
        t, y = trace_xy(trace)
        np.testing.assert_array_equal(y, getattr(response, name))
        np.testing.assert_allclose(t, response.t, rtol=0, atol=1e-12 * response.t[-1])
    steady, transient = (trace_xy(trace)[1] for trace in data[3:5])
    np.testing.assert_allclose(steady + transient, response.x, atol=1e-12)


def test_envelope_bounds_the_free_decay_and_touches_it():
    config = Config()
    osc = config.oscillator
    amplitude, _ = osc.free_amplitude_phase(config.x0, config.v0)
    data = figure(_time_figure(config).to_json())["data"]
    t_env, upper = trace_xy(data[3])
    lower = trace_xy(data[4])[1]
    np.testing.assert_allclose(lower, -upper)
    dense = free_response(osc, x0=config.x0, v0=config.v0, t=t_env)
    assert np.all(np.abs(dense.x) <= upper * (1 + 1e-12))  # |X e^{-σt} cos(...)| <= X e^{-σt}
    # x touches the envelope once per half period πs/ωd: somewhere within 1 % of it there.
    fine = np.linspace(0.0, 5.0, 20001)
    x = free_response(osc, x0=config.x0, v0=config.v0, t=fine).x
    assert np.max(np.abs(x) / (amplitude * np.exp(-osc.sigma * fine))) == pytest.approx(
        1.0, abs=1e-6
    )


@pytest.mark.parametrize("preset", PRESETS, ids=lambda p: p.key)
def test_time_figures_validate_and_stay_under_150_kB(preset):
    fig = _time_figure(preset.config, preset.comparison_c)
    go.Figure(fig.to_dict())  # full Plotly validation: raises on a misspelt property
    assert len(fig.to_json()) < MAX_JSON_BYTES


def test_time_figure_at_the_largest_sample_count_stays_under_150_kB():
    config = Config(
        P0=1.0, omega=QUANTITIES["omega"].maximum, duration=QUANTITIES["duration"].maximum
    )
    fig = _time_figure(config)
    assert len(figure(fig.to_json())["data"][0]["y"]["bdata"]) > 0
    assert len(fig.to_json()) < MAX_JSON_BYTES


def test_axes_carry_units_and_hover_text_carries_units():
    layout = figure(_time_figure(Config(P0=1.0)).to_json())["layout"]
    titles = [layout[axis]["title"]["text"] for axis in ("yaxis", "yaxis2", "yaxis3", "xaxis3")]
    assert titles == ["x (m)", "v (m/s)", "a (m/s²)", "time t (s)"]
    data = figure(_time_figure(Config(P0=1.0)).to_json())["data"]
    for trace, unit in zip(data[:3], (" m<", " m/s<", " m/s²<"), strict=True):
        assert " s<br>" in trace["hovertemplate"] and unit in trace["hovertemplate"]
    assert layout["font"]["size"] >= 16 and layout["paper_bgcolor"] == "rgba(0,0,0,0)"


def _frequency_data(osc: Oscillator, omega: float) -> list[dict]:
    fig = charts.frequency_response_figure(osc, omega)
    go.Figure(fig.to_dict())
    assert len(fig.to_json()) < MAX_JSON_BYTES
    return figure(fig.to_json())["data"]


def test_family_is_the_papers_fig_7_1():
    data = _frequency_data(Oscillator(m=1.0, c=0.2, k=1.0), 1.0)
    family = [trace for trace in data if trace.get("legendgroup") == "family"]
    assert len(family) == 2 * len(charts.FRF_FAMILY_ZETAS)
    beta, gain = trace_xy(family[0])  # ζ = 0.1
    assert beta[0] == pytest.approx(0.1) and beta[-1] == pytest.approx(10.0)
    assert gain.max() == pytest.approx(1.0 / (2 * 0.1 * math.sqrt(0.99)), rel=0.01, abs=0)
    for trace in family[len(charts.FRF_FAMILY_ZETAS) :]:  # every phase curve passes 90° at β = 1
        beta, lag = trace_xy(trace)
        assert np.interp(0.0, np.log(beta), lag) == pytest.approx(90.0, abs=0.5)
        assert lag.min() >= 0.0 and lag.max() <= 180.0


@pytest.mark.parametrize(
    ("osc", "omega"),
    [
        (Oscillator(m=2.0, c=1.0, k=8.0), 1.5),
        (Oscillator(m=1.0, c=0.0, k=1.0), 1.0),  # undamped resonance: unbounded, no inf sent
        (Oscillator.from_zeta(m=1.0, k=1.0, zeta=0.001), 1.0),
        (Oscillator(m=1.0, c=5.0, k=1.0), 0.0),  # ω = 0: no forcing marker
        (Oscillator(m=0.01, c=0.0, k=100_000.0), 10_000.0),
        (Oscillator(m=1000.0, c=0.0, k=0.01), 10_000.0),  # β = 3e6, far off the default range
    ],
)
def test_system_curve_is_the_cores_frequency_response(osc, omega):
    data = _frequency_data(osc, omega)
    gain_trace, lag_trace = (t for t in data if t.get("legendgroup") == "system")
    beta, gain = trace_xy(gain_trace)
    expected = amplification(osc, beta * osc.omega_n)
    finite = np.isfinite(expected)
    np.testing.assert_allclose(gain[finite], expected[finite], rtol=1e-12)
    assert np.all(np.isnan(gain[~finite]))
    np.testing.assert_allclose(
        trace_xy(lag_trace)[1], np.degrees(phase_lag(osc, beta * osc.omega_n)), rtol=1e-12
    )
    forcing = [t for t in data if t.get("legendgroup") == "forcing"]
    if omega > 0:
        assert trace_xy(forcing[0])[0][0] == pytest.approx(omega / osc.omega_n)
        assert beta.min() < omega / osc.omega_n < beta.max()
    else:
        assert forcing == []


def test_sharp_peak_is_drawn_at_full_height_and_named_in_the_legend():
    osc = Oscillator.from_zeta(m=1.0, k=1.0, zeta=0.001)
    fig = charts.frequency_response_figure(osc, 2.0)
    data = figure(fig.to_json())["data"]
    gain = trace_xy(next(t for t in data if t.get("legendgroup") == "system"))[1]
    assert np.nanmax(gain) == pytest.approx(
        1.0 / (2 * 0.001 * math.sqrt(1 - 1e-6)), rel=1e-9, abs=0
    )
    # No text over the plot, where it covered the peak on a phone: the legend names it.
    assert not fig.layout.annotations
    assert any(t["name"].startswith("peak k|H| = 500 at β = 1") for t in data)


@pytest.mark.parametrize(
    ("zeta", "said"), [(0.0, "(unbounded at β = 1)"), (0.8, "(no peak: k|H| ≤ 1)")]
)
def test_a_system_without_a_finite_peak_says_so_in_the_legend(zeta, said):
    fig = charts.frequency_response_figure(Oscillator.from_zeta(m=1.0, k=1.0, zeta=zeta), 2.0)
    names = [t["name"] for t in figure(fig.to_json())["data"]]
    assert f"this system (sidebar), ζ = {zeta:g} {said}" in names
    assert not any(name.startswith("peak") for name in names)
