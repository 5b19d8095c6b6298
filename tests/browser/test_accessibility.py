"""Accessibility in headless Chromium: keyboard-only use, a phone-width screen, 200 % zoom.

Keyboard: from the top of the main page, Tab alone reaches the preset picker, the mass slider and
the page links of the top navigation; arrow keys change the slider and the chart redraws; a Guide
link followed with Enter opens its page with its preset in the sidebar. 200 % zoom (640 CSS px):
no horizontal scrolling of the page or of the opened sidebar, on the main, Guide and Exercises
pages (a phone's width is measured on every page in ``test_every_screen.py``).
"""

from __future__ import annotations

from browser_pages import OVERFLOW_JS, open_sidebar
from playwright.sync_api import Page, expect

TIMEOUT_MS = 30_000
MAX_TABS = 120

#: What has the keyboard focus: tag, accessible label or text, link target.
FOCUS_JS = """() => { const e = document.activeElement;
    return {tag: e.tagName, label: e.getAttribute('aria-label') || '',
            role: e.getAttribute('role') || '', text: (e.innerText || '').trim().slice(0, 80),
            href: e.getAttribute('href') || ''}; }"""
#: The first 200 y values of the first trace of the first chart, or null before it is drawn.
FIRST_CHART_Y_JS = """() => {
    const plot = document.querySelector('[data-testid=stPlotlyChart] .js-plotly-plot');
    return plot && plot._fullData && plot._fullData.length
        ? Array.from(plot._fullData[0].y).slice(0, 200) : null; }"""


def wait_for_app(page: Page) -> None:
    expect(page.locator("h1").first).to_be_visible(timeout=TIMEOUT_MS)
    expect(page.get_by_test_id("stStatusWidget")).to_have_count(0, timeout=TIMEOUT_MS)


def tab_until(page: Page, wanted, seen: list[dict]) -> dict:
    """Press Tab until ``wanted(focus)`` holds; every focused element is appended to ``seen``."""
    expect(page.get_by_role("combobox", name="Preset")).to_be_visible(timeout=TIMEOUT_MS)
    for _ in range(MAX_TABS):
        page.keyboard.press("Tab")
        focus = page.evaluate(FOCUS_JS)
        seen.append(focus)
        if wanted(focus):
            return focus
    raise AssertionError(f"not reached with {MAX_TABS} Tabs; focus went through {seen}")


def test_keyboard_alone_reaches_the_links_the_preset_and_a_slider_that_redraws_the_chart(
    page, app_url, console_errors
):
    page.goto(app_url)
    wait_for_app(page)
    page.wait_for_function(f"({FIRST_CHART_Y_JS})() !== null", polling=10, timeout=TIMEOUT_MS)
    before = page.evaluate(FIRST_CHART_Y_JS)
    seen: list[dict] = []
    tab_until(page, lambda focus: focus["label"] == "Mass m (kg)", seen)
    assert any(f["label"] == "Preset" and f["role"] == "combobox" for f in seen)
    # Then the sidebar's other controls and boxes, then the top navigation's links.
    after: list[dict] = []
    tab_until(page, lambda focus: focus["href"].endswith("/damping_regimes"), after)
    hrefs = {focus["href"].rsplit("/", 1)[-1] for focus in after if focus["tag"] == "A"}
    assert {"guide", "exercises", "frequency_response", "damping_regimes"} <= hrefs
    assert any(f["tag"] == "SUMMARY" and "What to notice" in f["text"] for f in after)
    slider = page.get_by_role("slider", name="Mass m (kg)")
    slider.focus()
    expect(slider).to_be_focused()
    start = slider.get_attribute("aria-valuetext") or slider.get_attribute("aria-valuenow")
    page.keyboard.press("ArrowRight")
    page.wait_for_function(
        f"before => JSON.stringify(({FIRST_CHART_Y_JS})()) !== JSON.stringify(before)",
        arg=before,
        polling=10,
        timeout=TIMEOUT_MS,
    )
    assert (
        slider.get_attribute("aria-valuetext") or slider.get_attribute("aria-valuenow")
    ) != start
    assert console_errors == []


def test_keyboard_opens_the_preset_picker_and_picks_a_preset(page, app_url):
    page.goto(app_url)
    wait_for_app(page)
    tab_until(page, lambda focus: focus["label"] == "Preset", [])
    page.keyboard.type("Fig. 5.2")  # the picker filters its options as one types
    expect(page.get_by_role("option")).to_have_count(1, timeout=TIMEOUT_MS)
    page.keyboard.press("Enter")
    expect(page.get_by_role("slider", name="Stiffness k (N/m)")).to_have_attribute(
        "aria-valuetext", "288", timeout=TIMEOUT_MS
    )


def test_a_guide_link_followed_with_the_keyboard_opens_its_page_with_the_preset(page, app_url):
    page.goto(f"{app_url}/guide")
    wait_for_app(page)
    label = "Damping regimes, paper's Fig. 5.2"
    tab_until(page, lambda focus: focus["tag"] == "A" and focus["text"].endswith(label), [])
    page.keyboard.press("Enter")
    expect(page.locator("h1").first).to_have_text("Damping regimes", timeout=TIMEOUT_MS)
    expect(page.get_by_role("slider", name="Stiffness k (N/m)")).to_have_attribute(
        "aria-valuetext", "288", timeout=TIMEOUT_MS
    )
    expect(page.get_by_role("slider", name="Damping c (N·s/m)")).to_have_attribute(
        "aria-valuetext", "48", timeout=TIMEOUT_MS
    )


PAGES = ("", "guide", "exercises")


def test_200_percent_zoom_has_no_horizontal_scrolling(zoomed_page, app_url, artifacts_dir):
    for path in PAGES:
        zoomed_page.goto(f"{app_url}/{path}")
        wait_for_app(zoomed_page)
        assert zoomed_page.evaluate(OVERFLOW_JS)["page"] <= 0, path
        open_sidebar(zoomed_page)
        overflow = zoomed_page.evaluate(OVERFLOW_JS)
        assert overflow["page"] <= 0 and overflow["sidebar"] <= 0, (path, overflow)
        zoomed_page.screenshot(path=artifacts_dir / f"zoom-200-{path or 'main'}.png")
