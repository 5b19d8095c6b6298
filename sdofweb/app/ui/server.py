"""How ``streamlit run app.py`` serves the app: Streamlit's own server, as an ``st.App``, with a
gate in front of it that keeps a classroom's server to itself.

``app.py`` is both the script every session runs and, when ``streamlit run`` imports it to serve
it, the module that builds the server (``app = st.App(...)``, with :func:`middleware`). So the
plain command, with no variable or flag, gets what a class needs:

- **No lookup of the machine's public address.** Streamlit asks an IP-echo host on the internet
  for it (through ``requests``, whose DNS lookup has no timeout) to print an "External URL" when it
  listens on 0.0.0.0, and to compare with the Origin of a websocket from another site, on the
  event loop that serves every session: on a network whose DNS never answers the whole server
  froze for 20 s. :func:`never_look_up_public_address` makes the address unknown, so a foreign
  Origin is refused at once (Streamlit's other checks, localhost, ``server.corsAllowedOrigins``
  and ``browser.serverAddress``, need no lookup). Streamlit prints its banner before it imports
  ``app.py``, so ``.streamlit/config.toml`` turns it off (``logger.hideWelcomeMessage``) and
  :func:`print_addresses` prints the local and network addresses instead.
- **Uploads in memory.** Streamlit's upload handler parses the body with Starlette, which puts
  any file over 1 MB in a temporary file; on a full disk every upload then failed with an error
  500 that the page shows as "AxiosError". :func:`keep_uploads_in_memory` keeps a file up to
  ``server.maxUploadSize`` in memory (the handler reads it all into memory next anyway).
- **No operational endpoints for visitors.** ``/_stcore/metrics`` (the sessions and caches of the
  process), the agent API and the script health check answer 404 (:data:`NOT_PUBLIC`).
- **An address that is no page says so.** Streamlit answers every unknown address with its page:
  ``/nope`` or ``/Identify`` (pages are named in lower case) then shows its "Page not found"
  pop-up over the start page, and ``/time_response/extra`` is blank (the page's relative script
  addresses point into a folder that does not exist). The gate answers them with
  ``not-found.html`` and a 404 (:func:`is_no_page`), as nginx does in the deployment.

The deployment (``deploy/serve.py``) starts the same ``streamlit run app.py`` behind nginx.
"""

from __future__ import annotations

import functools
import os
from collections.abc import Awaitable, Callable, MutableMapping
from pathlib import Path
from typing import Any

from starlette.formparsers import MultiPartParser
from starlette.middleware import Middleware
from streamlit import config, file_util, net_util
from streamlit.web.server import server_util

__all__ = [
    "NOT_FOUND_PAGE",
    "NOT_PUBLIC",
    "STREAMLIT_ADDRESSES",
    "Gate",
    "is_no_page",
    "keep_uploads_in_memory",
    "middleware",
    "never_look_up_public_address",
    "page_url_paths",
    "print_addresses",
]

_Scope = MutableMapping[str, Any]
_Message = MutableMapping[str, Any]
_Receive = Callable[[], Awaitable[_Message]]
_Send = Callable[[_Message], Awaitable[None]]
_ASGIApp = Callable[[_Scope, _Receive, _Send], Awaitable[None]]

#: Paths (exact, or a prefix when ending in ``/``) that no visitor is answered on.
NOT_PUBLIC = ("/_stcore/metrics", "/_stcore/agent/", "/_stcore/script-health-check")


#: The page a visitor gets for an address that is no page of the app (nginx serves it too).
NOT_FOUND_PAGE = Path(__file__).with_name("not-found.html")
#: First path segments of Streamlit's own addresses that are not pages: its server's routes
#: (``_stcore``, ``media``, ``component``, ``app/static``, ``auth``, ``oauth2callback``) and the
#: frontend's files (``static/...``; the files at its root are found on disk).
STREAMLIT_ADDRESSES = frozenset(
    {"_stcore", "static", "media", "component", "app", "auth", "oauth2callback"}
)


@functools.cache
def page_url_paths() -> frozenset[str]:
    """The URL path of every page (``""`` for the root, ``"time_response"``, ...), from
    :data:`sdofweb.app.ui.shell.PAGES` (imported on first use: it imports the whole ui)."""
    from sdofweb.app.ui.shell import PAGES

    return frozenset({"", *(entry.url_path for entry in PAGES)})


@functools.cache
def _frontend_root_files() -> frozenset[str]:
    folder = file_util.get_static_dir()
    return frozenset(name for name in os.listdir(folder) if os.path.isfile(f"{folder}/{name}"))


def is_no_page(path: str, base_url_path: str = "") -> bool:
    """Whether Streamlit would answer ``path`` with its page though no page has that address.

    Parameters
    ----------
    path : str
        The request's path, e.g. ``"/Identify"``.
    base_url_path : str
        Streamlit's ``server.baseUrlPath`` (the app's addresses start with it).

    Returns
    -------
    bool
        ``True`` for an address under the app that is neither a page (:func:`page_url_paths`,
        exact case, a trailing slash allowed: Streamlit redirects it) nor one of Streamlit's
        own (:data:`STREAMLIT_ADDRESSES`, a file at the frontend's root).
    """
    base = "/" + base_url_path.strip("/") if base_url_path.strip("/") else ""
    if not path.startswith(base + "/") and path != base:
        return False  # not under the app: Streamlit's own answer stands
    segments = path[len(base) :].strip("/").split("/")
    first = segments[0]
    if first in STREAMLIT_ADDRESSES:
        return False
    if len(segments) == 1:
        return first not in page_url_paths() and first not in _frontend_root_files()
    return True


def _not_public(path: str) -> bool:
    return any(
        path.startswith(entry) if entry.endswith("/") else path in (entry, entry + "/")
        for entry in NOT_PUBLIC
    )


class Gate:
    """ASGI middleware in front of Streamlit's server: a request for a path in
    :data:`NOT_PUBLIC` gets 404 and never reaches Streamlit, a page asked for at an address that
    is no page (:func:`is_no_page`) gets :data:`NOT_FOUND_PAGE` with a 404; everything else
    passes untouched (websocket messages included, at no cost per message).

    Parameters
    ----------
    app : ASGI application
        Streamlit's server.
    """

    def __init__(self, app: _ASGIApp) -> None:
        self.app = app

    async def __call__(self, scope: _Scope, receive: _Receive, send: _Send) -> None:
        """Answer 404 for :data:`NOT_PUBLIC`, pass anything else to Streamlit."""
        if scope["type"] == "http" and _not_public(scope["path"]):
            await send(
                {
                    "type": "http.response.start",
                    "status": 404,
                    "headers": [(b"content-type", b"text/plain; charset=utf-8")],
                }
            )
            await send({"type": "http.response.body", "body": b"404: Not Found"})
            return
        if (
            scope["type"] == "http"
            and scope.get("method", "GET") in ("GET", "HEAD")
            and is_no_page(scope["path"], str(config.get_option("server.baseUrlPath") or ""))
        ):
            body = NOT_FOUND_PAGE.read_bytes()
            await send(
                {
                    "type": "http.response.start",
                    "status": 404,
                    "headers": [
                        (b"content-type", b"text/html; charset=utf-8"),
                        (b"content-length", str(len(body)).encode()),
                        (b"cache-control", b"no-cache"),
                    ],
                }
            )
            await send(
                {
                    "type": "http.response.body",
                    "body": b"" if scope.get("method") == "HEAD" else body,
                }
            )
            return
        if scope["type"] == "websocket" and _not_public(scope["path"]):
            await send({"type": "websocket.close", "code": 1008})
            return
        await self.app(scope, receive, send)


def _unknown_public_address() -> None:
    return None


def never_look_up_public_address() -> None:
    """Make this machine's public address unknown to Streamlit, so it never asks the internet.

    Replaces ``streamlit.net_util.get_external_ip`` (used by the start-up banner and by the
    websocket origin check, both looking it up on the internet) with a function returning
    ``None``, which is what Streamlit itself returns when the lookup fails.
    ``tests/deploy/test_deploy.py`` counts the DNS queries of a server in a network without DNS.
    """
    setattr(net_util, "get_external_ip", _unknown_public_address)  # noqa: B010


def keep_uploads_in_memory() -> int:
    """Let Starlette's multipart parser keep an uploaded file of up to ``server.maxUploadSize``
    MB (plus 1 MB) in memory instead of a temporary file on disk.

    Returns
    -------
    int
        The new spool size, in bytes.
    """
    limit = (int(config.get_option("server.maxUploadSize")) + 1) * 1024 * 1024
    MultiPartParser.spool_max_size = max(MultiPartParser.spool_max_size, limit)
    return MultiPartParser.spool_max_size


def middleware() -> list[Middleware]:
    """The middleware ``app.py`` gives ``st.App``: the :class:`Gate`.

    Returns
    -------
    list of starlette.middleware.Middleware
        For ``st.App(..., middleware=...)``.
    """
    return [Middleware(Gate)]


def print_addresses() -> None:
    """Print where the app answers, as Streamlit's banner does but with no "External URL": the
    configured address, or on 0.0.0.0 (all interfaces) this machine's local and network URLs.
    The network address is the one a route to the internet would leave from (a UDP socket's
    ``connect``, which sends nothing); none is printed on a machine without such a route."""
    address = str(config.get_option("server.address") or "localhost")
    if address in ("0.0.0.0", "::"):
        urls = [("Local URL", server_util.get_url("localhost"))]
        network = net_util.get_internal_ip()
        if network and network != "127.0.0.1":
            urls.append(("Network URL", server_util.get_url(network)))
    else:
        urls = [("URL", server_util.get_url(address))]
    lines = ["", "  You can now view sdofweb in your browser.", ""]
    lines += [f"  {name}: {url}" for name, url in urls]
    print("\n".join([*lines, ""]), flush=True)
