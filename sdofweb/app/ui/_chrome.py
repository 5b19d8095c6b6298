"""What every page shows around its chart: the header, the equations, the derived
quantities, the learning aids.
"""

from __future__ import annotations

import math

import streamlit as st

from sdofweb.app.content import guide, latex
from sdofweb.app.derived import Derived, derived_quantities
from sdofweb.app.parameters import Config, Preset
from sdofweb.app.ui import _keys as keys

__all__ = [
    "derived_table",
    "display_equation",
    "equations_markdown",
    "forcing_summary",
    "learning_aids",
    "note_visit",
    "notice_markdown",
    "page_header",
    "regime_badges",
]


_EM_SPACES = "\u2003\u2003"  # between formulas: wide, and a line may break there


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


def note_visit(page_name: str, title: str) -> bool:
    """Remember that this session has opened the page ``page_name`` (the Guide ends the
    newcomer's start link of :func:`page_header`) and that it is the page shown (downloads are
    named after it, exported figures titled after it until :func:`page_header` gives its
    heading); call it on every run of the whole app.

    Parameters
    ----------
    page_name : str
        The page's file name without ``.py``, e.g. ``"guide"``.
    title : str
        The page's title in the navigation, e.g. ``"Guide"``.

    Returns
    -------
    bool
        Whether the page was just opened: the session's previous run showed another page, or
        this is its first.
    """
    state = st.session_state
    state[keys.PAGE] = page_name
    state[keys.PAGE_TITLE] = title
    if page_name == "guide":
        state[keys.GUIDE_SEEN] = True
    opened = state.get(keys.LAST_PAGE) != page_name
    state[keys.LAST_PAGE] = page_name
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
    st.session_state[keys.PAGE_TITLE] = title  # exported figures are titled after it
    with st.container(horizontal=True, vertical_alignment="center", gap="small"):  # one row
        st.title(title, anchor=False, width="content")
        if badges:
            st.markdown(badges, width="content")
        if start_here and not st.session_state.get(keys.GUIDE_SEEN):
            st.page_link(
                "pages/guide.py",
                label="New here? Start with the Guide's first step",
                icon=":material/school:",
            )
        if preset is not None and elsewhere:  # name it, and link to its page
            st.caption(f"Preset: {preset.name}.", width="content")  # short: one row at 16 px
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
    with inline LaTeX: the equation of motion and the general form each stay on one line, the
    numbers break after their = and + signs, so it fits a narrow column or a phone.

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
    # Braces make a group KaTeX never breaks: the equation of motion and the general solution
    # stay whole (a narrow column broke "2ẍ + 1ẋ +" from "8x = 0"); the numbers may break.
    return (
        f"Equation of motion: ${{{motion}}}$  \n"
        f"Solution, t in s and angles in rad: $x(t) = {{{general_side}}} = {numeric_side}$"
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
        peak_text = f"unbounded at resonance, ω = ωₙ = {osc.omega_n:.4g} rad/s (no damping)"
    elif omega_peak == 0.0:
        peak_text = "none: k|H| falls from 1 at ω = 0 (ζ ≥ 1/√2)"
    else:
        peak_text = f"k|H| = {height:.4g} at ω = {omega_peak:.4g} rad/s"
    steady = values["steady amplitude"]
    st.markdown(
        f"At ω = {config.omega:.4g} rad/s (β = {config.omega / osc.omega_n:.4g}): "
        f"k|H| = {_shown(values['amplification at ω'])}, ψ = {values['phase lag at ω']:.4g}°, "
        f"steady amplitude P₀|H| = {_shown(steady, ' m')}. Peak of the amplitude: {peak_text}."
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
