"""Teaching figures: built and valid, axes titled with units, traces carrying the core's numbers."""

import math

import numpy as np
import plotly.graph_objects as go
import pytest
from numpy.testing import assert_allclose

import sdofweb as sw
from sdofweb import energy as en
from sdofweb import phenomena as ph
from sdofweb import transmissibility as tr
from sdofweb.app.charts import teaching as ct
from sdofweb.app.parameters import PRESETS_BY_KEY

OSC = sw.Oscillator(m=2.0, c=1.0, k=8.0)
T = np.linspace(0.0, 29.98, 1500)


def _check(fig: go.Figure) -> dict:
    """Rebuild with validation on; every titled axis names a unit; fonts readable; size bounded."""
    spec = go.Figure(fig.to_dict()).to_dict()
    layout = spec["layout"]
    assert layout["font"]["size"] >= 16
    for name, axis in layout.items():
        if name.startswith(("xaxis", "yaxis")) and axis.get("title", {}).get("text"):
            text = axis["title"]["text"]
            assert "(" in text and text.endswith(")"), f"{name} title {text!r} has no unit"
    for trace in spec["data"]:
        if trace.get("hovertemplate") and trace.get("x") is not None:
            assert any(unit in trace["hovertemplate"] for unit in (" s", " m", "1/s", "β", " J"))
    assert len(fig.to_json()) < 400_000
    return spec


def test_regimes_figure():
    curves = ph.damping_regimes(2.0, 288.0, x0=0.1, v0=0.0, t=np.linspace(0, 1.4, 281))
    fig = ct.regimes_figure(curves)
    _check(fig)
    assert [trace.name for trace in fig.data] == [c.label for c in curves]
    assert "ζ = 0.2" in fig.data[0].name and "ζ = 1 " in fig.data[1].name
    assert_allclose(
        fig.data[1].y,
        0.1 * (1 + 12 * curves[1].response.t) * np.exp(-12 * curves[1].response.t),
        rtol=1e-12,
    )


def test_root_locus_figure_marks_current_roots():
    osc = sw.Oscillator(m=2.0, c=10.0, k=288.0)
    fig = ct.root_locus_figure(ph.root_locus(osc), osc)
    spec = _check(fig)
    circle, _, double, current = fig.data
    assert_allclose(np.hypot(circle.x, circle.y), 12.0, rtol=1e-14)
    # The half circle where damped roots lie, from +iωn through −ωn to −iωn: none of it in the
    # right half-plane, which the axis shows up to 0.4 ωn.
    assert np.all(circle.x <= 1e-12 * 12.0)
    assert_allclose([circle.y[0], circle.y[-1]], [12.0, -12.0], rtol=1e-14)
    assert circle.x.min() == -12.0 and spec["layout"]["xaxis"]["range"][1] == 0.4 * 12.0
    assert (double.x[0], double.y[0]) == (-12.0, 0.0)
    sigma, wd = 2.5, math.sqrt(144 - 6.25)  # hand: σ = c/2m, ωd = √(ωn² − σ²)
    assert_allclose(current.x, [-sigma, -sigma], rtol=1e-15)
    assert_allclose(current.y, [wd, -wd], rtol=1e-15)
    assert spec["layout"]["yaxis"]["scaleanchor"] == "x"
    assert "c = 10 N·s/m" in current.name


def test_decrement_figure_peaks():
    reading = ph.log_decrement_reading(OSC, t=T, x0=0.3, v0=0.5)
    fig = ct.decrement_figure(sw.free_response(OSC, x0=0.3, v0=0.5, t=T), reading)
    _check(fig)
    peaks = fig.data[1]
    assert_allclose(peaks.customdata[:-1], 2 * math.pi * 0.125 / math.sqrt(1 - 0.125**2), rtol=1e-9)
    assert math.isnan(peaks.customdata[-1])


def test_forced_figure_parts_force_and_events():
    r = sw.forced_response(OSC, P0=10.0, omega=3.0, t=T, x0=0.3, v0=0.5)
    fig = ct.forced_figure(
        r, P0=10.0, omega=3.0, envelope=(np.abs(r.x), "an envelope"), events=[(5.0, "e")]
    )
    spec = _check(fig)
    total, steady, transient, force, upper, lower = fig.data
    assert_allclose(steady.y + transient.y, total.y, atol=1e-14)
    force_t = force.x0 + force.dx * np.arange(force.y.size)  # its own 20-a-period grid
    assert force_t[-1] == pytest.approx(T[-1], rel=1e-12, abs=0) and force.y.size <= T.size
    assert_allclose(force.y, 10.0 * np.sin(3.0 * force_t), atol=1e-12)
    assert force.yaxis == "y2" and spec["layout"]["yaxis2"]["overlaying"] == "y"
    assert_allclose(lower.y, -upper.y)
    assert spec["layout"]["shapes"][0]["x0"] == 5.0


def test_the_beats_time_axis_ends_where_the_record_does():
    """Autorange widened the axis to fit the last "amplitude max" label: 155 s and more for the
    beats preset's 140 s record. The axis is the record's span, and each label stands on the
    side of its line that keeps it inside the plot."""
    config = PRESETS_BY_KEY["beats"].config
    osc, t = config.oscillator, config.times()
    response = en.motion(osc, t=t, x0=0.0, v0=0.0, P0=config.P0, omega=config.omega)
    period = ph.beat_period(osc, config.omega)
    events = [(0.5 * period, "amplitude max"), (1.5 * period, "amplitude max")]
    assert t[0] == 0.0 and t[-1] == pytest.approx(140.0, rel=1e-12, abs=0.0)
    assert 1.5 * period == pytest.approx(30 * math.pi, rel=1e-12, abs=0.0)  # 2π/|ωn − ω| = 20π
    fig = ct.forced_figure(response, P0=config.P0, omega=config.omega, events=events)
    layout = _check(fig)["layout"]
    assert layout["xaxis"]["range"] == [0.0, t[-1]]
    assert [note["xanchor"] for note in layout["annotations"]] == ["left", "right"]


def test_phase_lag_figure_shows_the_lag():
    X, psi = en.steady_amplitude_phase(OSC, P0=10.0, omega=3.0)
    fig = ct.phase_lag_figure(amplitude=X, lag=psi, omega=3.0, P0=10.0)
    _check(fig)
    lag = fig.data[2]
    assert lag.x[1] - lag.x[0] == pytest.approx((math.pi - math.atan(0.3)) / 3.0, rel=1e-14, abs=0)
    # The displacement curve peaks at the right end of the lag segment.
    x_curve = fig.data[1]
    assert np.sin(3.0 * lag.x[1] - psi) == pytest.approx(1.0)
    assert_allclose(x_curve.customdata, X * np.asarray(x_curve.y), rtol=1e-14)


def test_transmissibility_figure():
    fig = ct.transmissibility_figure(tr.FAMILY_ZETAS, zeta_now=0.125, beta_now=0.75)
    spec = _check(fig)
    n = len(tr.FAMILY_ZETAS)
    assert len(fig.data) == 2 * n + 2
    beta = np.asarray(fig.data[0].x)
    root_two = np.argmin(np.abs(beta - math.sqrt(2.0)))
    assert_allclose([fig.data[i].y[root_two] for i in range(n)], 1.0, rtol=1e-14)
    assert fig.data[n].yaxis == "y2" and fig.data[n].y[0] == pytest.approx(0.05**2, rel=0.01, abs=0)
    assert spec["layout"]["yaxis"]["type"] == "log"


def test_base_excitation_figure_draws_y_x_and_z():
    moved = tr.base_excitation_response(OSC, Y=0.02, omega=1.5, t=T)
    fig = ct.base_excitation_figure(moved, Y=0.02, omega=1.5, steady_amplitude=0.03)
    _check(fig)
    base, absolute, relative, upper, lower = fig.data
    assert base.name == "base motion y = 0.02 sin(1.5 t) m"
    assert_allclose(base.y, 0.02 * np.sin(1.5 * T), rtol=0, atol=1e-16)
    assert_allclose(absolute.y, moved.x, rtol=0, atol=0)
    assert_allclose(relative.y, moved.x - 0.02 * np.sin(1.5 * T), rtol=0, atol=1e-16)
    assert list(upper.y) == [0.03, 0.03] and list(lower.y) == [-0.03, -0.03]
    assert upper.showlegend and not lower.showlegend
    bare = ct.base_excitation_figure(moved, Y=0.02, omega=1.5)  # no steady state: no lines
    assert len(bare.data) == 3


def test_energy_figure():
    balance = en.energy_balance(OSC, t=T, x0=0.3, v0=0.5, P0=1.0, omega=1.5)
    fig = ct.energy_figure(balance)
    _check(fig)
    *_, mechanical, _, _, initial, residual = fig.data
    assert_allclose(mechanical.y, balance.kinetic + balance.potential)
    assert_allclose(initial.y, 0.5 * 2 * 0.25 + 0.5 * 8 * 0.09)  # hand: E0 = 0.61 J
    assert np.abs(residual.y).max() < 1e-12 * balance.scale
    assert residual.yaxis == "y2"


def test_phase_portrait_with_ellipse():
    r = sw.forced_response(OSC, P0=1.0, omega=1.5, t=T, x0=0.3, v0=0.5)
    fig = ct.phase_portrait_figure(r, ellipse=en.steady_ellipse(OSC, P0=1.0, omega=1.5))
    _check(fig)
    trajectory, start, ellipse = fig.data
    assert_allclose(trajectory.customdata, T)
    assert_allclose([start.x[0], start.y[0]], [0.3, 0.5], rtol=1e-15)
    X = 1.0 / math.hypot(8 - 2 * 1.5**2, 1.5)
    assert_allclose((ellipse.x / X) ** 2 + (ellipse.y / (1.5 * X)) ** 2, 1.0, rtol=1e-12)
