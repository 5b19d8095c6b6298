"""Shared Streamlit pieces: the sidebar, its URL binding, presets, and the rendering helpers.

State lives in ``st.session_state`` under the URL parameter names (``m``, ``k``, ``c``, ``zeta``,
``x0``, ``v0``, ``P0``, ``omega``, ``duration``, ``damping_mode``, ``parts``), which are also the
slider keys; each slider's exact-number entry has the key ``<name>_exact`` and the two are kept
equal by their change callbacks. Every rerun writes the configuration back into the URL.
"""

from __future__ import annotations

import ctypes
import dataclasses
import gc
import importlib
import math
import sys
import threading
import time

import numpy as np
import streamlit as st

from sdofweb.app import parameters
from sdofweb.app.content import guide
from sdofweb.app.derived import Derived, derived_quantities
from sdofweb.app.parameters import QUANTITIES, Config, Preset, Quantity
from sdofweb.response import Response

_READY = "_sdofweb_ready"
_IGNORED = "_sdofweb_ignored"
_NOTICE = "_sdofweb_notice"
_WRITTEN = "_sdofweb_written"
_DAMPING_LABELS = {"c": "coefficient c", "zeta": "ratio ζ"}
RELEASE_INTERVAL_S = 10.0
_release_lock = threading.Lock()
_last_release_s = time.monotonic()
_MALLOC_TRIM = getattr(ctypes.CDLL(None), "malloc_trim", None) if sys.platform == "linux" else None


def _exact_key(name: str) -> str:
    return f"{name}_exact"


def _set(name: str, value: float) -> None:
    """Put ``value`` in the slider and its exact entry (allowed before they are drawn)."""
    st.session_state[name] = float(value)
    st.session_state[_exact_key(name)] = float(value)


def _write_config(config: Config) -> None:
    for name in QUANTITIES:
        _set(name, getattr(config, name))
    st.session_state["damping_mode"] = config.damping_mode
    st.session_state["parts"] = config.parts


def current_config() -> Config:
    """The configuration in the sidebar (call after :func:`sidebar` in the same run)."""
    state = st.session_state
    mode = state["damping_mode"]
    inactive = "c" if mode == "zeta" else "zeta"  # its widget is not drawn, so its state is gone
    values = {name: float(state[name]) for name in QUANTITIES if name != inactive}
    config = Config(damping_mode=mode, parts=bool(state["parts"]), **values)
    osc = config.oscillator
    return dataclasses.replace(config, **{inactive: osc.zeta if mode == "c" else osc.c})


def _copy(source: str, target: str) -> None:
    st.session_state[target] = st.session_state[source]


def _switch_damping() -> None:
    """Keep the motion when damping changes from c to ζ or back (clipped to the new range)."""
    state = st.session_state
    critical = 2.0 * math.sqrt(state["m"] * state["k"])
    if state["damping_mode"] == "zeta":
        quantity, value = QUANTITIES["zeta"], state["c"] / critical
    else:
        quantity, value = QUANTITIES["c"], state["zeta"] * critical
    _set(quantity.name, min(max(value, quantity.minimum), quantity.maximum))


def _apply_preset() -> None:
    key = st.session_state["preset"]
    if key is not None:
        preset_config = parameters.PRESETS_BY_KEY[key].config
        _write_config(dataclasses.replace(preset_config, parts=st.session_state["parts"]))


def _format_option(value: float) -> str:
    return parameters.format_number(value, 4)


def _quantity_input(quantity: Quantity) -> None:
    """A slider (logarithmic grid where the quantity spans decades) with an exact entry below it.

    No columns: each column is a message of its own to the browser, and the sidebar's eight
    quantities in columns cost a rerun 24 more messages.
    """
    name, exact = quantity.name, _exact_key(quantity.name)
    if quantity.log_scale:
        st.select_slider(
            quantity.label,
            options=parameters.slider_options(quantity, st.session_state[name]),
            format_func=_format_option,
            key=name,
            on_change=_copy,
            args=(name, exact),
        )
    else:
        st.slider(
            quantity.label,
            min_value=quantity.minimum,
            max_value=quantity.maximum,
            step=quantity.step,
            format="%g",
            key=name,
            on_change=_copy,
            args=(name, exact),
        )
    st.number_input(
        f"{quantity.label}, exact value",
        min_value=quantity.minimum,
        max_value=quantity.maximum,
        step=quantity.step,
        format="%g",
        key=exact,
        on_change=_copy,
        args=(exact, name),
        label_visibility="collapsed",
    )


def send_to_sidebar(**values: float) -> None:
    """Load quantities computed on a page (e.g. ``m``, ``c``, ``k``) into the shared sidebar.

    Use it as a button's ``on_click`` callback, so that the sidebar is drawn with the new values in
    the same rerun. Values beyond a slider's range are clipped to it, and the sidebar says so; a
    damping coefficient ``c`` switches the damping entry to c.

    Parameters
    ----------
    **values : float
        Sidebar quantities by their URL names, in the sidebar's units (kg, N/m, N·s/m, ...).
    """
    clipped = []
    for name, value in values.items():
        quantity = QUANTITIES[name]
        kept = min(max(float(value), quantity.minimum), quantity.maximum)
        if kept != float(value):
            clipped.append(f"{name} = {parameters.format_number(float(value), 4)} became {kept:g}")
        _set(name, kept)
    if "c" in values:
        st.session_state["damping_mode"] = "c"
    if clipped:
        st.session_state[_NOTICE] = (
            "Beyond the sidebar's range, so clipped to it: " + "; ".join(clipped) + "."
        )


def _load_url_once() -> None:
    """On a session's first run, read the URL into the sidebar and remember what was ignored."""
    if _READY in st.session_state:
        return
    parsed = parameters.parse_query(st.query_params.to_dict())
    _write_config(parsed.config)
    st.session_state[_IGNORED] = parsed.ignored
    st.session_state[_READY] = True


def sidebar() -> Config:
    """Draw the shared sidebar, sync the URL, and return the configuration it shows.

    On the first run of a session the URL's values are loaded first, and a short warning names
    every parameter that was ignored (the reasons quote a value only if it is a valid number).
    """
    _load_url_once()
    ignored = st.session_state.pop(_IGNORED, ())
    if ignored:
        reasons = "; ".join(item.reason for item in ignored)
        st.warning(
            f"Some link values were ignored, defaults used instead: {reasons}.",
            icon=":material/warning:",
        )
    notice = st.session_state.pop(_NOTICE, None)
    if notice:
        st.info(notice, icon=":material/info:")
    state = st.session_state
    state["preset"] = getattr(parameters.matching_preset(current_config()), "key", None)
    with st.sidebar:
        st.selectbox(
            "Preset",
            options=[preset.key for preset in parameters.PRESETS],
            format_func=lambda key: parameters.PRESETS_BY_KEY[key].title,
            index=None,
            placeholder="Custom values: choose a preset…",
            key="preset",
            on_change=_apply_preset,
        )
        st.subheader("System")
        for name in ("m", "k"):
            _quantity_input(QUANTITIES[name])
        st.radio(
            "Damping given as",
            options=parameters.DAMPING_MODES,
            format_func=_DAMPING_LABELS.get,
            key="damping_mode",
            horizontal=True,
            on_change=_switch_damping,
        )
        _quantity_input(QUANTITIES[state["damping_mode"]])
        osc = current_config().oscillator
        if state["damping_mode"] == "c":
            st.caption(f"ζ = c/c_c = {osc.zeta:.4g}, with c_c = {osc.c_critical:.4g} N·s/m")
        else:
            st.caption(f"c = ζ c_c = {osc.c:.4g} N·s/m, with c_c = {osc.c_critical:.4g} N·s/m")
        st.subheader("Start and forcing")
        for name in ("x0", "v0", "P0", "omega", "duration"):
            _quantity_input(QUANTITIES[name])
        st.caption(f"{state['duration'] / osc.period_n:.3g} natural periods 2π/ωₙ are shown.")
        st.toggle("Show steady and transient parts", key="parts")
    config = current_config()
    query = config.to_query()
    current = st.query_params.to_dict()
    pages_own = {name: current[name] for name in parameters.PAGE_PARAMETERS if name in current}
    if current != {**query, **pages_own}:
        st.query_params.from_dict({**query, **pages_own})
    st.session_state[_WRITTEN] = query
    return config


def preset_note(preset: Preset | None, *, page: str) -> None:
    """The active preset's note and what the paper's script gets wrong, on the preset's own page.

    Elsewhere the note would describe a chart that is not there: the page names the preset and
    links to its page instead.
    """
    if preset is None:
        return
    if page != preset.page:
        st.caption(f"Preset: {preset.title}.")
        st.page_link(f"pages/{preset.page}.py", label="Open the page this preset is for")
        return
    st.info(f"**{preset.title}.** {preset.note}", icon=":material/menu_book:")
    if preset.paper_error:
        st.caption(f"What the paper's script gets wrong: {preset.paper_error}")


def regime_badge(regime: str, *, forced: bool, resonant: bool) -> None:
    """A coloured badge naming the damping regime (and undamped resonance when it applies)."""
    colours = {
        "undamped": "orange",
        "underdamped": "blue",
        "critically damped": "green",
        "overdamped": "violet",
    }
    text = f":{colours[regime]}-badge[{regime}]"
    text += " :gray-badge[forced]" if forced else " :gray-badge[free]"
    if resonant:
        text += " :red-badge[undamped resonance: no steady state]"
    st.markdown(text)


def equations(motion: str, general: str, numeric: str) -> None:
    """The equation of motion and the solution (general form, then with numbers), as LaTeX."""
    st.latex(rf"\text{{equation of motion:}}\quad {motion}")
    general_side = general.removeprefix("x(t) = ")
    numeric_side = numeric.removeprefix("x(t) = ")
    st.latex(rf"\begin{{aligned}} x(t) &= {general_side} \\ &= {numeric_side} \end{{aligned}}")


def _shown(value: float, unit: str = "") -> str:
    """A value with 4 significant digits and its unit, or ∞."""
    return "∞" if math.isinf(value) else f"{value:.4g}{unit}"


def forcing_summary(config: Config, peak: tuple[float, float]) -> None:
    """One line: amplification and phase lag at the current ω, the steady amplitude, the peak."""
    osc = config.oscillator
    values = {item.name: item.value for item in derived_quantities(config)}
    omega_peak, height = peak
    if math.isinf(height):
        peak_text = f"unbounded at ω = ωₙ = {osc.omega_n:.4g} rad/s (no damping)"
    elif omega_peak == 0.0:
        peak_text = "none: k|H| falls from 1 at ω = 0 (ζ ≥ 1/√2)"
    else:
        peak_text = f"k|H| = {height:.4g} at ω = {omega_peak:.4g} rad/s"
    steady = values["steady amplitude"]
    st.markdown(
        f"At ω = {config.omega:.4g} rad/s (β = {config.omega / osc.omega_n:.4g}): "
        f"k|H| = {_shown(values['amplification at ω'])}, ψ = {values['phase lag at ω']:.4g}°, "
        f"steady amplitude P₀|H| = {_shown(steady, ' m')}. Resonance peak: {peak_text}."
    )


def derived_table(quantities: tuple[Derived, ...]) -> None:
    """A compact markdown table of the derived quantities (values with 4 significant digits)."""
    rows = ["| | quantity | value |", "|---|---|---|"]
    for item in quantities:
        if item.value is None:
            value = "—"
        else:
            separator = "" if item.unit == "°" else " "
            value = _shown(item.value, f"{separator}{item.unit}").strip()
        rows.append(f"| ${item.symbol}$ | {item.name} | {value} |")
    st.markdown("\n".join(rows))


#: Plotly configuration of every chart: no logo, and a toolbar PNG at twice the screen resolution.
CHART_CONFIG = {"displaylogo": False, "toImageButtonOptions": {"scale": 2}}


def time_series_csv(response: Response) -> bytes:
    """t (s), x (m), v (m/s), a (m/s²) as CSV with a header row, every float round-trip exact."""
    table = np.column_stack([response.t, response.x, response.v, response.a])
    header = "t (s),x (m),v (m/s),a (m/s^2)\n"
    rows = (",".join(repr(float(value)) for value in row) for row in table)
    return (header + "\n".join(rows)).encode()


def csv_download(response: Response) -> None:
    """A button that downloads the time series t, x, v, a as CSV (full float64 precision).

    The file is written only when the button is clicked, so a rerun pays nothing for it.
    """
    st.download_button(
        "Download t, x, v, a as CSV",
        data=lambda: time_series_csv(response),
        file_name="sdof-time-response.csv",
        mime="text/csv",
        key="csv",
        on_click="ignore",
    )


def follow_link() -> None:
    """Reload the sidebar from the URL when a link was followed within this session.

    The sidebar reads the URL on a session's first run only, then writes its values into it; a
    non-empty URL that differs from what it wrote last comes from a link (the Guide's page links),
    so the next :func:`sidebar` reads it again. An empty one comes from a page switch, which clears
    the URL, and is left alone. A page's own parameters (``parameters.PAGE_PARAMETERS``) are the
    page's business and not compared. Call it before :func:`sidebar`.
    """
    written = st.session_state.get(_WRITTEN)
    current = {
        name: value
        for name, value in st.query_params.to_dict().items()
        if name not in parameters.PAGE_PARAMETERS
    }
    if written is not None and current and current != written:  # a page switch clears the URL
        st.session_state.pop(_READY, None)


def learning_aids(page_name: str) -> None:
    """Collapsed sidebar boxes: what to notice on the page ``page_name``, and the glossary.

    Parameters
    ----------
    page_name : str
        The page's file name without ``.py`` (its URL path), a key of :data:`guide.NOTICES`.
    """
    with st.sidebar:
        notices = guide.NOTICES.get(page_name, ())
        if notices:
            with st.expander("What to notice on this page", icon=":material/visibility:"):
                st.markdown("\n".join(f"- {text}" for text in notices))
        with st.expander("Glossary of symbols", icon=":material/menu_book:"):
            st.markdown(guide.glossary_markdown())


def chart(figure, *, key: str, caption: str, on_select=None) -> None:
    """Draw a Plotly figure with :data:`CHART_CONFIG`, and below it its text alternative.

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
    if on_select is None:
        st.plotly_chart(figure, key=key, config=CHART_CONFIG)
    else:
        st.plotly_chart(
            figure, key=key, config=CHART_CONFIG, on_select=on_select, selection_mode="points"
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


def release_memory() -> None:
    """Collect garbage and give freed heap memory back, at most every ``RELEASE_INTERVAL_S``.

    Streamlit's collection after every rerun (``runner.postScriptGC``) is off in production: it
    took 40 % of the server's CPU under classroom load. Without any, the reference cycles of
    sessions that have expired wait for a full collection that an idle server never reaches. And
    glibc's ``malloc`` keeps the freed pages inside its heap unless asked (``malloc_trim``; other
    C libraries have no such call and skip that step). One call costs about 0.1 s of CPU, so about
    1 % of a core at this interval. Called from ``app.py`` on every rerun.
    """
    global _last_release_s
    if time.monotonic() - _last_release_s < RELEASE_INTERVAL_S:
        return
    if not _release_lock.acquire(blocking=False):
        return  # another session's rerun is at it
    try:
        _last_release_s = time.monotonic()
        gc.collect()
        if _MALLOC_TRIM is not None:
            _MALLOC_TRIM(0)
    finally:
        _release_lock.release()


#: Libraries a page loads on first use that other sessions' code may find half-imported.
PAGE_LIBRARIES = ("pandas", "pyarrow")  # both loaded by st.data_editor (Stiffness elements)


def import_page_libraries() -> None:
    """Import every library of :data:`PAGE_LIBRARIES` before this run builds anything.

    Plotly's validators look for pandas in ``sys.modules`` without importing it. While one
    session's first ``st.data_editor`` imports pandas, every session building a figure on another
    thread finds the module half-initialised and fails ("partially initialized module 'pandas'
    has no attribute 'Series'"). An ``import`` waits for an import running on another thread to
    finish, so importing here, from ``app.py`` at the start of every run, gives every session the
    whole module. Only the first run of a process pays for it: about 0.45 s, and 71 MB of
    resident memory that the process's first visit to Stiffness elements would add anyway.
    """
    for name in PAGE_LIBRARIES:
        importlib.import_module(name)
