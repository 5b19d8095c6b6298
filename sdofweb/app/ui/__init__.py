"""Shared Streamlit pieces: the sidebar, its URL binding, presets, and the rendering helpers.

State lives in ``st.session_state`` under the URL parameter names (``m``, ``k``, ``c``, ``zeta``,
``x0``, ``v0``, ``P0``, ``omega``, ``duration``, ``damping_mode``, ``parts``). The quantities'
names are also their slider keys; each slider's exact-number entry (shown while
``exact_values`` is on) has the key ``<name>_exact`` and copies a change to its slider.
``duration_follows`` is the toggle that lets the duration follow the system. ``damping_mode``,
``parts`` and ``exact_values`` are plain settings, shown by widgets ``<name>_choice`` in a box
built only while open. Every rerun writes the configuration back into the URL.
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
from collections.abc import Callable, Hashable
from typing import Any

import numpy as np
import streamlit as st

from sdofweb.app import exports, parameters
from sdofweb.app.charts.cache import FigureCache
from sdofweb.app.content import guide, latex
from sdofweb.app.derived import Derived, derived_quantities
from sdofweb.app.parameters import QUANTITIES, Config, Preset, Quantity
from sdofweb.app.ui import share
from sdofweb.response import Response

__all__ = [
    "CHART_CONFIG",
    "FIGURES",
    "PAGE_FRAGMENT",
    "PAGE_LIBRARIES",
    "RELEASE_INTERVAL_S",
    "chart",
    "clicked_start",
    "csv_download",
    "current_config",
    "derived_table",
    "display_equation",
    "download_stem",
    "equations_markdown",
    "follow_link",
    "forcing_summary",
    "import_page_libraries",
    "learning_aids",
    "linked_preset_page",
    "note_visit",
    "notice_markdown",
    "page_header",
    "regime_badges",
    "release_memory",
    "send_to_sidebar",
    "shared_figure",
    "sidebar",
    "sidebar_stale",
    "sync_url",
]

_READY = "_sdofweb_ready"
_IGNORED = "_sdofweb_ignored"
_NOTICE = "_sdofweb_notice"
_WRITTEN = "_sdofweb_written"
_GUIDE_SEEN = "_sdofweb_guide_seen"
_LAST_PAGE = "_sdofweb_last_page"
_PAGE = "_sdofweb_page"  # the URL path of the page shown (for the names of downloads)
_PAGE_USES = "_sdofweb_page_uses"  # the sidebar controls it uses
_SIDEBAR_STALE = "_sdofweb_sidebar_stale"
#: The key of the fragment a page runs in (see :mod:`sdofweb.app.ui.shell`).
PAGE_FRAGMENT = "page"
_EM_SPACES = "\u2003\u2003"  # between formulas: wide, and a line may break there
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
    st.session_state["duration_follows"] = config.duration_follows
    st.session_state["parts"] = config.parts


def current_config() -> Config:
    """The configuration in the sidebar (call after :func:`sidebar` in the same run).

    Returns
    -------
    Config
        The quantities, ``damping_mode``, ``parts`` and ``duration_follows`` held in the session
        (a duration that follows is that of :func:`~sdofweb.app.parameters.following_duration`),
        with both c and ζ filled in: the one not shown is derived from the other.
    """
    state = st.session_state
    mode = state["damping_mode"]
    inactive = "c" if mode == "zeta" else "zeta"  # its widget is not drawn, so its state is gone
    values: dict[str, Any] = {name: float(state[name]) for name in QUANTITIES if name != inactive}
    config = Config(
        damping_mode=mode,
        parts=bool(state["parts"]),
        duration_follows=bool(state.get("duration_follows", True)),
        **values,
    )
    osc = config.oscillator
    if mode == "c":
        return dataclasses.replace(config, zeta=osc.zeta)
    return dataclasses.replace(config, c=osc.c)


def _fragments_showing(name: str) -> list[str]:
    """The keyed fragments that show what a change of the quantity ``name`` (already in the
    session) changes: its own slider, the page, the preset picker if the matching preset
    changed, and for m, k and the damping, the damping line and a duration that follows them."""
    state = st.session_state
    shown = [_fragment_key(name), PAGE_FRAGMENT]
    if getattr(parameters.matching_preset(current_config()), "key", None) != state["preset"]:
        shown.append("preset")
    if name in ("m", "k", "c", "zeta"):
        shown.append("damping_note")
        if state.get("duration_follows", True):
            shown.append(_fragment_key("duration"))
    return shown


def _fragment_key(name: str) -> str:
    return f"quantity_{name}"


def _changed(name: str, source: str | None = None) -> None:
    """Widget callback: the quantity ``name`` moved (on its slider, or on its exact entry
    ``source``). Only the fragments showing it rerun, not the whole sidebar."""
    state = st.session_state
    if source is not None:
        state[name] = state[source]
    if name == "duration":  # a duration moved by hand stops following the system
        state["duration_follows"] = False
    st.rerun(_fragments_showing(name))


def _follows_changed() -> None:
    st.rerun(_fragments_showing("duration"))


def _choose(name: str) -> None:
    """Copy a "More controls" widget's value to the setting it shows."""
    st.session_state[name] = st.session_state[_choice_key(name)]


def _choice_key(name: str) -> str:
    return f"{name}_choice"


def _more_controls(uses: frozenset[str]) -> None:
    """A box, closed at first, with the settings a class changes seldom: damping given as c or
    ζ, the steady and transient parts, the exact-value entries.

    Their widgets are built only while the box is open (three elements fewer to send and draw
    on every rerun), so each shows a setting kept under its own name in the session
    (``damping_mode``, ``parts``, ``exact_values``) and copies a change back to it.
    """
    box = st.expander("More: ζ for c, exact values, parts", key="more_controls", on_change="rerun")
    if not box.open:
        return
    state = st.session_state
    for name in ("damping_mode", "parts", "exact_values"):
        state[_choice_key(name)] = state.get(name, False)
    box.radio(
        "Damping given as",
        options=parameters.DAMPING_MODES,
        format_func=_DAMPING_LABELS.get,
        key=_choice_key("damping_mode"),
        horizontal=True,
        on_change=_switch_damping,
        disabled="damping" not in uses,
    )
    box.toggle(
        "Show steady and transient parts",
        key=_choice_key("parts"),
        on_change=_choose,
        args=("parts",),
        disabled="parts" not in uses,
    )
    box.toggle(
        "Type exact values",
        key=_choice_key("exact_values"),
        on_change=_choose,
        args=("exact_values",),
    )


def _switch_damping() -> None:
    """Keep the motion when damping changes from c to ζ or back (clipped to the new range)."""
    _choose("damping_mode")
    state = st.session_state
    critical = 2.0 * math.sqrt(state["m"] * state["k"])
    if state["damping_mode"] == "zeta":
        quantity, value = QUANTITIES["zeta"], state["c"] / critical
    else:
        quantity, value = QUANTITIES["c"], state["zeta"] * critical
    _set(quantity.name, min(max(value, quantity.minimum), quantity.maximum))


def _apply_preset() -> None:
    """Preset picker callback: every value changes, so the whole app reruns."""
    key = st.session_state["preset"]
    if key is not None:
        preset_config = parameters.PRESETS_BY_KEY[key].config
        _write_config(dataclasses.replace(preset_config, parts=st.session_state["parts"]))
    st.rerun()


def _format_option(value: float) -> str:
    return parameters.format_number(value, 4)


def _quantity_input(quantity: Quantity, *, disabled: bool, exact: bool) -> None:
    """A slider (logarithmic grid where the quantity spans decades), and with ``exact`` an entry
    for the exact number below it; drawn in a keyed fragment of its own (see :func:`sidebar`).

    No columns: each column is a message of its own to the browser, and the sidebar's eight
    quantities in columns cost a rerun 24 more messages.
    """
    name, exact_key = quantity.name, _exact_key(quantity.name)
    state = st.session_state
    if name == "duration" and state.get("duration_follows", True):
        _set(name, current_config().duration)  # the window follows m, k and c
    unused = "Not used on this page: it keeps its value for the others." if disabled else None
    if quantity.log_scale:
        st.select_slider(
            quantity.label,
            options=parameters.slider_options(quantity, float(state[name])),
            format_func=_format_option,
            key=name,
            disabled=disabled,
            help=unused,
            on_change=_changed,
            args=(name,),
        )
    else:
        st.slider(
            quantity.label,
            min_value=quantity.minimum,
            max_value=quantity.maximum,
            step=quantity.step,
            format="%g",
            key=name,
            disabled=disabled,
            help=unused,
            on_change=_changed,
            args=(name,),
        )
    if exact:
        state[exact_key] = state[name]
        st.number_input(
            f"{quantity.label}, exact value",
            min_value=quantity.minimum,
            max_value=quantity.maximum,
            step=quantity.step,
            format="%g",
            key=exact_key,
            disabled=disabled,
            on_change=_changed,
            args=(name, exact_key),
            label_visibility="collapsed",
        )
    if name == "duration":
        st.toggle(
            "Duration follows m, k and c",
            key="duration_follows",
            disabled=disabled,
            on_change=_follows_changed,
            help="A few damped periods, or until the slowest decay is down to about 1 %, "
            "rounded. Moving the duration yourself turns this off.",
        )


def _load(values: dict[str, float]) -> list[str]:
    """Put quantities into the sidebar's state (before its widgets are drawn), each clipped to
    its slider's range; a damping coefficient ``c`` switches the damping entry to c. Returns
    what was clipped, as text."""
    clipped = []
    for name, value in values.items():
        quantity = QUANTITIES[name]
        kept = min(max(float(value), quantity.minimum), quantity.maximum)
        if kept != float(value):
            clipped.append(f"{name} = {parameters.format_number(float(value), 4)} became {kept:g}")
        _set(name, kept)
    if "c" in values:
        st.session_state["damping_mode"] = "c"
    return clipped


def _clipped_notice(clipped: list[str]) -> str:
    return "Beyond the sidebar's range, so clipped to it: " + "; ".join(clipped) + "."


def send_to_sidebar(**values: float) -> None:
    """Load quantities computed on a page (e.g. ``m``, ``c``, ``k``) into the shared sidebar.

    Use it as a button's ``on_click`` callback: the page's run that follows (a page runs in a
    fragment of its own) then reruns the whole app (:func:`sidebar_stale`), which draws the
    sidebar with the new values. Values beyond a slider's range are clipped to it, and the
    sidebar says so; a damping coefficient ``c`` switches the damping entry to c.

    Parameters
    ----------
    **values : float
        Sidebar quantities by their URL names, in the sidebar's units (kg, N/m, N·s/m, ...).
    """
    clipped = _load(values)
    st.session_state[_SIDEBAR_STALE] = True
    if clipped:
        st.session_state[_NOTICE] = _clipped_notice(clipped)


def _drive_if_free() -> None:
    """Give a configuration without a force (P0 = 0, or ω = 0) the force of
    :func:`parameters.drive`, in the sidebar's state before its widgets are drawn, and say so."""
    config = current_config()
    if config.forced and config.omega > 0.0:
        return
    values = parameters.drive(config)
    clipped = _load(values)
    driven = current_config()
    was_zero = "P₀" if config.P0 == 0.0 else "ω"
    notice = (
        f"Opened driven: {was_zero} was 0, so the sidebar and link now say P₀ = {driven.P0:.4g} N "
        f"(k · {driven.P0 / driven.k:.3g} m) at ω = {driven.omega:.4g} rad/s; set P₀ = 0 for "
        "free vibration."
    )
    st.session_state[_NOTICE] = notice + (" " + _clipped_notice(clipped) if clipped else "")


def linked_preset_page() -> str | None:
    """The page of the preset a link names, on the run that reads the link.

    A link such as ``/?preset=fig-7.1`` is about that preset's page.

    Returns
    -------
    str or None
        The page file ``"pages/<name>.py"`` of the preset in the URL's ``preset``, on a
        session's first run (before the sidebar has read the URL); otherwise None, and None for
        a name that is not a preset.
    """
    if _READY in st.session_state:
        return None
    preset = parameters.PRESETS_BY_KEY.get(st.query_params.get("preset", ""))
    return None if preset is None else f"pages/{preset.page}.py"


def _load_url_once() -> None:
    """On a session's first run, read the URL into the sidebar and remember what was ignored."""
    if _READY in st.session_state:
        return
    parsed = parameters.parse_query(st.query_params.to_dict())
    _write_config(parsed.config)
    st.session_state[_IGNORED] = parsed.ignored
    st.session_state[_READY] = True


def _controls_note(uses: frozenset[str]) -> None:
    """A line under the sidebar's sliders: which of its controls this page does not use."""
    if not uses & set(parameters.CONTROLS):
        st.caption(
            "This page does not use the system below: it keeps its values for the other pages."
        )
        return
    unused = [text for name, text in parameters.CONTROLS.items() if name not in uses]
    if unused:
        listed = ", ".join(unused[:-1]) + (" and " if len(unused) > 1 else "") + unused[-1]
        st.caption(f"Greyed out: {listed} change nothing on this page.")


def sidebar(
    uses: frozenset[str] = frozenset(parameters.CONTROLS), *, drive: bool = False
) -> Config:
    """Draw the shared sidebar and return the configuration it shows.

    On the first run of a session the URL's values are loaded first, and a short warning names
    every parameter that was ignored (the reasons quote a value only if it is a valid number).
    With ``drive``, a configuration without a force then gets one (:func:`parameters.drive`),
    and a note above the page says so: the sidebar and the link show the force drawn.
    While the duration follows the system it is set from m, k and c before its slider is drawn.

    The preset picker, each quantity's slider (with its exact entry) and the damping line are
    keyed fragments: moving a slider reruns what shows it (:func:`_fragments_showing`): the
    slider, the preset, the page (the fragment :data:`PAGE_FRAGMENT`), and for m, k and c the
    damping line and the duration; the rest of the sidebar is not sent again.

    Parameters
    ----------
    uses : frozenset of str
        The controls of :data:`parameters.CONTROLS` the page uses; the others are drawn greyed
        out (disabled), with a line saying so.
    drive : bool
        The page just opened is about forced vibration (:attr:`shell.PageEntry.opens_driven`).

    Returns
    -------
    Config
        The configuration it shows (:func:`current_config`).
    """
    _load_url_once()
    if drive:
        _drive_if_free()
    st.session_state[_PAGE_USES] = uses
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
    state.pop(_SIDEBAR_STALE, None)  # drawn now
    exact = bool(state.get("exact_values", False))
    with st.sidebar:
        st.fragment(_preset_picker, key="preset")()
        for name in ("m", "k", state["damping_mode"]):
            _quantity_fragment(name, uses, exact)
        st.fragment(_damping_note, key="damping_note")()
        for name in ("x0", "v0", "P0", "omega", "duration"):
            _quantity_fragment(name, uses, exact)
        _controls_note(uses)
        _more_controls(uses)
    return current_config()


def _quantity_fragment(name: str, uses: frozenset[str], exact: bool) -> None:
    disabled = parameters.control_of(name) not in uses
    st.fragment(_quantity_input, key=_fragment_key(name))(
        QUANTITIES[name], disabled=disabled, exact=exact
    )


def _preset_picker() -> None:
    """The preset picker, showing the preset the sidebar's values match (if any)."""
    st.session_state["preset"] = getattr(parameters.matching_preset(current_config()), "key", None)
    st.selectbox(
        "Preset",
        options=[preset.key for preset in parameters.PRESETS],
        format_func=lambda key: parameters.PRESETS_BY_KEY[key].name,
        index=None,
        placeholder="Preset: custom values",
        key="preset",
        on_change=_apply_preset,
        label_visibility="collapsed",
    )


def _damping_note() -> None:
    """The damping in the other form: ζ for a given c, or c for a given ζ."""
    osc = current_config().oscillator
    if st.session_state["damping_mode"] == "c":
        st.caption(f"ζ = c/c_c = {osc.zeta:.4g}, with c_c = {osc.c_critical:.4g} N·s/m")
    else:
        st.caption(f"c = ζ c_c = {osc.c:.4g} N·s/m, with c_c = {osc.c_critical:.4g} N·s/m")


def sync_url() -> None:
    """Write the sidebar's configuration into the URL (done by every run of a page)."""
    query = current_config().to_query()
    current = st.query_params.to_dict()
    pages_own = {name: current[name] for name in parameters.PAGE_PARAMETERS if name in current}
    if current != {**query, **pages_own}:
        st.query_params.from_dict({**query, **pages_own})
    st.session_state[_WRITTEN] = query


def sidebar_stale() -> bool:
    """True once: a callback changed the sidebar's values (:func:`send_to_sidebar`) during a run
    of the page alone, so the whole app must run to show them.

    Returns
    -------
    bool
        Whether the sidebar is stale; the flag is cleared by asking (and by drawing the sidebar).
    """
    return bool(st.session_state.pop(_SIDEBAR_STALE, False))


def regime_badges(regime: str, *, forced: bool, resonant: bool = False) -> str:
    """Coloured badges (Markdown) naming the damping regime, free or forced, and undamped
    resonance when it applies; for :func:`page_header`.

    Parameters
    ----------
    regime : str
        One of :data:`~sdofweb.REGIMES`.
    forced : bool
        Whether a force acts.
    resonant : bool
        Whether the system is undamped and driven at ω = ωn.

    Returns
    -------
    str
        Streamlit badges: the regime (orange undamped, blue underdamped, green critically
        damped, violet overdamped), then grey "forced" or "free", then, when ``resonant``, red
        "undamped resonance: no steady state".
    """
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
    return text


def note_visit(page_name: str) -> bool:
    """Remember that this session has opened the page ``page_name`` (the Guide ends the
    newcomer's start link of :func:`page_header`) and that it is the page shown (downloads are
    named after it); call it on every run of the whole app.

    Parameters
    ----------
    page_name : str
        The page's file name without ``.py``, e.g. ``"guide"``.

    Returns
    -------
    bool
        Whether the page was just opened: the session's previous run showed another page, or
        this is its first.
    """
    state = st.session_state
    state[_PAGE] = page_name
    if page_name == "guide":
        state[_GUIDE_SEEN] = True
    opened = state.get(_LAST_PAGE) != page_name
    state[_LAST_PAGE] = page_name
    return opened


def page_header(
    title: str,
    *,
    page: str,
    preset: Preset | None = None,
    badges: str = "",
    start_here: bool = False,
) -> None:
    """A page's header in one row: its title, ``badges``, and the active preset.

    On the preset's own page, its story and what the paper's script gets wrong fold into one
    line. Elsewhere that story would describe a chart that is not there:
    the row names the preset and links to its page instead.

    Parameters
    ----------
    title : str
        The page's title (its only ``h1``).
    page : str
        The page's file name without ``.py``, compared with the preset's page.
    preset : Preset, optional
        The preset the sidebar's values match, if any.
    badges : str
        Markdown badges shown beside the title, e.g. :func:`regime_badges`.
    start_here : bool
        On the page a root link opens: a link to the Guide's first step for a newcomer, until
        the session has opened the Guide.
    """
    elsewhere = preset is not None and preset.page != page
    with st.container(horizontal=True, vertical_alignment="center", gap="medium"):
        st.title(title, anchor=False, width="content")
        if badges:
            st.markdown(badges, width="content")
        if start_here and not st.session_state.get(_GUIDE_SEEN):
            st.page_link(
                "pages/guide.py",
                label="New here? Start with the Guide's first step",
                icon=":material/school:",
            )
        if preset is not None and elsewhere:  # name it, and link to its page
            st.caption(f"Preset: {preset.title}.", width="content")
            st.page_link(
                f"pages/{preset.page}.py",
                label="Open the page this preset is for",
                icon=":material/arrow_forward:",
            )
    if preset is None or elsewhere:
        return
    label = f"{preset.title}: what it shows"
    if preset.paper_error:
        label += ", and what the paper's script gets wrong"
    story = st.expander(label, icon=":material/menu_book:", key="preset_story", on_change="rerun")
    if story.open:  # built only when opened: one element on every rerun, not three
        story.markdown(preset.note)
        if preset.paper_error:
            story.caption(f"What the paper's script gets wrong: {preset.paper_error}")


def equations_markdown(motion: str, general: str, numeric: str) -> str:
    """The equation of motion and the solution (general form, then with numbers) as Markdown
    with inline LaTeX: a formula breaks after its = and + signs, so it fits a narrow column or a
    phone.

    Parameters
    ----------
    motion : str
        The equation of motion in LaTeX (:func:`~sdofweb.app.content.latex.equation_of_motion`).
    general, numeric : str
        The solution in LaTeX, general and with numbers, each starting ``x(t) =``
        (:func:`~sdofweb.app.content.latex.solution`).

    Returns
    -------
    str
        Two lines: the equation of motion, then x(t) = general form = with numbers, t in s and
        angles in rad.
    """
    general_side = general.removeprefix("x(t) = ")
    numeric_side = numeric.removeprefix("x(t) = ")
    return (
        f"Equation of motion: ${motion}$  \n"
        f"Solution, t in s and angles in rad: $x(t) = {general_side} = {numeric_side}$"
    )


def display_equation(latex: str) -> None:
    r"""A display equation that fits a phone: its formulas (the parts between ``\qquad``) in
    display style, side by side where they fit and one under another where they do not.

    ``st.latex`` draws one line, which a 390-px screen clips with no sign that it scrolls.

    Parameters
    ----------
    latex : str
        One or more formulas in LaTeX, separated by ``\qquad``.
    """
    parts = [part.strip() for part in latex.split(r"\qquad")]
    st.markdown(
        _EM_SPACES.join(rf"$\displaystyle {part}$" for part in parts),
        text_alignment="center",
    )


def _shown(value: float | None, unit: str = "") -> str:
    """A value with 4 significant digits and its unit, ∞, or — where there is none."""
    if value is None:
        return "—"
    return "∞" if math.isinf(value) else f"{value:.4g}{unit}"


def forcing_summary(config: Config, peak: tuple[float, float]) -> None:
    """One line: amplification and phase lag at the current ω, the steady amplitude, the peak.

    Parameters
    ----------
    config : Config
        The configuration; its ω (rad/s) and P0 (N) set the forcing.
    peak : tuple of float
        ``(omega_peak, height)``: ω in rad/s where k|H| is largest and that largest k|H|
        (dimensionless), as :func:`~sdofweb.frequency.amplification_peak` gives them; an
        infinite height (undamped) and ω = 0 (ζ >= 1/√2, no peak) are said in words.
    """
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


def derived_table(quantities: tuple[Derived, ...], *, above: str = "") -> None:
    """A compact markdown table of the derived quantities (values with 4 significant digits),
    their symbols in HTML rather than LaTeX (no formula for the browser to lay out).

    Parameters
    ----------
    quantities : tuple of Derived
        From :func:`sdofweb.app.derived.derived_quantities`.
    above : str
        Markdown drawn above the table in the same element (one element less to send and draw
        on every rerun), e.g. :func:`equations_markdown`.
    """
    rows = (
        [above, "", "| quantity | value |", "|---|---|"]
        if above
        else ["| quantity | value |", "|---|---|"]
    )
    for item in quantities:
        if item.value is None:
            value = "—"
        elif item.unit == "°":  # the formulas take radians: both units, so both read alike
            value = f"{_shown(math.radians(item.value), ' rad')} = {_shown(item.value, '°')}"
        else:
            value = _shown(item.value, f" {item.unit}").strip()
        rows.append(f"| {latex.symbol_html(item.symbol)} {item.name} | {value} |")
    st.markdown("\n".join(rows), unsafe_allow_html=True)  # the app's own text and numbers only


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
        state.get(_PAGE, "sdofweb"), chart_key, current_config(), state.get(_PAGE_USES, frozenset())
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
    link = share.current_link(st.session_state.get(_PAGE, "")).url
    st.download_button(
        "Download t, x, v, a as CSV",
        data=lambda: exports.time_series_csv(response, config, link),
        file_name=f"{download_stem()}.csv",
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


def notice_markdown(page_name: str) -> str:
    """What to notice on the page ``page_name``, as a Markdown list (empty if nothing).

    Parameters
    ----------
    page_name : str
        The page's file name without ``.py``, looked up in :data:`guide.NOTICES`.

    Returns
    -------
    str
        One ``- `` item per notice, separated by newlines; ``""`` for a page with none.
    """
    return "\n".join(f"- {text}" for text in guide.NOTICES.get(page_name, ()))


def learning_aids(page_name: str) -> None:
    """Sidebar boxes, closed at first: what to notice on the page ``page_name``, and the glossary.

    Their content is built only while a box is open: a rerun with both closed sends their two
    labels only (the glossary's formulas cost the browser more to draw than a chart does).

    Parameters
    ----------
    page_name : str
        The page's file name without ``.py`` (its URL path), a key of :data:`guide.NOTICES`.
    """
    with st.sidebar:
        notices = guide.NOTICES.get(page_name, ())
        if notices:
            box = st.expander(
                "What to notice on this page",
                icon=":material/visibility:",
                key="aid_notice",
                on_change="rerun",
            )
            if box.open:
                box.markdown(notice_markdown(page_name))
        box = st.expander(
            "Glossary of symbols",
            icon=":material/menu_book:",
            key="aid_glossary",
            on_change="rerun",
        )
        if box.open:
            box.markdown(guide.glossary_markdown())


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
