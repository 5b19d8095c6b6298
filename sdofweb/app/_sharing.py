"""The link a teacher shares with the class, and its QR code (``segno``; no Streamlit here).

The link is the page's address as the browser shows it (Streamlit's ``st.context.url``, which
behind nginx or a load balancer is already the public address) with the current query. A link
that names the teacher's own computer (``localhost``, ``127.0.0.1``) cannot be opened from a
phone: then the address Streamlit is told users reach it at (``browser.serverAddress``, with
``browser.serverPort``) replaces it when one is set, and otherwise the link is marked local.

>>> link = shared_link("http://127.0.0.1:8501/exercises", {"exercise": "regime", "seed": "3"})
>>> link.url, link.local_only
('http://127.0.0.1:8501/exercises?exercise=regime&seed=3', True)
>>> shared_link(link.url, {}, public_address="http://192.168.1.20:8501").url
'http://192.168.1.20:8501/exercises'
"""

from __future__ import annotations

import ipaddress
from collections.abc import Mapping
from dataclasses import dataclass
from urllib.parse import urlencode, urlsplit, urlunsplit

import segno

__all__ = [
    "QR_ERROR",
    "SharedLink",
    "is_local_host",
    "page_url_from_headers",
    "public_base",
    "qr_svg",
    "shared_link",
]

#: Error correction of the QR code: level M restores 15 % of damaged modules (a projector's glare,
#: a dusty screen); segno raises it further when that costs no larger symbol.
QR_ERROR = "m"


@dataclass(frozen=True)
class SharedLink:
    """A link for the class.

    Attributes
    ----------
    url : str
        The full link, query included.
    local_only : bool
        True when it names the computer it is opened on (loopback), so other machines cannot
        open it.
    """

    url: str
    local_only: bool


def is_local_host(host: str | None) -> bool:
    """True for ``localhost``, a loopback address (127.0.0.0/8, ::1) or the unspecified 0.0.0.0.

    Parameters
    ----------
    host : str or None
        A URL's host name or address, as :func:`urllib.parse.urlsplit` gives it (an IPv6
        address may keep its brackets); None when the URL has none.

    Returns
    -------
    bool
        True also for a name under ``.localhost`` and for no host at all (None or ``""``); False
        for any other name or address.
    """
    if not host:
        return True
    host = host.strip("[]").lower()
    if host == "localhost" or host.endswith(".localhost"):
        return True
    try:
        address = ipaddress.ip_address(host)
    except ValueError:
        return False
    return address.is_loopback or address.is_unspecified


def public_base(address: str, port: int | None = None) -> str:
    """The base URL for a configured public address, e.g. ``"192.168.1.20"`` and 8501.

    Parameters
    ----------
    address : str
        A host name or address, optionally with a scheme, a port and a path
        (``"https://sdof.example.org/lab"``).
    port : int or None
        The port, added when ``address`` has none and it is not the scheme's default.

    Returns
    -------
    str
        ``scheme://host[:port][/path]`` without a trailing slash.
    """
    parts = urlsplit(address if "://" in address else f"http://{address}")
    netloc = parts.netloc
    default_port = {"http": 80, "https": 443}.get(parts.scheme)
    if parts.port is None and port is not None and port != default_port:
        netloc = f"{netloc}:{port}"
    return urlunsplit((parts.scheme, netloc, parts.path.rstrip("/"), "", ""))


def page_url_from_headers(headers: Mapping[str, str], page_path: str) -> str | None:
    """The page's public URL from the request's headers, when the browser did not report it.

    Parameters
    ----------
    headers : Mapping of str to str
        The HTTP request headers (case as sent; looked up case-insensitively). Behind a proxy,
        ``X-Forwarded-Proto``, ``X-Forwarded-Host`` and ``X-Forwarded-Prefix`` win over the
        plain scheme and ``Host``.
    page_path : str
        The page's URL path, e.g. ``"exercises"`` (``""`` for the default page).

    Returns
    -------
    str or None
        ``scheme://host/prefix/page``, or None without a ``Host`` header.
    """
    lowered = {name.lower(): value for name, value in headers.items()}

    def first(name: str) -> str:
        return lowered.get(name, "").split(",")[0].strip()

    host = first("x-forwarded-host") or first("host")
    if not host:
        return None
    scheme = first("x-forwarded-proto") or "http"
    prefix = first("x-forwarded-prefix").rstrip("/")
    return f"{scheme}://{host}{prefix}/{page_path}".rstrip("/")


def shared_link(
    page_url: str, query: Mapping[str, str], *, public_address: str | None = None
) -> SharedLink:
    """The link that opens this page with this query on another machine.

    Parameters
    ----------
    page_url : str
        The page's address as the browser shows it, without the query (a query in it is
        replaced).
    query : Mapping of str to str
        The current URL query parameters.
    public_address : str or None
        A base URL other machines reach the app at (see :func:`public_base`); it replaces a
        loopback scheme and host, and its path goes before the page's.

    Returns
    -------
    SharedLink
        ``local_only`` when the link still names a loopback host.
    """
    parts = urlsplit(page_url)
    scheme, netloc, path = parts.scheme, parts.netloc, parts.path
    if public_address and is_local_host(parts.hostname):
        public = urlsplit(public_address)
        scheme, netloc, path = public.scheme, public.netloc, public.path.rstrip("/") + path
    url = urlunsplit((scheme, netloc, path, urlencode(dict(query)), ""))
    return SharedLink(url, is_local_host(urlsplit(url).hostname))


def qr_svg(text: str) -> str:
    """A QR code of ``text`` as an SVG document that scales to any size (a viewBox, no size).

    Black modules on white with the standard four-module quiet zone, so a phone reads it on a
    dark page too.

    Parameters
    ----------
    text : str
        What the code holds, e.g. the shared link.

    Returns
    -------
    str
        The ``<svg>`` element, inline (no XML declaration), at error correction :data:`QR_ERROR`
        or higher.

    Raises
    ------
    ValueError
        If ``text`` is empty or too long for a QR code.
    """
    if not text:
        raise ValueError("text must not be empty")
    try:
        code = segno.make(text, error=QR_ERROR, boost_error=True, micro=False)
    except segno.DataOverflowError as error:
        raise ValueError(f"text is too long for a QR code ({len(text)} characters)") from error
    return code.svg_inline(border=4, omitsize=True, dark="#000", light="#fff")
