"""The lab figures: valid Plotly, units on every axis and hover, and the core's numbers drawn."""

from __future__ import annotations

import math

import numpy as np
import plotly.graph_objects as go
import pytest
from plotly_spec import decode

from sdofweb import beams, examples, identification, measurement
from sdofweb.app.charts import lab as charts_lab
from sdofweb.app.content import lab as content_lab

CANTILEVER = beams.Beam(EI=53.9, mass_per_length=0.975, length=0.5)


def _identified(name: str = "rig-displacement"):
    example = examples.load_example(name)
    record = measurement.read_record(example.data, **example.read_options)
    return record, identification.identify_free_decay(record.t, record.y)


def _valid(figure: go.Figure) -> dict:
    """The figure rebuilt with Plotly's validation on (a misspelt property raises), as a dict."""
    go.Figure(figure.to_dict())
    return figure.to_dict()


def _axis_titles(spec: dict) -> list[str]:
    layout = spec["layout"]
    return [
        layout[name]["title"]["text"]
        for name in layout
        if name.startswith(("xaxis", "yaxis")) and layout[name]["title"]["text"]
    ]


def _figures() -> dict[str, go.Figure]:
    record, result = _identified()
    shapes = beams.mode_shapes(CANTILEVER, np.linspace(0, 0.5, 101), 4)
    study = beams.tip_mass_study(CANTILEVER, np.geomspace(1e-3, 1e3, 41) * CANTILEVER.mass)
    natural = beams.natural_frequencies(CANTILEVER, 4)
    omega = charts_lab.resonance_grid(natural, 0.02, 1.0, 1.3 * natural[-1])
    alpha = beams.receptance(CANTILEVER, omega, x_out=0.5, x_in=0.5, zeta=0.02)
    return {
        "decay": charts_lab.decay_figure(record, result),
        "shapes": charts_lab.mode_shapes_figure(shapes, "clamped-free"),
        "animation": charts_lab.mode_animation_figure(shapes, 2, "clamped-free"),
        "tip": charts_lab.tip_mass_figure(
            study, tolerance=0.01, valid_from=0.05, massless_valid_from=11.7, current_ratio=1.0
        ),
        "receptance": charts_lab.beam_receptance_figure(
            omega, alpha, natural=natural, forcing=(200.0, 1e-4 + 0j), label="beam"
        ),
    }


@pytest.mark.parametrize("name", ["decay", "shapes", "animation", "tip", "receptance"])
def test_figures_are_valid_with_units_on_axes_and_hovers(name):
    spec = _valid(_figures()[name])
    titles = _axis_titles(spec)
    assert titles and all("(" in title and title.endswith(")") for title in titles)
    for trace in spec["data"]:
        hover = trace.get("hovertemplate", "")
        assert hover, trace["name"]
        assert any(unit in hover for unit in (" s", " m", "Hz", "rad/s", "1/√kg", "%")), hover
    assert spec["layout"]["font"]["size"] >= 16


def test_thin_keeps_every_extreme():
    t = np.arange(1_000_001) * 1e-4
    y = np.exp(-0.1 * t) * np.cos(2 * np.pi * 3.0 * t)
    t_drawn, y_drawn = charts_lab.thin(t, y, 2000)
    assert t_drawn.size <= 2000 and np.all(np.diff(t_drawn) > 0)
    assert y_drawn.max() == y.max() and y_drawn.min() == y.min()
    # Every peak of the cosine (one per 1/3 s) is kept exactly: a peak is its bucket's maximum.
    peaks = np.exp(-0.1 * np.arange(0, 100, 1 / 3)) - 1e-9
    found = [np.any((np.abs(t_drawn - k / 3) < 0.05) & (y_drawn >= p)) for k, p in enumerate(peaks)]
    assert all(found)
    short = np.arange(10.0)
    assert charts_lab.thin(short, short)[0] is short


@pytest.mark.parametrize(
    ("value", "error", "text"),
    [
        (0.0200018286, 1.8068e-05, "0.020002 ± 0.000018"),
        (39.99998204, 0.00072780, "39.99998 ± 0.00073"),
        (316.2293, 3.16, "316.2 ± 3.2"),
        (12345.6, 87.0, "12346 ± 87"),
        (12345.6, 870.0, "12350 ± 870"),
        (1.5, 0.0, "1.5"),
        (1.5, math.inf, "1.5"),
    ],
)
def test_value_with_error(value, error, text):
    assert content_lab.value_with_error(value, error) == text


def test_decay_figure_draws_the_cores_window_fit_and_peaks():
    record, _ = _identified()
    result = identification.identify_free_decay(record.t, record.y, t_start=0.5, t_end=2.0)
    spec = _valid(charts_lab.decay_figure(record, result))
    whole, window, fit, peaks, residual = spec["data"]
    np.testing.assert_array_equal(decode(window["x"]), result.t)
    np.testing.assert_array_equal(decode(fit["y"]), result.fitted)
    np.testing.assert_array_equal(decode(residual["y"]), result.residuals)
    np.testing.assert_array_equal(decode(peaks["x"]), result.decrement.peak_times)
    # A peak drawn sits on the record: within the noise (0.02 mm) of the nearest sample's height.
    nearest = np.searchsorted(record.t, decode(peaks["x"]))
    assert np.max(np.abs(decode(peaks["y"]) - record.y[nearest])) < 2e-4
    assert f"n = {result.decrement.n_cycles} cycles" in peaks["name"]
    shape = spec["layout"]["shapes"][0]
    assert (shape["x0"], shape["x1"]) == (result.t[0], result.t[-1])
    # The whole record (1501 samples) is drawn thinned: each point drawn is a sample, peaks kept.
    whole_t, whole_y = decode(whole["x"]), decode(whole["y"])
    assert whole_t.size <= charts_lab.MAX_POINTS < record.t.size
    drawn = np.searchsorted(record.t, whole_t)
    np.testing.assert_array_equal(record.t[drawn], whole_t)
    np.testing.assert_array_equal(record.y[drawn], whole_y)
    assert (whole_y.min(), whole_y.max()) == (record.y.min(), record.y.max())


def test_identification_rows_show_both_estimates():
    _, result = _identified()
    rows = content_lab.identification_rows(result)
    assert len(rows) == 6
    zeta_row = rows[0]
    assert zeta_row[1] == f"{result.decrement.zeta:.5g}"
    assert zeta_row[2].startswith("0.0200") and "±" in zeta_row[2]


def test_animation_frames_are_the_mode_times_cos_phase():
    shapes = beams.mode_shapes(CANTILEVER, np.linspace(0, 0.5, 101), 3)
    figure = charts_lab.mode_animation_figure(shapes, 3, "clamped-free")
    spec = _valid(figure)
    frames = spec["frames"]
    assert len(frames) == charts_lab.FRAMES_PER_CYCLE * charts_lab.ANIMATION_CYCLES + 1
    quarter = charts_lab.FRAMES_PER_CYCLE // 4
    phi = shapes.phi[2]
    np.testing.assert_allclose(decode(frames[0]["data"][0]["y"]), phi, rtol=0, atol=0)
    np.testing.assert_allclose(
        decode(frames[quarter]["data"][0]["y"]), 0.0, atol=1e-15 * np.abs(phi).max()
    )
    np.testing.assert_allclose(decode(frames[2 * quarter]["data"][0]["y"]), -phi, rtol=1e-15)
    assert all(frame["traces"] == [3] for frame in frames)
    labels = [b["label"] for b in spec["layout"]["updatemenus"][0]["buttons"]]
    assert any("play" in label for label in labels) and any("pause" in label for label in labels)
    assert f"{shapes.omega[2] / (2 * math.pi):.4g} Hz" in spec["data"][3]["name"]
    # Kept modest: under 150 kB of JSON with 101 points per frame.
    assert len(figure.to_json()) < 150_000


def test_mode_shapes_figure_names_frequency_and_root():
    shapes = beams.mode_shapes(CANTILEVER, np.linspace(0, 0.5, 51), 2)
    spec = _valid(charts_lab.mode_shapes_figure(shapes, "clamped-free"))
    assert "β L = 1.87510" in spec["data"][0]["name"] and "β L = 4.69409" in spec["data"][1]["name"]
    np.testing.assert_array_equal(decode(spec["data"][1]["y"]), shapes.phi[1])
    assert spec["data"][-1]["marker"]["symbol"] == [
        "square"
    ]  # clamped at 0, nothing at the free end


def test_tip_mass_figure_errors_and_marks():
    study = beams.tip_mass_study(CANTILEVER, np.geomspace(1e-4, 1e3, 50) * CANTILEVER.mass)
    spec = _valid(
        charts_lab.tip_mass_figure(
            study, tolerance=0.01, valid_from=0.05, massless_valid_from=11.7, current_ratio=2.0
        )
    )
    effective_error = decode(spec["data"][3]["y"])
    # At a vanishing tip mass the m_eff estimate is √(3·140/33)/1.87510407² − 1 = +1.465 % off.
    assert effective_error[0] == pytest.approx(1.4652, abs=2e-3)
    assert np.all(np.diff(effective_error) < 0)
    lines = [s for s in spec["layout"]["shapes"] if s["type"] == "line"]
    assert sorted({s["x0"] for s in lines}) == [0.05, 2.0, 11.7]
    band = spec["layout"]["shapes"][0]
    assert band["y1"] == 1.0  # the tolerance, in %


def test_receptance_figure_marks_forcing_only_in_range():
    natural = beams.natural_frequencies(CANTILEVER, 3)
    omega = charts_lab.resonance_grid(natural, 0.01, 10.0, 2000.0)
    assert omega[0] >= 10.0 and omega[-1] <= 2000.0 and np.all(np.diff(omega) > 0)
    assert all(np.any(omega == w) for w in natural if w <= 2000.0)
    alpha = beams.receptance(CANTILEVER, omega, x_out=0.5, x_in=0.5, zeta=0.01)
    inside = _valid(
        charts_lab.beam_receptance_figure(
            omega, alpha, natural=natural, forcing=(300.0, 2e-5j), label="beam"
        )
    )
    assert decode(inside["data"][-1]["y"])[0] == pytest.approx(2e-5)
    outside = _valid(
        charts_lab.beam_receptance_figure(
            omega, alpha, natural=natural, forcing=(5000.0, 1e-6), label="beam"
        )
    )
    assert len(outside["data"]) == 1
