"""Plotly figures of the lab pages: a measured free decay and its fit, the beam behind the spring.

Core results in, ``go.Figure`` out; no Streamlit. The palette, fonts and layout are those of
:mod:`sdofweb.app.charts` and :mod:`sdofweb.app.charts.teaching` (Okabe–Ito colours with line
styles, projector-sized fonts, transparent backgrounds); every axis title carries its unit and every
hover its units. Measured records can hold a million samples: they are drawn thinned to the largest
and smallest sample of each of about :data:`MAX_POINTS` / 2 buckets, which keeps every peak on
screen."""

from __future__ import annotations

import itertools
import math

import numpy as np
import plotly.graph_objects as go

from sdofweb.app.charts import _base as base
from sdofweb.app.charts._base import COLOURS, DASHES, FAMILY_COLOURS, FONT_SIZE
from sdofweb.beams import ModeShapes, TipMassStudy
from sdofweb.identification import Identification
from sdofweb.lab import DampingModels, coulomb_local_zeta
from sdofweb.measurement import Record

__all__ = [
    "ANIMATION_CYCLES",
    "ANIMATION_POINTS",
    "FRAMES_PER_CYCLE",
    "MAX_POINTS",
    "beam_receptance_figure",
    "damping_figure",
    "decay_figure",
    "mode_animation_figure",
    "mode_shapes_figure",
    "resonance_grid",
    "thin",
    "tip_mass_figure",
]

#: Points per drawn trace of a measured record (a chart's width in px shows fewer): the decay
#: figure's four traces of 1200 points each send about 125 kB to the browser.
MAX_POINTS = 1200

#: Frames of one cycle of the mode-shape animation, and the cycles played per press of play.
FRAMES_PER_CYCLE = 24
ANIMATION_CYCLES = 3
#: Points along the beam per animation frame at most (each frame is sent; 101 points draw the
#: eighth mode with about 13 points per half wave).
ANIMATION_POINTS = 101

_TWO_PI = 2.0 * math.pi
_GOOD = "rgba(0,158,115,0.14)"  # bluish green, translucent: "the one-DOF model is good here"
_SUPPORT_SYMBOLS = {"clamped": "square", "pinned": "triangle-up"}


def thin(t: np.ndarray, y: np.ndarray, max_points: int = MAX_POINTS) -> tuple[np.ndarray, ...]:
    """At most about ``max_points`` samples of (t, y) for drawing: each bucket's min and max.

    Parameters
    ----------
    t, y : numpy.ndarray
        Times in s and values, the same length.
    max_points : int
        Largest number of points returned (rounded down to an even number), >= 2.

    Returns
    -------
    tuple of numpy.ndarray
        (t, y) unchanged when short enough, else the smallest and largest sample of each bucket
        in time order, so that no peak is lost.
    """
    buckets = max_points // 2
    if t.size <= max_points:
        return t, y
    edges = np.linspace(0, t.size, buckets + 1).astype(int)
    index: list[int] = []
    for start, stop in itertools.pairwise(edges):
        bucket = y[start:stop]
        index += sorted((start + int(np.argmin(bucket)), start + int(np.argmax(bucket))))
    return t[index], y[index]


def _log_ticks(values: np.ndarray) -> dict:
    """Tick settings of a log axis spanning the positive ``values``: labelled 1-2-5 over up to
    three decades, else as powers of ten, one label a decade over up to six, then fewer."""
    positive = values[np.isfinite(values) & (values > 0.0)]
    low, high = float(np.min(positive)), float(np.max(positive))
    if high <= 10**3.5 * low and base.LOG_TICKS[0] <= low and high <= base.LOG_TICKS[-1]:
        return {"tickvals": base.LOG_TICKS}
    return {"dtick": max(1, math.ceil(math.log10(high / low) / 6.0)), "exponentformat": "power"}


def resonance_grid(
    natural: np.ndarray, zeta: float, low: float, high: float, points: int = 1200
) -> np.ndarray:
    """Frequencies in rad/s for drawing a frequency response: log-spaced, dense at resonances.

    Parameters
    ----------
    natural : numpy.ndarray
        Natural frequencies in rad/s.
    zeta : float
        Modal damping ratio (dimensionless), >= 0: each peak's half-power width is about 2ζω_r.
    low, high : float
        The range in rad/s, 0 < low < high.
    points : int
        Number of log-spaced points before the resonances are refined.

    Returns
    -------
    numpy.ndarray
        Sorted unique frequencies in [low, high], including each ω_r and 41 points within
        ±max(5ζ, 0.002) ω_r of it.
    """
    half_width = max(5.0 * zeta, 0.002)
    grid = np.concatenate(
        [
            np.geomspace(low, high, points),
            *(w * (1.0 + half_width * np.linspace(-1.0, 1.0, 41)) for w in natural),
        ]
    )
    return np.unique(grid[(grid >= low) & (grid <= high)])


def decay_figure(record: Record, result: Identification, *, height: int = 520) -> go.Figure:
    """The measured record, the analysed window, the peaks, the fitted decay and its residuals.

    Parameters
    ----------
    record : Record
        The whole record as read (t in s, y in ``record.unit``).
    result : Identification
        The identification of a window of it.
    height : int
        Figure height in px.

    Returns
    -------
    plotly.graph_objects.Figure
        Traces: 0 whole record, 1 analysed window, 2 fit, 3 peaks used for δ (empty without
        two clear peaks), 4 residuals (on the lower panel). The window is shaded.
    """
    unit, quantity = record.unit, record.quantity
    hover = f"t = %{{x:.5g}} s<br>{quantity} = %{{y:.5g}} {unit}<extra>%{{fullData.name}}</extra>"
    whole_t, whole_y = thin(record.t, record.y)
    window_t, window_y = thin(result.t, result.y)
    fit_t, fit_y = thin(result.t, result.fitted)
    residual_t, residual_y = thin(result.t, result.residuals)
    peaks = result.decrement
    if peaks is None:
        peak_t, peak_y = np.empty(0), np.empty(0)
        peak_name = "peaks for δ: fewer than two clear ones"
    else:
        peak_t = peaks.peak_times
        peak_y = np.interp(peak_t, result.t, result.baseline) + peaks.peak_heights
        peak_name = f"peaks for δ over n = {peaks.n_cycles} cycles"
    fit = result.fit
    traces = [
        base.line(whole_t, whole_y, "whole record", COLOURS["family"], hover, width=1.5),
        base.line(window_t, window_y, "analysed window", COLOURS["x"], hover, width=2),
        base.line(
            fit_t,
            fit_y,
            f"fit A e<sup>−σt</sup> cos(ω<sub>d</sub>t − φ) + offset, ζ = {fit.zeta:.4g}",
            COLOURS["envelope"],
            hover,
            dash="dash",
            width=3,
        ),
        {
            "type": "scatter",
            "x": peak_t,
            "y": peak_y,
            "mode": "markers",
            "name": peak_name,
            "marker": {"color": COLOURS["v"], "size": 11, "symbol": "diamond"},
            "hovertemplate": f"peak at t = %{{x:.5g}} s<br>{quantity} = %{{y:.5g}} {unit}"
            "<extra></extra>",
        },
        base.line(
            residual_t,
            residual_y,
            f"residual: data − fit (rms {fit.rms_residual:.3g} {unit})",
            COLOURS["a"],
            f"t = %{{x:.5g}} s<br>residual = %{{y:.4g}} {unit}<extra></extra>",
            width=1.5,
            xaxis="x2",
            yaxis="y2",
        ),
    ]
    window = {
        "type": "rect",
        "xref": "x",
        "yref": "y domain",
        "x0": float(result.t[0]),
        "x1": float(result.t[-1]),
        "y0": 0,
        "y1": 1,
        "fillcolor": "rgba(0,114,178,0.08)",
        "line": {"width": 0},
        "layer": "below",
    }
    layout = base.layout(
        height,
        xaxis=base.axis("", anchor="y", showticklabels=False),
        yaxis=base.axis(f"{quantity} ({unit})", domain=[0.34, 1.0], zeroline=True),
        xaxis2=base.axis("time t (s)", anchor="y2", matches="x"),
        yaxis2=base.axis(f"residual ({unit})", domain=[0.0, 0.26], zeroline=True),
        shapes=[window],
    )
    return base.figure(traces, layout)


def damping_figure(
    damping: DampingModels, zeta: float, unit: str, *, height: int = 380
) -> go.Figure:
    """ζ against amplitude: the crests a cycle apart, and what viscous and dry friction predict.

    Parameters
    ----------
    damping : sdofweb.lab.DampingModels
        The window's crests and both envelopes.
    zeta : float
        The viscous fit's ζ (dimensionless), drawn flat.
    unit : str
        The record's unit, for the amplitude axis.
    height : int
        Figure height in px.

    Returns
    -------
    plotly.graph_objects.Figure
        Traces: 0 ζ from each pair of crests, 1 viscous (flat), 2 dry friction
        (:func:`sdofweb.lab.coulomb_local_zeta` with the straight envelope's drop).
    """
    amplitude = damping.local_amplitude
    finite = np.isfinite(damping.local_zeta)
    low, high = float(np.min(amplitude)), float(np.max(amplitude))
    grid = np.linspace(low, high, 200)
    drop = damping.drop_per_cycle
    dry = grid[grid > 0.5 * drop] if drop > 0.0 else grid[:0]  # where the model has a ζ
    hover = f"amplitude = %{{x:.4g}} {unit}<br>ζ = %{{y:.4g}}<extra>%{{fullData.name}}</extra>"
    traces = [
        {
            "type": "scatter",
            "x": amplitude[finite],
            "y": damping.local_zeta[finite],
            "mode": "markers",
            "name": "ζ = ln(A<sub>i</sub>/A<sub>i+2</sub>)/2π from crests a cycle apart",
            "marker": {"color": COLOURS["x"], "size": 9, "symbol": "circle"},
            "hovertemplate": hover,
        },
        base.line(
            grid,
            np.full(grid.size, zeta),
            f"viscous: the same ζ = {zeta:.3g} at every amplitude",
            COLOURS["envelope"],
            hover,
            dash="dash",
            width=3,
        ),
        base.line(
            dry,
            coulomb_local_zeta(dry, drop),
            f"dry friction: crests fall by {drop:.3g} {unit} a cycle",
            COLOURS["a"],
            hover,
            dash="dot",
            width=3,
        ),
    ]
    layout = base.layout(
        height,
        xaxis=base.axis(f"amplitude of the crests ({unit})"),
        yaxis=base.axis("damping ratio ζ (–)", rangemode="tozero"),
    )
    return base.figure(traces, layout)


def _support_trace(ends: str, length: float) -> dict:
    """Markers at the supported ends: a square where clamped, a triangle where pinned."""
    x, symbols = [], []
    for position, end in zip((0.0, length), ends.split("-"), strict=True):
        if end in _SUPPORT_SYMBOLS:
            x.append(position)
            symbols.append(_SUPPORT_SYMBOLS[end])
    return {
        "type": "scatter",
        "x": np.array(x),
        "y": np.zeros(len(x)),
        "mode": "markers",
        "name": f"supports ({ends}: ■ clamped, ▲ pinned)",
        "marker": {"color": COLOURS["family"], "size": 18, "symbol": symbols},
        "hovertemplate": "support at x = %{x:.4g} m<extra></extra>",
    }


def mode_shapes_figure(shapes: ModeShapes, ends: str, *, height: int = 520) -> go.Figure:
    """The mass-normalised mode shapes φ_r(x) of a beam, one line style per mode.

    Parameters
    ----------
    shapes : ModeShapes
        From :func:`sdofweb.beams.mode_shapes` (``derivative`` 0).
    ends : str
        The beam's end conditions, for the support markers.
    height : int
        Figure height in px.

    Returns
    -------
    plotly.graph_objects.Figure
        One trace per mode (named with its frequency in Hz and βL), then the supports.
    """
    traces = []
    for r, (phi, beta_l, omega) in enumerate(
        zip(shapes.phi, shapes.beta_l, shapes.omega, strict=True)
    ):
        traces.append(
            base.line(
                shapes.x,
                phi,
                f"mode {r + 1}: f = {omega / _TWO_PI:.4g} Hz (β L = {beta_l:.5f})",
                FAMILY_COLOURS[r % len(FAMILY_COLOURS)],
                f"x = %{{x:.4g}} m<br>φ<sub>{r + 1}</sub> = %{{y:.4g}} 1/√kg<extra>mode {r + 1}"
                "</extra>",
                dash=DASHES[r % len(DASHES)],
                width=3,
            )
        )
    traces.append(_support_trace(ends, float(shapes.x[-1])))
    layout = base.layout(
        height,
        xaxis=base.axis("position along the beam x (m)"),
        yaxis=base.axis("mass-normalised mode shape φ(x) (1/√kg)", zeroline=True),
    )
    return base.figure(traces, layout)


def mode_animation_figure(
    shapes: ModeShapes, mode: int, ends: str, *, frame_ms: int = 50, height: int = 460
) -> go.Figure:
    """One mode shape vibrating, φ_r(x) cos θ over :data:`ANIMATION_CYCLES` cycles, in the browser.

    The motion is slowed down to ``FRAMES_PER_CYCLE · frame_ms`` per cycle; the frames play in the
    browser (play and pause buttons) without asking the server.

    Parameters
    ----------
    shapes : ModeShapes
        From :func:`sdofweb.beams.mode_shapes`.
    mode : int
        Which mode to animate, counted from 1.
    ends : str
        The beam's end conditions, for the support markers.
    frame_ms : int
        Duration of one frame in ms.
    height : int
        Figure height in px.

    Returns
    -------
    plotly.graph_objects.Figure
        Traces 0 beam at rest, 1 and 2 the extreme shapes ±φ_r, 3 the moving beam, 4 supports;
        ``FRAMES_PER_CYCLE · ANIMATION_CYCLES + 1`` frames updating trace 3.
    """
    drawn = np.unique(np.linspace(0, shapes.x.size - 1, ANIMATION_POINTS).round().astype(int))
    phi = shapes.phi[mode - 1][drawn]
    x = shapes.x[drawn]
    f = shapes.omega[mode - 1] / _TWO_PI
    hover = "x = %{x:.4g} m<br>φ cos θ = %{y:.4g} 1/√kg<extra></extra>"
    extreme = "x = %{x:.4g} m<br>±φ = %{y:.4g} 1/√kg<extra></extra>"
    count = FRAMES_PER_CYCLE * ANIMATION_CYCLES + 1
    phases = np.arange(count) * (_TWO_PI / FRAMES_PER_CYCLE)
    traces = [
        base.line(
            x, np.zeros_like(x), "beam at rest", COLOURS["family"], hover, dash="dash", width=1.5
        ),
        base.line(x, phi, "extreme shapes ±φ", COLOURS["steady"], extreme, dash="dot", width=1.5),
        base.line(x, -phi, "extreme shapes ±φ", COLOURS["steady"], extreme, dash="dot", width=1.5),
        base.line(x, phi, f"mode {mode} vibrating at {f:.4g} Hz", COLOURS["x"], hover, width=5),
        _support_trace(ends, float(x[-1])),
    ]
    traces[2]["showlegend"] = False
    frames = [
        {"name": f"{i}", "traces": [3], "data": [{"type": "scatter", "y": phi * math.cos(p)}]}
        for i, p in enumerate(phases)
    ]
    still = {
        "frame": {"duration": 0, "redraw": False},
        "mode": "immediate",
        "transition": {"duration": 0},
    }
    play = {
        "frame": {"duration": frame_ms, "redraw": False},
        "transition": {"duration": 0},
        "fromcurrent": True,
        "mode": "immediate",
    }
    buttons = [
        {"label": "▶ play (slowed down)", "method": "animate", "args": [None, play]},
        {"label": "❚❚ pause", "method": "animate", "args": [[None], still]},
    ]
    reach = 1.15 * float(np.max(np.abs(phi)))
    layout = base.layout(
        height,
        xaxis=base.axis("position along the beam x (m)"),
        yaxis=base.axis("deflection φ(x) cos θ (1/√kg)", range=[-reach, reach], zeroline=False),
        updatemenus=[
            {
                "type": "buttons",
                "direction": "left",
                "x": 0.0,
                "y": 0.0,
                "xanchor": "left",
                "yanchor": "top",
                "pad": {"t": 80},  # in px below the plot area: under the x-axis title
                "showactive": False,
                "buttons": buttons,
                "font": {"size": FONT_SIZE - 2},
            }
        ],
    )
    layout["margin"]["b"] = 125
    return base.figure(traces, layout, frames)


def tip_mass_figure(
    study: TipMassStudy,
    *,
    tolerance: float,
    valid_from: float,
    massless_valid_from: float,
    current_ratio: float,
    height: int = 700,
) -> go.Figure:
    """A cantilever with a tip mass: exact first frequency against the one-DOF estimates.

    Parameters
    ----------
    study : TipMassStudy
        From :func:`sdofweb.beams.tip_mass_study` over a range of tip masses M > 0.
    tolerance : float
        The relative error called good (dimensionless), shaded on the error panel.
    valid_from, massless_valid_from : float
        M/m_beam from which each estimate is within ``tolerance``
        (:func:`sdofweb.beams.sdof_valid_from`), marked by vertical lines.
    current_ratio : float
        The page's M/m_beam, marked (not drawn when 0: the axis is logarithmic).
    height : int
        Figure height in px.

    Returns
    -------
    plotly.graph_objects.Figure
        Traces: 0 exact, 1 k/m_eff estimate, 2 k/M estimate (frequencies in Hz, upper panel),
        3 and 4 their relative errors in % (lower panel, logarithmic).
    """
    ratio = study.mass_ratio
    massless_error = study.omega_massless_beam / study.omega_exact - 1.0
    errors = [100.0 * np.abs(study.relative_error), 100.0 * np.abs(massless_error)]
    positive = np.concatenate(errors)
    band_floor = float(np.min(positive[positive > 0.0], initial=100.0 * tolerance)) / 3.0
    hover_f = (
        "M/m<sub>beam</sub> = %{x:.4g}<br>f<sub>1</sub> = %{y:.5g} Hz"
        "<extra>%{fullData.name}</extra>"
    )
    hover_e = "M/m<sub>beam</sub> = %{x:.4g}<br>error = %{y:.3g} %<extra>%{fullData.name}</extra>"
    effective = "one-DOF, k = 3EI/L³, m<sub>eff</sub> = M + 33/140 m<sub>beam</sub>"
    massless = "one-DOF ignoring the beam's mass, m = M"
    traces = [
        base.line(
            ratio,
            study.omega_exact / _TWO_PI,
            "exact (beam frequency equation)",
            COLOURS["x"],
            hover_f,
            width=4,
        ),
        base.line(
            ratio,
            study.omega_sdof / _TWO_PI,
            effective,
            COLOURS["v"],
            hover_f,
            dash="dash",
            width=3,
        ),
        base.line(
            ratio,
            study.omega_massless_beam / _TWO_PI,
            massless,
            COLOURS["a"],
            hover_f,
            dash="dot",
            width=3,
        ),
        base.line(
            ratio,
            errors[0],
            "error of m<sub>eff</sub> estimate",
            COLOURS["v"],
            hover_e,
            dash="dash",
            width=3,
            xaxis="x2",
            yaxis="y2",
            showlegend=False,
        ),
        base.line(
            ratio,
            errors[1],
            "error ignoring the beam's mass",
            COLOURS["a"],
            hover_e,
            dash="dot",
            width=3,
            xaxis="x2",
            yaxis="y2",
            showlegend=False,
        ),
    ]
    shapes = [
        {
            "type": "rect",
            "xref": "x2 domain",
            "yref": "y2",
            "x0": 0,
            "x1": 1,
            "y0": band_floor,
            "y1": 100.0 * tolerance,
            "fillcolor": _GOOD,
            "line": {"width": 0},
            "layer": "below",
        }
    ]
    annotations = [
        {
            "text": f"good: error below {100 * tolerance:g} %",
            "xref": "x2 domain",
            "yref": "y2",
            "x": 0.01,
            "y": math.log10(100.0 * tolerance),
            "xanchor": "left",
            "yanchor": "top",
            "showarrow": False,
            "font": {"size": FONT_SIZE - 2, "color": COLOURS["a"]},
        }
    ]
    marks = [
        (valid_from, COLOURS["v"], f"m<sub>eff</sub> good from {valid_from:.3g}"),
        (massless_valid_from, COLOURS["a"], f"m = M good from {massless_valid_from:.3g}"),
        (current_ratio, COLOURS["envelope"], f"this beam: {current_ratio:.3g}"),
    ]
    low, high = float(ratio[0]), float(ratio[-1])
    for row, (where, colour, text) in enumerate(marks):
        if not low <= where <= high:
            continue
        for axis in ("", "2"):
            shapes.append(
                {
                    "type": "line",
                    "xref": f"x{axis}",
                    "yref": f"y{axis} domain",
                    "x0": where,
                    "x1": where,
                    "y0": 0,
                    "y1": 1,
                    "line": {
                        "color": colour,
                        "width": 2.5,
                        "dash": "solid" if row == 2 else "dashdot",
                    },
                }
            )
        annotations.append(
            {
                "text": text,
                "xref": "x2",
                "yref": "y2 domain",
                "x": math.log10(where),
                "y": 1.0 - 0.13 * row,
                "xanchor": "left",
                "yanchor": "top",
                "showarrow": False,
                "font": {"size": FONT_SIZE - 4, "color": colour},
                "bgcolor": "rgba(128,128,128,0.12)",
            }
        )
    layout = base.layout(
        height,
        xaxis=base.axis("", type="log", anchor="y", showticklabels=False, **_log_ticks(ratio)),
        yaxis=base.axis(
            "first natural frequency f₁ (Hz)",
            type="log",
            domain=[0.5, 1.0],
            **_log_ticks(np.concatenate([trace["y"] for trace in traces[:3]])),
        ),
        xaxis2=base.axis(
            "tip mass over beam mass M/m<sub>beam</sub> (–)",
            type="log",
            anchor="y2",
            matches="x",
            **_log_ticks(ratio),
        ),
        yaxis2=base.axis(
            "error of the estimate (%)",
            type="log",
            domain=[0.0, 0.42],
            **_log_ticks(positive),
        ),
        shapes=shapes,
        annotations=annotations,
    )
    return base.figure(traces, layout)


def beam_receptance_figure(
    omega: np.ndarray,
    receptance: np.ndarray,
    *,
    natural: np.ndarray,
    forcing: tuple[float, complex],
    label: str,
    sdof: np.ndarray | None = None,
    height: int = 560,
) -> go.Figure:
    """|α(ω)| of the beam at a point, on log axes, with its resonances and the forcing frequency.

    Parameters
    ----------
    omega : numpy.ndarray
        Circular frequencies in rad/s, increasing, > 0.
    receptance : numpy.ndarray
        α(ω) in m/N (complex), from :func:`sdofweb.beams.receptance`.
    natural : numpy.ndarray
        The beam's natural frequencies in rad/s within the range, marked as resonances.
    forcing : tuple of (float, complex)
        The forcing frequency ω in rad/s and α there, marked (not drawn outside the range).
    label : str
        Legend name of the beam's curve (where it is driven and read, ζ, modes summed).
    sdof : numpy.ndarray, optional
        The one-DOF model's receptance in m/N on the same grid, drawn dashed for comparison.
    height : int
        Figure height in px.

    Returns
    -------
    plotly.graph_objects.Figure
        Traces: 0 the beam, then the one-DOF model (if given), then the forcing marker.
    """
    hover = (
        "ω = %{x:.5g} rad/s (f = %{customdata:.4g} Hz)<br>|α| = %{y:.4g} m/N"
        "<extra>%{fullData.name}</extra>"
    )
    hertz = omega / _TWO_PI
    traces = [
        base.line(omega, np.abs(receptance), label, COLOURS["x"], hover, width=3, customdata=hertz)
    ]
    if sdof is not None:
        traces.append(
            base.line(
                omega,
                np.abs(sdof),
                "one-DOF model (one resonance only)",
                COLOURS["v"],
                hover,
                dash="dash",
                width=2.5,
                customdata=hertz,
            )
        )
    shapes, annotations = [], []
    for r, w in enumerate(natural):
        shapes.append(
            {
                "type": "line",
                "xref": "x",
                "yref": "y domain",
                "x0": float(w),
                "x1": float(w),
                "y0": 0,
                "y1": 1,
                "line": {"color": COLOURS["family"], "width": 1.5, "dash": "dot"},
            }
        )
        annotations.append(
            {
                "text": f"ω<sub>{r + 1}</sub>",
                "xref": "x",
                "yref": "y domain",
                "x": math.log10(float(w)),
                "y": 1.0,
                "yanchor": "bottom",
                "showarrow": False,
                "font": {"size": FONT_SIZE - 2},
            }
        )
    omega_now, alpha_now = forcing
    if omega[0] <= omega_now <= omega[-1] and omega_now > 0.0:
        traces.append(
            {
                "type": "scatter",
                "x": np.array([omega_now]),
                "y": np.array([abs(alpha_now)]),
                "customdata": np.array([omega_now / _TWO_PI]),
                "mode": "markers",
                "name": f"forcing ω = {omega_now:.4g} rad/s (sidebar)",
                "marker": {
                    "color": COLOURS["forcing"],
                    "size": 15,
                    "symbol": "diamond",
                    "line": {"width": 1.5, "color": COLOURS["v"]},
                },
                "hovertemplate": hover,
            }
        )
        shapes.append(
            {
                "type": "line",
                "xref": "x",
                "yref": "y domain",
                "x0": omega_now,
                "x1": omega_now,
                "y0": 0,
                "y1": 1,
                "line": {"color": COLOURS["forcing"], "width": 2.5, "dash": "dash"},
            }
        )
    layout = base.layout(
        height,
        xaxis=base.axis("forcing frequency ω (rad/s)", type="log", **_log_ticks(omega)),
        yaxis=base.axis(
            "receptance |α| = |X/F| (m/N)", type="log", **_log_ticks(np.abs(receptance))
        ),
        shapes=shapes,
        annotations=annotations,
    )
    layout["margin"]["t"] = 110
    return base.figure(traces, layout)
