"""The class dashboard's figures: the room's latest answers by kind, and their spread about the key.

Plain values in (counts, ratios), ``go.Figure`` out; no names of students ever reach a figure.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence

import numpy as np
import plotly.graph_objects as go

from sdofweb.app.charts import _base as base

__all__ = [
    "CATEGORY_COLOURS",
    "CATEGORY_LABELS",
    "ROOM_HEIGHT",
    "answers_figure",
    "spread_figure",
]

#: Height in px of each dashboard figure: two side by side under the counts fit a 1280×720 screen.
ROOM_HEIGHT = 250
#: The dashboard's words for the store's categories (``CATEGORIES`` of the class store's records).
CATEGORY_LABELS = {
    "right": "right",
    "mistake": "a usual mistake",
    "wrong": "another wrong value",
    "unreadable": "nothing readable",
}
#: Okabe–Ito colours: right in bluish green, a usual mistake in vermillion, another wrong value
#: in orange, nothing readable in grey; each bar also carries its word, so colour is never the
#: only cue.
CATEGORY_COLOURS = {
    "right": "#009E73",
    "mistake": "#D55E00",
    "wrong": "#E69F00",
    "unreadable": "#999999",
}


def answers_figure(latest: Mapping[str, int]) -> go.Figure:
    """Students by the kind of their latest try, as horizontal bars with their counts.

    Parameters
    ----------
    latest : Mapping of str to int
        Students by category (keys of :data:`CATEGORY_LABELS`).

    Returns
    -------
    plotly.graph_objects.Figure
        One bar per category, top to bottom in the order of :data:`CATEGORY_LABELS`.
    """
    names = list(CATEGORY_LABELS)[::-1]  # Plotly draws the first category at the bottom
    counts = [int(latest.get(name, 0)) for name in names]
    bars = {
        "type": "bar",
        "orientation": "h",
        "x": counts,
        "y": [CATEGORY_LABELS[name] for name in names],
        "marker": {"color": [CATEGORY_COLOURS[name] for name in names]},
        "text": [str(count) for count in counts],
        "textposition": "outside",
        "cliponaxis": False,
        "name": "students by latest try",
        "hovertemplate": "%{y}: %{x} students<extra></extra>",
        "showlegend": False,
    }
    top = max([*counts, 1])
    layout = base.layout(
        ROOM_HEIGHT,
        title={"text": "Latest try of each student", "font": {"size": base.FONT_SIZE}},
        xaxis=base.axis("students", range=[0, top * 1.2], rangemode="tozero", dtick=_step(top)),
        yaxis=base.axis("", showgrid=False),
        margin={"l": 10, "r": 20, "t": 50, "b": 60},
    )
    return base.figure([bars], layout)


def _step(top: int) -> int:
    """A tick step for a count axis up to ``top``: whole students, at most about 6 ticks."""
    return max(1, math.ceil(top / 6))


def spread_figure(
    ratios: Sequence[float] = (), choices: Mapping[str, int] | None = None, key: str = ""
) -> go.Figure:
    """The room's latest readable answers against the key.

    A number: a histogram of answer/key on a log axis from 0.01 to 100, in bins of a factor
    10^0.1 (26 %), with the key at 1 marked; several seeds share one axis this way. A choice:
    students per option, the key's bar in bluish green.

    Parameters
    ----------
    ratios : sequence of float
        Each student's latest readable number over their key (positive or not; the values
        outside 0.01 to 100 and the non-positive ones are counted in the title, not drawn).
    choices : Mapping of str to int or None
        Students per option, for a choice (every option, zeros included); None for a number.
    key : str
        The right option, for a choice.

    Returns
    -------
    plotly.graph_objects.Figure
        The answers' spread against the key, with labelled axes.
    """
    if choices is not None:
        options = list(choices)
        counts = [int(choices[option]) for option in options]
        bars = {
            "type": "bar",
            "x": options,
            "y": counts,
            "marker": {
                "color": [CATEGORY_COLOURS["right" if o == key else "wrong"] for o in options]
            },
            "text": [str(count) for count in counts],
            "textposition": "outside",
            "cliponaxis": False,
            "name": "students per option",
            "hovertemplate": "%{x}: %{y} students<extra></extra>",
            "showlegend": False,
        }
        top = max([*counts, 1])
        layout = base.layout(
            ROOM_HEIGHT,
            title={"text": "Latest choice of each student", "font": {"size": base.FONT_SIZE}},
            xaxis=base.axis("", showgrid=False),
            yaxis=base.axis("students", range=[0, top * 1.25], dtick=_step(top)),
            margin={"l": 10, "r": 20, "t": 50, "b": 60},
        )
        return base.figure([bars], layout)
    values = np.asarray(ratios, dtype=float)
    shown = values[(values >= 0.01) & (values <= 100.0)]
    outside = values.size - shown.size
    title = "Latest answers over the key"
    if outside:
        title += f" ({outside} beyond 0.01 to 100 or ≤ 0, not drawn)"
    histogram = {
        "type": "histogram",
        "x": np.log10(shown) if shown.size else np.array([]),
        "xbins": {"start": -2.05, "end": 2.05, "size": 0.1},
        "marker": {"color": base.COLOURS["x"]},
        "name": "students",
        "hovertemplate": "about %{x:.2f} in log₁₀(answer/key): %{y} students<extra></extra>",
        "showlegend": False,
    }
    ticks = np.array([-2.0, -1.0, 0.0, 1.0, 2.0])
    layout = base.layout(
        ROOM_HEIGHT,
        title={"text": title, "font": {"size": base.FONT_SIZE}},
        xaxis=base.axis(
            "answer / key (1 is right; log scale)",
            range=[-2.05, 2.05],
            tickvals=ticks,
            ticktext=["0.01", "0.1", "1", "10", "100"],
            tickangle=0,
        ),
        yaxis=base.axis("students", rangemode="tozero", tick0=0, dtick=_step(shown.size)),
        shapes=[
            {
                "type": "line",
                "x0": 0.0,
                "x1": 0.0,
                "yref": "paper",
                "y0": 0.0,
                "y1": 1.0,
                "line": {"color": CATEGORY_COLOURS["right"], "width": 3, "dash": "dash"},
            }
        ],
        annotations=[
            {
                "x": 0.0,
                "y": 1.0,
                "yref": "paper",
                "text": "key",
                "showarrow": False,
                "xanchor": "left",
                "yanchor": "bottom",
                "font": {"size": base.FONT_SIZE - 2, "color": CATEGORY_COLOURS["right"]},
            }
        ],
        bargap=0.05,
        margin={"l": 10, "r": 20, "t": 50, "b": 60},
    )
    return base.figure([histogram], layout)
