"""The shared sidebar and its binding to the URL.

State lives in ``st.session_state`` under the URL parameter names (``m``, ``k``, ``c``, ``zeta``,
``x0``, ``v0``, ``P0``, ``omega``, ``duration``, ``damping_mode``, ``parts``). The quantities'
names are also their slider keys; each slider's exact-number entry (shown while
``exact_values`` is on) has the key ``<name>_exact`` and copies a change to its slider.
``duration_follows`` is the toggle that lets the duration follow the system. ``damping_mode``,
``parts`` and ``exact_values`` are plain settings, shown by widgets ``<name>_choice`` in a box
built only while open. Every rerun writes the configuration back into the URL.
"""

from __future__ import annotations

import dataclasses
import math

import streamlit as st

from sdofweb.app import _query, parameters
from sdofweb.app.parameters import DAMPING_MODES, QUANTITIES, Config, Quantity
from sdofweb.app.ui import _keys as keys

__all__ = [
    "PAGE_FRAGMENT",
    "current_config",
    "follow_link",
    "linked_preset_page",
    "send_to_sidebar",
    "sidebar",
    "sidebar_stale",
    "sync_url",
]


#: The key of the fragment a page runs in (see :mod:`sdofweb.app.ui.shell`).
PAGE_FRAGMENT = "page"


_DAMPING_LABELS = {"c": "coefficient c", "zeta": "ratio ζ"}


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


def _read_config() -> Config:
    """Read the configuration from the sidebar's values in the session, and keep it for the run.

    Called once per run, where the values can have changed: by :func:`sidebar` on a run of the
    whole app, and by the sidebar's callbacks, which run before the fragments they rerun. Every
    other reader takes the one kept (:func:`current_config`).
    """
    state = st.session_state
    mode = state["damping_mode"]  # the other damping's widget is not drawn: its state is gone
    config = Config(
        damping_mode=mode,
        damping=float(state[mode]),
        parts=bool(state["parts"]),
        duration_follows=bool(state.get("duration_follows", True)),
        **{name: float(state[name]) for name in QUANTITIES if name not in DAMPING_MODES},
    )
    state[keys.CONFIG] = config
    return config


def current_config() -> Config:
    """The configuration in the sidebar (call after :func:`sidebar` in the same run).

    Returns
    -------
    Config
        The quantities, ``damping_mode``, ``parts`` and ``duration_follows`` held in the session
        (a duration that follows is that of :func:`~sdofweb.app.parameters.following_duration`),
        as read once in this run.
    """
    return st.session_state[keys.CONFIG]


def _fragments_showing(name: str) -> list[str]:
    """The keyed fragments that show what a change of the quantity ``name`` (already in the
    session) changes: its own slider, the page, the preset picker if the matching preset
    changed, for m and k the damping's slider (its line gives the damping in the other form),
    and for m, k and the damping a duration that follows them."""
    state = st.session_state
    shown = [_fragment_key(name), PAGE_FRAGMENT]
    if getattr(parameters.matching_preset(current_config()), "key", None) != state["preset"]:
        shown.append("preset")
    if name in ("m", "k"):
        shown.append(_fragment_key(state["damping_mode"]))
    if name in ("m", "k", "c", "zeta"):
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
    _read_config()
    st.rerun(_fragments_showing(name))


def _follows_changed() -> None:
    _read_config()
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
    Under the damping's slider, the damping in the other form (:func:`_damping_note`).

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
    if name in DAMPING_MODES:
        _damping_note()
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
    st.session_state[keys.SIDEBAR_STALE] = True
    if clipped:
        st.session_state[keys.NOTICE] = _clipped_notice(clipped)


def _drive_if_free(config: Config) -> None:
    """Give a configuration without a force (P0 = 0, or ω = 0) the force of
    :func:`parameters.drive`, in the sidebar's state before its widgets are drawn, and say so."""
    if config.forced:
        return
    values = parameters.drive(config)
    clipped = _load(values)
    driven = _read_config()
    was_zero = "P₀" if config.P0 == 0.0 else "ω"
    notice = (
        f"Opened driven: {was_zero} was 0, so the sidebar and link now say P₀ = {driven.P0:.4g} N "
        f"(k · {driven.P0 / driven.k:.3g} m) at ω = {driven.omega:.4g} rad/s; set P₀ = 0 for "
        "free vibration."
    )
    st.session_state[keys.NOTICE] = notice + (" " + _clipped_notice(clipped) if clipped else "")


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
    if keys.READY in st.session_state:
        return None
    preset = parameters.PRESETS_BY_KEY.get(st.query_params.get("preset", ""))
    return None if preset is None else f"pages/{preset.page}.py"


def _load_url_once() -> None:
    """On a session's first run, read the URL into the sidebar and remember what was ignored."""
    if keys.READY in st.session_state:
        return
    parsed = _query.parse_query(st.query_params.to_dict())
    _write_config(parsed.config)
    st.session_state[keys.IGNORED] = parsed.ignored
    st.session_state[keys.READY] = True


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

    The preset picker and each quantity's slider (with its exact entry; the damping's with the
    damping in the other form under it) are keyed fragments: moving a slider reruns what shows
    it (:func:`_fragments_showing`): the slider, the preset, the page (the fragment
    :data:`PAGE_FRAGMENT`), for m and k the damping's slider, and for m, k and c the duration;
    the rest of the sidebar is not sent again.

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
    config = _read_config()
    if drive:
        _drive_if_free(config)
    st.session_state[keys.PAGE_USES] = uses
    ignored = st.session_state.pop(keys.IGNORED, ())
    if ignored:
        reasons = "; ".join(item.reason for item in ignored)
        st.warning(
            f"Some link values were ignored, defaults used instead: {reasons}.",
            icon=":material/warning:",
        )
    notice = st.session_state.pop(keys.NOTICE, None)
    if notice:
        st.info(notice, icon=":material/info:")
    state = st.session_state
    state.pop(keys.SIDEBAR_STALE, None)  # drawn now
    exact = bool(state.get("exact_values", False))
    _resend_values(("m", "k", state["damping_mode"], "x0", "v0", "P0", "omega", "duration"))
    with st.sidebar:
        st.fragment(_preset_picker, key="preset")()
        for name in ("m", "k", state["damping_mode"], "x0", "v0", "P0", "omega", "duration"):
            _quantity_fragment(name, uses, exact)
        _controls_note(uses)
        _more_controls(uses)
    return current_config()  # as read above (the widgets drawn change nothing)


def _resend_values(names: tuple[str, ...]) -> None:
    """Send the browser the values of the quantities ``names`` and of the duration's toggle with
    this run's widgets (set in the session before they are drawn), not only the widgets.

    The browser draws a slider once it has loaded the sliders' code, with the widget of the
    latest run; a widget that does not carry its value then starts at its minimum, and the next
    run of any fragment sends that minimum back. A run after a student joined a class did that.
    Only whole runs resend: a slider's own fragment reruns after a move on the drawn slider.
    """
    state = st.session_state
    for name in names:
        state[name] = state[name]
    state["duration_follows"] = state.get("duration_follows", True)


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
    """The damping in the other form: ζ for a given c, or c for a given ζ (and c_c)."""
    osc = current_config().oscillator
    if st.session_state["damping_mode"] == "c":
        st.caption(f"ζ = {osc.zeta:.4g}, c_c = {osc.c_critical:.4g} N·s/m")
    else:
        st.caption(f"c = {osc.c:.4g} N·s/m, c_c = {osc.c_critical:.4g} N·s/m")


def sync_url() -> None:
    """Write the sidebar's configuration into the URL (done by every run of a page)."""
    query = current_config().to_query()
    current = st.query_params.to_dict()
    pages_own = {name: current[name] for name in _query.PAGE_PARAMETERS if name in current}
    if current != {**query, **pages_own}:
        st.query_params.from_dict({**query, **pages_own})
    st.session_state[keys.WRITTEN] = query


def sidebar_stale() -> bool:
    """True once: a callback changed the sidebar's values (:func:`send_to_sidebar`) during a run
    of the page alone, so the whole app must run to show them.

    Returns
    -------
    bool
        Whether the sidebar is stale; the flag is cleared by asking (and by drawing the sidebar).
    """
    return bool(st.session_state.pop(keys.SIDEBAR_STALE, False))


def follow_link() -> None:
    """Reload the sidebar from the URL when a link was followed within this session.

    The sidebar reads the URL on a session's first run only, then writes its values into it; a
    non-empty URL that differs from what it wrote last comes from a link (the Guide's page links),
    so the next :func:`sidebar` reads it again. An empty one comes from a page switch, which clears
    the URL, and is left alone. A page's own parameters (``_query.PAGE_PARAMETERS``) are the
    page's business and not compared. Call it before :func:`sidebar`.
    """
    written = st.session_state.get(keys.WRITTEN)
    current = {
        name: value
        for name, value in st.query_params.to_dict().items()
        if name not in _query.PAGE_PARAMETERS
    }
    if written is not None and current and current != written:  # a page switch clears the URL
        st.session_state.pop(keys.READY, None)
