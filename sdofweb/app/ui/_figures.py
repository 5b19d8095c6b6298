"""Charts on a page: drawing a figure (keeping one is :func:`sdofweb.app.ui.memo`'s job)."""

from __future__ import annotations

import numpy as np
import streamlit as st

from sdofweb.app.ui._downloads import _IMAGE_OPTIONS, CHART_CONFIG, download_stem
from sdofweb.app.ui._sidebar import send_to_sidebar

__all__ = ["chart", "clicked_start"]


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
