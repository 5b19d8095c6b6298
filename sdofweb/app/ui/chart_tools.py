"""The charts' own tools, in the browser: the keyboard for the controls Plotly draws (the ζ and β
sliders of the Frequency, Regimes and Forced figures, the animation's buttons and time slider),
and the toolbar's exports (the figure as a PNG for a report, the plotted data as a CSV).

Plotly draws its controls in SVG, which Tab never reaches, and has no keyboard of its own for
them. The script (``chart_tools.js``, a Streamlit custom component run in the page) lays a
focusable stand-in over each: a button that clicks Plotly's button, and an element with the
slider role whose arrow keys, Page Up/Down, Home and End press Plotly's slider at that step. The
mouse goes through the stand-ins to Plotly's controls as before; the focus ring is the app's.

Streamlit hands Plotly a configuration of plain JSON, so the toolbar's PNG cannot be told what
to leave out. The script takes over its camera button: the figure is exported with its title
and caption (from ``toImageButtonOptions``, :func:`sdofweb.app.ui._downloads.image_options`) and
without the chart's sliders, buttons and the curves only a chart slider draws
(:data:`sdofweb.app.charts.sweep.SWEPT_META`). A button beside it writes the plotted data as a
CSV after the app's header block, with no round trip to the server.
"""

from __future__ import annotations

from pathlib import Path

import streamlit as st

__all__ = ["COMPONENT", "chart_tools"]

#: The component's registered name (unique in the app).
COMPONENT = "sdofweb_chart_tools"

_CSS = """
.sdof-keys { position: absolute; inset: 0; pointer-events: none; z-index: 3; }
.sdof-key { position: absolute; pointer-events: none; background: transparent; border: 0;
  padding: 0; margin: 0; border-radius: 4px; }
.sdof-key:focus-visible { outline: 3px solid #1a56c4; outline-offset: 2px; }
"""

_mount = st.components.v2.component(
    COMPONENT,
    js=(Path(__file__).with_name("chart_tools.js")).read_text(encoding="utf-8"),
    css=_CSS,
    isolate_styles=False,
)


def chart_tools(key: str = "chart_tools") -> None:
    """Start the script that gives the page's charts their keyboard and exports (once a page).

    Parameters
    ----------
    key : str
        The component's key.
    """
    _mount(key=key, data={})
