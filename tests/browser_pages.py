"""Waiting for the app in a browser page: shared by the browser tests (tests/browser)."""

from __future__ import annotations

from playwright.sync_api import expect

TIMEOUT_MS = 30_000

#: Every chart has drawn its data, no widget is still a placeholder, the script has finished.
DRAWN_JS = """() => document.querySelector('[data-testid=stApp]')
        ?.getAttribute('data-test-script-state') === 'notRunning'
    && document.querySelectorAll('[data-testid=stSkeleton]').length === 0
    && [...document.querySelectorAll('[data-testid=stPlotlyChart]')]
        .every(chart => chart.querySelector('.js-plotly-plot')?._fullData?.length)"""


def open_drawn(page, url: str, timeout_ms: float = TIMEOUT_MS) -> None:
    """Open ``url`` in the Playwright ``page`` and wait (at most ``timeout_ms`` for each step)
    until its title, its widgets and all its charts are drawn."""
    page.goto(url)
    page.locator("[data-testid=stMain] h1").first.wait_for(timeout=timeout_ms)
    page.wait_for_function(DRAWN_JS, polling=10, timeout=timeout_ms)


#: Horizontal overflow of the document and, when it is open, of the sidebar's content, in CSS px.
OVERFLOW_JS = """() => { const page = document.scrollingElement.scrollWidth - window.innerWidth;
    const content = document.querySelector('[data-testid=stSidebarContent]');
    const sidebar = document.querySelector('[data-testid=stSidebar]');
    const open = sidebar && sidebar.getAttribute('data-collapsed') === 'false';
    const inner = open && content ? content.scrollWidth - content.clientWidth : 0;
    return {page, sidebar: inner, open}; }"""


def open_sidebar(page, timeout_ms: float = TIMEOUT_MS) -> None:
    """Open the sidebar (on a narrow screen it starts folded) and let it slide in."""
    expand = page.get_by_test_id("stExpandSidebarButton")
    if expand.count():
        expand.first.click()
    expect(page.get_by_test_id("stSidebar")).to_have_attribute(
        "data-collapsed", "false", timeout=timeout_ms
    )
    page.wait_for_timeout(400)  # the sidebar slides in


def close_sidebar(page, timeout_ms: float = TIMEOUT_MS) -> None:
    """Fold the sidebar again: Streamlit keeps it open for the pages the tab opens next."""
    page.get_by_test_id("stSidebarCollapseButton").locator("button").click()
    expect(page.get_by_test_id("stSidebar")).to_have_attribute(
        "data-collapsed", "true", timeout=timeout_ms
    )
