"""A classroom without internet: no page of the app requests anything outside loopback.

Every request the page makes (documents, scripts, styles, fonts, images, fetches, websockets,
telemetry) is recorded with ``page.on("request")`` and ``page.on("websocket")`` while each page of
the navigation is opened and one of its sliders is moved. Chromium is started with a host
resolver that fails every name but localhost, so a request to the internet would fail here; the
test makes sure none is even tried.
"""

from __future__ import annotations

from urllib.parse import urlsplit

from playwright.sync_api import expect

LOOPBACK_HOSTS = {"127.0.0.1", "localhost", "::1", "[::1]"}
LOCAL_SCHEMES = {"data", "blob", "about"}


def _outside_loopback(url: str) -> bool:
    parts = urlsplit(url)
    if parts.scheme in LOCAL_SCHEMES:
        return False
    return parts.hostname not in LOOPBACK_HOSTS


def _settle(page) -> None:
    """Wait until the script has run and the page has fetched what it needs."""
    expect(page.get_by_test_id("stApp")).to_be_visible(timeout=20_000)
    expect(page.locator("h1").first).to_be_visible(timeout=20_000)
    page.wait_for_load_state("networkidle", timeout=20_000)
    expect(page.get_by_test_id("stStatusWidget")).to_have_count(0, timeout=20_000)


def test_no_page_requests_anything_outside_loopback(page, app_url):
    requested: list[str] = []
    page.on("request", lambda request: requested.append(request.url))
    page.on("websocket", lambda socket: requested.append(socket.url))

    page.goto(app_url)
    _settle(page)
    links = page.get_by_test_id("stTopNav").get_by_test_id("stTopNavLink")
    expect(links.first).to_be_visible(timeout=20_000)
    paths = sorted(
        {urlsplit(links.nth(i).get_attribute("href")).path for i in range(links.count())}
    )
    assert len(paths) >= 2, f"the navigation lists too few pages: {paths}"

    for path in paths:
        page.goto(f"{app_url}{path}")
        _settle(page)
        enabled = page.locator("input[type=range]:not([disabled])")  # greyed ones cannot move
        if enabled.count():
            enabled.first.focus()
            enabled.first.press("ArrowRight")
            _settle(page)

    outside = sorted({url for url in requested if _outside_loopback(url)})
    assert outside == [], f"requests outside loopback: {outside}"
    # the recording itself works: the page, its scripts and the websocket were all seen
    assert any(url.endswith("/_stcore/stream") for url in requested)
    assert any(urlsplit(url).path.endswith(".js") for url in requested)
