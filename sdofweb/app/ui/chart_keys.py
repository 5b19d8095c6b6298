"""The keyboard for the charts' own controls: the ζ and β sliders drawn in the Frequency, Regimes
and Forced figures, and the animation's buttons and time slider.

Plotly draws them in SVG, which Tab never reaches, and has no keyboard of its own for them. The
script (``chart_keys.js``, a Streamlit custom component run in the page) lays a focusable
stand-in over each: a button that clicks Plotly's button, and an element with the slider role
whose arrow keys, Page Up/Down, Home and End press Plotly's slider at that step. The mouse goes
through the stand-ins to Plotly's controls as before; the focus ring is the app's.
"""

from __future__ import annotations

from pathlib import Path

import streamlit as st

__all__ = ["COMPONENT", "chart_keys"]

#: The component's registered name (unique in the app).
COMPONENT = "sdofweb_chart_keys"

_CSS = """
.sdof-keys { position: absolute; inset: 0; pointer-events: none; z-index: 3; }
.sdof-key { position: absolute; pointer-events: none; background: transparent; border: 0;
  padding: 0; margin: 0; border-radius: 4px; }
.sdof-key:focus-visible { outline: 3px solid #1a56c4; outline-offset: 2px; }
"""

_mount = st.components.v2.component(
    COMPONENT,
    js=(Path(__file__).with_name("chart_keys.js")).read_text(encoding="utf-8"),
    css=_CSS,
    isolate_styles=False,
)


def chart_keys(key: str = "chart_keys") -> None:
    """Start the script that gives the page's chart controls their keyboard (once per page).

    Parameters
    ----------
    key : str
        The component's key.
    """
    _mount(key=key, data={})
