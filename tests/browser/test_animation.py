"""The animation plays in the browser, without a rerun of the script, and pauses."""

from __future__ import annotations

from playwright.sync_api import expect

#: The "now" cursor on the x(t) plot of the animation (trace 7): its time in s.
CURSOR_T_JS = """() => {
    const plot = [...document.querySelectorAll('[data-testid=stPlotlyChart] .js-plotly-plot')]
        .find(p => p._fullData && p._fullData.length >= 8 && p._fullData[7].name === 'now');
    return plot ? plot._fullData[7].x[0] : null;
}"""


def test_animation_plays_for_a_second_and_pauses(page, app_url, console_errors):
    frames_sent = []
    page.on("websocket", lambda ws: ws.on("framesent", frames_sent.append))
    page.goto(f"{app_url}/animation")
    expect(page.get_by_test_id("stApp")).to_have_attribute(
        "data-test-script-state", "notRunning", timeout=30_000
    )
    page.wait_for_function(f"({CURSOR_T_JS})() !== null", polling=10, timeout=30_000)
    assert page.evaluate(CURSOR_T_JS) == 0.0
    sent_before = len(frames_sent)
    page.get_by_text("▶ 1× real time").click()
    page.wait_for_timeout(1000)  # let it play for a second of wall time
    played = page.evaluate(CURSOR_T_JS)
    assert 0.3 < played < 3.0, played  # about one second of motion at real time
    page.get_by_text("❚❚ pause").click()
    page.wait_for_timeout(300)
    paused = page.evaluate(CURSOR_T_JS)
    page.wait_for_timeout(500)
    assert page.evaluate(CURSOR_T_JS) == paused  # it holds still
    assert len(frames_sent) == sent_before  # played in the browser: no message to the server
    # Pausing interrupts Plotly.animate, whose promise then rejects with no reason: the page logs
    # exactly one "undefined". Anything else is an error of ours.
    assert [e for e in console_errors if e != "pageerror: undefined"] == []
