"""Every page on a projector, a laptop and a phone, measured in Chromium: at 1280×720 and 1366×768
the page's first chart, the "Share with the class" button, a slider for each of m, k, c, x₀, v₀,
P₀ and ω and the Duration slider are in view with no scrolling, and every page is one click away
in one row of the top navigation; what a student reads (sidebar labels, slider values, captions)
is at least 16 px and the slider values pass WCAG AA contrast on the sidebar's grey; every
chart's toolbar offers its data as CSV; no page, nor its rerun after a slider moved, requests
anything outside loopback (a classroom without internet); the keyboard's focus is drawn as a
ring; after Check on Exercises the feedback and the tries are in view. At 390×844 no page scrolls
sideways, nor the opened sidebar of the main, Guide and Exercises pages.

One page per screen size is reused for every check (a page load is the cost). Each test writes
its screenshots and what it measured to ``test-artifacts/every-screen/``.
"""

from __future__ import annotations

import json
from urllib.parse import urlsplit

import pytest
from browser_pages import (
    DRAWN_JS,
    OVERFLOW_JS,
    TIMEOUT_MS,
    close_sidebar,
    open_drawn,
    open_sidebar,
)
from playwright.sync_api import expect

from sdofweb.app.ui import shell

SCREENS = {"1280x720": (1280, 720), "1366x768": (1366, 768)}
#: The sidebar's system sliders, on screen on every page.
SLIDERS = (
    "Mass m (kg)",
    "Stiffness k (N/m)",
    "Damping c (N·s/m)",
    "Initial displacement x₀ (m)",
    "Initial velocity v₀ (m/s)",
    "Force amplitude P₀ (N)",
    "Forcing frequency ω (rad/s)",
    "Duration (s)",
)
#: The main pages' main charts, by their keys: the first chart of the page.
MAIN_CHARTS = {
    "time_response": "time_chart",
    "frequency_response": "frequency_chart",
    "damping_regimes": "regimes_chart",
    "forced_vibration": "forced_chart",
    "energy_phase": "energy_chart",
}
PHONE = (390, 844)
#: Pages whose opened sidebar is measured on the phone too: the main page, Guide, Exercises.
SIDEBAR_OPENED = ("time_response", "guide", "exercises")
SMALLEST_TEXT_PX = 16.0
#: Patience for a page load (ms): this module opens every page three times, on a shared machine.
LOAD_MS = 90_000
AA_CONTRAST = 4.5

#: Font sizes (px) of what a student reads: sidebar labels, slider values, captions, main text.
TEXT_SIZES_JS = """() => {
    const sizes = (selector) => [...document.querySelectorAll(selector)]
        .filter(e => e.getClientRects().length && e.innerText.trim())
        .map(e => [e.innerText.trim().slice(0, 40), parseFloat(getComputedStyle(e).fontSize)]);
    return {
        "sidebar labels": sizes('[data-testid=stSidebar] [data-testid=stWidgetLabel] p'),
        "slider values": sizes('[data-testid=stSliderThumbValue] p'),
        "captions": sizes('[data-testid=stCaptionContainer]'),
        "main text": sizes('[data-testid=stMain] [data-testid=stMarkdownContainer] p'),
    };
}"""

#: The contrast ratio (WCAG 2) of each enabled sidebar slider's value against the sidebar.
CONTRAST_JS = """() => {
    const rgb = (text) => text.match(/[\\d.]+/g).slice(0, 3).map(Number);
    const luminance = (c) => {
        const [r, g, b] = c.map(v => v / 255)
            .map(v => v <= 0.04045 ? v / 12.92 : ((v + 0.055) / 1.055) ** 2.4);
        return 0.2126 * r + 0.7152 * g + 0.0722 * b;
    };
    const back = luminance(rgb(getComputedStyle(
        document.querySelector('[data-testid=stSidebar]')).backgroundColor));
    return [...document.querySelectorAll('[data-testid=stSidebar] [data-testid=stSlider]')]
        .filter(s => !s.querySelector('input[disabled]'))
        .map(s => {
            const fore = luminance(rgb(getComputedStyle(
                s.querySelector('[data-testid=stSliderThumbValue] p')).color));
            const [hi, lo] = [Math.max(fore, back), Math.min(fore, back)];
            return (hi + 0.05) / (lo + 0.05);
        });
}"""


#: The top (px) of each unbreakable piece of the first formula on the page (KaTeX's ``.base``
#: boxes): more than one top, and the formula is broken over lines.
EQUATION_LINES_JS = """() => [...document.querySelector('[data-testid=stMain] .katex-html')
    .querySelectorAll(':scope > .base')]
    .map(part => Math.round(part.getBoundingClientRect().top))"""


LOOPBACK_HOSTS = {"127.0.0.1", "localhost", "::1", "[::1]"}
LOCAL_SCHEMES = {"data", "blob", "about"}


def _outside_loopback(url: str) -> bool:
    parts = urlsplit(url)
    return parts.scheme not in LOCAL_SCHEMES and parts.hostname not in LOOPBACK_HOSTS


def box(locator) -> dict[str, float]:
    found = locator.bounding_box()
    assert found is not None, locator
    return {key: round(value, 1) for key, value in found.items()}


def in_view(found: dict[str, float], width: int, height: int) -> bool:
    return (
        found["x"] >= 0
        and found["y"] >= 0
        and found["x"] + found["width"] <= width
        and found["y"] + found["height"] <= height
    )


@pytest.fixture(scope="module")
def measured(artifacts_dir):
    folder = artifacts_dir / "every-screen"
    folder.mkdir(exist_ok=True)
    found: dict[str, dict] = {}
    yield folder, found
    (folder / "boxes.json").write_text(json.dumps(found, indent=1, ensure_ascii=False))


@pytest.fixture(scope="module", params=list(SCREENS))
def screen(request, shared_contexts, watch_errors):
    """One page of the given size, reused by every test of this module at that size, with the
    live lists of its JavaScript and console errors and of the URLs it requested (a test clears
    them before it opens a page)."""
    width, height = SCREENS[request.param]
    page = shared_contexts().new_page()
    page.set_viewport_size({"width": width, "height": height})
    requested: list[str] = []  # every request's URL, websockets included
    page.on("request", lambda sent: requested.append(sent.url))
    page.on("websocket", lambda socket: requested.append(socket.url))
    yield request.param, page, watch_errors(page), requested
    page.close()


@pytest.mark.parametrize("entry", shell.PAGES, ids=[entry.url_path for entry in shell.PAGES])
def test_the_first_chart_share_and_the_sliders_are_on_one_screen(screen, app_url, measured, entry):
    size, page, errors, requested = screen
    width, height = SCREENS[size]
    folder, found = measured
    errors.clear()
    requested.clear()
    open_drawn(page, f"{app_url}/{entry.url_path}", LOAD_MS)
    page.screenshot(path=folder / f"{entry.url_path}-{size}.png")
    boxes = {"share": box(page.get_by_role("button", name="Share with the class"))}
    for label in SLIDERS:
        slider = page.get_by_test_id("stSlider").filter(has=page.get_by_label(label, exact=True))
        boxes[label] = box(slider)
    charts = page.locator("[data-testid=stMain] [data-testid=stPlotlyChart]")
    if charts.count():
        boxes["first chart"] = box(charts.first)
    page.wait_for_function(  # every chart's toolbar offers its data as CSV beside its PNG
        """(n) => document.querySelectorAll('[data-testid=stMain] [data-testid=stPlotlyChart]'
            + ' .modebar-btn.sdof-csv').length === n""",
        arg=charts.count(),
        timeout=TIMEOUT_MS,
    )
    main_chart = MAIN_CHARTS.get(entry.url_path)
    if main_chart:  # the first chart is the page's main one
        main = box(page.locator(f".st-key-{main_chart} [data-testid=stPlotlyChart]"))
        assert main == boxes["first chart"], (main_chart, boxes)
    links = page.get_by_test_id("stTopNav").get_by_test_id("stTopNavLink")
    expect(links).to_have_count(len(shell.PAGES))
    assert page.get_by_test_id("stTopNavSection").count() == 0, "pages folded under 'N more'"
    navigation = {links.nth(i).inner_text(): box(links.nth(i)) for i in range(links.count())}
    assert list(navigation) == [page_entry.title for page_entry in shell.PAGES]
    found[f"{entry.url_path} {size}"] = {**boxes, "navigation": navigation}
    sizes = page.evaluate(TEXT_SIZES_JS)
    small = {
        kind: [(text, px) for text, px in items if px < SMALLEST_TEXT_PX]
        for kind, items in sizes.items()
    }
    assert sizes["sidebar labels"] and sizes["slider values"], sizes
    assert not any(small.values()), small
    contrasts = page.evaluate(CONTRAST_JS)  # of the sliders the page uses (not greyed out)
    assert bool(contrasts) == bool(entry.controls), contrasts
    assert min(contrasts, default=AA_CONTRAST) >= AA_CONTRAST, contrasts

    if entry.url_path == "time_response":  # the side column's equation of motion, unbroken
        tops = page.evaluate(EQUATION_LINES_JS)
        assert len(set(tops)) == 1, tops

    if entry.url_path == "forced_vibration":  # the default is free: the page loads a force
        page.wait_for_function("() => location.search.includes('P0=1.2&')", polling=10)
        expect(page.get_by_role("slider", name="Force amplitude P₀ (N)")).to_have_attribute(
            "aria-valuetext", "1.2"
        )
        expect(page.get_by_text("Opened driven")).to_be_visible()
        names = page.evaluate(
            "() => document.querySelector('.st-key-forced_chart .js-plotly-plot')._fullData"
            ".map(trace => trace.name)"
        )
        assert "force P = 1.2 sin(1.5 t) N (right axis)" in names  # k · x₀/2 = 8 · 0.15 N

    assert page.evaluate("() => [scrollX, scrollY]") == [0, 0]
    assert page.evaluate("() => document.querySelector('[data-testid=stMain]').scrollTop") == 0
    dialogs = page.get_by_role("dialog")
    assert dialogs.count() == 0, dialogs.first.inner_text()
    for name, measured_box in boxes.items():
        assert in_view(measured_box, width, height), (name, boxes)
    for title, measured_box in navigation.items():  # one row, all in view
        assert in_view(measured_box, width, height), (title, measured_box)
        assert measured_box["y"] + measured_box["height"] <= 60, (title, measured_box)

    # A classroom without internet: the page, and a rerun after a slider moved, request nothing
    # outside loopback (Chromium's resolver fails every other name: none is even tried).
    enabled = page.locator("[data-testid=stSidebar] input[type=range]:not([disabled])")
    if size == "1280x720" and enabled.count():
        enabled.first.focus()
        enabled.first.press("ArrowRight")
        page.wait_for_function(DRAWN_JS, polling=10, timeout=LOAD_MS)
    assert any(url.endswith("/_stcore/stream") for url in requested), requested  # recorded
    outside = sorted({url for url in requested if _outside_loopback(url)})
    assert outside == [], outside
    assert errors == []


def test_the_keyboards_focus_is_a_ring_round_the_slider_thumb(screen, app_url):
    _, page, _, _ = screen
    open_drawn(page, f"{app_url}/energy_phase", LOAD_MS)
    page.get_by_role("button", name="Share with the class").focus()
    for _ in range(12):  # past the preset picker to the mass slider
        page.keyboard.press("Tab")
        if page.evaluate("() => document.activeElement.type") == "range":  # a slider's input
            break
    label = page.evaluate("() => document.activeElement.getAttribute('aria-label')")
    assert label == "Mass m (kg)"
    thumb = page.evaluate(
        """() => {
        const thumb = document.activeElement.closest('[data-testid=stSlider] div:has(> '
            + '[data-testid=stSliderThumbValue])');
        const style = getComputedStyle(thumb);
        return [style.outlineStyle, parseFloat(style.outlineWidth)];
    }"""
    )
    assert thumb[0] == "solid" and thumb[1] >= 3.0, thumb
    for _ in range(12):  # back to the Share button: a button gets the same ring
        page.keyboard.press("Shift+Tab")
        if page.evaluate("() => document.activeElement.innerText.includes('Share with')"):
            break
    ring = page.evaluate(
        "() => [getComputedStyle(document.activeElement).outlineStyle,"
        " parseFloat(getComputedStyle(document.activeElement).outlineWidth)]"
    )
    assert ring[0] == "solid" and ring[1] >= 3.0, ring


def test_after_check_the_feedback_and_the_tries_are_in_view(new_page, app_url, measured):
    folder, found = measured
    page = new_page({"width": 1366, "height": 768})
    open_drawn(page, f"{app_url}/exercises", LOAD_MS)
    answers = page.get_by_test_id("stForm").get_by_role("textbox")
    for i in range(answers.count()):
        answers.nth(i).fill("1")  # wrong: a hint, and a try counted
    page.get_by_role("button", name="Check my answer").click()
    tries = page.get_by_text("Try 1 of 3")
    expect(tries).to_be_visible(timeout=TIMEOUT_MS)
    page.wait_for_function(DRAWN_JS, polling=10, timeout=TIMEOUT_MS)
    page.screenshot(path=folder / "exercises-checked-1366x768.png")
    boxes = {
        "feedback": box(page.get_by_test_id("stAlert").first),
        "tries": box(tries),
        "solution button": box(page.get_by_role("button", name="Show the worked solution")),
    }
    found["exercises checked 1366x768"] = boxes
    for name, measured_box in boxes.items():
        assert in_view(measured_box, 1366, 768), (name, boxes)


def test_no_page_scrolls_sideways_on_a_phone(new_page, app_url, measured):
    folder, found = measured
    width, height = PHONE
    page = new_page({"width": width, "height": height}, has_touch=True, is_mobile=True)
    wide, sidebars = {}, {}
    for entry in shell.PAGES:
        open_drawn(page, f"{app_url}/{entry.url_path}", LOAD_MS)
        expect(page.get_by_test_id("stSidebar")).to_have_attribute("data-collapsed", "true")
        page.screenshot(path=folder / f"{entry.url_path}-{width}x{height}.png")
        scroll = page.evaluate("() => document.querySelector('[data-testid=stMain]').scrollWidth")
        overflow = page.evaluate(OVERFLOW_JS)
        if scroll > width or overflow["page"] > 0:
            wide[entry.url_path] = (scroll, overflow)
        if entry.url_path in SIDEBAR_OPENED:  # and the opened sidebar fits the phone too
            open_sidebar(page, LOAD_MS)
            sidebars[entry.url_path] = page.evaluate(OVERFLOW_JS)
            page.screenshot(path=folder / f"{entry.url_path}-sidebar-{width}x{height}.png")
            close_sidebar(page, LOAD_MS)  # the next page opens as a student's phone would
    found["phone scroll widths over 390"] = wide
    found["phone, sidebar opened"] = sidebars
    assert wide == {}
    assert sidebars.keys() == set(SIDEBAR_OPENED)
    for path, overflow in sidebars.items():
        assert overflow["open"] and overflow["page"] <= 0 and overflow["sidebar"] <= 0, path
