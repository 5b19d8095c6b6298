"""Downloads: the names of a page's files, its CSV, the charts' PNG options."""

from __future__ import annotations

import streamlit as st

from sdofweb.app import _exports as exports
from sdofweb.app.ui import _keys as keys
from sdofweb.app.ui import _share as share
from sdofweb.app.ui._sidebar import current_config
from sdofweb.response import Response

__all__ = [
    "CHART_CONFIG",
    "csv_download",
    "download_stem",
]


#: Plotly configuration of every chart: no logo, and a toolbar PNG at twice the screen resolution
#: (:func:`chart` names the PNG after the page, the chart and the system).
_IMAGE_OPTIONS: dict[str, object] = {"scale": 2}


CHART_CONFIG = {"displaylogo": False, "toImageButtonOptions": _IMAGE_OPTIONS}


def download_stem(chart_key: str | None = None) -> str:
    """The name, without extension, of a download from the page shown.

    Parameters
    ----------
    chart_key : str, optional
        The chart's widget key, e.g. ``"time_chart"``; None for the page's CSV.

    Returns
    -------
    str
        The page, the chart and, where the page shows the sidebar's system, the system
        (:func:`exports.file_stem`).
    """
    state = st.session_state
    return exports.file_stem(
        state.get(keys.PAGE, "sdofweb"),
        chart_key,
        current_config(),
        state.get(keys.PAGE_USES, frozenset()),
    )


def csv_download(response: Response) -> None:
    """A button that downloads the time series t, x, v, a as CSV (full float64 precision), after
    a header block with the system and the page's link (:func:`exports.time_series_csv`).

    The file is written only when the button is clicked, so a rerun pays nothing for it; its
    name and link are made now, while the URL holds this run's values.

    Parameters
    ----------
    response : Response
        The time series to download: t in s, x in m, v in m/s, a in m/s².
    """
    config = current_config()
    link = share.current_link(st.session_state.get(keys.PAGE, "")).url
    st.download_button(
        "Download t, x, v, a as CSV",
        data=lambda: exports.time_series_csv(response, config, link),
        file_name=f"{download_stem()}.csv",
        mime="text/csv",
        key="csv",
        on_click="ignore",
    )
