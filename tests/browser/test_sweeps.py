"""The chart sliders sweep ζ or β in the browser: a drag redraws the curve at once, no server rerun.

A drag is the mouse pressed on a chart's slider and moved across its rail in small steps; the swept
curve's SVG path is read on every animation frame meanwhile. Frame to frame is the time between
two successive different curves; the drag never sends a message to the server and leaves the URL
(the sidebar's values) as it was.
"""

from __future__ import annotations

import itertools
import os
import statistics

import pytest
from playwright.sync_api import expect

#: Start recording, on every animation frame, the swept curve of the chart with a slider.
START_JS = """() => {
    const plot = [...document.querySelectorAll('[data-testid=stPlotlyChart] .js-plotly-plot')]
        .find(p => p._fullLayout && p._fullLayout.sliders && p._fullLayout.sliders.length);
    const k = plot._fullData.findIndex(t => t.name.startsWith("chart slider"));
    window.__sweep = [];
    window.__sweeping = true;
    function tick(now) {
        const layer = [...plot.querySelectorAll('g.scatterlayer g.trace')]
            .find(g => g.__data__ && g.__data__[0] && g.__data__[0].trace.index === k);
        // At the sidebar's own value the swept curve is empty (the system's curve stands alone).
        const line = layer && layer.querySelector('path.js-line');
        window.__sweep.push([now, line ? line.getAttribute('d') : '']);
        if (window.__sweeping) requestAnimationFrame(tick);
    }
    requestAnimationFrame(tick);
    const rail = plot.querySelector('.slider-rail-rect').getBoundingClientRect();
    return [rail.x, rail.y + rail.height / 2, rail.width, plot._fullLayout.sliders[0].steps.length];
}"""
STOP_JS = "() => { window.__sweeping = false; return window.__sweep; }"

#: Step through every frame as the slider does; for each, the time from the call to the
#: animation frame in which the new curve is drawn (ms) and how many animation frames that took.
STEP_TIMES_JS = """async () => {
    const plot = [...document.querySelectorAll('[data-testid=stPlotlyChart] .js-plotly-plot')]
        .find(p => p._fullLayout && p._fullLayout.sliders && p._fullLayout.sliders.length);
    const k = plot._fullData.findIndex(t => t.name.startsWith("chart slider"));
    const path = () => {
        const layer = [...plot.querySelectorAll('g.scatterlayer g.trace')]
            .find(g => g.__data__ && g.__data__[0] && g.__data__[0].trace.index === k);
        const line = layer && layer.querySelector('path.js-line');
        return line ? line.getAttribute('d') : '';
    };
    const names = plot._fullLayout.sliders[0].steps.map(step => step.args[0][0]);
    const options = {frame: {duration: 0, redraw: false}, transition: {duration: 0},
                     mode: 'immediate'};
    await Plotly.animate(plot, [names[0]], options);
    await new Promise(r => requestAnimationFrame(r));
    const times = [], frames = [];
    for (const name of names.slice(1)) {  // each differs from the one before
        const before = path();
        const start = performance.now();
        Plotly.animate(plot, [name], options);
        let waited = 0;
        for (; waited < 120 && path() === before; waited++) {
            await new Promise(r => requestAnimationFrame(r));
        }
        times.push(performance.now() - start);
        frames.push(waited);
    }
    return {times, frames};
}"""

PAGES = [  # page, swept symbol, the slider's last value
    ("damping_regimes?preset=fig-5.2", "ζ", "5"),
    ("frequency_response", "ζ", "2"),
    ("forced_vibration?preset=beats", "β", "2.5"),
]


def report(name: str, figures: dict) -> None:
    shown = ", ".join(f"{key} {value:.3g}" for key, value in figures.items())
    print(f"\n{name}: {shown} (load {os.getloadavg()[0]:.2f})")


@pytest.mark.parametrize(("path", "symbol", "last"), PAGES, ids=[p[0].split("?")[0] for p in PAGES])
def test_a_drag_sweeps_the_curve_in_the_browser(page, app_url, path, symbol, last):
    frames_sent = []
    page.on("websocket", lambda ws: ws.on("framesent", frames_sent.append))
    page.goto(f"{app_url}/{path}")
    expect(page.get_by_test_id("stApp")).to_have_attribute(
        "data-test-script-state", "notRunning", timeout=30_000
    )
    slider = page.locator(".js-plotly-plot .slider-rail-rect").first
    slider.scroll_into_view_if_needed()
    page.wait_for_timeout(500)
    url = page.url
    read_out = page.locator(".js-plotly-plot .slider-group text.slider-label").first  # read-out
    assert f"; sidebar {symbol} = " in read_out.text_content()
    x, y, width, steps = page.evaluate(START_JS)
    sent_before = len(frames_sent)
    page.mouse.move(x + 1, y)
    page.mouse.down()
    page.mouse.move(x + width - 1, y, steps=2 * steps)  # about two mouse moves per step
    page.mouse.up()
    page.wait_for_timeout(300)
    samples = page.evaluate(STOP_JS)
    changes = [b[0] for a, b in itertools.pairwise(samples) if b[1] != a[1]]
    intervals = [b - a for a, b in itertools.pairwise(changes)]
    curves = len({sample[1] for sample in samples})
    assert curves >= steps // 2  # most steps were drawn on the way
    assert len(frames_sent) == sent_before  # no message to the server
    assert page.url == url  # the sidebar's values, in the URL, unchanged
    assert read_out.text_content().startswith(f"slider {symbol} = {last};")  # at the far end
    stepped = page.evaluate(STEP_TIMES_JS)
    step_times = stepped["times"]
    report(
        f"sweep on {path}",
        {
            "curves drawn in the drag": curves,
            "of steps": steps,
            "drag: median ms between curves": statistics.median(intervals),
            "step to drawn: median ms": statistics.median(step_times),
            "longest ms": max(step_times),
            "step to drawn: median animation frames": statistics.median(stepped["frames"]),
        },
    )
    # Each step is drawn within two animation frames of the call (33 ms at 60 frames a second;
    # a rerun through the server takes about 200 ms on an idle machine). Counted in the page's
    # own frames, which a loaded machine spaces out (a median of 118 ms a step while the suite
    # shared 2 cores with other work).
    assert statistics.median(stepped["frames"]) <= 2, stepped
    assert len(frames_sent) == sent_before
