"""The README's screenshots, taken from the running app in headless Chromium.

Each run saves them to ``test-artifacts/readme/``; with ``SDOFWEB_README_SCREENSHOTS=1`` they also
replace the committed images in ``docs/`` (run that after a visible change, and look at them).
"""

from __future__ import annotations

import os
import shutil
from pathlib import Path

import pytest
from playwright.sync_api import expect

DOCS = Path(__file__).resolve().parents[2] / "docs"
SHOTS = {
    "time-response.png": "time_response?preset=fig-4.1.1",
    "frequency-response.png": "frequency_response?preset=fig-7.1",
    "damping-regimes.png": "damping_regimes?preset=fig-5.2",
    "forced-vibration.png": "forced_vibration?preset=beats",
}
CHARTS_DRAWN_JS = """() => {
    const charts = document.querySelectorAll('[data-testid=stPlotlyChart] .js-plotly-plot');
    return charts.length > 0 && [...charts].every(plot => plot._fullData && plot._fullData.length);
}"""


@pytest.fixture(scope="module")
def readme_page(shared_contexts):
    page = shared_contexts().new_page()
    page.set_viewport_size({"width": 1280, "height": 720})
    yield page
    page.close()


@pytest.mark.parametrize("name", SHOTS)
def test_readme_screenshot(readme_page, app_url, artifacts_dir, name):
    page = readme_page
    page.goto(f"{app_url}/{SHOTS[name]}")
    expect(page.locator("[data-testid=stMain] h1").first).to_be_visible(timeout=30_000)
    expect(page.get_by_test_id("stApp")).to_have_attribute(
        "data-test-script-state", "notRunning", timeout=30_000
    )
    page.wait_for_function(CHARTS_DRAWN_JS, polling=10, timeout=30_000)
    chart = page.locator("[data-testid=stPlotlyChart]").first
    chart.scroll_into_view_if_needed()
    out = artifacts_dir / "readme" / name
    out.parent.mkdir(exist_ok=True)
    assert page.get_by_role("dialog").count() == 0, "a dialog over the screenshot"
    page.screenshot(path=out)
    assert out.stat().st_size > 20_000  # a drawn page, not a blank one
    if os.environ.get("SDOFWEB_README_SCREENSHOTS") == "1":
        shutil.copyfile(out, DOCS / name)
