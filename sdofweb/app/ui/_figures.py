"""Charts on a page: drawing a figure (keeping one is :func:`sdofweb.app.ui.memo`'s job)."""

from __future__ import annotations

import streamlit as st

from sdofweb.app.ui._downloads import _IMAGE_OPTIONS, CHART_CONFIG, download_stem

__all__ = ["chart"]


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
