"""Downloads: the names of a page's files, its CSV, what a chart's own exports say.

Every chart's toolbar downloads the chart as a PNG and its plotted data as a CSV; the browser
writes both (``chart_tools.js``) from what :func:`image_options` gives it: the file's name, the
figure's title and caption, and the CSV's header block.
"""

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
    "image_options",
]


#: Plotly configuration of every chart: no logo, and a toolbar PNG at twice the screen resolution
#: (:func:`image_options` adds its name, title and caption).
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


def image_options(chart_key: str, caption: str) -> dict[str, object]:
    """The toolbar's export options of a chart (Plotly's ``toImageButtonOptions``).

    Parameters
    ----------
    chart_key : str
        The chart's widget key, e.g. ``"time_chart"``.
    caption : str
        What the chart shows (Markdown), printed under the exported figure's title.

    Returns
    -------
    dict
        Plotly's ``scale`` and ``filename`` (:func:`download_stem`), and under ``"sdofweb"`` what
        ``chart_tools.js`` writes into the files: the figure's ``title`` (the page and the
        system, :func:`exports.figure_title`), its ``caption``, and the CSV's ``header`` lines
        (:func:`exports.header_lines`: the system only where the page shows it).
    """
    state = st.session_state
    page = state.get(keys.PAGE, "sdofweb")
    uses = state.get(keys.PAGE_USES, frozenset())
    config = current_config()
    shows_system = exports.SYSTEM <= uses
    title = exports.figure_title(state.get(keys.PAGE_TITLE, page), config, uses)
    link = share.link_to_what_shows(page, config, uses).url
    header = exports.header_lines(
        f"chart data: {title}", config if shows_system else None, link, uses
    )
    return {
        **_IMAGE_OPTIONS,
        "filename": download_stem(chart_key),
        "sdofweb": {"title": title, "caption": caption, "header": header},
    }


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
