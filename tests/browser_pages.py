"""Waiting for the app in a browser page: shared by the browser tests (tests/browser)."""

from __future__ import annotations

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
