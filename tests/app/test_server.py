"""sdofweb.app.ui.server: the gate in front of Streamlit's server, and what app.py sets up.

The whole command (``streamlit run app.py`` in a network without DNS, a foreign Origin, the
metrics, a full disk) is tested in ``tests/deploy/test_deploy.py``; these are the parts alone.
"""

from __future__ import annotations

import asyncio

import pytest
from starlette.formparsers import MultiPartParser
from streamlit import config, net_util

from sdofweb.app.ui import server


def _through_gate(kind: str, path: str) -> tuple[list[dict], bool]:
    """What the gate sends for one request, and whether Streamlit's server was asked."""
    asked = []

    async def streamlit_server(scope, receive, send):
        asked.append(scope["path"])

    sent: list[dict] = []

    async def send(message):
        sent.append(message)

    async def receive():
        return {"type": "http.request", "body": b""}

    scope = {"type": kind, "path": path}
    asyncio.run(server.Gate(streamlit_server)(scope, receive, send))
    return sent, bool(asked)


@pytest.mark.parametrize(
    "path",
    [
        "/_stcore/metrics",
        "/_stcore/metrics/",
        "/_stcore/agent/openapi.json",
        "/_stcore/script-health-check",
    ],
)
def test_no_visitor_reads_the_operational_endpoints(path):
    sent, asked = _through_gate("http", path)
    assert not asked
    assert sent[0]["status"] == 404


@pytest.mark.parametrize(
    "path", ["/_stcore/health", "/_stcore/stream", "/_stcore/upload_file/a/b", "/_stcore/metricsx"]
)
def test_everything_else_reaches_streamlit_untouched(path):
    sent, asked = _through_gate("http", path)
    assert asked and sent == []


def test_a_websocket_to_a_hidden_endpoint_is_closed():
    sent, asked = _through_gate("websocket", "/_stcore/agent/x")
    assert not asked and sent == [{"type": "websocket.close", "code": 1008}]


def test_the_public_address_is_never_looked_up(monkeypatch):
    monkeypatch.setattr(net_util, "get_external_ip", net_util.get_external_ip)  # restored after
    server.never_look_up_public_address()
    assert net_util.get_external_ip() is None  # what Streamlit returns when the lookup fails


def test_an_upload_up_to_the_limit_stays_in_memory(monkeypatch):
    monkeypatch.setattr(MultiPartParser, "spool_max_size", 1024 * 1024)  # Starlette's 1 MB
    before = config.get_option("server.maxUploadSize")
    config.set_option("server.maxUploadSize", 20)
    try:
        assert server.keep_uploads_in_memory() == 21 * 1024 * 1024
        assert MultiPartParser.spool_max_size == 21 * 1024 * 1024
    finally:
        config.set_option("server.maxUploadSize", before)


#: Every page's address, from the files in pages/ (Streamlit names a page by its file's stem).
PAGE_ADDRESSES = sorted(
    f"/{p.stem}" for p in (server.NOT_FOUND_PAGE.parents[3] / "pages").glob("*.py")
)


@pytest.mark.parametrize(
    "path",
    ["/Identify", "/nope", "/nope/", "/time_response/extra", "/TIME_RESPONSE", "/start", "/etc/x"],
)
def test_an_address_that_is_no_page_gets_the_not_found_page(path):
    sent, asked = _through_gate("http", path)
    assert not asked
    assert sent[0]["status"] == 404
    assert (b"content-type", b"text/html; charset=utf-8") in sent[0]["headers"]
    body = sent[1]["body"].decode()
    assert "not a page of sdofweb" in body and 'href="/"' in body and "<script" not in body


@pytest.mark.parametrize(
    "path",
    [
        "/",
        *PAGE_ADDRESSES,
        "/identify/",  # Streamlit redirects it to the page
        "/favicon.png",
        "/manifest.json",
        "/static/js/index.js",
        "/media/abc.png",
        "/component/x/index.html",
        "/app/static/x.png",
        "/oauth2callback",
        "/auth/login",
    ],
)
def test_pages_and_streamlits_own_addresses_reach_streamlit(path):
    sent, asked = _through_gate("http", path)
    assert asked and sent == [], path


def test_a_base_url_path_is_taken_into_account():
    assert server.is_no_page("/class/nope", "class")
    assert not server.is_no_page("/class/identify", "/class/")
    assert not server.is_no_page("/class", "class")
    assert not server.is_no_page("/elsewhere", "class")  # not under the app: Streamlit answers
