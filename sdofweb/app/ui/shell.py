"""What every page shares: the page list, the navigation, the sidebar; and how a page starts.

``app.py`` calls :func:`run`: it draws the navigation and the shared sidebar, then runs the chosen
page in a keyed fragment. Every page file starts with :func:`ensure`, which does nothing then.

Why pages check: a ``pages/`` folder beside ``app.py`` makes Streamlit start each fresh process in
its legacy multipage mode, which lasts until the first ``st.navigation`` call of the process. In
that mode a link to ``/time_response`` runs ``pages/time_response.py`` on its own, without
``app.py``. On a server that happens only to the first run of a session (its first run ends the
mode for the whole process): :func:`ensure` then declares the navigation, which ends the mode, and
reruns, so that the run the visitor sees goes through ``app.py`` as every later one will (widgets
drawn outside it would lose the visitor's first click). A link always finds its page, so no "Page
not found" dialog is shown. AppTest resets the mode before every run, so there a page switch runs
the page on its own every time: :func:`ensure` then does what ``app.py`` does (the page runs again
inside its fragment) and stops the outer run of the page file.
"""

from __future__ import annotations

import threading
from dataclasses import dataclass
from pathlib import Path

import streamlit as st

from sdofweb.app.ui import _chrome, _process, _sidebar, chart_tools, classroom
from sdofweb.app.ui import _share as share

__all__ = [
    "DEFAULT_PAGE",
    "PAGES",
    "SIDEBAR_WIDTH",
    "STYLE",
    "PageEntry",
    "ensure",
    "run",
]


@dataclass(frozen=True)
class PageEntry:
    """One page of the app.

    Attributes
    ----------
    path : str
        The page file, relative to the folder of ``app.py``, e.g. ``"pages/time_response.py"``.
    title : str
        Its name in the navigation: one or two short words, so that every page fits in one row
        of the top navigation at 1280 px (the page's own heading says more).
    controls : frozenset of str
        The sidebar's controls (names of :data:`sdofweb.app.parameters.CONTROLS`) that change
        what the page shows; the sidebar greys out the others. ``tests/app/test_page_controls.py``
        moves each control on each page to check this list.
    opens_driven : bool
        The page is about forced vibration: opened with no force in the sidebar, it loads one
        there (:func:`sdofweb.app.parameters.drive`) and says so, rather than draw nothing.
    """

    path: str
    title: str
    controls: frozenset[str]
    opens_driven: bool = False

    @property
    def url_path(self) -> str:
        """The page's URL path, e.g. ``"time_response"`` (Streamlit's default, the file stem)."""
        return self.path.removeprefix("pages/").removesuffix(".py")


_SYSTEM = frozenset({"m", "k", "damping"})
_FREE = _SYSTEM | {"x0", "v0", "duration"}
_DRIVEN = _FREE | {"P0", "omega"}
_NONE: frozenset[str] = frozenset()

#: Every page, in navigation order. The pages have no icons: a page icon becomes the favicon,
#: which Streamlit fetches from the internet.
PAGES: tuple[PageEntry, ...] = (
    PageEntry("pages/guide.py", "Guide", _NONE),
    PageEntry("pages/exercises.py", "Exercises", _NONE),
    PageEntry("pages/classroom.py", "Class", _DRIVEN | {"parts"}),
    PageEntry("pages/time_response.py", "Time", _DRIVEN | {"parts"}),
    PageEntry("pages/frequency_response.py", "Frequency", _SYSTEM | {"P0", "omega"}),
    PageEntry("pages/damping_regimes.py", "Regimes", _FREE),
    PageEntry("pages/forced_vibration.py", "Forced", _DRIVEN, opens_driven=True),
    PageEntry("pages/energy_phase.py", "Energy", _DRIVEN),
    PageEntry("pages/animation.py", "Animation", _DRIVEN),
    PageEntry("pages/stiffness_elements.py", "Stiffness", frozenset({"m"})),
    PageEntry("pages/dry_friction.py", "Friction", _FREE),
    PageEntry("pages/hysteretic_damping.py", "Hysteretic", _SYSTEM | {"P0", "omega"}),
    PageEntry("pages/any_excitation.py", "Any force", _FREE | {"omega"}),
    PageEntry("pages/identify.py", "Identify", _NONE),
    PageEntry("pages/beams.py", "Beams", frozenset({"omega"})),
)

#: The sidebar's width in px (Streamlit's default is 300): narrow enough that the top navigation
#: holds every page in one row at 1280 px, wide enough for the preset names and the sliders.
SIDEBAR_WIDTH = 256

#: The few style rules Streamlit's options do not reach (see the file's comments).
STYLE = Path(__file__).with_name("style.css")

#: The page at the root URL.
DEFAULT_PAGE = "pages/time_response.py"
_ROOT_NAME = "start"  # the root page's internal name: never in a URL, but not the page's own

_running = threading.local()  # a script run happens in one thread: the page knows app.py is on
_SHELL_DRAWN = "_sdofweb_shell_drawn"  # session state: the shared parts were drawn in this session


def _navigation() -> tuple[st.Page, PageEntry, bool]:
    """Declare the pages to Streamlit (in one row at the top).

    Returns
    -------
    page : streamlit.navigation.page.StreamlitPage
        The page the URL asks for.
    entry : PageEntry
        Its entry in :data:`PAGES`.
    at_root : bool
        Whether the URL is the root (the default page under no name of its own).
    """
    home = next(entry for entry in PAGES if entry.path == DEFAULT_PAGE)
    # The root runs the default page; its own name (/time_response) is a hidden second entry,
    # since Streamlit answers a default page's name with "Page not found". (A switch from it to
    # the root, where the navigation marks the page, would drop the sidebar's widget state.)
    root = st.Page(home.path, title=home.title, url_path=_ROOT_NAME, default=True)
    named = st.Page(home.path, title=home.title, url_path=home.url_path, visibility="hidden")
    pages = {
        entry.path: root
        if entry is home
        else st.Page(entry.path, title=entry.title, url_path=entry.url_path)
        for entry in PAGES
    }
    page = st.navigation([*pages.values(), named], position="top")
    entry = home if page is named else next(e for e in PAGES if pages[e.path] is page)
    return page, entry, page is root


def _draw() -> tuple[st.Page, str]:
    """The page config, the navigation and the shared sidebar; returns the page to show and
    its URL path (``""`` for the root)."""
    _process.import_page_libraries()  # before any figure: a half-imported pandas breaks Plotly
    st.set_page_config(
        page_title="sdofweb: SDOF vibrations", layout="wide", initial_sidebar_state=SIDEBAR_WIDTH
    )
    page, entry, at_root = _navigation()
    st.session_state[_SHELL_DRAWN] = True
    st.html(STYLE)
    _sidebar.follow_link()
    opened = _chrome.note_visit(entry.url_path, entry.title)
    linked = _sidebar.linked_preset_page()
    if linked is not None and at_root and linked != entry.path:  # the root with a preset
        st.switch_page(linked, query_params=st.query_params.to_dict())
    page_path = "" if at_root else entry.url_path
    share.share_control(page_path)  # first: in view on every screen
    config = _sidebar.sidebar(entry.controls, drive=entry.opens_driven and opened)
    classroom.follow_control(page_path, config.to_query())
    _chrome.learning_aids(entry.url_path)
    _process.release_memory()
    return page, page_path


def run() -> None:
    """The entry point's whole work: the shared parts, then the chosen page in a fragment.

    The page is the keyed fragment :data:`_sidebar.PAGE_FRAGMENT`: a sidebar slider's callback
    reruns it (with the slider's own fragment) instead of the whole app, and so do the page's own
    widgets, so a rerun sends the page and not the navigation and the sidebar again. Under the
    page, a student in a class gets the class's watch (:func:`classroom.watch`).
    """
    page, page_path = _draw()
    st.fragment(_run_page, key=_sidebar.PAGE_FRAGMENT)(page, page_path)


def _run_page(page: st.Page, page_path: str) -> None:
    if _sidebar.sidebar_stale():  # a page's callback changed the sidebar: draw it all again
        st.rerun()
    _sidebar.sync_url()
    # Streamlit lets a page run once per run of the app (a private flag, no public way around
    # it); a rerun of this fragment alone runs it again. pyproject.toml pins the tested minor;
    # tests/app/test_streamlit_pin.py and every AppTest that moves a sidebar slider and reads
    # the page (tests/app/test_app.py, test_time_window.py) hold it.
    page._can_be_called = True
    _running.active = True
    try:
        page.run()
    finally:
        _running.active = False
    chart_tools.chart_tools()  # the keyboard and the exports of the charts
    # After the page, which has noted what it shows (the Class page its question); inside the
    # page's fragment, so that each rerun of the page draws the class's watch under it again.
    classroom.watch(page_path, {entry.url_path: entry.path for entry in PAGES})


def ensure() -> None:
    """First call of every page: unless ``app.py`` is running it, draw the shared parts, run the
    page in its fragment as :func:`run` does, and stop this run of the page file there. The
    first run of a session only declares the navigation and reruns (see the module's notes)."""
    if getattr(_running, "active", False):
        return
    if _SHELL_DRAWN not in st.session_state:
        _navigation()  # ends Streamlit's pages-folder mode for the process
        st.rerun()
    run()
    st.stop()
