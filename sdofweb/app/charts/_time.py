"""The time-response figure: x, v and a against t in three panels, with envelopes, parts and
comparison curves."""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
import plotly.graph_objects as go

from sdofweb.app.charts import _base as base
from sdofweb.response import ForcedResponse, Response

__all__ = ["COMPARISON_DASHES", "ENVELOPE_HEADROOM", "RESONANT_TERM", "time_response_figure"]

#: Dash styles of the comparison curves (Fig. 5.2's other dampings).
COMPARISON_DASHES = ("dash", "dot", "dashdot")
#: Legend name of the particular solution at undamped resonance, which grows as t: the part that
#: is the steady state everywhere else (the core's ``ForcedResponse.steady``).
RESONANT_TERM = "resonant term x_p = −(P₀t/2mωn) cos(ωn t), growing: no steady state"
#: Legend name of the free part without damping, which never dies out: no transient.
UNDAMPED_FREE_PART = "free part at ωn (undamped: it never dies out)"


def forced_part_names(*, damped: bool, resonant: bool) -> tuple[str, str, str]:
    """Legend names of the total motion, the particular part x_p and the free part.

    With damping the free part is a transient and x_p the steady state; without, neither word
    applies: the free part never dies out, and at resonance x_p grows (:data:`RESONANT_TERM`).

    Parameters
    ----------
    damped : bool
        Whether c > 0.
    resonant : bool
        The forcing is at undamped resonance (:func:`sdofweb.frequency.undamped_resonance`).

    Returns
    -------
    tuple of str
        ``(total, particular, free)``.
    """
    if damped:
        return "total x = steady + transient", "steady state x_p", "transient (free) part"
    particular = RESONANT_TERM if resonant else "forced part x_p at ω"
    return "total x = x_p + free part", particular, UNDAMPED_FREE_PART


#: The displacement axis holds the envelope while it rises no further than this fraction above
#: the motion's largest |x|; beyond, the axis holds the motion and the envelope enters it from
#: above (before the first crest the envelope X e^{−σt} can stand far above the motion).
ENVELOPE_HEADROOM = 0.1

#: Margins in px of the time-response figure: the y tick labels and titles, the t axis below.
TIME_LEFT_MARGIN, TIME_BOTTOM_MARGIN = 96, 64

_PANELS = (  # (name, axis suffix, y domain, legend name, hover unit); axis titles: symbol (unit)
    ("x", "", (0.70, 1.0), "displacement x", "m"),
    ("v", "2", (0.36, 0.64), "velocity v", "m/s"),
    ("a", "3", (0.0, 0.30), "acceleration a", "m/s²"),
)


def time_response_figure(
    response: Response,
    *,
    envelope: tuple[float, float] | None = None,
    parts: bool = False,
    resonant: bool = False,
    damped: bool = True,
    comparisons: Sequence[tuple[str, Response]] = (),
    name: str = "displacement x",
    height: int = base.MAIN_HEIGHT,
) -> go.Figure:
    """x, v and a against t, stacked over one shared time axis.

    Parameters
    ----------
    response : Response or ForcedResponse
        The motion drawn: t in s, x in m, v in m/s, a in m/s².
    envelope : tuple of float, optional
        ``(X, sigma)``: amplitude X in m and decay rate σ in 1/s of the free decay envelope
        ±X e^{−σt}, drawn on the displacement panel.
    parts : bool
        Draw the steady and transient displacements too (only for a ForcedResponse).
    resonant : bool
        The forcing is at undamped resonance (:func:`sdofweb.frequency.undamped_resonance`):
        the steady part drawn with ``parts`` is then named :data:`RESONANT_TERM`.
    damped : bool
        Whether c > 0: the parts are then named steady and transient, else forced and free
        (:func:`forced_part_names`).
    comparisons : sequence of (str, Response)
        Further displacements drawn dashed on the displacement panel, each with its legend name.
    name : str
        Legend name of the displacement (say which system it is when comparisons are drawn).
    height : int
        Figure height in px.

    Returns
    -------
    plotly.graph_objects.Figure
        The first three traces are x, v and a, in that order.
    """
    time = base.time_axis(response.t)
    traces = []
    for panel, suffix, _domain, title, unit in _PANELS:
        traces.append(
            dict(
                type="scatter",
                **time,
                y=getattr(response, panel),
                xaxis=f"x{suffix}",
                yaxis=f"y{suffix}",
                mode="lines",
                name=name if panel == "x" else title,
                line={"color": base.COLOURS[panel], "width": 2.5},
                hovertemplate=f"t = %{{x:.4g}} s<br>{panel} = %{{y:.4g}} {unit}<extra></extra>",
            )
        )
    if envelope is not None and response.t.size:
        amplitude, sigma = envelope
        t_env = np.linspace(response.t[0], response.t[-1], 201)
        upper = amplitude * np.exp(-sigma * t_env)
        for sign, show in ((1.0, True), (-1.0, False)):
            traces.append(
                dict(
                    type="scatter",
                    **base.time_axis(t_env),
                    y=sign * upper,
                    mode="lines",
                    name="envelope ±X e<sup>−σt</sup>",
                    legendgroup="envelope",
                    showlegend=show,
                    line={"color": base.COLOURS["envelope"], "width": 2, "dash": "dash"},
                    hovertemplate="t = %{x:.4g} s<br>±X e<sup>−σt</sup> = %{y:.4g} m"
                    "<extra></extra>",
                )
            )
    if parts and isinstance(response, ForcedResponse):
        _, particular, free = forced_part_names(damped=damped, resonant=resonant)
        for part, part_name, symbol in (
            ("steady", particular, "x_p"),
            ("transient", free, "free part x"),
        ):
            traces.append(
                dict(
                    type="scatter",
                    **time,
                    y=getattr(response, part).x,
                    mode="lines",
                    name=part_name,
                    line={"color": base.COLOURS[part], "width": 2, "dash": "dot"},
                    hovertemplate=f"t = %{{x:.4g}} s<br>{symbol} = %{{y:.4g}} m<extra></extra>",
                )
            )
    for (label, other), dash in zip(comparisons, COMPARISON_DASHES, strict=False):
        traces.append(
            dict(
                type="scatter",
                **base.time_axis(other.t),
                y=other.x,
                mode="lines",
                name=label,
                line={
                    "color": base.COLOURS["transient"]
                    if dash == "dash"
                    else base.COLOURS["steady"],
                    "width": 2,
                    "dash": dash,
                },
                hovertemplate=f"t = %{{x:.4g}} s<br>x = %{{y:.4g}} m<extra>{label}</extra>",
            )
        )
    layout = base.layout(height)
    motion_range = _displacement_range(response, parts, comparisons, envelope)
    for panel, suffix, domain, _title, unit in _PANELS:
        bottom = suffix == "3"
        layout[f"xaxis{suffix}"] = base.axis(
            "time t (s)" if bottom else "",
            anchor=f"y{suffix}",
            showticklabels=bottom,
            zeroline=False,
            **({} if suffix == "" else {"matches": "x"}),
        )
        layout[f"yaxis{suffix}"] = base.axis(  # a short title: a panel is 150 px high
            f"{panel} ({unit})",
            domain=domain,
            anchor=f"x{suffix}",
            zeroline=True,
            exponentformat="power",
            **({"range": motion_range} if suffix == "" and motion_range else {}),
        )
    # Fixed margins wide enough for the tick labels ("−2×10⁻⁵" is the widest) and the titles:
    # with automargin Plotly draws the figure twice on every rerun, which doubled its time.
    layout["margin"] = dict(layout["margin"], l=TIME_LEFT_MARGIN, b=TIME_BOTTOM_MARGIN)
    for name in ("xaxis", "xaxis2", "xaxis3", "yaxis", "yaxis2", "yaxis3"):
        layout[name]["automargin"] = False
    return base.figure(traces, layout)


def _displacement_range(
    response: Response,
    parts: bool,
    comparisons: Sequence[tuple[str, Response]],
    envelope: tuple[float, float] | None,
) -> list[float] | None:
    """The displacement axis's range in m when the envelope would set it beyond the motion.

    Returns
    -------
    list of float or None
        [low, high] around every displacement drawn but the envelope, 5 % of their span
        added each side; None (Plotly's own range) without an envelope or while the envelope's
        X is within :data:`ENVELOPE_HEADROOM` of the motion's largest |x|.
    """
    if envelope is None or not response.t.size:
        return None
    curves = [response.x, *(other.x for _, other in comparisons)]
    if parts and isinstance(response, ForcedResponse):
        curves += [response.steady.x, response.transient.x]
    low = min(float(np.min(curve)) for curve in curves)
    high = max(float(np.max(curve)) for curve in curves)
    if envelope[0] <= (1.0 + ENVELOPE_HEADROOM) * max(abs(low), abs(high)) or high == low:
        return None
    margin = 0.05 * (high - low)
    return [low - margin, high + margin]
