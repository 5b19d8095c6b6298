"""The animation as an apparatus: the mass dragged to set x₀, a stopwatch, a reference line.

The script (``apparatus.js``, a Streamlit custom component run in the page) works on every
animation chart of the page (those whose layout carries ``meta.apparatus``, from
:func:`sdofweb.app.charts.animation.handles`):

* **Drag the mass** (mouse, pen or touch) in the lane it slides in: the drawing follows the
  pointer on the x₀ slider's own step; released, the value goes to the sidebar
  (:func:`released`, with v₀ = 0: it was held still) and, once the page shows the new start,
  the animation plays from it.
* **A stopwatch** (Start / Stop / Reset above the chart) that reads the animation's own clock, the
  simulated time the drawing shows (at 1× that is wall time; in slow motion it still reads the
  system's seconds).
* **A reference line**, dragged along the motion, that reads on the ruler's scale.
* **Two charts play together**: a button or the time slider of one drives the other too.
"""

from __future__ import annotations

import time
from pathlib import Path

import numpy as np
import streamlit as st

from sdofweb.app import parameters
from sdofweb.app.charts import animation as charts_animation
from sdofweb.app.ui import _keys as keys
from sdofweb.app.ui._sidebar import send_to_sidebar

__all__ = [
    "COMPONENT",
    "apparatus",
    "clicked_start",
    "control_data",
    "measured",
    "released",
    "start",
]

#: The component's registered name (unique in the app).
COMPONENT = "sdofweb_apparatus"

_CSS = """
.sdof-tools { display: flex; flex-wrap: wrap; align-items: center; gap: 0.5rem;
  font-size: 16px; min-height: 40px; }
.sdof-tools button { font: inherit; min-height: 40px; min-width: 4.5rem; padding: 0 0.8rem;
  border-radius: 0.5rem; border: 1px solid rgba(128,128,128,0.6); background: transparent;
  color: inherit; cursor: pointer; }
.sdof-tools button:focus-visible, .sdof-tools input:focus-visible {
  outline: 3px solid #0072B2; outline-offset: 2px; }
.sdof-watch b { font-variant-numeric: tabular-nums; font-size: 20px; display: inline-block;
  min-width: 5.5rem; text-align: right; }
.sdof-line-switch { display: inline-flex; align-items: center; gap: 0.3rem; min-height: 40px; }
.sdof-line-switch input { width: 20px; height: 20px; }
.sdof-overlay { position: absolute; inset: 0; pointer-events: none; z-index: 2; }
.sdof-lane { position: absolute; pointer-events: auto; cursor: grab; touch-action: none; }
.sdof-lane:active { cursor: grabbing; }
.sdof-lane:focus-visible, .sdof-line:focus-visible { outline: 3px solid #1a56c4;
  outline-offset: 2px; }
.sdof-line { position: absolute; pointer-events: none; }
.sdof-line i { position: absolute; left: 50%; top: 0; bottom: 0; border-left: 2px dashed #CC79A7;
  transform: translateX(-1px); }
.sdof-line span { position: absolute; left: 50%; top: -30px; transform: translateX(-50%);
  font-size: 16px; line-height: 24px; padding: 0 6px; color: #A8447D; white-space: nowrap;
  font-family: Arial, sans-serif; background: rgba(255,255,255,0.7); border: 1px solid #CC79A7;
  border-radius: 4px; pointer-events: auto; cursor: ew-resize; touch-action: none; }
.sdof-line.sdof-across span { cursor: ns-resize; }
.sdof-line.sdof-across i { left: 0; right: 0; top: 50%; bottom: auto; border-left: 0;
  border-top: 2px dashed #CC79A7; transform: translateY(-1px); }
.sdof-line.sdof-across span { left: 100%; top: 50%; transform: translateY(-50%); margin-left: 4px; }
.sdof-held { position: absolute; font-size: 16px; font-family: Arial, sans-serif;
  background: rgba(255,255,255,0.85); color: #222; padding: 0 0.3rem; border-radius: 0.25rem; }
.sdof-hidden { display: none; }
"""

_mount = st.components.v2.component(
    COMPONENT,
    js=(Path(__file__).with_name("apparatus.js")).read_text(encoding="utf-8"),
    css=_CSS,
    isolate_styles=False,
)


def control_data(quantity: parameters.Quantity) -> dict:
    """The x₀ control as the script needs it: range, step and the step's decimals.

    Parameters
    ----------
    quantity : Quantity
        The sidebar quantity the drag sets (x₀).

    Returns
    -------
    dict
        ``min``, ``max``, ``step`` in the quantity's unit and ``decimals`` (of the step), so that
        a value the script rounds is the one :meth:`Quantity.on_step` gives.
    """
    decimals = next(d for d in range(16) if round(quantity.step, d) == quantity.step)
    return {
        "min": quantity.minimum,
        "max": quantity.maximum,
        "step": quantity.step,
        "decimals": decimals,
    }


def released(key: str) -> None:
    """The component's callback: the released mass's x₀ goes to the sidebar, on its step, with
    v₀ = 0 (it was held still), and the animation then plays from it. A value that is not a
    number is ignored.

    Parameters
    ----------
    key : str
        The component's key.
    """
    value = (st.session_state[key].get("released") or {}).get("x0")
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        return
    try:
        x0 = parameters.QUANTITIES["x0"].on_step(float(value))
    except ValueError:
        return
    start(x0, v0=0.0)


def start(x0: float, **more: float) -> None:
    """Load ``x0`` (m) into the sidebar and have the animation play from it once shown.

    Parameters
    ----------
    x0 : float
        The initial displacement in m, on the x₀ slider's step.
    **more : float
        Further sidebar quantities: a mass held still and let go starts with ``v0=0``.
    """
    send_to_sidebar(x0=x0, **more)
    st.session_state[keys.AUTOPLAY] = time.time_ns()


def apparatus(x0: float, key: str = "apparatus") -> bool:
    """Draw the stopwatch's controls here and give the page's animation charts their handles.

    Parameters
    ----------
    x0 : float
        The x₀ in m the page's animations start from (they play on their own when this run
        follows a drag or a ruler click).
    key : str
        The component's key.

    Returns
    -------
    bool
        Whether the charts are narrower than
        :data:`sdofweb.app.charts.animation.NARROW_BELOW` px (a phone), as the script measured
        them; False until it has.
    """
    # Kept, not taken: a render the browser replaces before it has drawn the new start (a rerun
    # after it, under load) would otherwise lose the play; the script plays each token once.
    play = st.session_state.get(keys.AUTOPLAY)
    narrow = st.session_state.get(keys.NARROW) is True
    _mount(
        key=key,
        data={
            "control": control_data(parameters.QUANTITIES["x0"]),
            "play": play,
            "x0": x0,
            "narrow": narrow,
            "narrow_below": charts_animation.NARROW_BELOW,
        },
        default={"narrow": False},
        on_released_change=lambda: released(key),
        on_narrow_change=lambda: measured(key),
    )
    return narrow


def measured(key: str) -> None:
    """The component's callback: the width it measured, narrow or not, kept for the session.

    Kept apart from the component's own state, which Streamlit forgets on a page without it, so
    that coming back to the animation draws it narrow at once on a phone.

    Parameters
    ----------
    key : str
        The component's key.
    """
    st.session_state[keys.NARROW] = (st.session_state[key] or {}).get("narrow") is True


def clicked_start(key: str):
    """An ``on_select`` callback for the chart ``key``: a clicked ruler tick becomes x₀.

    The ruler's ticks are the chart's only points with ``customdata``, which holds the tick's
    displacement in m; a click elsewhere is ignored. The value lands on the x₀ slider's step
    (a tick at −0.5 + 0.05 · 14 m gives 0.2, not 0.20000000000000007) and the animation plays
    from it (:func:`start`).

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
            start(parameters.QUANTITIES["x0"].on_step(float(np.ravel(ticks[-1])[0])))

    return set_start
