"""Chart-native sliders that sweep a parameter through frames computed in advance by the core.

A slider under the chart steps through Plotly frames named ``"<name> i"``, each of which replaces
the y values of a few traces (and, where the curves grow, an axis range). Dragging it redraws the
curve at once in the browser, with no server rerun; the sidebar's value, which is the one in the
link, is not changed. The slider's read-out names both, so the chart says which curve is which.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

from sdofweb.app.charts._base import FONT_SIZE

__all__ = [
    "SLIDER_MARGIN",
    "SWEEP_COLOUR",
    "SWEEP_SAMPLES",
    "SWEPT_META",
    "frames",
    "hide_at",
    "nearest",
    "reads_the_same",
    "slider",
    "steps_with",
    "sweep_times",
]

#: Colour of a swept curve (Okabe–Ito reddish purple), drawn thick.
SWEEP_COLOUR = "#CC79A7"
#: Most samples of a swept time curve (each frame sends them as float32).
SWEEP_SAMPLES = 601
#: The ``meta`` of a trace that only a chart slider draws: an exported figure or its CSV, which
#: are of the saved system, leave it out (``sdofweb/app/ui/chart_tools.js``).
SWEPT_META = {"control": "chart slider"}
#: Margin in px under the plots for a sweep slider and its read-out.
SLIDER_MARGIN = 92


def nearest(values: Sequence[float], value: float) -> int:
    """Index of the entry of ``values`` closest to ``value`` (the slider's starting step).

    Parameters
    ----------
    values : sequence of float
        The swept parameter's value at each frame.
    value : float
        The value to find, in the same units (e.g. the sidebar's ζ).

    Returns
    -------
    int
        The index of the closest entry; the first of them on a tie.
    """
    return int(np.argmin(np.abs(np.asarray(values, dtype=float) - value)))


def reads_the_same(step: float, value: float) -> bool:
    """Whether a slider's step and a value read the same on its label (3 significant digits).

    Parameters
    ----------
    step, value : float
        A step of a chart slider and the sidebar's value, in the same units.

    Returns
    -------
    bool
        True when both print alike, so that the step stands for the value.
    """
    return f"{step:.3g}" == f"{value:.3g}"


def steps_with(values: Sequence[float], value: float) -> tuple[tuple[float, ...], int]:
    """The slider's steps with the sidebar's ``value`` among them, and the index it has there.

    A slider that opens on the sidebar's own value draws, at first, the class's system and no
    other curve: the sidebar's ζ = 0.125 is not one of the round steps, and opening on the
    nearest (0.1) would draw a curve that is not the system's.

    Parameters
    ----------
    values : sequence of float
        The slider's round steps, increasing.
    value : float
        The sidebar's value, in the same units.

    Returns
    -------
    steps : tuple of float
        ``values`` with ``value`` inserted in order, unless a step already reads the same to the
        3 significant digits its label shows (then that step stands for it).
    active : int
        The index of ``value`` (or of the step that reads the same) in ``steps``.
    """
    steps = [float(v) for v in values]
    for i, step in enumerate(steps):
        if reads_the_same(step, value):
            return tuple(steps), i
    active = int(np.searchsorted(steps, value))
    steps.insert(active, float(value))
    return tuple(steps), active


def hide_at(data: list[list[dict]], active: int) -> list[list[dict]]:
    """The frames' data with the swept curves of step ``active`` left empty (y all NaN).

    At the sidebar's own value the swept curve would lie on the system's own curve: the chart
    then shows the system alone, and the dotted curve appears once the slider moves.

    Parameters
    ----------
    data : list of list of dict
        Each frame's trace updates, each with a ``"y"`` array.
    active : int
        The step whose curves to empty.

    Returns
    -------
    list of list of dict
        A copy of ``data`` in which the entries of step ``active`` have ``y`` all NaN (float32).
    """
    hidden = [
        {**update, "y": np.full(np.shape(update["y"]), np.nan, dtype=np.float32)}
        for update in data[active]
    ]
    return [hidden if i == active else frame for i, frame in enumerate(data)]


def sweep_times(t: np.ndarray, most: int = SWEEP_SAMPLES) -> np.ndarray:
    """Times in s for a swept curve, at most ``most`` samples of them.

    Parameters
    ----------
    t : numpy.ndarray
        The sidebar curve's times in s, increasing.
    most : int
        Most samples to keep (each frame sends them as float32).

    Returns
    -------
    numpy.ndarray
        ``t`` itself if it has at most ``most`` samples, else ``most`` evenly spaced samples in s
        over the same span, from ``t[0]`` to ``t[-1]``.
    """
    t = np.asarray(t, dtype=float)
    return t if t.size <= most else np.linspace(t[0], t[-1], most)


def frames(
    name: str, traces: Sequence[int], data: Sequence[Sequence[dict]], layouts=None
) -> list[dict]:
    """Frames ``"<name> i"`` that set ``data[i]`` on ``traces`` (and ``layouts[i]`` if given).

    Parameters
    ----------
    name : str
        The frames' name prefix, the same as the :func:`slider`'s.
    traces : sequence of int
        Indices of the figure's traces that each frame changes.
    data : sequence of sequence of dict
        For each frame, one trace update per entry of ``traces`` (e.g. ``{"y": ...}``).
    layouts : sequence of dict, optional
        For each frame, a layout update (e.g. a y axis range where the curves grow); none if
        ``None``.

    Returns
    -------
    list of dict
        One Plotly frame per entry of ``data``, in order: ``name``, ``traces``, ``data`` and, if
        ``layouts`` is given, ``layout``.
    """
    built = []
    for i, values in enumerate(data):
        frame = {"name": f"{name} {i}", "traces": list(traces), "data": list(values)}
        if layouts is not None:
            frame["layout"] = layouts[i]
        built.append(frame)
    return built


def slider(
    name: str,
    values: Sequence[float],
    *,
    active: int,
    symbol: str,
    sidebar_value: float,
    margin: int = SLIDER_MARGIN,
) -> dict:
    """A slider over the frames ``"<name> i"``, labelled with ``values``.

    Parameters
    ----------
    name : str
        The frames' name prefix.
    values : sequence of float
        The swept parameter's value at each frame (dimensionless, e.g. ζ or β).
    active : int
        The step shown first.
    symbol : str
        The parameter's symbol, e.g. ``"ζ"``.
    sidebar_value : float
        The sidebar's (and the link's) value, named in the read-out beside the slider's.
    margin : int
        Margin in px under the plots that the slider sits in.

    Returns
    -------
    dict
        The layout's slider: each step jumps to its frame without a transition or a redraw.
    """
    steps = [
        {
            "label": f"{value:.3g}",
            "method": "animate",
            "args": [
                [f"{name} {i}"],
                {
                    "frame": {"duration": 0, "redraw": False},
                    "mode": "immediate",
                    "transition": {"duration": 0},
                },
            ],
        }
        for i, value in enumerate(values)
    ]
    return {
        "active": active,
        "steps": steps,
        "x": 0.0,
        "len": 1.0,
        "y": 0.0,
        "yanchor": "top",
        "pad": {"t": margin - 40, "b": 0},
        "currentvalue": {
            "prefix": f"slider {symbol} = ",
            "suffix": f"; sidebar {symbol} = {sidebar_value:.3g} (in the link)",
            "font": {"size": FONT_SIZE - 4},
        },
        "font": {"size": FONT_SIZE - 5},
        "transition": {"duration": 0},
    }
