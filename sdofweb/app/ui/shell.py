"""What every page shares: the page list, the navigation, the sidebar; and how a page starts.

``app.py`` calls :func:`run`: it draws the navigation and the shared sidebar, then runs the chosen
page. Every page file starts with :func:`ensure`, which does nothing in that case.

Why pages check: a ``pages/`` folder beside ``app.py`` makes Streamlit start each fresh process in
its legacy multipage mode, which lasts until the first ``st.navigation`` call of the process. In
that mode a link to ``/time_response`` runs ``pages/time_response.py`` on its own, without
``app.py``. On a server that happens only to the first run of a session (its first run ends the
mode for the whole process): :func:`ensure` then declares the navigation, which ends the mode, and
reruns, so that the run the visitor sees goes through ``app.py`` as every later one will (widgets
drawn outside it would lose the visitor's first click). A link always finds its page, so no "Page
not found" dialog is shown. AppTest resets the mode before every run, so there a page switch runs
the page on its own every time: :func:`ensure` draws the shared parts in place, the same way in
each of those runs.
"""

from __future__ import annotations

import threading
from dataclasses import dataclass

import streamlit as st

from sdofweb.app import ui
from sdofweb.app.ui import share


@dataclass(frozen=True)
class PageEntry:
    """One page of the app.

    Attributes
    ----------
    path : str
        The page file, relative to the folder of ``app.py``, e.g. ``"pages/time_response.py"``.
    title : str
        Its title in the navigation.
    section : str
        Its section in the navigation.
    """

    path: str
    title: str
    section: str

    @property
    def url_path(self) -> str:
        """The page's URL path, e.g. ``"time_response"`` (Streamlit's default, the file stem)."""
        return self.path.removeprefix("pages/").removesuffix(".py")


#: Every page, in navigation order. The pages have no icons: a page icon becomes the favicon,
#: which Streamlit fetches from the internet.
PAGES: tuple[PageEntry, ...] = (
    PageEntry("pages/guide.py", "Guide", "Learn"),
    PageEntry("pages/exercises.py", "Exercises", "Learn"),
    PageEntry("pages/time_response.py", "Time response", "Response"),
    PageEntry("pages/frequency_response.py", "Frequency response", "Response"),
    PageEntry("pages/damping_regimes.py", "Damping regimes", "Phenomena"),
    PageEntry("pages/forced_vibration.py", "Forced vibration", "Phenomena"),
    PageEntry("pages/energy_phase.py", "Energy and phase plane", "Phenomena"),
    PageEntry("pages/animation.py", "Animation", "Phenomena"),
    PageEntry("pages/stiffness_elements.py", "Stiffness elements", "Models"),
    PageEntry("pages/dry_friction.py", "Dry friction", "Models"),
    PageEntry("pages/hysteretic_damping.py", "Hysteretic damping", "Models"),
    PageEntry("pages/any_excitation.py", "Any excitation", "Models"),
    PageEntry("pages/identify.py", "Identify from a free decay", "Lab"),
    PageEntry("pages/beams.py", "Beams and mode shapes", "Lab"),
)

#: The page at the root URL.
DEFAULT_PAGE = "pages/time_response.py"

_running = threading.local()  # a script run happens in one thread: the page knows app.py is on
_SHELL_DRAWN = "_sdofweb_shell_drawn"  # session state: the shared parts were drawn in this session


def _navigation() -> st.Page:
    """Declare the pages to Streamlit; returns the page the URL asks for."""
    sections: dict[str, list[st.Page]] = {}
    for entry in PAGES:
        sections.setdefault(entry.section, []).append(
            st.Page(entry.path, title=entry.title, default=entry.path == DEFAULT_PAGE)
        )
    return st.navigation(sections)


def _draw() -> st.Page:
    """The page config, the navigation and the shared sidebar; returns the page to show."""
    ui.import_page_libraries()  # before any figure: a half-imported pandas breaks Plotly
    st.set_page_config(page_title="sdofweb: SDOF vibrations", layout="wide")
    page = _navigation()
    st.session_state[_SHELL_DRAWN] = True
    ui.follow_link()
    default = next(entry for entry in PAGES if entry.path == DEFAULT_PAGE)
    share.share_control(page.url_path)
    ui.learning_aids(page.url_path or default.url_path)  # the default page's url_path is ""
    ui.sidebar()
    ui.release_memory()
    return page


def run() -> None:
    """The entry point's whole work: the shared parts, then the chosen page."""
    page = _draw()
    _running.active = True
    try:
        page.run()
    finally:
        _running.active = False


def ensure() -> None:
    """First call of every page: the shared parts, if Streamlit started the page on its own."""
    if getattr(_running, "active", False):
        return
    if _SHELL_DRAWN not in st.session_state:
        _navigation()  # ends Streamlit's pages-folder mode for the process
        st.rerun()
    _draw()
