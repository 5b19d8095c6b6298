"""Plotly figures of the model pages: springs, dry friction, hysteretic damping, any excitation.

Core results in, ``go.Figure`` out; no Streamlit. Colours are Okabe–Ito (from
:data:`~sdofweb.app.charts._base.COLOURS`, :data:`~sdofweb.app.charts._base.FAMILY_COLOURS`), paired
with line dashes or marker symbols so that no curve is told apart by colour alone. Every axis title
carries its unit and every hover its units. Figures are built from plain dicts without Plotly's
per-property validation (the tests rebuild them with validation on)."""

from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np
import plotly.graph_objects as go

from sdofweb.app.charts import _base as base
from sdofweb.app.charts._base import COLOURS, FONT_SIZE
from sdofweb.excitation import Forcing, HarmonicResponse, RandomResponseSpectra
from sdofweb.friction import DecayComparison, FrictionResponse
from sdofweb.hysteretic import DampingLoop
from sdofweb.response import Response

__all__ = [
    "MAX_POINTS",
    "decay_figure",
    "excitation_figure",
    "friction_figure",
    "harmonics_figure",
    "hysteretic_frequency_figure",
    "loops_figure",
    "random_psd_figure",
    "springs_figure",
]

#: Most samples of a record drawn: a longer record is drawn from its start to this many samples
#: (thinning it instead would alias a lightly damped response into false beats).
MAX_POINTS = 2048


def _finite(values: np.ndarray) -> np.ndarray:
    """NaN (a gap in the curve) where a value is infinite: JSON and plotly.js have no infinity."""
    return np.where(np.isfinite(values), values, np.nan)


def _vertical(
    x: float, colour: str, text: str, *, xref: str = "x", log: bool = False, side: str = "right"
) -> tuple[dict, dict]:
    """A dotted vertical line across the plot at ``x`` and its label just above the plot area.

    Above the plot area the label never covers a curve; ``side`` ("left" or "right") is the
    side of the line it stands on. On a logarithmic axis (``log``) an annotation is placed by
    log10 of its position, a shape by the position itself.
    """
    line = {
        "type": "line",
        "xref": xref,
        "yref": "paper",
        "x0": x,
        "x1": x,
        "y0": 0.0,
        "y1": 1.0,
        "line": {"color": colour, "dash": "dot", "width": 2},
    }
    label = {
        "x": math.log10(x) if log else x,
        "y": 1.0,
        "xref": xref,
        "yref": "paper",
        "text": text,
        "showarrow": False,
        "xanchor": "right" if side == "left" else "left",
        "yanchor": "bottom",
        "font": {"size": FONT_SIZE - 2, "color": colour},
    }
    return line, label


def springs_figure(
    stiffnesses: Sequence[float], *, series: float, parallel: float, height: int = 420
) -> go.Figure:
    """Each spring's stiffness beside the series and parallel equivalents.

    Parameters
    ----------
    stiffnesses : sequence of float
        The springs k₁, k₂, ... in N/m.
    series : float
        1 / Σ(1/kᵢ) in N/m.
    parallel : float
        Σ kᵢ in N/m.
    height : int
        Figure height in px.

    Returns
    -------
    plotly.graph_objects.Figure
        Traces: the springs, the series equivalent, the parallel equivalent (bars).
    """
    names = [f"k{i + 1}" for i in range(len(stiffnesses))]
    bars = (
        (names, np.asarray(stiffnesses, dtype=float), "each spring kᵢ", COLOURS["x"], ""),
        (["series"], np.array([series]), "series: 1/Σ(1/kᵢ), below the softest", COLOURS["v"], "/"),
        (["parallel"], np.array([parallel]), "parallel: Σ kᵢ", COLOURS["a"], "x"),
    )
    traces = [
        {
            "type": "bar",
            "x": x,
            "y": y,
            "name": name,
            "marker": {"color": colour, "pattern": {"shape": pattern}},
            # The unit under the number: one line was wider than a phone's bar (11000 N/m cut).
            "texttemplate": "%{y:.5~g}<br>N/m",
            "textposition": "outside",
            "cliponaxis": False,
            "hovertemplate": "%{x}: %{y:.6g} N/m<extra></extra>",
        }
        for x, y, name, colour, pattern in bars
    ]
    layout = base.layout(
        height,
        xaxis=base.axis("spring (–)", type="category"),
        yaxis=base.axis("stiffness k (N/m)", rangemode="tozero"),
        showlegend=True,
        uniformtext={"minsize": FONT_SIZE - 4, "mode": "show"},
    )
    return base.figure(traces, layout)


def friction_figure(motion: FrictionResponse, *, dead_band: float, height: int = 440) -> go.Figure:
    """Displacement under dry friction, its stops, its resting place and the sticking band.

    Parameters
    ----------
    motion : FrictionResponse
        From :func:`sdofweb.friction.coulomb_free_response` (t in s, x in m).
    dead_band : float
        F_s / k in m: a mass at rest with |x| at most this stays put.
    height : int
        Figure height in px.

    Returns
    -------
    plotly.graph_objects.Figure
        Traces: displacement x, the stops within the window (exact zeros of v), the resting
        position, then the two edges ±F_s/k of the sticking band.
    """
    t = motion.t
    end = float(t[-1]) if t.size else 0.0
    shown = motion.stop_times <= end
    traces = [
        base.line(t, motion.x, "displacement x", COLOURS["x"], "t = %{x:.4g} s<br>x = %{y:.4g} m"),
        {
            "type": "scatter",
            "x": motion.stop_times[shown],
            "y": motion.stop_positions[shown],
            "mode": "markers",
            "name": "stops (v = 0, exact)",
            "marker": {"color": COLOURS["v"], "size": 11, "symbol": "diamond"},
            "hovertemplate": "stop at t = %{x:.5g} s<br>x = %{y:.5g} m<extra></extra>",
        },
    ]
    if math.isfinite(motion.rest_time) and motion.rest_time <= end:
        traces.append(
            {
                "type": "scatter",
                "x": np.array([motion.rest_time]),
                "y": np.array([motion.final_position]),
                "mode": "markers",
                "name": "comes to rest (sticks)",
                "marker": {"color": COLOURS["a"], "size": 18, "symbol": "star"},
                "hovertemplate": "rest from t = %{x:.5g} s<br>x = %{y:.5g} m<extra></extra>",
            }
        )
    edges = np.array([0.0, end])
    for sign, show in ((1.0, True), (-1.0, False)):
        traces.append(
            base.line(
                edges,
                np.full(2, sign * dead_band),
                "sticking band |x| ≤ F_s/k",
                COLOURS["family"],
                "|x| ≤ F_s/k = %{y:.4g} m<extra></extra>",
                dash="dash",
                width=2,
                legendgroup="band",
                showlegend=show,
            )
        )
    layout = base.layout(
        height, xaxis=base.axis("time t (s)"), yaxis=base.axis("displacement x (m)", zeroline=True)
    )
    return base.figure(traces, layout)


def decay_figure(comparison: DecayComparison, *, loss_per_cycle: float, height: int = 420):
    """Amplitude after each cycle: linear under dry friction, exponential under viscous damping.

    Parameters
    ----------
    comparison : DecayComparison
        From :func:`sdofweb.friction.coulomb_decay_comparison`.
    loss_per_cycle : float
        4F/k in m, the amplitude lost per cycle to friction (named in the legend).
    height : int
        Figure height in px.

    Returns
    -------
    plotly.graph_objects.Figure
        Traces: the dry-friction amplitudes, then the equivalent viscous ones.
    """
    cycles = comparison.cycles
    traces = [
        base.line(
            cycles,
            comparison.coulomb,
            f"dry friction: straight line, −4F/k = −{loss_per_cycle:.3g} m per cycle",
            COLOURS["v"],
            "cycle %{x}<br>amplitude %{y:.4g} m<extra>dry friction</extra>",
            mode="lines+markers",
            marker={"symbol": "square", "size": 9},
        ),
        base.line(
            cycles,
            comparison.viscous,
            f"equivalent viscous c_eq = {comparison.c_equivalent:.3g} N·s/m: exponential",
            COLOURS["x"],
            "cycle %{x}<br>amplitude %{y:.4g} m<extra>viscous</extra>",
            dash="dash",
            mode="lines+markers",
            marker={"symbol": "circle-open", "size": 10},
        ),
    ]
    layout = base.layout(
        height,
        xaxis=base.axis("cycles n after release (–)", dtick=1 if cycles.size <= 16 else None),
        yaxis=base.axis("amplitude after n cycles (m)", rangemode="tozero"),
    )
    return base.figure(traces, layout)


def hysteretic_frequency_figure(
    omega: np.ndarray,
    *,
    k: float,
    hysteretic: np.ndarray,
    viscous: np.ndarray,
    viscous_label: str,
    omega_now: float | None = None,
    omega_n: float,
    height: int = 500,
) -> go.Figure:
    """Dynamic amplification k|H| (log) and phase lag of hysteretic and viscous damping against ω.

    Parameters
    ----------
    omega : numpy.ndarray
        Circular frequencies in rad/s.
    k : float
        Stiffness in N/m (k|H| is dimensionless).
    hysteretic : numpy.ndarray
        Receptance 1/(k(1 + iη) − mω²) in m/N, shaped like ``omega``.
    viscous : numpy.ndarray
        Receptance 1/(k − mω² + icω) of the viscous comparison in m/N.
    viscous_label : str
        Legend name of the viscous system (its c and ζ).
    omega_now : float, optional
        Forcing frequency in rad/s, marked by a dotted line.
    omega_n : float
        Natural frequency √(k/m) in rad/s, marked.
    height : int
        Figure height in px.

    Returns
    -------
    plotly.graph_objects.Figure
        Traces: hysteretic k|H|, viscous k|H| (top, y), hysteretic lag, viscous lag (bottom, y2).
    """
    traces = []
    curves = (
        ("hysteretic k(1 + iη)", hysteretic, COLOURS["v"], "solid"),
        (viscous_label, viscous, COLOURS["x"], "dash"),
    )
    for suffix, show in (("", True), ("2", False)):
        for name, receptance, colour, dash in curves:
            if suffix == "":
                values = _finite(k * np.abs(receptance))
                hover = "ω = %{x:.4g} rad/s<br>k|H| = %{y:.4g}"
            else:
                values = np.degrees(-np.angle(receptance))
                hover = "ω = %{x:.4g} rad/s<br>ψ = %{y:.4g}°"
            traces.append(
                base.line(
                    omega,
                    values,
                    name,
                    colour,
                    f"{hover}<extra>{name}</extra>",
                    dash=dash,
                    xaxis=f"x{suffix}",
                    yaxis=f"y{suffix}",
                    legendgroup=name,
                    showlegend=show,
                )
            )
    shapes, annotations = [], []
    marks = [(omega_n, COLOURS["family"], "ωn")]
    if omega_now is not None:  # the lower frequency labelled on its left, the higher on its right
        marks.insert(omega_now > omega_n, (omega_now, COLOURS["a"], "ω"))
    for (x, colour, text), side in zip(marks, ("left", "right"), strict=False):
        for xref in ("x", "x2"):
            line, label = _vertical(x, colour, text, xref=xref, side=side)
            shapes.append(line)
            if xref == "x":
                annotations.append(label)
    layout = base.layout(
        height,
        xaxis=base.axis("", anchor="y", showticklabels=False),
        yaxis=base.axis(
            "amplification k|H| (–)", type="log", domain=[0.45, 1.0], tickvals=base.LOG_TICKS
        ),
        xaxis2=base.axis("forcing frequency ω (rad/s)", anchor="y2", matches="x"),
        yaxis2=base.axis(
            "phase lag ψ (°)", domain=[0.0, 0.36], range=[0.0, 180.0], dtick=45, zeroline=True
        ),
        shapes=shapes,
        annotations=annotations,
    )
    return base.figure(traces, layout)


def loops_figure(loops: Sequence[tuple[str, DampingLoop]], *, height: int = 520) -> go.Figure:
    """Element force against displacement over one steady period: ellipses whose area is the loss.

    Parameters
    ----------
    loops : sequence of (str, DampingLoop)
        Each loop with its legend name, from :func:`sdofweb.hysteretic.damping_loop`.
    height : int
        Figure height in px.

    Returns
    -------
    plotly.graph_objects.Figure
        One closed trace per loop (customdata: t in s), then the spring line k x of the first.
    """
    styles = ((COLOURS["v"], "solid"), (COLOURS["x"], "dash"), (COLOURS["a"], "dot"))
    traces = [
        base.line(
            loop.x,
            loop.force,
            name,
            colour,
            "x = %{x:.4g} m<br>force = %{y:.4g} N<br>t = %{customdata:.4g} s"
            f"<extra>{name}</extra>",
            dash=dash,
            customdata=loop.t,
        )
        for (name, loop), (colour, dash) in zip(loops, styles, strict=False)
    ]
    if loops:
        first = loops[0][1]
        ends = np.array([np.argmin(first.x), np.argmax(first.x)])
        traces.append(
            base.line(
                first.x[ends],
                first.elastic_force[ends],
                "spring force k x alone (no loss)",
                COLOURS["family"],
                "x = %{x:.4g} m<br>k x = %{y:.4g} N<extra></extra>",
                dash="dot",
                width=2,
            )
        )
    layout = base.layout(
        height,
        xaxis=base.axis("displacement x (m)", zeroline=True),
        yaxis=base.axis("element force, spring + damping (N)", zeroline=True),
    )
    return base.figure(traces, layout)


def _force_path(forcing: Forcing) -> tuple[np.ndarray, np.ndarray]:
    """Times and forces that draw each jump as a vertical step: (t, f(t⁻)), (t, f(t⁺)) pairs."""
    shown = slice(0, MAX_POINTS)
    t, before, after = forcing.t[shown], forcing.before[shown], forcing.after[shown]
    return np.repeat(t, 2), np.column_stack((before, after)).ravel()


def excitation_figure(
    forcing: Forcing,
    response: Response,
    *,
    steady: HarmonicResponse | None = None,
    height: int = 500,
) -> go.Figure:
    """The force (top) and the exact sampled response (bottom) on one time axis.

    Parameters
    ----------
    forcing : Forcing
        The force (N), drawn with its jumps; exact impulses are drawn as stems labelled in N·s.
        Of a record longer than :data:`MAX_POINTS` samples, the first :data:`MAX_POINTS` are drawn.
    response : Response
        The response to it (t in s, x in m).
    steady : HarmonicResponse, optional
        The steady response built from the Fourier series, drawn dashed over the response.
    height : int
        Figure height in px.

    Returns
    -------
    plotly.graph_objects.Figure
        Traces: force f(t) (x, y), displacement x (x2, y2), then the steady response if given,
        then the impulse stems if any.
    """
    path_t, path_f = _force_path(forcing)
    keep = slice(0, MAX_POINTS)
    traces = [
        base.line(
            path_t, path_f, "force f(t)", COLOURS["forcing"], "t = %{x:.4g} s<br>f = %{y:.4g} N"
        ),
        base.line(
            response.t[keep],
            response.x[keep],
            "displacement x (exact discretisation)",
            COLOURS["x"],
            "t = %{x:.4g} s<br>x = %{y:.4g} m<extra>response</extra>",
            xaxis="x2",
            yaxis="y2",
        ),
    ]
    if steady is not None:
        traces.append(
            base.line(
                steady.t[keep],
                steady.x[keep],
                f"steady response from {steady.orders.size} harmonics",
                COLOURS["v"],
                "t = %{x:.4g} s<br>x_steady = %{y:.4g} m<extra>Fourier sum</extra>",
                dash="dash",
                xaxis="x2",
                yaxis="y2",
            )
        )
    kicks = np.flatnonzero(forcing.impulses[keep])
    if kicks.size:
        traces.append(
            {
                "type": "bar",
                "x": forcing.t[kicks],
                "y": forcing.impulses[kicks],
                "width": 0.01 * max(float(forcing.t[-1] - forcing.t[0]), 1e-300),
                "name": "impulse (N·s, exact)",
                "marker": {"color": COLOURS["v"]},
                "yaxis": "y3",
                "hovertemplate": "t = %{x:.4g} s<br>impulse = %{y:.4g} N·s<extra></extra>",
            }
        )
    layout = base.layout(
        height,
        xaxis=base.axis("", anchor="y", showticklabels=False),
        yaxis=base.axis("force f (N)", domain=[0.58, 1.0], zeroline=True),
        xaxis2=base.axis("time t (s)", anchor="y2", matches="x"),
        yaxis2=base.axis("displacement x (m)", domain=[0.0, 0.5], zeroline=True),
        bargap=0.0,
    )
    if kicks.size:  # both axes symmetric about 0, so that the stems rise from f = 0
        force_axis, kick_axis = base.symmetric_axes(
            [
                float(np.max(np.abs(path_f), initial=0.0)),
                float(np.max(np.abs(forcing.impulses[keep]))),
            ]
        )
        layout["yaxis"].update(force_axis)
        layout["yaxis3"] = base.axis(
            "impulse (N·s)",
            overlaying="y",
            side="right",
            showgrid=False,
            zeroline=False,
            **kick_axis,
        )
        layout["margin"]["r"] = 90
    return base.figure(traces, layout)


def random_psd_figure(
    spectra: RandomResponseSpectra, *, f_n: float, bandwidth: float, height: int = 520
) -> go.Figure:
    """Welch PSD of the response beside |H|² × the force's PSD, log-log, f_n and the band marked.

    Parameters
    ----------
    spectra : RandomResponseSpectra
        From :func:`sdofweb.excitation.random_response_spectra`.
    f_n : float
        Natural frequency in Hz, marked.
    bandwidth : float
        Upper edge of the force's flat band in Hz, marked.
    height : int
        Figure height in px.

    Returns
    -------
    plotly.graph_objects.Figure
        Traces: the measured (Welch) response PSD, then the prediction, over
        0 < f <= 2 × bandwidth.
    """
    positive = (spectra.frequency > 0.0) & (spectra.frequency <= 2.0 * bandwidth)
    f = spectra.frequency[positive]
    traces = [
        base.line(
            f,
            spectra.response_psd[positive],
            "response PSD S_x (Welch, this record)",
            COLOURS["x"],
            "f = %{x:.4g} Hz<br>S_x = %{y:.4g} m²/Hz<extra>Welch</extra>",
        ),
        base.line(
            f,
            spectra.predicted_psd[positive],
            "|H|² × force PSD S_f (prediction)",
            COLOURS["v"],
            "f = %{x:.4g} Hz<br>|H|² S_f = %{y:.4g} m²/Hz<extra>prediction</extra>",
            dash="dash",
        ),
    ]
    shapes, annotations = [], []
    for x, colour, text in (
        (f_n, COLOURS["family"], "f_n"),
        (bandwidth, COLOURS["a"], "band edge"),
    ):
        line, label = _vertical(x, colour, text, log=True)
        shapes.append(line)
        annotations.append(label)
    finite = spectra.predicted_psd[positive][np.isfinite(spectra.predicted_psd[positive])]
    top = float(np.max(finite, initial=0.0))
    yaxis = {"type": "log", "exponentformat": "power", "dtick": 1}
    if top > 0.0:  # six decades below the peak: the Welch leakage beyond the band is not shown
        yaxis["range"] = [math.log10(top) - 6.0, math.log10(top) + 0.5]
    layout = base.layout(
        height,
        xaxis=base.axis("frequency f (Hz)", type="log", tickvals=base.LOG_TICKS),
        yaxis=base.axis("displacement PSD (m²/Hz)", **yaxis),
        shapes=shapes,
        annotations=annotations,
    )
    return base.figure(traces, layout)


def harmonics_figure(response: HarmonicResponse, *, omega_n: float, height: int = 560) -> go.Figure:
    """Bars of each harmonic's force amplitude (top) and displacement amplitude (bottom).

    Parameters
    ----------
    response : HarmonicResponse
        From :func:`sdofweb.excitation.periodic_steady_response`.
    omega_n : float
        Natural frequency in rad/s: the harmonic number ωn/ω at which it lies is marked.
    height : int
        Figure height in px.

    Returns
    -------
    plotly.graph_objects.Figure
        Traces: force amplitudes (x, y), displacement amplitudes (x2, y2); customdata jω in rad/s.
    """
    panels = (
        ("", response.force_amplitudes, "force harmonic F_j (N)", COLOURS["forcing"], "N", ""),
        ("2", response.amplitudes, "response X_j = |H(jω)| F_j (m)", COLOURS["x"], "m", "/"),
    )
    traces = [
        {
            "type": "bar",
            "x": response.orders,
            "y": values,
            "customdata": response.omegas,
            "name": name,
            "marker": {"color": colour, "pattern": {"shape": pattern}},
            "xaxis": f"x{suffix}",
            "yaxis": f"y{suffix}",
            "hovertemplate": f"harmonic j = %{{x}}, jω = %{{customdata:.4g}} rad/s"
            f"<br>amplitude %{{y:.4g}} {unit}<extra></extra>",
        }
        for suffix, values, name, colour, unit, pattern in panels
    ]
    shapes, annotations = [], []
    fundamental = response.omegas[0] / response.orders[0] if response.orders.size else 0.0
    if fundamental > 0.0:
        position = omega_n / fundamental
        for xref in ("x", "x2"):
            line, label = _vertical(position, COLOURS["v"], f"ωn = {position:.3g} ω", xref=xref)
            shapes.append(line)
            if xref == "x":
                annotations.append(label)
    layout = base.layout(
        height,
        xaxis=base.axis("", anchor="y", showticklabels=False),
        yaxis=base.axis("force amplitude F_j (N)", domain=[0.56, 1.0], rangemode="tozero"),
        xaxis2=base.axis("harmonic number j (frequency jω) (–)", anchor="y2", matches="x", dtick=1),
        yaxis2=base.axis("displacement amplitude X_j (m)", domain=[0.0, 0.44], rangemode="tozero"),
        shapes=shapes,
        annotations=annotations,
        bargap=0.35,
    )
    return base.figure(traces, layout)
