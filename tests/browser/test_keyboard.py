"""The charts' own controls by keyboard alone, in Chromium: Tab reaches the in-chart ζ and β
sliders (Frequency, Regimes, Forced) and the animation's play, 0.25×, pause and ↺ buttons, its
time slider, the mass on the ruler and the reference line; each shows the focus ring, and real
key presses (Playwright's ``keyboard.press``) work it: the slider's step moves and its curve is
redrawn, the clock runs and stops, the mass moved by arrow keys and let go with Enter starts the
motion from the new x₀ on the slider's step.

What is checked is read from what Plotly draws and keeps (its slider's active step, the clock's
text, the swept trace's data, the URL), not from the stand-ins' own attributes alone.
"""

from __future__ import annotations

import pytest
from browser_pages import open_drawn
from playwright.sync_api import expect

#: Where the focus is: its class, role and accessible name, and the ring drawn round it.
FOCUS_JS = """() => { const e = document.activeElement; const s = getComputedStyle(e);
    return {cls: e.className || '', role: e.getAttribute('role'),
            name: e.getAttribute('aria-label') || e.textContent.trim(),
            ring: [s.outlineStyle, parseFloat(s.outlineWidth)]}; }"""

#: The focused control's chart: its first slider's active step and every trace's y values, as
#: JSON (NaN, where a curve has a gap, becomes null, so that two drawings compare by value).
CHART_JS = """() => { const gd = document.activeElement.closest('.js-plotly-plot');
    return {active: gd._fullLayout.sliders[0].active, steps: gd._fullLayout.sliders[0].steps.length,
            y: JSON.stringify(gd._fullData.map(t => Array.from(t.y || [])))}; }"""

#: The animation's clock text ("t = 1.2 s") in seconds (NaN while the chart is being redrawn).
CLOCK_JS = """() => {
    const gd = document.querySelector('[data-testid=stPlotlyChart] .js-plotly-plot');
    const t = [...(gd ? gd.querySelectorAll('g.textpoint text') : [])].map(t => t.textContent)
        .find(t => t.startsWith('t = '));
    return t ? parseFloat(t.slice(4)) : NaN; }"""

LOAD_MS = 180_000  # a page load on a shared machine (the animation took over 90 s at load 24)
TABS = 60  # at most this many Tab presses from the page's title to the control


def tab_to(page, wanted, key: str = "Tab") -> dict:
    """Press Tab (or ``key``, e.g. Shift+Tab) from where the focus is until ``wanted(focus)``
    holds; the focus found. The count is not fixed: Streamlit adds the chart's toolbar (its
    Fullscreen button) to the order while the pointer is over the chart."""
    for _ in range(TABS):
        page.keyboard.press(key)
        focus = page.evaluate(FOCUS_JS)
        if wanted(focus):
            return focus
    raise AssertionError(f"Tab never reached it; last focus {focus}")


def from_the_title(page) -> None:
    """Start the Tab order at the page's title (a click there, as a visitor would)."""
    page.locator("[data-testid=stMain] h1").first.click()


def assert_ring(focus: dict) -> None:
    assert focus["ring"][0] == "solid" and focus["ring"][1] >= 3.0, focus


@pytest.mark.parametrize(
    ("path", "symbol"),
    [("frequency_response", "ζ"), ("damping_regimes", "ζ"), ("forced_vibration", "β")],
)
def test_tab_reaches_the_chart_slider_and_the_arrow_keys_move_it(page, app_url, path, symbol):
    open_drawn(page, f"{app_url}/{path}", LOAD_MS)
    page.wait_for_selector(".sdof-slider-key", state="attached", timeout=60_000)
    from_the_title(page)
    focus = tab_to(page, lambda f: f["role"] == "slider" and "sdof-key" in f["cls"])
    assert focus["name"] == f"slider {symbol}"
    assert_ring(focus)
    before = page.evaluate(CHART_JS)
    page.keyboard.press("ArrowRight")
    page.wait_for_function(
        f"() => ({CHART_JS})().active === {before['active'] + 1}", polling=20, timeout=10_000
    )
    # The swept curve redrawn at the next step: Plotly applies the frame on an animation frame of
    # its own after it has moved the slider, so the new curve is awaited, not read at once.
    page.wait_for_function(
        f"(y) => ({CHART_JS})().y !== y", arg=before["y"], polling=20, timeout=10_000
    )
    page.keyboard.press("End")
    page.wait_for_function(
        f"() => ({CHART_JS})().active === {before['steps'] - 1}", polling=20, timeout=10_000
    )
    page.keyboard.press("Home")
    page.wait_for_function(f"() => ({CHART_JS})().active === 0", polling=20, timeout=10_000)
    assert page.evaluate(FOCUS_JS)["role"] == "slider"  # the focus stays on it


def test_the_animation_by_keyboard_alone(page, app_url):
    open_drawn(page, f"{app_url}/animation", LOAD_MS)
    page.wait_for_selector(".sdof-key", state="attached", timeout=60_000)
    from_the_title(page)
    reached = {}
    names = ("the mass on the ruler", "reference line", "▶ play", "▶ 0.25×", "❚❚ pause", "↺ 0 s")
    for name in names:
        focus = tab_to(page, lambda f, name=name: f["name"].startswith(name))
        assert_ring(focus)
        reached[name] = focus
    focus = tab_to(page, lambda f: f["name"] == "time slider")
    assert_ring(focus)

    # The time slider: two steps along, the clock shows the second keyframe's time.
    page.keyboard.press("ArrowRight")
    page.keyboard.press("ArrowRight")
    page.wait_for_function(f"() => ({CHART_JS})().active === 2", polling=20, timeout=10_000)
    page.wait_for_function(f"() => ({CLOCK_JS})() > 0", polling=20, timeout=10_000)
    # ↺ 0 s (Shift+Tab back to it), Enter: the clock at 0.
    tab_to(page, lambda f: f["name"] == "↺ 0 s", "Shift+Tab")
    page.keyboard.press("Enter")
    page.wait_for_function(f"() => ({CLOCK_JS})() === 0", polling=20, timeout=10_000)
    # ▶ play with Enter: the clock runs on its own.
    tab_to(page, lambda f: f["name"].startswith("▶ play"), "Shift+Tab")
    page.keyboard.press("Enter")
    page.wait_for_function(f"() => ({CLOCK_JS})() >= 0.5", polling=20, timeout=30_000)
    # ❚❚ pause with Space: the clock stops and stays.
    tab_to(page, lambda f: f["name"] == "❚❚ pause")
    page.keyboard.press(" ")
    page.wait_for_function(
        f"""() => new Promise(done => {{ const a = ({CLOCK_JS})();
            setTimeout(() => done(({CLOCK_JS})() === a), 400); }})""",
        polling=20,
        timeout=10_000,
    )

    # The reference line: three presses right, 0.03 m on the ruler's scale.
    tab_to(page, lambda f: f["name"].startswith("reference line"), "Shift+Tab")
    for _ in range(3):
        page.keyboard.press("ArrowRight")
    expect(page.locator(".sdof-line span").first).to_have_text("0.030 m")

    # The mass on the ruler: five presses left from x₀ = 0.3 m, Enter lets it go at 0.25 m.
    tab_to(page, lambda f: f["name"].startswith("the mass on the ruler"), "Shift+Tab")
    for _ in range(5):
        page.keyboard.press("ArrowLeft")
    expect(page.locator(".sdof-held").first).to_have_text("x₀ = 0.250 m")
    page.keyboard.press("Enter")
    page.wait_for_function(
        "new URLSearchParams(location.search).get('x0') === '0.25'", polling=20, timeout=60_000
    )
    assert page.evaluate("new URLSearchParams(location.search).get('v0')") == "0"
    page.wait_for_function(
        f"""() => {{
            const gd = document.querySelector('[data-testid=stPlotlyChart] .js-plotly-plot');
            const x0 = gd?.layout?.meta?.apparatus?.x0;  // the chart is redrawn meanwhile
            return Math.abs(x0 - 0.25) < 1e-9 && ({CLOCK_JS})() >= 0.5; }}""",
        polling=20,
        timeout=60_000,
    )  # drawn from the new x₀ and moving off without Play
