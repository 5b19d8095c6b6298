"""The app in headless Chromium, driven with real key presses and clicks.

Every test reads what the browser drew: the Plotly traces' data (``_fullData[i].y``, a
Float64Array), the derived-quantities table, the sliders' values and the address bar. Waits use
``expect`` or ``wait_for_function(polling=10)``, never fixed sleeps.
"""

from __future__ import annotations

import math
from pathlib import Path
from urllib.parse import parse_qs, urlsplit

import pytest
from playwright.sync_api import Page, expect

from sdofweb.app.ui import shell

REPO = Path(__file__).resolve().parents[2]
TIMEOUT_MS = 30_000

#: The rendered data of every trace of every Plotly chart on the page, as plain lists (x from
#: ``x0 + i dx`` where the trace gives a uniform axis that way).
CHARTS_JS = """() => [...document.querySelectorAll('[data-testid=stPlotlyChart] .js-plotly-plot')]
    .map(plot => (plot._fullData || []).map(trace => ({
        name: trace.name,
        x: trace.x ? Array.from(trace.x)
           : trace.y ? Array.from(trace.y, (_, i) => trace.x0 + i * trace.dx) : null,
        y: trace.y ? Array.from(trace.y) : null,
    })))"""

#: True once the first chart has data that differs from ``before`` (a JSON string of its traces' y).
FIRST_CHART_CHANGED_JS = """before => {
    const plot = document.querySelector('[data-testid=stPlotlyChart] .js-plotly-plot');
    if (!plot || !plot._fullData || !plot._fullData.length) return false;
    return JSON.stringify(plot._fullData.map(trace => Array.from(trace.y || []))) !== before;
}"""

FIRST_CHART_Y_JS = """() => JSON.stringify(
    document.querySelector('[data-testid=stPlotlyChart] .js-plotly-plot')._fullData
        .map(trace => Array.from(trace.y || [])))"""

#: Every chart on the page has drawn at least one trace with data.
CHARTS_DRAWN_JS = """() => {
    const charts = document.querySelectorAll('[data-testid=stPlotlyChart]');
    return charts.length > 0 && [...charts].every(chart => {
        const plot = chart.querySelector('.js-plotly-plot');
        return plot && plot._fullData && plot._fullData.some(
            trace => (trace.y && trace.y.length) || (trace.z && trace.z.length));
    });
}"""

#: The derived-quantities table as [name, value text] rows (the name after its symbol).
DERIVED_JS = """() => {
    const table = [...document.querySelectorAll('[data-testid=stMain] table')]
        .find(t => t.innerText.includes('natural frequency'));
    const name = cell => cell.textContent.trim().split(' ').slice(1).join(' ');
    return table ? [...table.tBodies[0].rows].map(r => [name(r.cells[0]), r.cells[1].innerText])
                 : null;
}"""


#: (url path, page name) of every page, the default page at path ``""``. Only names the tests; the
#: test that reads the navigation checks that the browser lists exactly these pages, and visits any
#: page this list missed.
APP_PAGES = [
    ("" if entry.path == shell.DEFAULT_PAGE else entry.url_path, entry.url_path)
    for entry in shell.PAGES
]


def _wait_for_run(page: Page) -> None:
    """The page's title is drawn (so a run has started) and the script has finished its run."""
    expect(page.locator("[data-testid=stMain] h1").first).to_be_visible(timeout=TIMEOUT_MS)
    expect(page.get_by_test_id("stApp")).to_have_attribute(
        "data-test-script-state", "notRunning", timeout=TIMEOUT_MS
    )


def _open(page: Page, url: str) -> None:
    page.goto(url)
    _wait_for_run(page)
    page.wait_for_function(CHARTS_DRAWN_JS, polling=10, timeout=TIMEOUT_MS)


def _charts(page: Page) -> list[list[dict]]:
    return page.evaluate(CHARTS_JS)


def _derived(page: Page) -> dict[str, str]:
    rows = page.evaluate(DERIVED_JS)
    assert rows, "the derived-quantities table is missing"
    return {
        f"{name} {value.split()[-1]}" if name == "natural frequency" else name: value
        for name, value in rows
    }


def _slider_text(page: Page, label: str) -> str:
    return page.get_by_role("slider", name=label).get_attribute("aria-valuetext")


def _press_and_wait_for_chart(page: Page, locator, key: str) -> None:
    """Focus ``locator``, press ``key`` and wait until the first chart's data has changed."""
    before = page.evaluate(FIRST_CHART_Y_JS)
    locator.focus()
    locator.press(key)
    page.wait_for_function(FIRST_CHART_CHANGED_JS, arg=before, polling=10, timeout=TIMEOUT_MS)
    _wait_for_run(page)


def _query(url: str) -> dict[str, str]:
    return {name: values[-1] for name, values in parse_qs(urlsplit(url).query).items()}


def test_time_page_draws_the_default_motion(page, app_url, console_errors):
    _open(page, app_url)
    expect(page.get_by_role("heading", name="Time response")).to_be_visible()
    displacement, velocity, acceleration = _charts(page)[0][:3]
    assert [displacement["name"], velocity["name"], acceleration["name"]] == [
        "displacement x",
        "velocity v",
        "acceleration a",
    ]
    # The default start x0 = 0.3 m, v0 = 0.5 m/s; m a(0) = -c v0 - k x0 = -0.5 - 2.4 = -2.9 N.
    assert displacement["y"][0] == pytest.approx(0.3, abs=1e-12)
    assert velocity["y"][0] == pytest.approx(0.5, abs=1e-12)
    assert acceleration["y"][0] == pytest.approx(-1.45, abs=1e-12)
    assert displacement["x"][0] == 0.0
    # The window follows the system: ln(100)/σ = 18.4 s with σ = c/2m = 0.25 1/s, so 20 s.
    assert displacement["x"][-1] == pytest.approx(20.0, abs=1e-12)
    assert len(displacement["y"]) >= 500
    # ζ = c / (2 sqrt(k m)) = 1 / 8; ωn = sqrt(8 / 2) = 2 rad/s.
    derived = _derived(page)
    assert derived["natural frequency rad/s"] == "2 rad/s"
    assert derived["damping ratio"] == "0.125"
    assert _query(page.url) == {
        "damping_mode": "c",
        "m": "2",
        "k": "8",
        "c": "1",
        "x0": "0.3",
        "v0": "0.5",
        "P0": "0",
        "omega": "1.5",
    }  # no duration: the window follows the system, and so does the link's
    assert console_errors == []


def test_keyboard_slider_changes_chart_panel_and_url_and_the_url_reproduces_it(
    page, app_url, browser, console_errors, watch_errors
):
    _open(page, app_url)
    mass = page.get_by_role("slider", name="Mass m (kg)")
    before = _charts(page)[0]

    _press_and_wait_for_chart(page, mass, "ArrowRight")
    stepped = float(_slider_text(page, "Mass m (kg)"))
    assert 2.0 < stepped < 3.0, "one step of the logarithmic mass grid from 2 kg"
    after_step = _charts(page)[0]
    assert after_step[0]["y"] != before[0]["y"]
    assert after_step[0]["y"][0] == pytest.approx(0.3, abs=1e-12), "x0 stays the start"

    _press_and_wait_for_chart(page, mass, "End")
    assert _slider_text(page, "Mass m (kg)") == "1000"
    # ωn = sqrt(8 / 1000) = 0.0894427 rad/s; ζ = 1 / (2 sqrt(8000)) = 0.00559017.
    derived = _derived(page)
    assert derived["natural frequency rad/s"] == "0.08944 rad/s"
    assert derived["damping ratio"] == "0.00559"
    page.wait_for_function("() => location.search.includes('m=1000')", polling=10)
    shared_url = page.url
    assert _query(shared_url)["m"] == "1000"
    drawn = _charts(page)

    fresh = browser.new_context(viewport={"width": 1600, "height": 1000})
    try:
        other = fresh.new_page()
        errors = watch_errors(other)
        _open(other, shared_url)
        assert _slider_text(other, "Mass m (kg)") == "1000"
        assert _charts(other) == drawn
        assert _derived(other) == derived
        assert errors == []
    finally:
        fresh.close()
    assert console_errors == []


def test_preset_chosen_with_the_keyboard_applies(page, app_url, console_errors):
    _open(page, app_url)
    before = page.evaluate(FIRST_CHART_Y_JS)
    picker = page.get_by_role("combobox", name="Preset")
    picker.click()
    picker.press("ControlOrMeta+a")
    picker.press_sequentially("beats")
    option = page.get_by_role("option", name="Beats: ω near ωn")
    expect(option).to_be_visible(timeout=TIMEOUT_MS)
    picker.press("Enter")
    page.wait_for_function(FIRST_CHART_CHANGED_JS, arg=before, polling=10, timeout=TIMEOUT_MS)
    _wait_for_run(page)

    expect(picker).to_have_value("Beats: ω near ωn")
    expect(
        page.get_by_test_id("stMain").get_by_text("Preset: Beats: ω near ωn").first
    ).to_be_visible()
    assert _slider_text(page, "Mass m (kg)") == "1"
    assert _slider_text(page, "Forcing frequency ω (rad/s)") == "0.9"
    displacement = _charts(page)[0][0]
    assert displacement["y"][0] == 0.0, "the beats preset starts at rest"
    assert displacement["x"][-1] == pytest.approx(140.0)
    # Undamped, P0 = 0.1 N, k = 1 N/m, ω = 0.9 rad/s from rest: |x| <= 2 P0 / (k |1 - 0.81|).
    assert max(abs(value) for value in displacement["y"]) <= 2 * 0.1 / 0.19 + 1e-9
    assert _derived(page)["natural frequency rad/s"] == "1 rad/s"
    page.wait_for_function("() => location.search.includes('omega=0.9')", polling=10)
    assert _query(page.url)["P0"] == "0.1"
    assert console_errors == []


def test_hostile_url_is_warned_about_and_runs_nothing(page, app_url, console_errors):
    dialogs: list[str] = []
    page.on("dialog", lambda dialog: (dialogs.append(dialog.message), dialog.dismiss()))
    page.goto(f"{app_url}/?m=<script>alert(1)</script>&k=nan")
    warning = page.get_by_test_id("stAlert").filter(has_text="link values were ignored")
    expect(warning).to_be_visible(timeout=TIMEOUT_MS)
    _wait_for_run(page)
    page.wait_for_function(CHARTS_DRAWN_JS, polling=10, timeout=TIMEOUT_MS)
    text = warning.inner_text()
    assert "m " in text and "k " in text, text
    assert "<script>" not in text
    assert page.locator("script", has_text="alert(1)").count() == 0
    assert _slider_text(page, "Mass m (kg)") == "2"
    assert _slider_text(page, "Stiffness k (N/m)") == "8"
    page.wait_for_function("() => location.search.includes('m=2&')", polling=10)
    assert "script" not in page.url
    assert dialogs == []
    assert console_errors == []


def _nav_links(page: Page) -> dict[str, str]:
    """URL path (no leading /) to page title of every link in the top navigation."""
    nav = page.get_by_test_id("stTopNav")
    expect(nav).to_be_visible(timeout=TIMEOUT_MS)
    links = nav.get_by_test_id("stTopNavLink")
    return {
        urlsplit(links.nth(i).get_attribute("href")).path.strip("/"): links.nth(i).inner_text()
        for i in range(links.count())
    }


@pytest.fixture(scope="module")
def tour(shared_contexts, app_url, watch_errors):
    """One tab on the app for visiting the pages through the top navigation (no reload per page)."""
    page = shared_contexts().new_page()
    errors = watch_errors(page)
    _open(page, app_url)
    yield page, errors
    page.close()


def _visit(page: Page, path: str, title: str, screenshot: Path) -> None:
    """Open a page from the top navigation: it draws its title, its main content and every chart,
    shows no traceback, and is photographed whole."""
    page.set_viewport_size({"width": 1600, "height": 1000})
    heading = page.locator("[data-testid=stMain] h1").first
    if urlsplit(page.url).path.strip("/") != path:
        previous = heading.inner_text()
        page.get_by_test_id("stTopNav").get_by_role("link", name=title, exact=True).click()
        page.wait_for_function(
            "path => location.pathname.replace(/^\\/|\\/$/g, '') === path", arg=path, polling=10
        )
        expect(heading).not_to_have_text(previous, timeout=TIMEOUT_MS)
    _wait_for_run(page)
    assert page.get_by_test_id("stException").count() == 0
    assert page.locator("[data-testid=stMain] [data-testid=stMarkdown]").count() > 0
    if page.get_by_test_id("stPlotlyChart").count():
        page.wait_for_function(CHARTS_DRAWN_JS, polling=10, timeout=TIMEOUT_MS)
    _photograph(page, screenshot)


def _photograph(page: Page, path: Path) -> None:
    """Screenshot the whole page: the window is made as tall as the main column's content (the
    main column scrolls by itself, so a full-page screenshot alone would stop at the window)."""
    height = page.evaluate(
        "() => Math.max(...[...document.querySelectorAll('[data-testid=stMain], "
        "[data-testid=stMainBlockContainer]')].map(e => e.scrollHeight))"
    )
    page.set_viewport_size({"width": 1600, "height": max(1000, min(int(height) + 120, 8000))})
    if page.get_by_test_id("stPlotlyChart").count():
        page.wait_for_function(CHARTS_DRAWN_JS, polling=10, timeout=TIMEOUT_MS)
    page.screenshot(path=path, full_page=True)


@pytest.mark.parametrize(("path", "name"), APP_PAGES, ids=[name for _, name in APP_PAGES])
def test_every_page_renders(tour, artifacts_dir, path, name):
    page, errors = tour
    errors.clear()
    links = _nav_links(page)
    assert path in links, f"{name} is in app.py but not in the navigation: {links}"
    _visit(page, path, links[path], artifacts_dir / f"{name}.png")
    assert errors == []


def test_navigation_lists_only_tested_pages(tour, artifacts_dir):
    """Pages the navigation lists beyond app.py's st.Page calls are checked here, then reported."""
    page, errors = tour
    errors.clear()
    links = _nav_links(page)
    known = {path for path, _ in APP_PAGES}
    missed = [path for path in links if path not in known]
    for path in missed:
        _visit(page, path, links[path], artifacts_dir / f"{path}.png")
    assert len(links) >= 2
    assert errors == []
    assert missed == [], f"pages drawn but not parametrised (their checks passed): {missed}"


def test_time_page_in_dark_theme(browser, app_url, artifacts_dir, watch_errors):
    context = browser.new_context(viewport={"width": 1600, "height": 1000}, color_scheme="dark")
    try:
        page = context.new_page()
        errors = watch_errors(page)
        _open(page, app_url)
        background = page.evaluate(
            "() => getComputedStyle(document.querySelector('[data-testid=stApp]')).backgroundColor"
        )
        channels = [float(v) for v in background[background.index("(") + 1 : -1].split(",")[:3]]
        assert sum(channels) / 3 < 80, f"the app is not dark: {background}"
        # The chart follows the theme: its axis titles are drawn in a light colour.
        fill = page.evaluate(
            "() => getComputedStyle(document.querySelector("
            "'[data-testid=stPlotlyChart] .g-ytitle text')).fill"
        )
        channels = [float(v) for v in fill[fill.index("(") + 1 : -1].split(",")[:3]]
        assert sum(channels) / 3 > 150, f"axis titles are too dark on a dark page: {fill}"
        _photograph(page, artifacts_dir / "time_response_dark.png")
        assert errors == []
    finally:
        context.close()


def test_undamped_resonance_grows_linearly_in_the_browser(page, app_url, console_errors):
    """The resonance link: x(t) = P0 / (2 m ωn) (sin(ωn t)/ωn - t cos(ωn t)) by hand."""
    _open(page, f"{app_url}/?damping_mode=c&m=1&k=1&c=0&x0=0&v0=0&P0=0.1&omega=1&duration=60")
    badge = page.get_by_test_id("stMain").get_by_text("undamped resonance: no steady state")
    expect(badge).to_be_visible()
    displacement = _charts(page)[0][0]
    for t, x in zip(displacement["x"][::50], displacement["y"][::50], strict=True):
        assert x == pytest.approx(0.05 * (math.sin(t) - t * math.cos(t)), abs=1e-9)
    assert console_errors == []
