"""The look shared by every figure: Okabe–Ito colours, projector-sized fonts, axes, lines, figures.

Plotly only; no Streamlit. A chart is a :class:`PlainFigure`: the plain dicts its builder made,
with the numpy arrays encoded once as Plotly sends them, and no Plotly objects built for them.
Building Plotly's objects costs 2 to 7 times as much with property validation, and Plotly's own
``to_dict`` deep-copies and re-encodes the figure every time ``st.plotly_chart`` draws it
(bench/figures.py measures the ways). Only Plotly's public API is used: the figure is a
``go.Figure`` whose ``to_dict`` gives the dict Plotly would give, and the tests build each figure
again with validation on, so a misspelt property still fails there.
"""

from __future__ import annotations

import base64
import math
from collections.abc import Sequence
from typing import Any

import numpy as np
import plotly.graph_objects as go

from sdofweb.app._mechanism import round_scale

__all__ = [
    "COLOURS",
    "DASHES",
    "FAMILY_COLOURS",
    "FONT_FAMILY",
    "FONT_SIZE",
    "LOG_TICKS",
    "MAIN_HEIGHT",
    "SPARSE_LOG_TICKS",
    "SYMMETRIC_TICK_COUNTS",
    "TOOLBAR_HEIGHT",
    "TYPED_ARRAY_DTYPES",
    "PlainFigure",
    "axis",
    "figure",
    "layout",
    "line",
    "symmetric_axes",
    "time_axis",
    "typed_array",
]

#: Okabe–Ito colours (readable by colour-blind viewers), by role; none is black or yellow, so each
#: stays visible on both light and dark backgrounds.
COLOURS = {
    "x": "#0072B2",  # blue
    "v": "#D55E00",  # vermillion
    "a": "#009E73",  # bluish green
    "envelope": "#E69F00",  # orange
    "steady": "#56B4E9",  # sky blue
    "transient": "#CC79A7",  # reddish purple
    "family": "#999999",  # grey
    "forcing": "#E69F00",  # orange
}
#: Okabe–Ito colours for a family of curves, in drawing order (no yellow or black: both vanish on
#: one of the light and dark themes).
FAMILY_COLOURS = ("#0072B2", "#D55E00", "#009E73", "#CC79A7", "#E69F00", "#56B4E9", "#999999")
#: Dash styles paired with FAMILY_COLOURS, so that colour is never the only cue.
DASHES = ("solid", "dash", "dot", "dashdot", "longdash", "longdashdot", "solid")
#: Font size in px of every text in the figures: readable on a projector.
FONT_SIZE = 18
#: Fonts of every text in the figures: fonts of the visitor's own system, never the page's web
#: font (Streamlit's Source Sans). The toolbar's PNG is the figure's SVG drawn as an image, where
#: no web font loads: a text laid out in Source Sans was drawn in a wider fallback and cut at the
#: legend's edge ("e^−σt" came out as "e^−c"). Arial is metric-compatible with Helvetica and
#: with Linux's Liberation Sans, so a legend takes the same room on every system.
FONT_FAMILY = "Arial, Helvetica, sans-serif"
#: Height in px kept free at the top of every figure for Plotly's toolbar (26 px high, 2 px from
#: the top), so that the legend below it is never covered.
TOOLBAR_HEIGHT = 30
#: Height in px of each page's main chart (time response, frequency response, damping regimes,
#: forced vibration, energy): with the compact page header above it, the whole chart stays on a
#: 1280×720 screen (tests/browser/test_every_screen.py measures it).
MAIN_HEIGHT = 500
#: Tick values of a log axis: a 1-2-5 sequence reads better than Plotly's minor log labels.
LOG_TICKS = np.array([m * 10.0**e for e in range(-4, 5) for m in (1.0, 2.0, 5.0)])
#: Tick values of a short log axis (a panel of a few hundred px over several decades): 1-3 per
#: decade, half a decade apart, so 16 px labels stay clear of each other (1 and 2 touched).
SPARSE_LOG_TICKS = np.array([m * 10.0**e for e in range(-4, 5) for m in (1.0, 3.0)])


def axis(title: str, **settings: object) -> dict:
    """An axis with projector-sized title and tick labels (Streamlit's theme would shrink them).

    Parameters
    ----------
    title : str
        Axis title with its unit, e.g. ``"time t (s)"``.
    **settings
        Further Plotly axis properties.

    Returns
    -------
    dict
        The axis layout.
    """
    return {
        "title": {"text": title, "font": {"size": FONT_SIZE}},
        "tickfont": {"size": FONT_SIZE - 2},
        "automargin": True,
        "showgrid": True,
        **settings,
    }


#: Ticks on each side of zero that :func:`symmetric_axes` may choose from.
SYMMETRIC_TICK_COUNTS = (2, 3, 4, 5)


def symmetric_axes(peaks: Sequence[float], *, headroom: float = 1.05) -> list[dict]:
    """Ranges and ticks of overlaid axes, each symmetric about zero, ticks at a 1-2-5 step.

    Every axis gets the same number n of ticks on each side of zero, so the ticks of all of
    them stand at the same heights (on the grid lines of the one that draws them); n is chosen
    so that the curves fill as much of the height as they can. Plotly's own ticks of an overlaid
    axis follow the other's grid (``tickmode="sync"``) and so fall on values like ±0.575.

    Parameters
    ----------
    peaks : sequence of float
        The largest |value| drawn on each axis, in its unit (0 for an axis with nothing
        drawn: it then gets ticks at steps of 1-2-5 × 10^e about 1/n).
    headroom : float
        Each range reaches at least this multiple of its peak.

    Returns
    -------
    list of dict
        For each axis, Plotly axis properties ``range`` ([−n s, n s]), ``tickvals`` (the
        multiples of its step s) and ``tickmode`` ``"array"``.
    """

    def step(peak: float, count: int) -> float:
        return round_scale(headroom * peak / count) if peak > 0.0 else round_scale(1.0 / count)

    def fill(count: int) -> float:
        shown = [peak / (count * step(peak, count)) for peak in peaks if peak > 0.0]
        return min(shown, default=1.0)

    count = max(SYMMETRIC_TICK_COUNTS, key=fill)  # the first of equals: fewer ticks
    axes = []
    for peak in peaks:
        size = step(peak, count)
        exponent = math.floor(math.log10(size))
        mantissa = round(size / 10.0**exponent)
        ticks = [float(f"{j * mantissa}e{exponent}") for j in range(-count, count + 1)]
        axes.append({"range": [ticks[0], ticks[-1]], "tickvals": ticks, "tickmode": "array"})
    return axes


def layout(height: int, **extra: object) -> dict:
    """A transparent layout (Streamlit's light or dark theme shows through) with a top legend.

    The legend hangs from :data:`TOOLBAR_HEIGHT` below the figure's top, under the toolbar, and
    the plot area starts below the legend however many rows it wraps into (on a phone, several).
    The left margin is small: axis titles and tick labels widen it as far as they need.

    Parameters
    ----------
    height : int
        Figure height in px.
    **extra
        Further layout properties (axes, annotations...).

    Returns
    -------
    dict
        The layout.
    """
    return {
        "template": {},  # Streamlit's theme supplies one; Plotly's default would add 6.5 kB
        "height": height,
        "font": {"size": FONT_SIZE, "family": FONT_FAMILY},
        "paper_bgcolor": "rgba(0,0,0,0)",
        "plot_bgcolor": "rgba(0,0,0,0)",
        "margin": {"l": 40, "r": 20, "t": 70, "b": 70},
        "legend": {
            "orientation": "h",
            "x": 0.0,
            "y": 1.0 - TOOLBAR_HEIGHT / height,
            "yref": "container",
            "xanchor": "left",
            "yanchor": "top",
            "font": {"size": FONT_SIZE - 2},
        },
        "hovermode": "closest",
        "hoverlabel": {"font": {"size": FONT_SIZE - 2, "family": FONT_FAMILY}},
        **extra,
    }


def time_axis(t: np.ndarray) -> dict:
    """A trace's time coordinates: ``x0``/``dx`` for an evenly spaced ``t``, else ``t`` itself.

    Parameters
    ----------
    t : numpy.ndarray
        Times in s.

    Returns
    -------
    dict
        ``{"x0", "dx"}`` (half the JSON of a time array) or ``{"x": t}``.
    """
    if t.size >= 2:
        step = (t[-1] - t[0]) / (t.size - 1)
        if np.allclose(np.diff(t), step, rtol=1e-9, atol=0.0):
            return {"x0": float(t[0]), "dx": float(step)}
    return {"x": t}


def line(x, y, name: str, colour: str, hover: str, *, dash="solid", width=2.5, **extra) -> dict:
    """A line trace.

    Parameters
    ----------
    x, y : array_like
        Coordinates, in the units of the axes.
    name : str
        Legend entry naming the physics.
    colour : str
        Line colour (one of COLOURS or FAMILY_COLOURS).
    hover : str
        Hover template with units.
    dash : str, optional
        Plotly dash style.
    width : float, optional
        Line width in px.
    **extra
        Further trace properties.

    Returns
    -------
    dict
        The scatter trace.
    """
    return {
        "type": "scatter",
        "x": x,
        "y": y,
        "mode": "lines",
        "name": name,
        "line": {"color": colour, "width": width, "dash": dash},
        "hovertemplate": hover,
        **extra,
    }


#: Plotly.js's names of the numpy dtypes it takes as typed arrays (Plotly 7's ``to_dict`` sends
#: every numpy array of these dtypes so; others go as JSON lists).
TYPED_ARRAY_DTYPES = {
    "int8": "i1",
    "uint8": "u1",
    "int16": "i2",
    "uint16": "u2",
    "int32": "i4",
    "uint32": "u4",
    "float32": "f4",
    "float64": "f8",
}
_UNENCODED_KEYS = frozenset({"geojson", "layer", "layers", "range"})  # Plotly sends these as given
_INTEGER_WIDTHS = (np.int8, np.int16, np.int32)  # a 64-bit integer array goes as the narrowest
_UNSIGNED_WIDTHS = (np.uint8, np.uint16, np.uint32)


def typed_array(values: np.ndarray) -> dict | np.ndarray:
    """A numpy array as the typed array ``{"dtype", "bdata"[, "shape"]}`` Plotly sends for it.

    Parameters
    ----------
    values : numpy.ndarray
        The array, in its own unit.

    Returns
    -------
    dict or numpy.ndarray
        ``{"dtype": "f8", "bdata": <base64 of its bytes>}`` (and ``"shape"`` for more than one
        dimension); a 64-bit integer array in the narrowest integer type holding its values. An
        empty array, one of another dtype, or 64-bit integers beyond 32 bits: the array itself
        (sent as a JSON list).
    """
    if values.size == 0:
        return values
    if values.dtype in (np.int64, np.uint64):
        low, high = values.min(), values.max()
        widths = _INTEGER_WIDTHS if values.dtype == np.int64 else _UNSIGNED_WIDTHS
        fits = [w for w in widths if np.iinfo(w).min <= low and high <= np.iinfo(w).max]
        if not fits:
            return values
        values = values.astype(fits[0])
    dtype = TYPED_ARRAY_DTYPES.get(str(values.dtype))
    if dtype is None:
        return values
    encoded = {
        "dtype": dtype,
        "bdata": base64.b64encode(np.ascontiguousarray(values).tobytes()).decode(),
    }
    if values.ndim > 1:
        encoded["shape"] = str(values.shape)[1:-1]
    return encoded


def _encoded(item: Any) -> Any:
    """A copy of nested dicts and lists with every array a dict holds as a :func:`typed_array`
    (an array directly in a list is left as it is, as Plotly leaves it)."""
    if isinstance(item, dict):
        return {
            key: typed_array(value)
            if isinstance(value, np.ndarray) and key not in _UNENCODED_KEYS
            else _encoded(value)
            for key, value in item.items()
        }
    if isinstance(item, (list, tuple)):
        return [_encoded(value) for value in item] if isinstance(item, list) else item
    return item


def _copy_tree(item: Any) -> Any:
    """A copy of nested dicts and lists; their leaves (strings and numbers) are shared."""
    if isinstance(item, dict):
        return {key: _copy_tree(value) for key, value in item.items()}
    if isinstance(item, list):
        return [_copy_tree(value) for value in item]
    return item


def _array_text_bytes(item: Any) -> int:
    """Characters of the base64 text of every typed array (``{"dtype", "bdata"}``) in ``item``."""
    if isinstance(item, dict):
        own = len(item["bdata"]) if isinstance(item.get("bdata"), str) else 0
        return own + sum(_array_text_bytes(value) for value in item.values())
    if isinstance(item, list):
        return sum(_array_text_bytes(value) for value in item)
    return 0


def _typed_frame(frame: dict, traces: list[dict]) -> dict:
    """A frame whose traces name the type of the trace each one sets (Plotly's validation takes
    a typeless trace for a scatter; plotly.js keeps the trace's own, so the app leaves it out)."""
    indices = frame.get("traces", range(len(frame.get("data", []))))
    data = [
        {"type": traces[i].get("type", "scatter"), **trace}
        for i, trace in zip(indices, frame.get("data", []), strict=True)
    ]
    return {**frame, "data": data}


_BUILT = "_built"  # a PlainFigure's attribute, set once Plotly's constructor is done


class PlainFigure(go.Figure):
    """A figure held as the plain dicts it was built from, drawn without building Plotly's objects.

    Its :meth:`to_dict` returns what Plotly's own would for the same dicts, from a dict made
    once (numpy arrays as typed arrays): ``st.plotly_chart``, ``plotly.io.to_json`` and
    ``Figure.to_json`` all go through it. Reading ``data``, ``layout`` or ``frames`` builds the
    figure the Plotly way, every property validated, once (the tests read them; the app only
    draws). A figure is shared between sessions as it is (:func:`sdofweb.app.ui.memo`): it is
    never changed once built, and each ``to_dict`` call gets containers of its own.

    Parameters
    ----------
    traces : list of dict
        The traces (numpy arrays for the data).
    layout : dict
        The layout.
    frames : list of dict, optional
        Animation frames, their traces without a type (plotly.js keeps each trace's own).
    """

    def __init__(self, traces: list[dict], layout: dict, frames: list[dict] | None = None) -> None:
        super().__init__()  # an empty Plotly figure: nothing in it to validate
        spec: dict[str, Any] = {"data": traces, "layout": layout}
        if frames:
            spec["frames"] = frames
        self._spec = spec
        self._sent = _encoded(spec)
        self._built: go.Figure | None = None

    def to_dict(self) -> dict:
        """The figure as Plotly sends it (arrays as base64 typed arrays), in new containers.

        Returns
        -------
        dict
            ``{"data": [...], "layout": {...}}``, and ``"frames"`` if it has any.
        """
        return _copy_tree(self._sent)

    def _validated(self) -> go.Figure:
        if self._built is None:
            spec = dict(self._spec)
            if "frames" in spec:
                spec["frames"] = [_typed_frame(frame, spec["data"]) for frame in spec["frames"]]
            self._built = go.Figure(spec)
        return self._built

    # Plotly's own constructor reads these of the empty figure; once it is done they are the
    # validated figure's.
    @property
    def data(self) -> tuple:
        """The traces as Plotly's validated trace objects (built once, on the first read)."""
        return self._validated().data if _BUILT in self.__dict__ else super().data

    @property
    def layout(self) -> go.Layout:
        """The layout as Plotly's validated object (built once, on the first read)."""
        return self._validated().layout if _BUILT in self.__dict__ else super().layout

    @property
    def frames(self) -> tuple:
        """The frames as Plotly's validated objects (built once, on the first read)."""
        return self._validated().frames if _BUILT in self.__dict__ else super().frames

    @property
    def nbytes(self) -> int:
        """Characters of the base64 text of its arrays: most of its JSON, and about a quarter of
        the memory it holds (measured with ``tracemalloc``: the time chart's 20 kB of array text
        are in 28 kB of JSON and 78 kB resident; the frequency chart's 98 kB, 129 kB, 353 kB)."""
        return _array_text_bytes(self._sent)


def figure(traces: list[dict], layout: dict, frames: list[dict] | None = None) -> PlainFigure:
    """A figure from plain dicts (a :class:`PlainFigure`); every line is drawn through every
    sample.

    Plotly simplifies a line by default: it drops the samples within max(width, 3)/4 px (0.75 px
    for most lines here) of the chord between the ones it keeps, which the toolbar's PNG, drawn
    at twice the size, shows as corners. No trace here has more than a few thousand samples, so
    ``line.simplify`` is off.

    Parameters
    ----------
    traces : list of dict
        The traces.
    layout : dict
        The layout.
    frames : list of dict, optional
        Animation frames.

    Returns
    -------
    PlainFigure
        The figure.
    """
    for trace in traces:
        if trace.get("type", "scatter") == "scatter" and "lines" in trace.get("mode", "lines"):
            trace["line"] = {**trace.get("line", {}), "simplify": False}
    return PlainFigure(traces, layout, frames)
