"""Model-page figures: valid, axes and hovers with units, traces carrying the core's numbers."""

from __future__ import annotations

import itertools
import math
from fractions import Fraction

import numpy as np
import plotly.graph_objects as go
import pytest
from hypothesis import given
from hypothesis import strategies as st
from numpy.testing import assert_allclose

import sdofweb as sw
from sdofweb import excitation as ex
from sdofweb import friction as fr
from sdofweb import hysteretic as hy
from sdofweb.app.charts import _base as base
from sdofweb.app.charts import models as cm

OSC = sw.Oscillator(m=2.0, c=1.0, k=8.0)
UNITS = (" s", " m", " N", "N/m", " Hz", "rad/s", "m²/Hz", "°", "N·s")


def check(fig: go.Figure) -> dict:
    """Rebuild with validation; axis titles and hovers carry units; fonts readable; size bounded."""
    spec = go.Figure(fig.to_dict()).to_dict()
    layout = spec["layout"]
    assert layout["font"]["size"] >= 16
    for name, axis in layout.items():
        if name.startswith(("xaxis", "yaxis")):
            text = axis.get("title", {}).get("text")
            if text:
                assert "(" in text and text.endswith(")"), f"{name} title {text!r} has no unit"
            assert axis["tickfont"]["size"] >= 14, name
    for trace in spec["data"]:
        hover = trace.get("hovertemplate", "")
        assert any(unit in hover for unit in UNITS), f"{trace.get('name')}: {hover!r}"
        assert trace.get("name"), "every trace is named in the legend"
    assert len(fig.to_json()) < 400_000
    return spec


def test_springs_figure_holds_each_spring_and_both_equivalents():
    fig = cm.springs_figure([2000.0, 3000.0, 6000.0], series=1000.0, parallel=11000.0)
    check(fig)
    springs, series, parallel = fig.data
    assert_allclose(springs.y, [2000.0, 3000.0, 6000.0])
    assert (series.y[0], parallel.y[0]) == (1000.0, 11000.0)
    assert springs.marker.color != series.marker.color != parallel.marker.color


def test_friction_figure_marks_exact_stops_rest_and_the_sticking_band():
    t = np.linspace(0.0, 20.0, 1001)
    motion = fr.coulomb_free_response(
        sw.Oscillator(m=2.0, c=0.0, k=8.0), friction=0.2, x0=0.3, v0=0.5, t=t
    )
    fig = cm.friction_figure(motion, dead_band=0.025)
    check(fig)
    x, stops, rest, upper, lower = fig.data
    assert_allclose(x.y, motion.x)
    # Undamped: stops half a period π/ωn = π/2 s apart, the first where tan(2t) = 0.5/(2·0.325).
    assert_allclose(stops.x[0], math.atan(0.5 / 0.65) / 2, rtol=1e-12)
    assert_allclose(np.diff(stops.x), math.pi / 2, rtol=1e-12)
    assert_allclose(rest.y, [motion.final_position])
    assert (upper.y[0], lower.y[0]) == (0.025, -0.025)


def test_decay_figure_is_linear_for_friction_and_geometric_for_viscous():
    decay = fr.coulomb_decay_comparison(m=2.0, k=8.0, friction=0.2, x0=0.4, cycles=3)
    fig = cm.decay_figure(decay, loss_per_cycle=0.1)
    check(fig)
    coulomb, viscous = fig.data
    assert_allclose(coulomb.y, [0.4, 0.3, 0.2, 0.1], rtol=1e-12)  # x0 − 4nF/k by hand
    assert_allclose(viscous.y[1:] / viscous.y[:-1], viscous.y[1] / viscous.y[0], rtol=1e-12)
    assert "4F/k = −0.1 m" in coulomb.name


def test_hysteretic_figure_peaks_at_one_over_eta_and_drops_infinity():
    omega = np.linspace(0.0, 6.0, 601)  # holds ωn = 2 exactly
    structural = hy.hysteretic_receptance(m=2.0, k=8.0, eta=0.5, omega=omega)
    undamped = hy.hysteretic_receptance(m=2.0, k=8.0, eta=0.0, omega=omega)
    fig = cm.hysteretic_frequency_figure(
        omega,
        k=8.0,
        hysteretic=structural,
        viscous=undamped,
        viscous_label="viscous c = 0",
        omega_now=1.5,
        omega_n=2.0,
    )
    spec = check(fig)
    amplification = fig.data[0].y
    assert_allclose(amplification[200], 2.0, rtol=1e-14)  # k|H(ωn)| = 1/η
    assert np.isnan(fig.data[1].y[200])  # infinite at undamped resonance: a gap, not inf
    assert_allclose(fig.data[2].y[0], math.degrees(math.atan(0.5)), rtol=1e-12)  # lag at ω → 0
    assert "Infinity" not in fig.to_json()
    assert len(spec["layout"]["shapes"]) == 4


def test_loops_figure_encloses_the_energy_per_cycle():
    loop = hy.damping_loop(k=8.0, amplitude=0.2, omega=1.5, eta=0.5, samples=2001)
    fig = cm.loops_figure([("hysteretic", loop)])
    check(fig)
    x, force = fig.data[0].x, fig.data[0].y
    shoelace = 0.5 * abs(np.dot(x[:-1], force[1:]) - np.dot(x[1:], force[:-1]))
    assert_allclose(shoelace, math.pi * 0.5 * 8.0 * 0.2**2, rtol=1e-5)  # π η k X² by hand
    assert_allclose(fig.data[1].y, [-1.6, 1.6], rtol=1e-12)  # spring line k x at x = ∓X


def test_excitation_figure_draws_jumps_as_vertical_steps_and_impulses_as_stems():
    t = np.linspace(0.0, 10.0, 101)
    pulse = ex.rectangular_pulse(t, amplitude=2.0, start=1.0, duration=2.0)
    fig = cm.excitation_figure(pulse, ex.excitation_response(OSC, pulse))
    check(fig)
    times, forces = fig.data[0].x, fig.data[0].y
    at_start = np.flatnonzero(np.isclose(times, 1.0))
    assert_allclose(forces[at_start], [0.0, 2.0])  # f(1⁻) then f(1⁺)
    kick = ex.impulse_force(t, area=3.0, time=2.0)
    fig = cm.excitation_figure(kick, ex.excitation_response(OSC, kick))
    check(fig)
    assert (fig.data[-1].x[0], fig.data[-1].y[0]) == (2.0, 3.0)


def _step_125(ticks: list[float]) -> Fraction:
    """The step of evenly spaced decimal ticks, asserted to be 1, 2 or 5 × 10^e (exactly)."""
    exact = [Fraction(repr(tick)) for tick in ticks]
    (step,) = {b - a for a, b in itertools.pairwise(exact)}
    mantissa = step / Fraction(10) ** math.floor(math.log10(step))
    mantissa *= 10 if mantissa < 1 else Fraction(1, 10) if mantissa >= 10 else 1
    assert mantissa in (1, 2, 5), ticks
    return step


def test_the_impulse_charts_axes_tick_at_round_values_on_the_same_heights():
    """The Any excitation page's impulse (1 N·s at 1 s, no force besides): Plotly synced the
    impulse axis's ticks to the force axis's grid, at ±0.575 and ±1.15 N·s."""
    t = np.linspace(0.0, 20.0, 501)
    kick = ex.impulse_force(t, area=1.0, time=1.0)
    layout = check(cm.excitation_figure(kick, ex.excitation_response(OSC, kick)))["layout"]
    force, impulse = layout["yaxis"], layout["yaxis3"]
    assert impulse["tickmode"] == "array" and impulse["overlaying"] == "y"
    assert impulse["tickvals"] == [-1.5, -1.0, -0.5, 0.0, 0.5, 1.0, 1.5]
    assert impulse["range"] == [-1.5, 1.5]
    assert len(force["tickvals"]) == len(impulse["tickvals"])  # the same heights
    assert force["range"] == [force["tickvals"][0], force["tickvals"][-1]]
    _step_125(force["tickvals"])


@given(st.lists(st.one_of(st.just(0.0), st.floats(1e-9, 1e9)), min_size=1, max_size=3).filter(any))
def test_symmetric_axes_tick_at_1_2_5_steps_and_hold_their_peaks(peaks):
    axes = base.symmetric_axes(peaks)
    counts = {len(axis["tickvals"]) for axis in axes}
    assert len(counts) == 1 and counts.pop() % 2 == 1  # ±n ticks and zero on every axis
    for peak, axis in zip(peaks, axes, strict=True):
        ticks = axis["tickvals"]
        assert ticks == [-tick for tick in reversed(ticks)] and axis["range"] == [
            ticks[0],
            ticks[-1],
        ]
        _step_125(ticks)
        if peak > 0.0:  # within the top, and filling more than 1/(2.5 × 1.05) of it
            assert 1.05 * peak <= ticks[-1] * (1 + 1e-12)
            assert peak / ticks[-1] > 1 / 2.625


def test_excitation_figure_draws_the_start_of_a_long_record():
    t = np.arange(3 * cm.MAX_POINTS) * 0.05
    noise = ex.random_force(t, rms=1.0, bandwidth=2.0, seed=3)
    fig = cm.excitation_figure(noise, ex.excitation_response(OSC, noise))
    check(fig)
    assert fig.data[1].x.size == cm.MAX_POINTS
    assert_allclose(fig.data[1].x, t[: cm.MAX_POINTS])


def test_random_psd_figure_holds_the_welch_and_predicted_spectra():
    t = np.arange(4096) * 0.1
    noise = ex.random_force(t, rms=1.0, bandwidth=1.0, seed=1)
    spectra = ex.random_response_spectra(OSC, noise, ex.excitation_response(OSC, noise))
    fig = cm.random_psd_figure(spectra, f_n=OSC.f_n, bandwidth=1.0)
    spec = check(fig)
    keep = (spectra.frequency > 0) & (spectra.frequency <= 2.0)
    assert_allclose(fig.data[0].y, spectra.response_psd[keep])
    assert_allclose(fig.data[1].y, spectra.predicted_psd[keep])
    labels = {a["text"]: a["x"] for a in spec["layout"]["annotations"]}
    assert_allclose(labels["f_n"], math.log10(OSC.f_n))  # annotations sit at log10 on a log axis


@pytest.mark.parametrize("omega_n", [2.0, 2.0944])
def test_harmonics_figure_bars_are_the_fourier_amplitudes(omega_n):
    series = ex.square_wave_series(amplitude=1.0, period=9.0, harmonics=7)
    steady = ex.periodic_steady_response(OSC, series, np.linspace(0.0, 9.0, 91))
    fig = cm.harmonics_figure(steady, omega_n=omega_n)
    spec = check(fig)
    orders = np.arange(1, 8)
    assert_allclose(fig.data[0].y, np.where(orders % 2, 4 / (math.pi * orders), 0.0), atol=1e-15)
    assert_allclose(fig.data[1].y, steady.amplitudes)
    assert_allclose(spec["layout"]["shapes"][0]["x0"], omega_n / (2 * math.pi / 9.0))
