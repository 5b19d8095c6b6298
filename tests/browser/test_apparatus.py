"""The animation as an apparatus, in Chromium: the mass dragged by a mouse and by a finger, a
stopwatch timing the default system, the reference line, two systems played together.

Positions are read from what is drawn (bounding boxes of the mass, the ruler's ticks, the
reference line), never from the script's own numbers; the period is checked against the exact
damped period 2π/ωd of Fig. 4.1.1 (m = 2 kg, k = 8 N/m, c = 1 N·s/m), worked by hand.
"""

from __future__ import annotations

import itertools
import math
import os
import re

import pytest
from playwright.sync_api import expect

from sdofweb.app.charts.animation import NARROW_HEIGHT

PLOT = "[data-testid=stPlotlyChart] .js-plotly-plot"
MASS = f"{PLOT} g.barlayer g.trace path"

#: Centres in CSS px of the first chart's ruler ticks, with the displacement each stands for (m).
TICKS_JS = """() => {
    const gd = document.querySelector('PLOT');
    const k = gd._fullData.findIndex(t => t.name === 'ruler');
    const layer = [...gd.querySelectorAll('g.scatterlayer g.trace')]
        .find(g => g.__data__ && g.__data__[0] && g.__data__[0].trace.index === k);
    return [...layer.querySelectorAll('path.point')].map((p, i) => {
        const box = p.getBoundingClientRect();
        return [box.x + box.width / 2, box.y + box.height / 2, gd._fullData[k].customdata[i]];
    });
}""".replace("PLOT", PLOT)

#: The clock texts of every animation chart on the page.
CLOCKS_JS = f"""() => [...document.querySelectorAll('{PLOT}')].map(gd =>
    [...gd.querySelectorAll('g.textpoint text')].map(t => t.textContent)
        .find(t => t.startsWith('t = ')))"""

#: Watches the mass's face (its left edge) on every animation frame and presses the stopwatch's
#: button (Start, then Stop) at the frames where the face crosses the reference line's centre
#: moving right: first at the next crossing, then ``periods`` crossings later. Pressing it from
#: the frame that shows the crossing, as a quick student would, leaves out the test driver's own
#: delay; the reading then errs by at most the time between two drawn frames at each end.
TIME_CROSSINGS_JS = f"""(periods) => new Promise(resolve => {{
    const line = document.querySelector('.sdof-line').getBoundingClientRect();
    const at = line.left + line.width / 2;
    const button = document.querySelector('.sdof-start');
    let before = null, crossings = 0;
    function tick() {{
        const face = document.querySelector('{MASS}').getBoundingClientRect().left;
        if (before !== null && before < at && face >= at) {{
            if (crossings === 0 || crossings === periods) button.click();
            if (crossings === periods) return resolve(crossings);
            crossings++;
        }}
        before = face;
        requestAnimationFrame(tick);
    }}
    requestAnimationFrame(tick);
}})"""

#: The exact damped period of the default system: ωd = √(k/m) √(1 − ζ²), ζ = c / (2√(km)) = 1/8.
DAMPED_PERIOD = 2.0 * math.pi / (2.0 * math.sqrt(1.0 - 1.0 / 64.0))


def open_animation(page, url: str) -> None:
    page.goto(url)
    expect(page.get_by_test_id("stApp")).to_have_attribute(
        "data-test-script-state", "notRunning", timeout=60_000
    )
    page.wait_for_selector(".sdof-lane", state="attached", timeout=60_000)
    page.wait_for_function(f"document.querySelector('{MASS}')", polling=10, timeout=60_000)
    page.locator(PLOT).first.scroll_into_view_if_needed()


def metres_per_px(page) -> tuple[float, float]:
    """The ruler's scale: (px of x = 0, metres per px), from its end ticks' bounding boxes."""
    ticks = page.evaluate(TICKS_JS)
    (x_low, _, low), (x_high, _, high) = ticks[0], ticks[-1]
    per_px = (high - low) / (x_high - x_low)
    return x_low - low / per_px, per_px


def url_value(page, name: str) -> str:
    return page.evaluate(f"new URLSearchParams(location.search).get('{name}')")


def clock(page) -> float:
    return float(page.evaluate(CLOCKS_JS)[0].removeprefix("t = ").removesuffix(" s"))


def assert_started_at(page, x0_text: str, zero_px: float, per_px: float) -> None:
    """The sidebar's x₀ is on its 0.001 m step, and the mass then moves off without Play."""
    assert re.fullmatch(r"-?\d+(\.\d{1,3})?", x0_text), x0_text  # on the slider's step
    assert url_value(page, "v0") == "0"  # held still, then let go
    page.wait_for_function(
        f"""() => {{
            const t = ({CLOCKS_JS})()[0];
            return t && parseFloat(t.slice(4)) >= 0.5;
        }}""",
        polling=10,
        timeout=60_000,
    )
    assert clock(page) >= 0.5  # the motion started by itself


def test_dragging_the_mass_with_a_mouse_sets_x0_and_lets_it_go(page, app_url):
    open_animation(page, f"{app_url}/animation")
    zero_px, per_px = metres_per_px(page)
    mass = page.locator(MASS).first.bounding_box()
    # At t = 0 the face is at x0 = 0.3 m on the ruler.
    assert (mass["x"] - zero_px) * per_px == pytest.approx(0.3, abs=0.01)
    grab_x, grab_y = mass["x"] + mass["width"] / 2, mass["y"] + mass["height"] / 2
    page.mouse.move(grab_x, grab_y)
    page.mouse.down()
    dx = -round(0.42 / per_px)  # 0.42 m to the left: to x ≈ −0.12 m
    page.mouse.move(grab_x + dx, grab_y, steps=12)
    held = page.locator(MASS).first.bounding_box()
    expected = 0.3 + dx * per_px
    assert (held["x"] - zero_px) * per_px == pytest.approx(expected, abs=0.01)  # it follows
    page.mouse.up()
    page.wait_for_function(
        "new URLSearchParams(location.search).get('x0') !== '0.3'", polling=10, timeout=60_000
    )
    x0_text = url_value(page, "x0")
    assert float(x0_text) == pytest.approx(expected, abs=0.008)  # within a px of the drag
    assert_started_at(page, x0_text, zero_px, per_px)


def test_dragging_the_mass_with_a_finger_on_a_phone(phone_page, app_url, artifacts_dir):
    page = phone_page
    open_animation(page, f"{app_url}/animation")
    zero_px, per_px = metres_per_px(page)
    mass = page.locator(MASS).first.bounding_box()
    start = (mass["x"] + mass["width"] / 2, mass["y"] + mass["height"] / 2)
    dx = -round(0.5 / per_px)
    cdp = page.context.new_cdp_session(page)

    def touch(kind: str, x: float, y: float) -> None:
        points = [] if kind == "touchEnd" else [{"x": x, "y": y, "id": 1}]
        cdp.send("Input.dispatchTouchEvent", {"type": kind, "touchPoints": points})

    touch("touchStart", *start)
    for i in range(1, 13):
        touch("touchMove", start[0] + dx * i / 12, start[1])
        page.wait_for_timeout(16)
    page.screenshot(path=artifacts_dir / "phone-animation-held.png")
    touch("touchEnd", start[0] + dx, start[1])
    page.wait_for_function(
        "new URLSearchParams(location.search).get('x0') !== '0.3'", polling=10, timeout=60_000
    )
    x0_text = url_value(page, "x0")
    assert float(x0_text) == pytest.approx(0.3 + dx * per_px, abs=2.5 * per_px)
    assert_started_at(page, x0_text, zero_px, per_px)


def test_a_ruler_click_lands_on_the_step_and_plays(page, app_url):
    """Each wait is on a state: the URL on the step, the chart drawn from it, then its own
    clock running (no sleeps; generous limits for a machine under load)."""
    open_animation(page, f"{app_url}/animation")
    x, y, value = page.evaluate(TICKS_JS)[14]
    assert value == pytest.approx(0.2, abs=1e-12) and value != 0.2  # 0.20000000000000007
    page.mouse.click(x, y)
    page.wait_for_function(
        "new URLSearchParams(location.search).get('x0') === '0.2'", polling=20, timeout=90_000
    )
    page.wait_for_function(  # the chart redrawn from the new start
        f"Math.abs(document.querySelector('{PLOT}')?.layout?.meta?.apparatus?.x0 - 0.2) < 1e-9",
        polling=20,
        timeout=90_000,
    )
    page.wait_for_function(  # and moving off on its own clock
        f"document.querySelector('{PLOT}').sdofClock?.to >= 0.5", polling=20, timeout=90_000
    )
    assert clock(page) > 0.0  # the clock drawn on the chart runs too


#: Records the index of the ruler point Plotly picks on each hover of the first chart.
PICKED_JS = f"""() => {{
    const gd = document.querySelector('{PLOT}');
    window.sdofPicked = [];
    gd.on('plotly_hover', e => e.points.filter(p => p.data.name === 'ruler')
        .forEach(p => window.sdofPicked.push(p.pointIndex)));
}}"""


def assert_each_tick_picks_itself(page, url: str) -> None:
    """The pointer on each tick's centre: Plotly picks that tick (its hover names its x), the
    reference line crossing the ruler at x = 0 letting the pointer through."""
    open_animation(page, url)
    ticks = page.evaluate(TICKS_JS)
    print(
        f"\nruler ticks {math.dist(ticks[0][:2], ticks[1][:2]):.2f} px apart "
        f"(load {os.getloadavg()[0]:.2f})"
    )
    page.evaluate(PICKED_JS)
    picked = []
    for x, y, _ in ticks:
        page.mouse.move(x, y)
        page.wait_for_function("window.sdofPicked.length > 0", polling=10, timeout=30_000)
        picked.append(page.evaluate("window.sdofPicked.at(-1)"))
        page.mouse.move(x, y - 150)  # off the ruler: the next tick is a new hover
        page.evaluate("window.sdofPicked = []")
    assert picked == list(range(len(ticks)))


def test_the_pointer_on_a_tick_picks_that_tick(page, app_url):
    """Ticks closer than a marker's radius (5.25 px apart at 1600 px) once tied in Plotly's
    pick, and the later tick won: the centre of tick 14 (0.2 m) read and set 0.25."""
    assert_each_tick_picks_itself(page, f"{app_url}/animation")


def test_the_stopwatch_measures_the_damped_period(page, app_url):
    # In slow motion, as a class would time it: the stopwatch runs on the animation's clock, so
    # it reads the system's seconds at any playback speed.
    open_animation(page, f"{app_url}/animation")
    page.get_by_text("▶ 0.25×").click()
    # One period: the face crosses x = 0 moving right once per period. Each end errs by at most
    # a drawn frame's time, 42 ms at CI's 24 frames a second: 10 ms of the system's time at ¼×,
    # 0.7 % of the period at the two ends together.
    page.evaluate(TIME_CROSSINGS_JS, 1)
    expect(page.get_by_role("button", name="Start")).to_be_visible()  # stopped
    measured = float(page.locator(".sdof-tools").get_attribute("data-seconds"))
    print(f"\nstopwatch: one period {measured:.4f} s (load {os.getloadavg()[0]:.2f})")
    assert measured == pytest.approx(DAMPED_PERIOD, rel=0.02, abs=0)  # 3.166 s


def test_the_reference_line_reads_on_the_ruler(page, app_url):
    open_animation(page, f"{app_url}/animation")
    zero_px, per_px = metres_per_px(page)
    line = page.locator(".sdof-line").first.bounding_box()
    centre = line["x"] + line["width"] / 2
    assert (centre - zero_px) * per_px == pytest.approx(0.0, abs=0.01)  # starts at x = 0
    # The line lets the pointer through to the ruler's ticks and the mass it crosses ...
    on_line = page.evaluate(
        """(ticks) => ticks.filter(([x, y]) =>
            document.elementFromPoint(x, y).closest('.sdof-line')).map(([, , m]) => m)""",
        page.evaluate(TICKS_JS),
    )
    assert on_line == []
    # ... and is dragged by its label, its handle.
    handle = page.locator(".sdof-line span").first.bounding_box()
    assert handle["height"] >= 24 and handle["width"] >= 44  # a finger's target
    grip_y = handle["y"] + handle["height"] / 2
    page.mouse.move(centre, grip_y)
    page.mouse.down()
    page.mouse.move(centre + round(-0.25 / per_px), grip_y, steps=8)
    page.mouse.up()
    moved = page.locator(".sdof-line").first.bounding_box()
    at = (moved["x"] + moved["width"] / 2 - zero_px) * per_px
    assert at == pytest.approx(-0.25, abs=0.01)
    label = float(page.locator(".sdof-line span").first.text_content().removesuffix(" m"))
    assert label == pytest.approx(at, abs=0.01)


def test_two_systems_play_together_each_with_its_energy_bars(page, app_url):
    open_animation(page, f"{app_url}/animation")
    page.get_by_text("Compare · mystery system").click()
    page.get_by_text("A second system beside it").click()
    page.wait_for_function(f"document.querySelectorAll('{PLOT}').length === 2", timeout=60_000)
    expect(page.get_by_test_id("stApp")).to_have_attribute(
        "data-test-script-state", "notRunning", timeout=60_000
    )
    page.keyboard.press("Escape")
    page.wait_for_timeout(500)
    charts = page.locator(PLOT)
    boxes = [charts.nth(i).bounding_box() for i in range(2)]
    assert boxes[0]["x"] + boxes[0]["width"] <= boxes[1]["x"] + 1  # side by side
    bars = page.evaluate(
        f"""() => [...document.querySelectorAll('{PLOT}')].map(gd =>
            gd._fullData.filter(t => t.name === 'energy').map(t => t.x.length))"""
    )
    assert bars == [[4], [4]]
    page.get_by_text("▶ play (1×)").first.click()
    page.wait_for_timeout(1500)
    clocks = [float(t.removeprefix("t = ").removesuffix(" s")) for t in page.evaluate(CLOCKS_JS)]
    assert clocks[0] > 0.0 and clocks[1] == pytest.approx(clocks[0], abs=0.15), clocks


def test_on_a_phone_the_chart_reads_clearly(phone_page, app_url, artifacts_dir):
    page = phone_page
    open_animation(page, f"{app_url}/animation")
    page.wait_for_function(
        f"document.querySelector('{PLOT}').layout.height === 460", timeout=60_000
    )
    page.wait_for_timeout(500)
    page.screenshot(path=artifacts_dir / "phone-animation-apparatus.png", full_page=True)
    found = page.evaluate(
        f"""() => {{
            const gd = document.querySelector('{PLOT}');
            const box = e => {{ const b = e.getBoundingClientRect();
                return {{l: b.left, t: b.top, r: b.right, b: b.bottom}}; }};
            const texts = s => [...gd.querySelectorAll(s)]
                .map(e => ({{...box(e), text: e.textContent}}));
            return {{
                curve: box(gd.querySelector('.x2y2 .nsewdrag, .xy2 .nsewdrag') ||
                           gd.querySelector('g.x2y2 rect, g.xy2 rect')),
                yticks: texts('g.y2tick text'),
                bars: texts('g.x3tick text'),
                energy: texts('g.y3tick text'),
                notes: texts('g.annotation-text-g text, g.annotation text'),
                ruler: texts('g.annotation text').filter(t => t.text === '0.5'),
                chart: box(gd),
            }};
        }}"""
    )
    # x(t)'s tick labels sit left of its plot, not on the curve.
    assert found["yticks"] and all(t["r"] <= found["curve"]["l"] + 1 for t in found["yticks"])
    # Every energy bar is labelled.
    assert [t["text"] for t in found["bars"]] == ["½mv²", "½kx²", "∫cv²dt", "∫Pv dt"]
    # E₀ clear of the energy axis's tick labels.
    (e0,) = [t for t in found["notes"] if t["text"] == "E₀"]
    for tick in found["energy"]:
        assert (
            e0["r"] <= tick["l"]
            or e0["l"] >= tick["r"]
            or e0["b"] <= tick["t"]
            or e0["t"] >= tick["b"]
        )
    # The mechanism, then x(t) close below it: no blank strip of a quarter of the screen.
    ruler_bottom = max(t["b"] for t in found["ruler"])
    assert found["curve"]["t"] - ruler_bottom <= 90, (ruler_bottom, found["curve"])
    assert found["chart"]["r"] <= 390
    # The mechanism spans the chart's width (246 of 358 px with the desktop's margins), and
    # its ruler's ticks lie far enough apart to tell (3.0 px with the desktop's 20 ticks).
    mechanism = page.evaluate(f"() => document.querySelector('{PLOT}')._fullLayout.xaxis._length")
    assert mechanism >= 0.85 * (found["chart"]["r"] - found["chart"]["l"]), (mechanism, found)
    ticks = page.evaluate(TICKS_JS)
    apart = min(b[0] - a[0] for a, b in itertools.pairwise(ticks))
    assert apart >= 6.0, apart


def test_a_phone_that_comes_back_to_the_animation_sees_it_narrow_at_once(phone_page, app_url):
    """Away to another page and back by the navigation: the first drawing is the narrow one
    (it was drawn wide, and stayed wide, when the page forgot what the script had measured)."""
    page = phone_page
    open_animation(page, f"{app_url}/animation")
    narrow = f"document.querySelector('{PLOT}')?._fullLayout?.height === {NARROW_HEIGHT}"
    page.wait_for_function(narrow, polling=50, timeout=60_000)
    for path in ("damping_regimes", "animation"):
        expand = page.get_by_test_id("stExpandSidebarButton")
        if expand.count():  # the sidebar is closed
            expand.click()
        page.locator(f"[data-testid=stSidebarNav] a[href$='/{path}']").click()
        page.wait_for_url(f"**/{path}*", timeout=60_000)
        expect(page.get_by_test_id("stApp")).to_have_attribute(
            "data-test-script-state", "notRunning", timeout=60_000
        )
    page.wait_for_function(
        f"document.querySelector('{PLOT}')?._fullLayout?.height", polling=10, timeout=60_000
    )
    first = page.evaluate(f"document.querySelector('{PLOT}')._fullLayout.height")
    assert first == NARROW_HEIGHT
