""" "Share with the class": the current link and its QR code, large enough for a projector.

:func:`share_control` is called once per run by the shell, so every page has it. The dialog is
drawn when the button is pressed; by then the URL holds every value the page wrote on its last
run (the sidebar's and, on the Exercises page, the exercise and seed), so the link is complete.
"""

from __future__ import annotations

from collections.abc import Mapping, Set

import streamlit as st
from streamlit import config

from sdofweb.app import _query
from sdofweb.app import _sharing as sharing
from sdofweb.app.parameters import Config

__all__ = [
    "QR_WIDTH_PX",
    "current_link",
    "link_and_qr",
    "link_to_what_shows",
    "share_control",
]

#: Width of the QR code in the dialog, in CSS px: at 1280×720 on a 3 m wide screen a module of a
#: 150-character link (49 modules plus the quiet zone) is about 2 cm, which a phone reads from the
#: back of a lecture hall.
QR_WIDTH_PX = 440


def _public_address() -> str | None:
    """Streamlit's ``browser.serverAddress`` (with ``browser.serverPort``), if set by hand."""
    if not config.is_manually_set("browser.serverAddress"):
        return None
    address = str(config.get_option("browser.serverAddress"))
    return sharing.public_base(address, int(config.get_option("browser.serverPort")))


def current_link(page_path: str, query: Mapping[str, str] | None = None) -> sharing.SharedLink:
    """The link to this page with the current URL query, as other machines should open it.

    Parameters
    ----------
    page_path : str
        The page's URL path (``""`` for the default page), used when the browser has not told
        the server its address.
    query : Mapping of str to str, optional
        The link's query instead of the current URL's (the Class page's student link).

    Returns
    -------
    SharedLink
        The page's address as the browser reports it, else as the request's headers give it,
        else ``/<page_path>``; a loopback host replaced by ``browser.serverAddress`` when that is
        set; ``local_only`` when the link still names a loopback host. The current query
        never passes on a student's id (the Class page's ``student``).
    """
    page_url = st.context.url or sharing.page_url_from_headers(st.context.headers, page_path)
    return sharing.shared_link(
        page_url or f"/{page_path}",
        _without_student(st.query_params.to_dict()) if query is None else query,
        public_address=_public_address(),
    )


def link_to_what_shows(page_path: str, system: Config, controls: Set[str]) -> sharing.SharedLink:
    """The link to what a page shows: its controls' values and the page's own parameters.

    Parameters
    ----------
    page_path : str
        The page's URL path, as for :func:`current_link`.
    system : Config
        The sidebar's configuration.
    controls : set of str
        The sidebar controls the page uses (``PageEntry.controls``): the others are left out,
        so that a control the page greys out changes nothing the page shows.

    Returns
    -------
    SharedLink
        As :func:`current_link`, its query ``system.to_query(controls)`` and the page's own
        parameters of the current URL (``_query.PAGE_PARAMETERS``, never a student's id).
    """
    current = _without_student(st.query_params.to_dict())
    own = {name: current[name] for name in _query.PAGE_PARAMETERS if name in current}
    return current_link(page_path, {**system.to_query(controls), **own})


def _without_student(query: dict[str, str]) -> dict[str, str]:
    """The query without the Class page's ``student``: a student's id opens their own tries."""
    return {name: value for name, value in query.items() if name != "student"}


@st.dialog("Share with the class", width="large")
def _share_dialog(page_path: str) -> None:
    link = current_link(page_path)
    link_and_qr(link)
    st.caption(
        "Scan the code with a phone's camera, or copy the link: it opens this page with the same "
        "values on any machine."
    )


def link_and_qr(link: sharing.SharedLink) -> None:
    """A link's QR code (:data:`QR_WIDTH_PX` wide), its text, and a warning if it is local only.

    Parameters
    ----------
    link : SharedLink
        From :func:`current_link`.
    """
    st.image(sharing.qr_svg(link.url), width=QR_WIDTH_PX)
    st.code(link.url, language=None, wrap_lines=True)
    if link.local_only:
        st.warning(
            "This link names this computer itself, so phones and other laptops cannot open it. "
            "Open the app at this computer's network address (for example "
            "`http://192.168.1.20:8501`) and share again, or start the server with "
            "`--browser.serverAddress` set to that address.",
            icon=":material/warning:",
        )


def share_control(page_path: str) -> None:
    """A sidebar button that opens the current link and its QR code in a dialog.

    Parameters
    ----------
    page_path : str
        The current page's URL path (``""`` for the default page).
    """
    if st.sidebar.button(
        "Share with the class", key="share", icon=":material/qr_code_2:", width="stretch"
    ):
        _share_dialog(page_path)
