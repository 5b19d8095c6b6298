"""Fixtures for the browser tests: one Streamlit server for the session and Debian's Chromium.

The tests need ``/usr/bin/chromium`` (Debian package ``chromium``). Without it they are skipped
with a message; with ``SDOFWEB_REQUIRE_BROWSER=1`` (set by ``.ci/run``) a missing browser is an
error instead.
"""

from __future__ import annotations

import contextlib
import os
import subprocess
import sys
from pathlib import Path
from urllib.parse import urlsplit

import pytest

CHROMIUM = Path("/usr/bin/chromium")
REPO = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(REPO / "deploy"))
import serve  # noqa: E402  (deploy/serve.py: free ports, health checks, stopping processes)

ARTIFACTS = REPO / "test-artifacts"
CHROMIUM_ARGS = [
    "--headless",
    "--no-sandbox",
    "--disable-gpu",
    "--disable-quic",
    "--no-first-run",
    "--disable-background-networking",
    "--disable-component-update",
    "--disable-sync",
    "--host-resolver-rules=MAP * ~NOTFOUND, EXCLUDE localhost, EXCLUDE 127.0.0.1",
]


def pytest_collection_modifyitems(config, items):
    browser_items = [item for item in items if "tests/browser/" in item.nodeid.replace("\\", "/")]
    for item in browser_items:
        item.add_marker(pytest.mark.browser)
    if CHROMIUM.exists() or not browser_items:
        return
    if os.environ.get("SDOFWEB_REQUIRE_BROWSER") == "1":
        raise pytest.UsageError(f"{CHROMIUM} is missing but SDOFWEB_REQUIRE_BROWSER=1")
    skip = pytest.mark.skip(
        reason=f"{CHROMIUM} not found: install Debian's chromium (apt-get install chromium) "
        "to run the browser tests"
    )
    for item in browser_items:
        item.add_marker(skip)


@pytest.fixture(scope="session")
def browser_type_launch_args(browser_type_launch_args):
    return {**browser_type_launch_args, "executable_path": str(CHROMIUM), "args": CHROMIUM_ARGS}


@pytest.fixture(scope="session")
def browser_context_args(browser_context_args):
    return {**browser_context_args, "viewport": {"width": 1600, "height": 1000}}


@contextlib.contextmanager
def streamlit_server(env: dict[str, str] | None = None):
    """A new Streamlit process running app.py on a free loopback port; yields its base URL.

    ``env`` adds environment variables (the class database and teacher key, for instance)."""
    port = serve.free_port()
    process = subprocess.Popen(
        [
            sys.executable,
            "-m",
            "streamlit",
            "run",
            "app.py",
            "--server.port",
            str(port),
            "--server.address",
            "127.0.0.1",
            "--server.headless",
            "true",
            "--browser.gatherUsageStats",
            "false",
        ],
        cwd=REPO,
        env={**os.environ, **(env or {})},
        stdout=subprocess.DEVNULL,
        stderr=subprocess.DEVNULL,
    )
    base_url = f"http://127.0.0.1:{port}"
    try:
        serve.wait_healthy(base_url, process, timeout_s=30)
        yield base_url
    finally:
        serve.stop_processes(process)


@pytest.fixture(scope="session")
def app_url():
    """Base URL of the Streamlit server the browser tests share."""
    with streamlit_server() as base_url:
        yield base_url


@pytest.fixture(scope="session")
def start_server():
    """:func:`streamlit_server`, for a test that needs a server with settings of its own."""
    return streamlit_server


@pytest.fixture
def fresh_app_url():
    """Base URL of a Streamlit process of its own that no request has reached yet."""
    with streamlit_server() as base_url:
        yield base_url


#: Streamlit's client first asks for these under the page's own path (``/<page>/_stcore/health``) to
#: find the server's base path, and logs the expected 404 before it falls back to ``/_stcore/...``.
_BASE_PATH_PROBES = ("/_stcore/health", "/_stcore/host-config")


def _is_base_path_probe(message) -> bool:
    path = urlsplit(message.location.get("url", "")).path
    return (
        message.text.startswith("Failed to load resource")
        and path.endswith(_BASE_PATH_PROBES)
        and not path.startswith("/_stcore/")
    )


def watch_errors(page) -> list[str]:
    """Start recording the page's JavaScript errors and console errors; return the live list."""
    errors: list[str] = []
    page.on("pageerror", lambda error: errors.append(f"pageerror: {error}"))

    def on_console(message) -> None:
        if message.type == "error" and not _is_base_path_probe(message):
            errors.append(f"console: {message.text} at {message.location.get('url')}")

    page.on("console", on_console)
    return errors


@pytest.fixture(name="watch_errors", scope="session")
def watch_errors_fixture():
    """The function :func:`watch_errors`, for pages a test opens itself."""
    return watch_errors


@pytest.fixture
def console_errors(page):
    """JavaScript errors and console errors logged by the page during the test."""
    return watch_errors(page)


@pytest.fixture(scope="session")
def artifacts_dir() -> Path:
    """Folder for screenshots (ignored by git)."""
    ARTIFACTS.mkdir(exist_ok=True)
    return ARTIFACTS


#: A phone held upright (CSS pixels), and a 1280×900 screen at 200 % browser zoom: zooming halves
#: the CSS viewport, which is what the layout sees (the doubled pixel ratio keeps text sharp).
PHONE_VIEWPORT = {"width": 390, "height": 844}
ZOOMED_VIEWPORT = {"width": 640, "height": 450}


@pytest.fixture(scope="session")
def shared_contexts(browser, browser_context_args):
    """Browser contexts the tests of a worker share, one per kind of device: ``get(
    device_scale_factor=1, is_mobile=False, has_touch=False)``.

    A page opened in a context that has loaded the app before takes its scripts from the
    context's cache (4.7 MB of Plotly among them, compiled once): a page load about 1 s
    sooner than in a new context, and no new context's own renderer to start. Each test still
    opens pages of its own (:func:`new_page`), and the cookies are cleared after it.
    """
    made: dict[tuple, object] = {}

    def get(device_scale_factor: float = 1, is_mobile: bool = False, has_touch: bool = False):
        key = (device_scale_factor, is_mobile, has_touch)
        if key not in made:
            made[key] = browser.new_context(
                **browser_context_args,
                device_scale_factor=device_scale_factor,
                is_mobile=is_mobile,
                has_touch=has_touch,
            )
        return made[key]

    yield get
    for context in made.values():
        context.close()


@pytest.fixture
def new_page(shared_contexts):
    """``open(viewport=None, **device)``: a new page of the given size in the shared context of
    its kind of device (:func:`shared_contexts`); closed, and the cookies cleared, after the
    test."""
    opened = []

    def open_page(viewport: dict[str, int] | None = None, **device):
        context = shared_contexts(**device)
        page = context.new_page()
        if viewport is not None:
            page.set_viewport_size(viewport)
        opened.append(page)
        return page

    yield open_page
    for page in opened:
        context = page.context
        page.close()
        context.clear_cookies()


@pytest.fixture
def context(shared_contexts):
    """The shared desktop context in place of a new one per test (pytest-playwright's ``page``
    opens its page here); the test's pages are closed and the cookies cleared after it."""
    context = shared_contexts()
    before = set(context.pages)
    yield context
    for page in set(context.pages) - before:
        page.close()
    context.clear_cookies()


@pytest.fixture
def phone_page(new_page):
    """A page 390×844 CSS px wide, touch enabled, at device pixel ratio 2."""
    return new_page(PHONE_VIEWPORT, device_scale_factor=2, has_touch=True, is_mobile=True)


@pytest.fixture
def zoomed_page(new_page):
    """A page as a 1280×900 window shows it at 200 % zoom (640×450 CSS px, pixel ratio 2)."""
    return new_page(ZOOMED_VIEWPORT, device_scale_factor=2)
