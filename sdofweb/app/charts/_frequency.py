"""The frequency-response figure: k|H| (log-log) and ψ against β, over the paper's Fig. 7.1 family,
with a chart slider that sweeps ζ in the browser."""

from __future__ import annotations

import functools
import math

import numpy as np
import plotly.graph_objects as go

from sdofweb.app.charts import _base as base
from sdofweb.app.charts import sweep
from sdofweb.frequency import amplification, amplification_peak, phase_lag
from sdofweb.oscillator import Oscillator

__all__ = [
    "BETA_RANGE",
    "FAMILY_POINTS",
    "FREQUENCY_HEIGHT",
    "FRF_FAMILY_ZETAS",
    "FRF_SWEEP_ZETAS",
    "frequency_response_figure",
]

#: Damping ratios of the paper's Fig. 7.1 family.
FRF_FAMILY_ZETAS = tuple(round(0.1 * i, 1) for i in range(1, 11))
#: Points per family curve; the current system gets twice as many plus its peak.
FAMILY_POINTS = 200
#: Default β range of the frequency figure (the paper's logspace(−1, 1)).
BETA_RANGE = (0.1, 10.0)
#: Damping ratios the frequency figure's chart slider steps through.
FRF_SWEEP_ZETAS = (0.0, 0.02, 0.05, 0.1, 0.15, 0.2, 0.3, 0.4, 0.5, 0.6, 0.707, 0.8, 1.0, 1.5, 2.0)
#: Half width of the band about β = 1 where the swept curves are sampled densely (resolving the
#: peak of ζ = 0.02, whose half-power width is 0.04), and the points in it and elsewhere.
SWEEP_BAND, SWEEP_BAND_POINTS, SWEEP_POINTS = 0.15, 45, 110

#: Height in px of the frequency page's figure with its chart slider: the main charts' height
#: and most of the slider's margin, since the page's equations stand below it.
FREQUENCY_HEIGHT = base.MAIN_HEIGHT + 70


@functools.lru_cache(maxsize=4)
def _family(
    beta_low: float, beta_high: float
) -> tuple[np.ndarray, tuple[tuple[np.ndarray, ...], ...]]:
    """β grid and (k|H|, ψ in degrees) for each ζ of :data:`FRF_FAMILY_ZETAS`, as float32."""
    beta = np.geomspace(beta_low, beta_high, FAMILY_POINTS)
    curves = []
    for zeta in FRF_FAMILY_ZETAS:
        unit = Oscillator.from_zeta(m=1.0, k=1.0, zeta=zeta)  # ωn = 1 rad/s, so ω = β
        curves.append(
            (
                amplification(unit, beta).astype(np.float32),
                np.degrees(phase_lag(unit, beta)).astype(np.float32),
            )
        )
    return beta.astype(np.float32), tuple(curves)


def _sweep_grid(low: float, high: float) -> np.ndarray:
    """β grid of the swept curves: geometric over [low, high], dense within SWEEP_BAND of 1."""
    band = np.linspace(1.0 - SWEEP_BAND, 1.0 + SWEEP_BAND, SWEEP_BAND_POINTS)
    grid = np.concatenate(
        (np.geomspace(low, high, SWEEP_POINTS), band[(band > low) & (band < high)])
    )
    return np.unique(grid)


def _swept_traces(
    osc: Oscillator, low: float, high: float
) -> tuple[list[dict], list[list[dict]], tuple[float, ...], int]:
    """The chart slider's two curves (k|H| and ψ against β), each ζ's frame data, the ζ of the
    steps (:data:`FRF_SWEEP_ZETAS` with the system's ζ among them) and the system's step."""
    beta = _sweep_grid(low, high)
    zetas, active = sweep.steps_with(FRF_SWEEP_ZETAS, osc.zeta)
    data = []
    for zeta in zetas:
        unit = Oscillator.from_zeta(m=1.0, k=1.0, zeta=zeta)  # ωn = 1 rad/s, so ω = β
        with np.errstate(divide="ignore"):
            gain = amplification(unit, beta)
        gain = np.where(np.isfinite(gain), gain, np.nan).astype(np.float32)
        data.append([{"y": gain}, {"y": np.degrees(phase_lag(unit, beta)).astype(np.float32)}])
    data = sweep.hide_at(data, active)  # at the sidebar's ζ: the system's own curves alone
    traces = [
        dict(
            type="scatter",
            x=beta.astype(np.float32),
            y=data[active][panel]["y"],
            xaxis=f"x{suffix}",
            yaxis=f"y{suffix}",
            mode="lines",
            name="chart slider's ζ (below; not saved)",
            legendgroup="sweep",
            meta=sweep.SWEPT_META,
            showlegend=False,  # the slider's read-out names it; the legend keeps two rows
            line={"color": sweep.SWEEP_COLOUR, "width": 3, "dash": "dot"},
            hovertemplate=f"β = %{{x:.3g}}<br>%{{y:.4g}}{unit}<extra>chart slider</extra>",
        )
        for panel, suffix, unit in ((0, "", ""), (1, "2", "°"))
    ]
    return traces, data, zetas, active


def frequency_response_figure(
    osc: Oscillator, omega: float, *, swept: bool = False, height: int = base.MAIN_HEIGHT
) -> go.Figure:
    """Dynamic amplification k|H| (log-log) and phase lag ψ (0–180°) against β = ω/ωn.

    Parameters
    ----------
    osc : Oscillator
        The current system, drawn on top of the paper's family ζ = 0.1 … 1.0.
    omega : float
        Current forcing frequency in rad/s, marked on both panels.
    swept : bool
        Add a chart slider that sweeps ζ over :data:`FRF_SWEEP_ZETAS` and the system's own ζ
        (frames ``"zeta i"``): a dotted pair of curves redrawn in the browser, opening on the
        system's ζ, where they are left empty (the system's own curves are drawn).
    height : int
        Figure height in px.

    Returns
    -------
    plotly.graph_objects.Figure
        Traces: the family's amplification curves, the family's phase curves, then the current
        system's amplification and phase (named ``"this system …"``), the forcing markers, and
        with ``swept`` the slider's two curves last.
    """
    beta_now = omega / osc.omega_n
    low = min(BETA_RANGE[0], beta_now / 2.0) if beta_now > 0 else BETA_RANGE[0]
    high = max(BETA_RANGE[1], beta_now * 2.0)
    family_beta, family = _family(low, high)
    traces = []
    for panel, suffix in ((0, ""), (1, "2")):
        for zeta, curve in zip(FRF_FAMILY_ZETAS, family, strict=True):
            unit = "" if panel == 0 else "°"
            traces.append(
                dict(
                    type="scatter",
                    x=family_beta,
                    y=curve[panel],
                    xaxis=f"x{suffix}",
                    yaxis=f"y{suffix}",
                    mode="lines",
                    name="paper's family ζ = 0.1 … 1.0",
                    legendgroup="family",
                    showlegend=panel == 0 and zeta == FRF_FAMILY_ZETAS[0],
                    line={"color": base.COLOURS["family"], "width": 1.3},
                    hovertemplate=f"β = %{{x:.3g}}<br>%{{y:.3g}}{unit}<extra>ζ = {zeta:g}</extra>",
                )
            )
    omega_peak, peak = amplification_peak(osc)
    beta = np.geomspace(low, high, 2 * FAMILY_POINTS)
    extra = [beta_now] if low < beta_now < high else []
    if osc.c > 0.0 and omega_peak > 0.0:
        extra.append(omega_peak / osc.omega_n)  # so that a sharp peak is drawn at its full height
    beta = np.unique(np.concatenate([beta, extra]))
    gain = amplification(osc, beta * osc.omega_n)
    gain = np.where(np.isfinite(gain), gain, np.nan)
    lag = np.degrees(phase_lag(osc, beta * osc.omega_n))
    name = f"this system (sidebar), ζ = {osc.zeta:.3g}"
    if osc.c == 0.0:
        name += " (unbounded at β = 1)"
    elif omega_peak == 0.0:
        name += " (no peak: k|H| ≤ 1)"
    for suffix, values, unit, label in (("", gain, "", "k|H|"), ("2", lag, "°", "ψ")):
        traces.append(
            dict(
                type="scatter",
                x=beta,
                y=values,
                customdata=beta * osc.omega_n,
                xaxis=f"x{suffix}",
                yaxis=f"y{suffix}",
                mode="lines",
                name=name,
                legendgroup="system",
                showlegend=suffix == "",
                line={"color": base.COLOURS["x"], "width": 3.5},
                hovertemplate=(
                    f"β = %{{x:.4g}} (ω = %{{customdata:.4g}} rad/s)<br>{label} = %{{y:.4g}}{unit}"
                    "<extra>this system</extra>"
                ),
            )
        )
    gain_now = float(amplification(osc, omega))
    lag_now = math.degrees(float(phase_lag(osc, omega)))
    shapes = []
    if beta_now > 0.0:
        for suffix, value, unit in (("", gain_now, ""), ("2", lag_now, "°")):
            traces.append(
                dict(
                    type="scatter",
                    x=np.array([beta_now]),
                    y=np.array([value if math.isfinite(value) else np.nan]),
                    xaxis=f"x{suffix}",
                    yaxis=f"y{suffix}",
                    mode="markers",
                    name=f"forcing ω = {omega:.4g} rad/s (β = {beta_now:.3g})",
                    legendgroup="forcing",
                    showlegend=suffix == "",
                    marker={
                        "color": base.COLOURS["forcing"],
                        "size": 14,
                        "symbol": "diamond",
                        "line": {"width": 1.5, "color": base.COLOURS["v"]},
                    },
                    hovertemplate=f"forcing β = %{{x:.4g}}<br>%{{y:.4g}}{unit}<extra></extra>",
                )
            )
            shapes.append(
                {
                    "type": "line",
                    "xref": f"x{suffix}",
                    "yref": f"y{suffix} domain",
                    "x0": beta_now,
                    "x1": beta_now,
                    "y0": 0,
                    "y1": 1,
                    "line": {"color": base.COLOURS["forcing"], "width": 2, "dash": "dash"},
                }
            )
    if osc.c > 0.0 and omega_peak > 0.0:  # named in the legend, which never covers the curves
        beta_peak = omega_peak / osc.omega_n
        traces.append(
            dict(
                type="scatter",
                x=np.array([beta_peak]),
                y=np.array([peak]),
                mode="markers",
                name=f"peak k|H| = {peak:.4g} at β = {beta_peak:.3g}",
                marker={"color": base.COLOURS["x"], "size": 12, "symbol": "star"},
                hovertemplate="peak β = %{x:.4g}<br>k|H| = %{y:.4g}<extra></extra>",
            )
        )
    layout = base.layout(height)
    log_range = [math.log10(low), math.log10(high)]
    layout.update(
        xaxis=base.axis(
            "",
            type="log",
            anchor="y",
            showticklabels=False,
            range=log_range,
            tickvals=base.LOG_TICKS,
        ),
        xaxis2=base.axis(
            "frequency ratio β = ω/ωₙ",
            type="log",
            anchor="y2",
            matches="x",
            range=log_range,
            tickvals=base.LOG_TICKS,
        ),
        yaxis=base.axis(
            "k|H| (–)",  # short: a longer title ran into the phase panel's
            type="log",
            domain=(0.47, 1.0),
            anchor="x",
            tickvals=base.SPARSE_LOG_TICKS,  # 1-3 labels, so the peak region has labels too
        ),
        yaxis2=base.axis(
            "lag ψ (°)",
            domain=(0.0, 0.40),
            anchor="x2",
            range=[-5, 185],
            tickvals=[0, 45, 90, 135, 180],
        ),
        shapes=shapes,
    )
    if not swept:
        return base.figure(traces, layout)
    swept_traces, data, zetas, active = _swept_traces(osc, low, high)
    indices = [len(traces), len(traces) + 1]
    traces += swept_traces
    layout["sliders"] = [
        sweep.slider(
            "zeta",
            zetas,
            active=active,
            symbol="ζ",
            sidebar_value=osc.zeta,
        )
    ]
    layout["margin"]["b"] += sweep.SLIDER_MARGIN
    return base.figure(traces, layout, sweep.frames("zeta", indices, data))
