"""Charts on a page: drawing a figure (keeping one is :func:`sdofweb.app.ui.memo`'s job)."""

from __future__ import annotations

import streamlit as st

from sdofweb.app.ui._downloads import CHART_CONFIG, image_options

__all__ = ["chart"]


def chart(figure, *, key: str, caption: str, on_select=None) -> None:
    """Draw a Plotly figure with :data:`CHART_CONFIG` (its toolbar's PNG and CSV described by
    :func:`image_options`), and below it its text alternative.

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
    config = {**CHART_CONFIG, "toImageButtonOptions": image_options(key, caption)}
    if on_select is None:
        st.plotly_chart(figure, key=key, config=config)
    else:
        st.plotly_chart(
            figure, key=key, config=config, on_select=on_select, selection_mode="points"
        )
    st.caption(caption)
