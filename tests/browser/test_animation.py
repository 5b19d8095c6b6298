"""The animation in Chromium: smooth, in true time, paused, scrubbed and started by a click.

Frame rates are measured the way a viewer sees them: the drawn mass (its bar's SVG path) is read on
every ``requestAnimationFrame`` for two seconds and the distinct positions are counted. This
machine has 2 cores shared with other work, and under load Chromium itself gets fewer animation
frames (62 a second idle, 24 while the suite ran in CI); so each test counts the frames the page
got in the same two seconds and asks for 30 distinct positions a second, or 80 % of those frames
when they are fewer than 37.5 a second (the load is then the limit, not the animation).
"""

from __future__ import annotations

import itertools
import os

import pytest
from playwright.sync_api import expect

#: The animation's chart on the page.
PLOT = "[data-testid=stPlotlyChart] .js-plotly-plot"

#: Samples, on every animation frame for ``ms`` milliseconds, of the time, the drawn mass (the
#: first bar's path) and the clock's text.
SAMPLE_JS = """async (ms) => {
    const gd = document.querySelector('PLOT');
    const samples = [];
    const start = performance.now();
    await new Promise(resolve => {
        function tick(now) {
            const mass = gd.querySelector('g.barlayer g.trace path');
            const clock = [...gd.querySelectorAll('g.textpoint text')]
                .map(t => t.textContent).find(t => t.startsWith('t = '));
            // The apparatus's own clock: the simulated time the drawing shows (s).
            const c = gd.sdofClock, wall = performance.now();
            const shown = !c ? null : c.duration <= 0 ? c.to
                : c.from + (c.to - c.from) * Math.min(1, Math.max(0, (wall - c.wall) / c.duration));
            samples.push([now, mass ? mass.getAttribute('d') : null, clock || null, shown]);
            if (now - start < ms) requestAnimationFrame(tick); else resolve();
        }
        requestAnimationFrame(tick);
    });
    return samples;
}""".replace("PLOT", PLOT)

#: Centre in CSS px of the ruler's tick ``index``, and the displacement it stands for (m).
TICK_JS = """(index) => {
    const gd = document.querySelector('PLOT');
    const k = gd._fullData.findIndex(t => t.name === 'ruler');
    const layer = [...gd.querySelectorAll('g.scatterlayer g.trace')]
        .find(g => g.__data__ && g.__data__[0] && g.__data__[0].trace.index === k);
    const box = layer.querySelectorAll('path.point')[index].getBoundingClientRect();
    return [box.x + box.width / 2, box.y + box.height / 2, gd._fullData[k].customdata[index]];
}""".replace("PLOT", PLOT)

REQUIRED_RATE = 30.0  # distinct drawn positions per second


def _clock_seconds(text: str) -> float:
    return float(text.removeprefix("t = ").removesuffix(" s"))


def rates(samples: list) -> dict:
    """Distinct positions per second, the longest gap between them, and the clock's speed."""
    span_s = (samples[-1][0] - samples[0][0]) / 1000.0
    changes = [b[0] for a, b in itertools.pairwise(samples) if b[1] != a[1]]
    gaps = [b - a for a, b in itertools.pairwise(changes)]
    clock = _clock_seconds(samples[-1][2]) - _clock_seconds(samples[0][2])
    shown = [sample[3] for sample in samples if sample[3] is not None]
    return {
        "distinct_per_s": len(changes) / span_s,
        "longest_gap_ms": max(gaps, default=float("inf")),
        "clock_speed": clock / span_s,
        "frames_per_s": len(samples) / span_s,
        # simulated seconds per second on the apparatus's own clock (not the 0.1 s clock text)
        "own_clock_speed": (shown[-1] - shown[0]) / span_s if len(shown) > 1 else float("nan"),
        # the share of the frames the browser drew that showed the mass somewhere new
        "new_per_frame": len(changes) / max(len(samples) - 1, 1),
    }


def report(name: str, figures: dict) -> None:
    """Print a measured figure with the machine's load beside it (shown with ``pytest -s``)."""
    load = os.getloadavg()[0]
    shown = ", ".join(f"{key} {value:.3g}" for key, value in figures.items())
    print(f"\n{name}: {shown} (load {load:.2f})")


def required(frame_rate: float) -> float:
    """Distinct positions a second asked of an animation that got ``frame_rate`` frames a second."""
    return min(REQUIRED_RATE, 0.8 * frame_rate)


def open_animation(page, url: str) -> None:
    page.goto(url)
    expect(page.get_by_test_id("stApp")).to_have_attribute(
        "data-test-script-state", "notRunning", timeout=90_000
    )
    page.wait_for_function(
        f"document.querySelector('{PLOT}') && "
        f"document.querySelector('{PLOT}').querySelector('g.barlayer path')",
        polling=10,
        timeout=90_000,
    )


def test_animation_plays_smoothly_in_true_time_without_the_server(page, app_url, console_errors):
    frames_sent = []
    page.on("websocket", lambda ws: ws.on("framesent", frames_sent.append))
    open_animation(page, f"{app_url}/animation")
    sent_before = len(frames_sent)
    page.get_by_text("▶ play (1×)").click()
    page.wait_for_timeout(300)
    measured = rates(page.evaluate(SAMPLE_JS, 2000))
    report("animation, Fig. 4.1.1 at 1×", measured)
    assert measured["distinct_per_s"] >= required(measured["frames_per_s"]), measured
    # True time: the clock gains a second per second. It can only fall behind (a late frame),
    # by at most about one animation frame per 0.1 s keyframe under load.
    assert 0.75 <= measured["clock_speed"] <= 1.06, measured
    page.get_by_text("❚❚ pause").click()
    page.wait_for_timeout(300)
    held = page.evaluate(SAMPLE_JS, 500)
    assert len({sample[1] for sample in held}) == 1  # it holds still
    assert len(frames_sent) == sent_before  # played in the browser: no message to the server
    # Pausing interrupts Plotly.animate, whose promise then rejects with no reason: the page logs
    # exactly one "undefined". Anything else is an error of ours.
    assert [e for e in console_errors if e != "pageerror: undefined"] == []


def test_slow_motion_of_a_fast_system_is_smooth_too(page, app_url):
    """Measured against the page's own frames and the apparatus's own clock in the same window,
    so that a machine under load (fewer frames for everything) does not read as a jerky
    animation: nearly every frame drawn shows the mass somewhere new, and the simulated time
    runs at a quarter of the frames' time."""
    open_animation(page, f"{app_url}/animation?preset=fig-5.2")  # ωn = 12 rad/s: ¼× speed
    page.wait_for_selector(".sdof-lane", state="attached", timeout=90_000)  # the clock's script
    page.get_by_text("▶ play (0.25×)").click()
    page.wait_for_function(  # playing: the apparatus's clock has left 0
        f"document.querySelector('{PLOT}').sdofClock?.to > 0", polling=20, timeout=30_000
    )
    measured = rates(page.evaluate(SAMPLE_JS, 2000))
    report("animation, Fig. 5.2 at 0.25×", measured)
    assert measured["new_per_frame"] >= 0.8, measured
    assert 0.75 * 0.25 <= measured["own_clock_speed"] <= 1.06 * 0.25, measured


def test_the_slider_scrubs_in_the_browser(page, app_url):
    frames_sent = []
    page.on("websocket", lambda ws: ws.on("framesent", frames_sent.append))
    open_animation(page, f"{app_url}/animation?duration=30")  # a 30 s window, whatever follows
    page.locator(PLOT).scroll_into_view_if_needed()
    rail = page.locator(f"{PLOT} .slider-rail-rect").bounding_box()
    before = page.evaluate(SAMPLE_JS, 50)[-1]
    sent_before = len(frames_sent)
    y = rail["y"] + rail["height"] / 2
    page.mouse.move(rail["x"] + 2, y)
    page.mouse.down()
    page.mouse.move(rail["x"] + rail["width"] * 0.5, y, steps=10)
    page.mouse.up()
    page.wait_for_timeout(300)
    after = page.evaluate(SAMPLE_JS, 50)[-1]
    assert after[1] != before[1]  # the mass moved
    assert 13.0 <= _clock_seconds(after[2]) <= 17.0  # half way along the 0–30 s slider
    assert len(frames_sent) == sent_before


def test_clicking_the_ruler_sets_the_start(page, app_url):
    tick = 15  # x = +0.25 m on the ±0.5 m ruler
    open_animation(page, f"{app_url}/animation")
    page.locator(PLOT).scroll_into_view_if_needed()
    x, y, value = page.evaluate(TICK_JS, tick)
    assert value == pytest.approx(-0.5 + 0.05 * tick, abs=1e-12)
    page.mouse.click(x, y)
    page.wait_for_function(
        f"new URLSearchParams(location.search).get('x0') === '{value:g}'",
        polling=10,
        timeout=90_000,
    )
    expect(page.get_by_test_id("stApp")).to_have_attribute(
        "data-test-script-state", "notRunning", timeout=90_000
    )
    # The mass now starts at the clicked tick (and plays from it): the first keyframe's face is
    # where the tick is, on the same ruler.
    page.wait_for_function(
        f"document.querySelector('{PLOT}')._fullData.find(t => t.name === 'mass')",
        polling=10,
        timeout=90_000,
    )
    face, tick_along, same = page.evaluate(
        f"""(index) => {{
            const gd = document.querySelector('{PLOT}');
            const k = gd._fullData.findIndex(t => t.name === 'ruler');
            return [gd._transitionData._frames[0].data[1].base, gd._fullData[k].x[index],
                    gd._fullData[k].customdata[index]];
        }}""",
        tick,
    )
    assert same == value  # the ruler kept its scale
    assert face == pytest.approx(tick_along, abs=1e-3)
