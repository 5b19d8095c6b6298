"""Charts on a page: drawing a figure, and the figures shared between sessions."""

from __future__ import annotations

from collections.abc import Callable, Hashable

import numpy as np
import streamlit as st

from sdofweb.app.charts.cache import FigureCache
from sdofweb.app.ui._downloads import _IMAGE_OPTIONS, CHART_CONFIG, download_stem
from sdofweb.app.ui._sidebar import send_to_sidebar

__all__ = [
    "FIGURES",
    "chart",
    "clicked_start",
    "shared_figure",
]


#: The figures shared by every session of this process (:mod:`sdofweb.app.charts.cache`): up to
#: 256 figures and 4 MB of their arrays' text, about 16 MB resident (195 time charts). A class on
#: the teacher's values needs a few dozen; a class dragging sliders anywhere shares few anyway.
FIGURES = FigureCache(max_entries=256, max_bytes=4_000_000)


def shared_figure(name: str, inputs: Hashable, build: Callable):
    """The figure ``build()`` makes of ``inputs``, built once for all sessions of the process.

    A class opening the teacher's link draws the same charts in every session: from the second
    session on that asks for it, they get the same object from :data:`FIGURES`, whose JSON form
    is computed once too. Pass it to :func:`chart` (Streamlit only reads it); never change it.

    Parameters
    ----------
    name : str
        Names the figure among the app's shared figures, e.g. ``"time_response"``.
    inputs : hashable
        Everything the figure is built from: the :class:`~sdofweb.app.parameters.Config` and the
        page's own inputs. Two requests share a figure exactly when their names and inputs are
        equal, so nothing ``build`` uses may be left out.
    build : callable
        Builds the figure from ``inputs`` (called with no arguments, only when none is held).

    Returns
    -------
    plotly.graph_objects.Figure
        The figure (a :class:`~sdofweb.app.charts.cache.SharedFigure` once shared).
    """
    return FIGURES.get((name, inputs), build)


def chart(figure, *, key: str, caption: str, on_select=None) -> None:
    """Draw a Plotly figure with :data:`CHART_CONFIG` (its PNG named by :func:`download_stem`),
    and below it its text alternative.

    Parameters
    ----------
    figure : plotly.graph_objects.Figure
        The chart.
    key : str
        Streamlit element key.
    caption : str
        What the chart shows, with its key numbers and units, for readers who cannot see it.
    on_select : callable, optional
        Called (before the rerun) when a point of the chart is clicked; the clicked points are
        then in ``st.session_state[key].selection.points``.
    """
    image = {**_IMAGE_OPTIONS, "filename": download_stem(key)}
    config = {**CHART_CONFIG, "toImageButtonOptions": image}
    if on_select is None:
        st.plotly_chart(figure, key=key, config=config)
    else:
        st.plotly_chart(
            figure, key=key, config=config, on_select=on_select, selection_mode="points"
        )
    st.caption(caption)


def clicked_start(key: str):
    """An ``on_select`` callback for the chart ``key``: a clicked ruler tick becomes x₀.

    The ruler's ticks are the chart's only points with ``customdata``, which holds the tick's
    displacement in m; a click elsewhere is ignored.

    Parameters
    ----------
    key : str
        The chart's Streamlit key.

    Returns
    -------
    callable
        The callback, which loads the clicked displacement into the sidebar's x₀.
    """

    def set_start() -> None:
        points = st.session_state[key].selection.points
        ticks = [point["customdata"] for point in points if point.get("customdata") is not None]
        if ticks:
            send_to_sidebar(x0=float(np.ravel(ticks[-1])[0]))

    return set_start
