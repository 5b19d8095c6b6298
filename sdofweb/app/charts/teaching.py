"""Plotly figures of the teaching pages: damping regimes, the s-plane, forced phenomena,
transmissibility, energy and the phase plane (the animated mechanism is in
:mod:`sdofweb.app.charts.animation`).

Core results in, ``go.Figure`` out; no Streamlit. Colours are Okabe–Ito (from
:data:`sdofweb.app.charts._base.COLOURS`), every axis title carries its unit and every hover its
units. Figures are built from plain dicts without Plotly's per-property validation (the tests
rebuild them with validation on)."""

from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np
import plotly.graph_objects as go

from sdofweb.app.charts import _base as base
from sdofweb.app.charts import sweep
from sdofweb.app.charts._base import COLOURS, DASHES, FAMILY_COLOURS, FONT_SIZE
from sdofweb.app.charts._time import forced_part_names
from sdofweb.energy import EnergyBalance
from sdofweb.oscillator import Oscillator
from sdofweb.phenomena import DecrementReading, RegimeCurve, RootLocus
from sdofweb.response import ForcedResponse, Response
from sdofweb.transmissibility import transmissibility, unbalance_ratio

__all__ = [
    "FORCED_SWEEP_SAMPLES",
    "REGIME_SWEEP_ZETAS",
    "RESONANCE_BAND",
    "SMOOTH_SAMPLES",
    "SWEEP_BETAS",
    "TRANSMISSIBILITY_POINTS",
    "base_excitation_figure",
    "decrement_figure",
    "energy_figure",
    "forced_figure",
    "phase_lag_figure",
    "phase_portrait_figure",
    "regimes_figure",
    "root_locus_figure",
    "transmissibility_figure",
]

#: Points per curve of the transmissibility family, evenly spread over the β range drawn ...
TRANSMISSIBILITY_POINTS = 160
#: ... and added within ±RESONANCE_BAND of β = 1, where the lightly damped curves peak, 0.01 apart.
RESONANCE_BAND = 0.3


def _x_hover(label: str) -> str:
    return f"t = %{{x:.4g}} s<br>x = %{{y:.4g}} m<extra>{label}</extra>"


def _on_time_axis(trace: dict, t: np.ndarray) -> dict:
    """``trace`` against ``t`` (s): by ``x0`` and ``dx`` when evenly spaced (half the JSON)."""
    del trace["x"]
    trace.update(base.time_axis(t))
    return trace


#: Damping ratios the regimes figure's chart slider steps through.
REGIME_SWEEP_ZETAS = (
    0.0,
    0.05,
    0.1,
    0.15,
    0.2,
    0.3,
    0.4,
    0.5,
    0.6,
    0.7,
    0.8,
    0.9,
    1.0,
    1.2,
    1.5,
    2.0,
    3.0,
    5.0,
)
#: Frequency ratios the forced figure's chart slider steps through, dense about resonance.
SWEEP_BETAS = (
    0.2,
    0.4,
    0.6,
    0.7,
    0.8,
    0.85,
    0.9,
    0.95,
    0.98,
    1.0,
    1.02,
    1.05,
    1.1,
    1.2,
    1.3,
    1.5,
    2.0,
    2.5,
)

#: Samples of each swept forced curve: fewer than other sweeps, since the forced chart also
#: carries the steady and transient parts, the force and the envelopes.
FORCED_SWEEP_SAMPLES = 401


def _swept_curve(
    t: np.ndarray, x: np.ndarray, name: str, hover: str, colour: str = sweep.SWEEP_COLOUR
) -> dict:
    """The chart slider's curve: thick, dotted, against evenly spaced t (s)."""
    curve = base.line(t, x.astype(np.float32), name, colour, hover, dash="dot", width=4)
    return _on_time_axis({**curve, "meta": sweep.SWEPT_META}, t)


def regimes_figure(
    curves: Sequence[RegimeCurve],
    *,
    swept: Sequence[RegimeCurve] = (),
    zeta_now: float | None = None,
    height: int = base.MAIN_HEIGHT,
) -> go.Figure:
    """Displacements of the under-, critically and overdamped systems overlaid against time.

    Parameters
    ----------
    curves : sequence of RegimeCurve
        From :func:`sdofweb.phenomena.damping_regimes`; each legend names its regime, ζ and c.
    swept : sequence of RegimeCurve, optional
        The same system at each ζ of the slider's steps (:data:`REGIME_SWEEP_ZETAS` with the
        sidebar's ζ among them), in increasing ζ, on evenly spaced times: a chart slider then
        steps a dotted curve through them in the browser (frames ``"zeta i"``).
    zeta_now : float, optional
        The sidebar's ζ: its curve among ``curves`` is drawn thicker, its legend entry starts
        "this system:" on a line of its own (the entry fits a phone's width); the slider starts
        at the nearest step and its read-out names it. At a step that reads the same
        (:func:`sweep.steps_with` puts ζ among the steps), the swept curve is left empty until
        the slider moves.
    height : int
        Figure height in px.

    Returns
    -------
    plotly.graph_objects.Figure
        One trace per curve, in order: x in m against t in s; then the swept curve, if any.
    """
    traces = []
    for i, c in enumerate(curves):
        mine = zeta_now is not None and math.isclose(c.oscillator.zeta, zeta_now, rel_tol=1e-9)
        traces.append(
            _on_time_axis(
                base.line(
                    c.response.t,
                    c.response.x,
                    f"this system:<br>{c.label}" if mine else c.label,
                    FAMILY_COLOURS[i % len(FAMILY_COLOURS)],
                    _x_hover(f"ζ = {c.oscillator.zeta:.3g}"),
                    dash="solid" if mine else DASHES[(i + 1) % len(DASHES)],
                    width=4.0 if mine else 2.0,
                ),
                c.response.t,
            )
        )
    layout = base.layout(
        height, xaxis=base.axis("time t (s)"), yaxis=base.axis("displacement x (m)", zeroline=True)
    )
    if not swept:
        return base.figure(traces, layout)
    zetas = [c.oscillator.zeta for c in swept]
    active = sweep.nearest(zetas, zeta_now if zeta_now is not None else zetas[0])
    data = [[{"y": c.response.x.astype(np.float32)}] for c in swept]
    if zeta_now is not None and sweep.reads_the_same(zetas[active], zeta_now):
        data = sweep.hide_at(data, active)  # at the sidebar's ζ: the system's own curve alone
    t = swept[active].response.t
    traces.append(
        _swept_curve(
            t, data[active][0]["y"], "chart slider's ζ (below; not saved)", _x_hover("slider")
        )
    )
    extent = max(float(np.max(np.abs(c.response.x), initial=0.0)) for c in (*curves, *swept))
    layout["yaxis"]["range"] = [-1.1 * extent, 1.1 * extent] if extent else None
    layout["sliders"] = [
        sweep.slider(
            "zeta",
            zetas,
            active=active,
            symbol="ζ",
            sidebar_value=zeta_now if zeta_now is not None else zetas[active],
        )
    ]
    layout["margin"]["b"] += sweep.SLIDER_MARGIN
    return base.figure(traces, layout, sweep.frames("zeta", [len(traces) - 1], data))


def root_locus_figure(locus: RootLocus, osc: Oscillator, *, height: int = 520) -> go.Figure:
    """The s-plane: the roots' locus as c grows, the half circle |s| = ωn, Re s <= 0, on which
    the underdamped roots lie, and the current roots.

    Parameters
    ----------
    locus : RootLocus
        From :func:`sdofweb.phenomena.root_locus`.
    osc : Oscillator
        The current system, whose roots are marked.
    height : int
        Figure height in px.

    Returns
    -------
    plotly.graph_objects.Figure
        Traces: the half circle |s| = ωn, the locus (both branches, c in the hover), the double
        root at c = c_c, the current roots (Re s in 1/s, Im s in rad/s).
    """
    omega_n = locus.omega_n
    # Only Re s <= 0: the roots of a system with c >= 0 never leave it, and the axis shows a strip
    # of the right half-plane (to 0.4 ωn) where the rest of the circle would stand out as stubs.
    angle = np.linspace(0.5 * math.pi, 1.5 * math.pi, 91)
    hover = "Re s = %{x:.4g} 1/s<br>Im s = %{y:.4g} rad/s"
    branches = np.concatenate((locus.first, [np.nan], locus.second))
    c_values = np.concatenate((locus.c, [np.nan], locus.c))
    current = np.array(osc.roots)
    traces = [
        base.line(
            omega_n * np.cos(angle),
            omega_n * np.sin(angle),
            f"circle |s| = ωn = {omega_n:.4g} rad/s",
            COLOURS["family"],
            hover + "<extra>|s| = ωn</extra>",
            dash="dot",
            width=1.5,
        ),
        base.line(
            branches.real,
            branches.imag,
            f"roots as c runs 0 → {locus.c[-1]:.3g} N·s/m",
            COLOURS["x"],
            hover + "<br>c = %{customdata:.4g} N·s/m<extra>root locus</extra>",
            customdata=c_values,
        ),
        {
            "type": "scatter",
            "x": np.array([-omega_n]),
            "y": np.array([0.0]),
            "mode": "markers",
            "name": f"c = c_c = {locus.c_critical:.4g} N·s/m: double root −ωn",
            "marker": {"color": COLOURS["a"], "size": 14, "symbol": "x-thin", "line": {"width": 3}},
            "hovertemplate": hover + "<extra>critical damping</extra>",
        },
        {
            "type": "scatter",
            "x": current.real,
            "y": current.imag,
            "mode": "markers",
            "name": f"this system: c = {osc.c:.4g} N·s/m, ζ = {osc.zeta:.3g}",
            "marker": {"color": COLOURS["v"], "size": 16, "symbol": "circle"},
            "hovertemplate": hover + "<extra>current roots</extra>",
        },
    ]
    left = min(-2.5 * omega_n, 1.15 * float(current.real.min()))
    layout = base.layout(
        height,
        xaxis=base.axis("real part Re s (1/s)", range=[left, 0.4 * omega_n], zeroline=True),
        yaxis=base.axis(
            "imaginary part Im s (rad/s)",
            range=[-1.3 * omega_n, 1.3 * omega_n],
            zeroline=True,
            scaleanchor="x",
            scaleratio=1.0,
        ),
    )
    return base.figure(traces, layout)


def decrement_figure(
    response: Response, reading: DecrementReading, *, height: int = 460
) -> go.Figure:
    """The free response with its successive positive peaks marked, δ per pair in the hover.

    Parameters
    ----------
    response : Response
        The plotted free response (t in s, x in m).
    reading : DecrementReading
        From :func:`sdofweb.phenomena.log_decrement_reading` on the same response.
    height : int
        Figure height in px.

    Returns
    -------
    plotly.graph_objects.Figure
        Traces: displacement x, then the peaks (customdata: the δ measured from this peak to the
        next, NaN for the last).
    """
    measured = np.concatenate((reading.measured, [np.nan]))[: reading.peak_t.size]
    traces = [
        base.line(response.t, response.x, "displacement x", COLOURS["x"], _x_hover("x")),
        {
            "type": "scatter",
            "x": reading.peak_t,
            "y": reading.peak_x,
            "customdata": measured,
            "mode": "markers",
            "name": "peaks x_i (exact zeros of v)",
            "marker": {"color": COLOURS["v"], "size": 12, "symbol": "triangle-down"},
            "hovertemplate": "t_i = %{x:.5g} s<br>x_i = %{y:.5g} m"
            "<br>ln(x_i/x_i+1) = %{customdata:.6g}<extra>peak</extra>",
        },
    ]
    layout = base.layout(
        height, xaxis=base.axis("time t (s)"), yaxis=base.axis("displacement x (m)", zeroline=True)
    )
    return base.figure(traces, layout)


#: Samples of the smooth curves of the forced chart: the envelopes, and the force's sine unless it
#: has more than SMOOTH_SAMPLES / 20 periods (then 20 a period).
SMOOTH_SAMPLES = 401


def _sine_times(t: np.ndarray, omega: float) -> np.ndarray:
    """Evenly spaced times in s over ``t``'s span for drawing sin(ωt): 20 a period, at least
    SMOOTH_SAMPLES and never more than ``t`` has."""
    periods = omega * (t[-1] - t[0]) / (2.0 * math.pi) if t.size else 0.0
    count = min(t.size, max(SMOOTH_SAMPLES, math.ceil(20 * periods) + 1))
    return np.linspace(t[0], t[-1], count) if t.size else t


def forced_figure(
    response: ForcedResponse,
    *,
    P0: float,
    omega: float,
    envelope: tuple[np.ndarray, str] | None = None,
    events: Sequence[tuple[float, str]] = (),
    swept: Sequence[Response] = (),
    betas: Sequence[float] = SWEEP_BETAS,
    beta_now: float | None = None,
    resonant: bool = False,
    damped: bool = True,
    height: int = base.MAIN_HEIGHT,
) -> go.Figure:
    """Total, steady and transient displacement on one time axis, with the force on a second axis.

    Parameters
    ----------
    response : ForcedResponse
        The response to P0 sin(ωt) (t in s, x in m).
    P0 : float
        Force amplitude in N.
    omega : float
        Forcing frequency in rad/s.
    envelope : tuple, optional
        ``(values, name)``: an envelope in m sampled at ``response.t``, drawn as ±values.
    events : sequence of (float, str)
        Times in s marked by vertical dotted lines with a label (beat maxima, 95 % build-up...).
    swept : sequence of Response, optional
        The total response at each β = ω/ωn of ``betas`` (same P0, x0, v0), on evenly spaced
        times: a chart slider then steps a dotted curve through them in the browser (frames
        ``"beta i"``), the displacement axis following each curve's size.
    betas : sequence of float
        The frequency ratios of ``swept``, one per curve, increasing: :data:`SWEEP_BETAS` with
        the sidebar's β among them (:func:`sweep.steps_with`).
    beta_now : float, optional
        The sidebar's β: the slider starts at the nearest step and its read-out names it; at a
        step that reads the same, the swept curve is left empty until the slider moves.
    resonant : bool
        The forcing is at undamped resonance (:func:`sdofweb.frequency.undamped_resonance`):
        ``response.steady`` is then no steady state but the particular solution growing as t,
        and its legend says so (:data:`sdofweb.app.charts._time.RESONANT_TERM`).
    damped : bool
        Whether c > 0: without damping the parts are named forced and free, not steady and
        transient (:func:`sdofweb.app.charts._time.forced_part_names`).
    height : int
        Figure height in px.

    Returns
    -------
    plotly.graph_objects.Figure
        Traces: total x, steady x (or the resonant term), transient x, force P(t) (right axis,
        N), then ± envelope, then the swept curve, if any.
    """
    t = response.t
    force_t = _sine_times(t, omega)
    total, particular, free = forced_part_names(damped=damped, resonant=resonant)
    traces = [
        base.line(t, response.x, total, COLOURS["x"], _x_hover("total")),
        base.line(
            t,
            response.steady.x,
            particular,
            COLOURS["steady"],
            _x_hover("x_p"),
            dash="dash",
            width=2,
        ),
        base.line(
            t,
            response.transient.x,
            free,
            COLOURS["transient"],
            _x_hover("free part"),
            dash="dot",
            width=2,
        ),
        base.line(
            force_t,
            P0 * np.sin(omega * force_t),
            f"force P = {P0:.3g} sin({omega:.3g} t) N (right axis)",
            COLOURS["forcing"],
            "t = %{x:.4g} s<br>P = %{y:.4g} N<extra>force</extra>",
            width=1.5,
            yaxis="y2",
            opacity=0.7,
        ),
    ]
    traces = [_on_time_axis(trace, t) for trace in traces[:3]] + [_on_time_axis(traces[3], force_t)]
    if envelope is not None:
        values, name = envelope
        stride = max(1, math.ceil(t.size / SMOOTH_SAMPLES))
        t_envelope, values = t[::stride], values[::stride]
        for sign, show in ((1.0, True), (-1.0, False)):
            traces.append(
                base.line(
                    t_envelope,
                    sign * values,
                    name,
                    COLOURS["v"],
                    "t = %{x:.4g} s<br>envelope = %{y:.4g} m<extra></extra>",
                    dash="dash",
                    width=2,
                    legendgroup="envelope",
                    showlegend=show,
                )
            )
            traces[-1] = _on_time_axis(traces[-1], t_envelope)
    shapes = [
        {
            "type": "line",
            "xref": "x",
            "yref": "paper",
            "x0": time,
            "x1": time,
            "y0": 0,
            "y1": 1,
            "line": {"color": COLOURS["a"], "dash": "dot", "width": 2},
        }
        for time, _ in events
    ]
    span = [float(t[0]), float(t[-1])] if t.size else None
    middle = 0.5 * (t[0] + t[-1]) if t.size else 0.0
    annotations = [
        {
            "x": time,
            "y": 1.0,
            "xref": "x",
            "yref": "paper",
            "text": label,
            "showarrow": False,
            "yanchor": "top",
            "xanchor": "left" if time <= middle else "right",  # inside the plot, either half
            "font": {"size": FONT_SIZE - 2},
        }
        for time, label in events
    ]
    x_extent = float(np.max(np.abs(response.x), initial=0.0)) or 1.0
    layout = base.layout(
        height,
        # The record's span: autorange would widen the axis to fit the labels' text.
        xaxis=base.axis("time t (s)", range=span),
        yaxis=base.axis(
            "displacement x (m)", zeroline=True, range=[-1.15 * x_extent, 1.15 * x_extent]
        ),
        yaxis2=base.axis(
            "force P (N)",
            overlaying="y",
            side="right",
            showgrid=False,
            range=[-1.15 * abs(P0), 1.15 * abs(P0)] if P0 else None,
            tickvals=abs(P0) * np.array([-1.0, -0.5, 0.0, 0.5, 1.0]) if P0 else None,
            tickformat=".3~g",  # ±P0 itself is labelled: the force amplitude reads off the axis
        ),
        shapes=shapes,
        annotations=annotations,
    )
    layout["margin"]["r"] = 90
    if not swept:
        return base.figure(traces, layout)
    if len(betas) != len(swept):
        raise ValueError(f"betas has {len(betas)} entries for {len(swept)} swept curves")
    active = sweep.nearest(betas, beta_now if beta_now is not None else 1.0)
    data, ranges = [], []
    for curve in swept:
        data.append([{"y": curve.x.astype(np.float32)}])
        extent = max(x_extent, float(np.max(np.abs(curve.x), initial=0.0)))
        ranges.append({"yaxis": {"range": [-1.15 * extent, 1.15 * extent]}})
    if beta_now is not None and f"{betas[active]:.3g}" == f"{beta_now:.3g}":
        data = sweep.hide_at(data, active)  # at the sidebar's β: the system's own curve alone
    t_swept = swept[active].t
    traces.append(
        _swept_curve(
            t_swept,
            data[active][0]["y"],
            "chart slider's β (below; not saved)",
            _x_hover("slider"),
            COLOURS["a"],  # the transient part has the sweep's usual colour here
        )
    )
    layout["yaxis"]["range"] = ranges[active]["yaxis"]["range"]
    layout["sliders"] = [
        sweep.slider(
            "beta",
            betas,
            active=active,
            symbol="β",
            sidebar_value=beta_now if beta_now is not None else SWEEP_BETAS[active],
        )
    ]
    layout["margin"]["b"] += sweep.SLIDER_MARGIN
    return base.figure(traces, layout, sweep.frames("beta", [len(traces) - 1], data, ranges))


def phase_lag_figure(
    *, amplitude: float, lag: float, omega: float, P0: float, height: int = 420
) -> go.Figure:
    """Two forcing periods of P/P0 and x_p/X together, with the time lag ψ/ω marked.

    Parameters
    ----------
    amplitude : float
        Steady amplitude X in m.
    lag : float
        Phase lag ψ in rad, in [0, π].
    omega : float
        Forcing frequency in rad/s, > 0.
    P0 : float
        Force amplitude in N.
    height : int
        Figure height in px.

    Returns
    -------
    plotly.graph_objects.Figure
        Traces: P/P0, x_p/X (both dimensionless, the hover giving N and m), then the lag segment
        from the force's peak at t = π/(2ω) to the displacement's at (π/2 + ψ)/ω.
    """
    t = np.linspace(0.0, 4.0 * math.pi / omega, 401)
    force_peak = 0.5 * math.pi / omega
    x_peak = force_peak + lag / omega
    traces = [
        base.line(
            t,
            np.sin(omega * t),
            "force P/P₀",
            COLOURS["forcing"],
            "t = %{x:.4g} s<br>P/P₀ = %{y:.3f}<br>P = %{customdata:.4g} N<extra>force</extra>",
            customdata=P0 * np.sin(omega * t),
        ),
        base.line(
            t,
            np.sin(omega * t - lag),
            "steady displacement x_p/X",
            COLOURS["x"],
            "t = %{x:.4g} s<br>x_p/X = %{y:.3f}<br>x_p = %{customdata:.4g} m<extra>steady</extra>",
            customdata=amplitude * np.sin(omega * t - lag),
        ),
        {
            "type": "scatter",
            "x": np.array([force_peak, x_peak]),
            "y": np.array([1.08, 1.08]),
            "mode": "lines+markers",
            "name": f"lag ψ/ω = {lag / omega:.3g} s (ψ = {math.degrees(lag):.1f}°)",
            "line": {"color": COLOURS["v"], "width": 3},
            "marker": {
                "symbol": "line-ns",
                "size": 14,
                "line": {"width": 3, "color": COLOURS["v"]},
            },
            "hovertemplate": "t = %{x:.4g} s<extra>peak</extra>",
        },
    ]
    layout = base.layout(
        height,
        xaxis=base.axis("time t (s)"),
        yaxis=base.axis("normalised P/P₀ and x_p/X (–)", range=[-1.25, 1.25], zeroline=True),
    )
    return base.figure(traces, layout)


def transmissibility_figure(
    zetas: Sequence[float],
    *,
    zeta_now: float,
    beta_now: float | None = None,
    beta_range: tuple[float, float] = (0.05, 5.0),
    height: int = 720,
) -> go.Figure:
    """Displacement/force transmissibility and the rotating-unbalance ratio against β, per ζ.

    Parameters
    ----------
    zetas : sequence of float
        The family of damping ratios (dimensionless).
    zeta_now : float
        The current system's ζ, drawn thick on both panels.
    beta_now : float, optional
        The current β = ω/ωn, marked on both panels.
    beta_range : tuple of float
        β range drawn (dimensionless).
    height : int
        Figure height in px.

    Returns
    -------
    plotly.graph_objects.Figure
        Top panel (y): |X/Y| = force transmissibility, log scale; bottom panel (y2):
        m X/(m0 e). Family traces first (top, then bottom), then the current system's two curves.
    """
    low, high = beta_range
    band = np.linspace(1.0 - RESONANCE_BAND, 1.0 + RESONANCE_BAND, 61)
    beta = np.concatenate(
        (
            np.linspace(low, high, TRANSMISSIBILITY_POINTS),
            band[(band > low) & (band < high)],
            [math.sqrt(2.0)],
            [beta_now] if beta_now else [],
        )
    )
    beta = np.unique(beta)
    traces = []
    panels = (
        ("", transmissibility, "|X/Y| = F_T/P₀"),
        ("2", unbalance_ratio, "m X/(m₀ e)"),
    )
    for suffix, ratio, label in panels:
        for i, zeta in enumerate(zetas):
            traces.append(
                base.line(
                    beta,
                    np.where(np.isfinite(v := ratio(zeta, beta)), v, np.nan),
                    f"ζ = {zeta:g}",
                    FAMILY_COLOURS[i % len(FAMILY_COLOURS)],
                    f"β = %{{x:.3g}}<br>{label} = %{{y:.4g}}<extra>ζ = {zeta:g}</extra>",
                    width=1.5,
                    xaxis=f"x{suffix}",
                    yaxis=f"y{suffix}",
                    legendgroup=f"zeta{i}",
                    showlegend=suffix == "",
                )
            )
    for suffix, ratio, label in panels:
        values = ratio(zeta_now, beta)
        traces.append(
            base.line(
                beta,
                np.where(np.isfinite(values), values, np.nan),
                f"this system, ζ = {zeta_now:.3g}",
                COLOURS["v"],
                f"β = %{{x:.4g}}<br>{label} = %{{y:.4g}}<extra>this system</extra>",
                width=4,
                xaxis=f"x{suffix}",
                yaxis=f"y{suffix}",
                legendgroup="now",
                showlegend=suffix == "",
            )
        )
    shapes = [
        {
            "type": "line",
            "xref": "x",
            "yref": "paper",
            "x0": math.sqrt(2.0),
            "x1": math.sqrt(2.0),
            "y0": 0.55,
            "y1": 1.0,
            "line": {"color": COLOURS["family"], "dash": "dot"},
        }
    ]
    if beta_now:
        shapes.append(
            {
                "type": "line",
                "xref": "x",
                "yref": "paper",
                "x0": beta_now,
                "x1": beta_now,
                "y0": 0,
                "y1": 1,
                "line": {"color": COLOURS["v"], "dash": "dash", "width": 2},
            }
        )
    annotations = [
        {
            "x": math.sqrt(2.0),
            "y": 1.0,
            "xref": "x",
            "yref": "paper",
            "text": "β = √2: |X/Y| = 1 for all ζ",
            "showarrow": False,
            "xanchor": "left",
            "yanchor": "top",
            "font": {"size": FONT_SIZE - 2},
        }
    ]
    layout = base.layout(
        height,
        xaxis=base.axis("", anchor="y", showticklabels=False, range=list(beta_range)),
        yaxis=base.axis(
            "transmissibility |X/Y| (–)",
            type="log",
            domain=[0.55, 1.0],
            range=[-1.5, 1.3],
            tickvals=base.LOG_TICKS,  # 0.5 reads 0.5, not Plotly's minor "5"
        ),
        xaxis2=base.axis("frequency ratio β = ω/ωn (–)", anchor="y2", matches="x"),
        yaxis2=base.axis("unbalance m X/(m₀ e) (–)", domain=[0.0, 0.45], range=[0.0, 5.0]),
        shapes=shapes,
        annotations=annotations,
    )
    return base.figure(traces, layout)


def base_excitation_figure(
    response: Response,
    *,
    Y: float,
    omega: float,
    steady_amplitude: float | None = None,
    height: int = 420,
) -> go.Figure:
    """A base moving as y = Y sin(ωt): the base, the mass's absolute motion x and its motion
    relative to the base z = x − y, against t.

    Parameters
    ----------
    response : Response
        The mass's absolute motion (t in s, x in m), from
        :func:`sdofweb.transmissibility.base_excitation_response`.
    Y : float
        Base amplitude in m.
    omega : float
        Base circular frequency in rad/s.
    steady_amplitude : float, optional
        The steady amplitude |X| = |X/Y| Y of x in m, drawn as dotted lines at ±|X|; None where
        there is no steady state (undamped resonance).
    height : int
        Figure height in px.

    Returns
    -------
    plotly.graph_objects.Figure
        Traces: base motion y, absolute x, relative z = x − y (all in m, against t in s), then
        ±|X| if given.
    """
    t = response.t
    y = Y * np.sin(omega * t)

    def hover(symbol: str, label: str) -> str:
        return f"t = %{{x:.4g}} s<br>{symbol} = %{{y:.4g}} m<extra>{label}</extra>"

    traces = [
        base.line(
            t,
            y,
            f"base motion y = {Y:.3g} sin({omega:.3g} t) m",
            COLOURS["forcing"],
            hover("y", "base"),
            width=2,
        ),
        base.line(t, response.x, "absolute x(t) of the mass", COLOURS["x"], hover("x", "absolute")),
        base.line(
            t,
            response.x - y,
            "relative z = x − y (the spring's stretch)",
            COLOURS["transient"],
            hover("z", "relative"),
            dash="dash",
            width=2,
        ),
    ]
    traces = [_on_time_axis(trace, t) for trace in traces]
    if steady_amplitude is not None and t.size:
        for sign, show in ((1.0, True), (-1.0, False)):
            traces.append(
                base.line(
                    t[[0, -1]],
                    np.full(2, sign * steady_amplitude),
                    "steady amplitude ±|X| = |X/Y| Y",
                    COLOURS["steady"],
                    "|X| = %{y:.4g} m<extra></extra>",
                    dash="dot",
                    width=2,
                    legendgroup="steady",
                    showlegend=show,
                )
            )
    layout = base.layout(
        height,
        xaxis=base.axis("time t (s)"),
        yaxis=base.axis("displacement (m)", zeroline=True),
    )
    return base.figure(traces, layout)


def energy_figure(balance: EnergyBalance, *, height: int = base.MAIN_HEIGHT) -> go.Figure:
    """Energies against time, and the balance residual KE + PE + D − W − E0 below.

    Parameters
    ----------
    balance : EnergyBalance
        From :func:`sdofweb.energy.energy_balance`.
    height : int
        Figure height in px.

    Returns
    -------
    plotly.graph_objects.Figure
        Top panel traces: kinetic, potential, KE + PE, dissipated D, input work W, initial E0
        (all J); bottom panel: the residual in J.
    """
    t = balance.t
    hover = "t = %{x:.4g} s<br>%{y:.5g} J<extra>"
    curves = (
        (balance.kinetic, "kinetic ½mv²", COLOURS["v"], "solid", 2),
        (balance.potential, "potential ½kx²", COLOURS["a"], "solid", 2),
        (balance.mechanical, "KE + PE", COLOURS["x"], "solid", 3.5),
        (balance.dissipated, "dissipated D = ∫cv²dt", COLOURS["transient"], "dash", 3),
        (balance.input_work, "work W = ∫Pv dt", COLOURS["forcing"], "dashdot", 3),
    )
    traces = [
        _on_time_axis(
            base.line(t, values, name, colour, hover + name + "</extra>", dash=dash, width=width),
            t,
        )
        for values, name, colour, dash, width in curves
    ]
    ends = t[[0, -1]]
    traces.append(
        base.line(
            ends,
            np.full(2, balance.initial),
            "initial energy E₀",
            COLOURS["family"],
            hover + "initial energy E₀</extra>",
            dash="dot",
            width=2,
        )
    )
    traces.append(
        _on_time_axis(
            base.line(
                t,
                balance.residual,
                "residual (lower panel)",  # short: the legend keeps two columns at 1280 px
                COLOURS["steady"],
                "t = %{x:.4g} s<br>residual = %{y:.3e} J<extra></extra>",
                width=1.5,
                xaxis="x2",
                yaxis="y2",
            ),
            t,
        )
    )
    layout = base.layout(
        height,
        xaxis=base.axis("", anchor="y", showticklabels=False),
        yaxis=base.axis("energy (J)", domain=[0.35, 1.0], zeroline=True),
        xaxis2=base.axis("time t (s)", anchor="y2", matches="x"),
        yaxis2=base.axis(  # a short panel: three ticks at most, or their labels overlap
            "residual (J)", domain=[0.0, 0.24], exponentformat="power", nticks=3
        ),
    )
    return base.figure(traces, layout)


def phase_portrait_figure(
    response: Response,
    *,
    ellipse: tuple[np.ndarray, np.ndarray] | None = None,
    height: int = 520,
) -> go.Figure:
    """The phase portrait: velocity against displacement, start marked, limit ellipse optional.

    Parameters
    ----------
    response : Response
        The motion (x in m, v in m/s).
    ellipse : tuple of numpy.ndarray, optional
        ``(x, v)`` of the steady-state limit cycle, from :func:`sdofweb.energy.steady_ellipse`.
    height : int
        Figure height in px.

    Returns
    -------
    plotly.graph_objects.Figure
        Traces: the trajectory (t in customdata), the start point, then the ellipse if given.
    """
    hover = "x = %{x:.4g} m<br>v = %{y:.4g} m/s"
    traces = [
        base.line(
            response.x,
            response.v,
            "trajectory (x(t), v(t))",
            COLOURS["x"],
            hover + "<br>t = %{customdata:.4g} s<extra>trajectory</extra>",
            customdata=response.t,
        ),
        {
            "type": "scatter",
            "x": response.x[:1],
            "y": response.v[:1],
            "mode": "markers",
            "name": "start (x₀, v₀)",
            "marker": {"color": COLOURS["v"], "size": 14},
            "hovertemplate": hover + "<extra>start</extra>",
        },
    ]
    if ellipse is not None:
        traces.append(
            base.line(
                *ellipse,
                "steady-state limit ellipse (x/X)² + (v/ωX)² = 1",
                COLOURS["forcing"],
                hover + "<extra>limit cycle</extra>",
                dash="dash",
                width=3,
            )
        )
    layout = base.layout(
        height,
        xaxis=base.axis("displacement x (m)", zeroline=True),
        yaxis=base.axis("velocity v (m/s)", zeroline=True),
    )
    return base.figure(traces, layout)
