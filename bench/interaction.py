"""Key press to chart updated, in headless Chromium: the app's pages against a bare Streamlit app.

Usage::

    python bench/interaction.py [--presses 25] [--pages time_response,frequency_response]

The script starts two Streamlit servers on free loopback ports: app.py, and a bare app (one
st.slider, one Plotly line chart of 1,000 points) that it writes to a temporary folder. In one
Chromium tab per page it focuses a slider and presses ArrowRight, then ArrowLeft, and so on, and
records for each press, with the page's own clock:

* key press to chart updated: from the keydown event to the moment the charts' rendered data
  (``_fullData[i].y``) differs from what it was before the press (seen by a MutationObserver on the
  main column, with a 10 ms poll as a fallback). It includes the server's rerun, the transfer and
  Plotly's redraw. Where the slider changes no chart, the row says so and gives the key press to
  the run's ``script_finished`` message instead.
* server time of the rerun: from the websocket message that asks for the rerun (a BackMsg with
  ``rerun_script``) leaving the page to the last ``script_finished`` ForwardMsg arriving (a
  slider whose callback reruns keyed fragments gives an empty run, then the fragments' run).
  The page's WebSocket is wrapped by an init script that timestamps every frame; the frames are
  decoded with Streamlit's own protobuf classes. No change to the app is needed.
* bytes of each chart's JSON: the length of ``plotly_chart.spec`` in the ForwardMsgs the rerun
  received, and how many ForwardMsgs (one websocket frame each) a rerun sends.

The server time is seen from the page, so it also holds the page's own work on the messages that
arrive before ``script_finished`` (their handlers run on the page's main thread).

The pages are measured on the mass slider (a select_slider), the bare app on its only slider; the
bare app's presses alternate with the time page's, so that a change of load falls on both alike.
Every page of the app's navigation (read from the top navigation's links) gets one row; a page
that draws no chart with the default values is opened once more with a driven, lightly damped
system, and if it still draws none, its row gives the key press to script finished instead.

Targets: the time page within 1.2 times the bare app's median, every chart's JSON under 150 kB.
Run it on a quiet machine; the load average is printed with the figures.
"""

from __future__ import annotations

import argparse
import base64
import os
import statistics
import subprocess
import sys
import tempfile
import textwrap
from dataclasses import dataclass, field
from pathlib import Path
from urllib.parse import urlsplit

from playwright.sync_api import Page, sync_playwright
from playwright.sync_api import TimeoutError as PlaywrightTimeoutError
from streamlit.proto.BackMsg_pb2 import BackMsg
from streamlit.proto.ForwardMsg_pb2 import ForwardMsg

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "deploy"))
import serve

REPO = Path(__file__).resolve().parents[1]
CHROMIUM = "/usr/bin/chromium"
CHROMIUM_ARGS = [
    "--headless",
    "--no-sandbox",
    "--disable-gpu",
    "--disable-quic",
    "--no-first-run",
    "--disable-background-networking",
    "--disable-component-update",
    "--disable-sync",
    "--host-resolver-rules=MAP * ~NOTFOUND, EXCLUDE localhost, EXCLUDE 127.0.0.1",
]
TIMEOUT_MS = 60_000
WARM_UP_PRESSES = 2
#: How long to wait, after the run's end, for a chart that might not change at all.
UNCHANGED_CHART_MS = 3_000
MASS_LABEL = "Mass m (kg)"
BARE_LABEL = "Frequency ω (rad/s)"
#: A driven, lightly damped system, for pages that draw nothing while no force acts.
FORCED_QUERY = "damping_mode=zeta&m=1&k=1&zeta=0.05&x0=0&v0=0&P0=0.1&omega=1&duration=100"

BARE_APP = textwrap.dedent(
    f'''
    """One slider, one Plotly line chart: what any Streamlit rerun costs."""
    import numpy as np
    import plotly.graph_objects as go
    import streamlit as st

    st.title("Bare app")
    omega = st.slider("{BARE_LABEL}", 0.1, 10.0, 1.5, 0.01)
    t = np.linspace(0.0, 30.0, 1000)
    figure = go.Figure(go.Scatter(x=t, y=np.sin(omega * t), mode="lines"))
    st.plotly_chart(figure, key="chart")
    '''
)

#: Timestamps every websocket frame (performance.now(), direction, bytes as base64) and every
#: keydown; the measurement reads and clears ``window.__frames``.
INIT_SCRIPT = """
(() => {
    window.__frames = [];
    const toBase64 = buffer => {
        const bytes = new Uint8Array(buffer);
        let text = '';
        for (let i = 0; i < bytes.length; i += 0x8000) {
            text += String.fromCharCode.apply(null, bytes.subarray(i, i + 0x8000));
        }
        return btoa(text);
    };
    const record = (direction, data) => {
        const t = performance.now();
        if (data instanceof ArrayBuffer) {
            window.__frames.push({t, direction, data: toBase64(data)});
        } else if (ArrayBuffer.isView(data)) {
            window.__frames.push({t, direction, data: toBase64(
                data.buffer.slice(data.byteOffset, data.byteOffset + data.byteLength))});
        }
    };
    const Native = window.WebSocket;
    window.WebSocket = class extends Native {
        constructor(...args) {
            super(...args);
            this.addEventListener('message', event => record('in', event.data));
        }
        send(data) {
            record('out', data);
            return super.send(data);
        }
    };
    window.addEventListener('keydown', () => { window.__keyT = performance.now(); }, true);
})();
"""

#: A number that changes when any chart's rendered data changes.
FINGERPRINT_JS = """() => {
    const plots = document.querySelectorAll('[data-testid=stPlotlyChart] .js-plotly-plot');
    let sum = 0, count = 0;
    for (const trace of [...plots].flatMap(plot => plot._fullData || [])) {
        const y = trace.y || [];
        count += y.length;
        for (let i = 0; i < y.length; i += 1) {
            const v = Number(y[i]);
            if (Number.isFinite(v)) sum += v * (1 + (i % 7));
        }
    }
    return `${count}:${sum}`;
}"""

#: Starts watching: ``window.__updated`` resolves with the time a chart's data changed.
WATCH_JS = (
    """() => {
    const fingerprint = """
    + FINGERPRINT_JS
    + """;
    const before = fingerprint();
    window.__updated = new Promise(resolve => {
        let done = false;
        const check = () => {
            if (!done && fingerprint() !== before) {
                done = true;
                observer.disconnect();
                clearInterval(timer);
                resolve(performance.now());
            }
        };
        const observer = new MutationObserver(check);
        observer.observe(document.querySelector('[data-testid=stMain]') || document.body,
                         {subtree: true, childList: true, attributes: true});
        const timer = setInterval(check, 10);
    });
}"""
)

CHARTS_DRAWN_JS = """() => {
    const charts = document.querySelectorAll('[data-testid=stPlotlyChart]');
    return [...charts].every(chart => chart.querySelector('.js-plotly-plot')?._fullData);
}"""


@dataclass
class Row:
    """The measurements on one page."""

    name: str
    to_chart_ms: list[float] = field(default_factory=list)
    server_ms: list[float] = field(default_factory=list)
    messages: list[int] = field(default_factory=list)
    chart_bytes: dict[str, int] = field(default_factory=dict)
    charted: bool = True
    note: str = ""


def _start_streamlit(script: Path, cwd: Path) -> tuple[subprocess.Popen, str]:
    port = serve.free_port()
    process = subprocess.Popen(
        [
            sys.executable,
            "-m",
            "streamlit",
            "run",
            str(script),
            "--server.port",
            str(port),
            "--server.address",
            "127.0.0.1",
            "--server.headless",
            "true",
            "--server.runOnSave",
            "false",
            "--browser.gatherUsageStats",
            "false",
        ],
        cwd=cwd,
        stdout=subprocess.DEVNULL,
        stderr=subprocess.DEVNULL,
    )
    url = f"http://127.0.0.1:{port}"
    try:
        serve.wait_healthy(url, process, timeout_s=60)
    except RuntimeError:
        serve.stop_processes(process)
        raise
    return process, url


def _wait_for_run(page: Page) -> None:
    page.locator("[data-testid=stMain] h1").first.wait_for(timeout=TIMEOUT_MS)
    page.wait_for_function(
        "() => document.querySelector('[data-testid=stApp]')"
        "?.getAttribute('data-test-script-state') === 'notRunning'",
        polling=10,
        timeout=TIMEOUT_MS,
    )
    page.wait_for_function(CHARTS_DRAWN_JS, polling=10, timeout=TIMEOUT_MS)


def _decode(frames: list[dict]) -> list[tuple[float, str, object]]:
    """(time ms, direction, message) of every frame, decoded with Streamlit's protobufs."""
    decoded = []
    for frame in frames:
        data = base64.b64decode(frame["data"])
        kind = ForwardMsg if frame["direction"] == "in" else BackMsg
        message = kind()
        try:
            message.ParseFromString(data)
        except Exception:  # a frame that is not a Streamlit message (none are expected)
            continue
        decoded.append((frame["t"], frame["direction"], message))
    return decoded


def _chart_specs(messages) -> dict[str, int]:
    """Chart id (or position) to the bytes of its JSON, for every Plotly chart in ``messages``."""
    sizes = {}
    for _, direction, message in messages:
        if direction != "in" or message.WhichOneof("type") != "delta":
            continue
        if message.delta.WhichOneof("type") != "new_element":
            continue
        element = message.delta.new_element
        if element.WhichOneof("type") == "plotly_chart":
            chart = element.plotly_chart
            name = chart.id.rsplit("-", 1)[-1] if chart.id else f"chart {len(sizes) + 1}"
            sizes[name] = len(chart.spec.encode())
    return sizes


def _server_ms(messages) -> float | None:
    """From the rerun request leaving the page to the last script_finished message arriving."""
    sent = next(
        (t for t, d, m in messages if d == "out" and m.WhichOneof("type") == "rerun_script"), None
    )
    if sent is None:
        return None
    finished = max(
        (
            t
            for t, d, m in messages
            if d == "in" and t > sent and m.WhichOneof("type") == "script_finished"
        ),
        default=None,
    )
    return None if finished is None else finished - sent


def _take_frames(page: Page) -> list[dict]:
    return page.evaluate("() => window.__frames.splice(0, window.__frames.length)")


def _settle(page: Page, promise: str, timeout_ms: int) -> float | None:
    """Await one of the watcher's promises for at most ``timeout_ms``; None if it did not settle."""
    timeout = f"new Promise(resolve => setTimeout(() => resolve(null), {timeout_ms}))"
    return page.evaluate(f"() => Promise.race([{promise}, {timeout}])")


#: How long to wait, after a run that drew nothing, for the run it asked for.
FOLLOW_UP_MS = 1_000


def _drew(messages) -> bool:
    return any(d == "in" and m.WhichOneof("type") == "delta" for _, d, m in messages)


def _finished(messages) -> bool:
    return any(d == "in" and m.WhichOneof("type") == "script_finished" for _, d, m in messages)


def _messages_until_finished(page: Page) -> list:
    """The messages of the rerun in progress, up to the ``script_finished`` of the run that
    drew (times are the page's own, so how often this looks does not matter).

    A widget whose callback asks for keyed fragments (``st.rerun(["a", "b"])``) gives two runs:
    one that runs the callback and draws nothing, then the fragments' run.
    """
    messages = []
    while not (_finished(messages) and _drew(messages)):
        try:
            page.wait_for_function(
                "() => window.__frames.length > 0",
                polling=10,
                timeout=FOLLOW_UP_MS if _finished(messages) else TIMEOUT_MS,
            )
        except PlaywrightTimeoutError:
            break  # a run that drew nothing and asked for nothing more
        messages += _decode(_take_frames(page))
    return messages


def _press(page: Page, label: str, key: str, row: Row, *, record: bool) -> None:
    """Press ``key`` on the slider, wait for the chart and the end of the run, fill ``row``."""
    page.bring_to_front()  # a background tab's timers are throttled
    slider = page.get_by_role("slider", name=label)
    slider.focus()
    _take_frames(page)
    page.evaluate(WATCH_JS)
    slider.press(key)
    messages = _messages_until_finished(page)
    # The charts may redraw after script_finished arrives; one that the slider does not change
    # never does, and then the run's end is the reading.
    updated = _settle(page, "window.__updated", UNCHANGED_CHART_MS) if row.charted else None
    page.wait_for_function(CHARTS_DRAWN_JS, polling=10, timeout=TIMEOUT_MS)
    if row.charted and updated is None:
        row.note = f"charts unchanged by {label!r}: key press to script finished"
    if not record:
        return
    if updated is None:
        updated = max(t for t, _, m in messages if m.WhichOneof("type") == "script_finished")
    row.to_chart_ms.append(updated - page.evaluate("() => window.__keyT"))
    server = _server_ms(messages)
    if server is not None:
        row.server_ms.append(server)
    row.messages.append(sum(direction == "in" for _, direction, _ in messages))
    for name, size in _chart_specs(messages).items():
        row.chart_bytes[name] = max(size, row.chart_bytes.get(name, 0))


def _open(page: Page, url: str) -> list:
    """Open ``url``, wait until every chart its first run sent is drawn, return its messages."""
    page.goto(url)
    _wait_for_run(page)
    messages = _decode(_take_frames(page))
    charts = len(_chart_specs(messages))
    page.wait_for_function(  # Plotly's code loads lazily, so the charts mount after the run
        "n => [...document.querySelectorAll('[data-testid=stPlotlyChart] .js-plotly-plot')]"
        ".filter(plot => plot._fullData).length >= n",
        arg=charts,
        polling=10,
        timeout=TIMEOUT_MS,
    )
    return messages


def _percentile(values: list[float], fraction: float) -> float:
    ordered = sorted(values)
    return ordered[min(len(ordered) - 1, round(fraction * (len(ordered) - 1)))]


def _nav_links(page: Page) -> list[tuple[str, str]]:
    links = page.get_by_test_id("stTopNav").get_by_test_id("stTopNavLink")
    links.first.wait_for(timeout=TIMEOUT_MS)
    found = []
    for i in range(links.count()):
        path = urlsplit(links.nth(i).get_attribute("href")).path.strip("/")
        found.append((path, links.nth(i).inner_text().strip()))
    return found


def _prepare(context, base_url: str, path: str, name: str, label: str) -> tuple[Page, Row, str]:
    """A tab on the page, opened and drawn, its row with the first run's chart sizes, and the
    label of the slider to press (``label``, or the page's first slider if it has no such one)."""
    page = context.new_page()
    row = Row(name)
    messages = _open(page, f"{base_url}/{path}")
    if page.get_by_test_id("stPlotlyChart").count() == 0:
        messages = _open(page, f"{base_url}/{path}?{FORCED_QUERY}")
        row.note = "driven system" if page.get_by_test_id("stPlotlyChart").count() else ""
    row.chart_bytes = _chart_specs(messages)
    row.charted = page.get_by_test_id("stPlotlyChart").count() > 0
    if not row.charted:
        row.note = "no chart: key press to script finished"
    if page.get_by_role("slider", name=label).count() == 0:
        row.note = "no slider at all"
        if page.get_by_role("slider").count():
            label = page.get_by_role("slider").first.get_attribute("aria-label")
            row.note = f"slider {label!r}" + (f"; {row.note}" if row.charted else "")
    return page, row, label


def _measure(tabs: list[tuple[Page, Row, str]], presses: int) -> None:
    """Press ArrowRight, ArrowLeft, ... on each tab in turn, so that a change of the machine's
    load falls on every tab alike."""
    for press in range(WARM_UP_PRESSES + presses):
        key = "ArrowRight" if press % 2 == 0 else "ArrowLeft"
        for page, row, label in tabs:
            if row.note != "no slider at all":
                _press(page, label, key, row, record=press >= WARM_UP_PRESSES)


def _print_table(rows: list[Row], bare: Row, load_before, load_after) -> None:
    def median(values):
        return f"{statistics.median(values):7.0f}" if values else "      –"

    def p95(values):
        return f"{_percentile(values, 0.95):7.0f}" if values else "      –"

    print()
    print(f"load average before: {load_before[0]:.2f} {load_before[1]:.2f} {load_before[2]:.2f}")
    print(f"load average after:  {load_after[0]:.2f} {load_after[1]:.2f} {load_after[2]:.2f}")
    print(f"presses per page: {len(bare.to_chart_ms)} (after {WARM_UP_PRESSES} warm-up presses)")
    print()
    header = (
        "page                    key→chart ms  p95 ms  server ms  messages  ratio"
        "  largest chart JSON"
    )
    print(header)
    print("-" * len(header))
    bare_median = statistics.median(bare.to_chart_ms) if bare.to_chart_ms else float("nan")
    for row in [bare, *rows]:
        ratio = (
            statistics.median(row.to_chart_ms) / bare_median if row.to_chart_ms else float("nan")
        )
        largest = max(row.chart_bytes.values(), default=0)
        flag = "  over 150 kB" if largest > 150_000 else ""
        print(
            f"{row.name:<24}{median(row.to_chart_ms)}      {p95(row.to_chart_ms)}  "
            f"{median(row.server_ms)}   {median(row.messages)}  {ratio:5.2f}"
            f"  {largest / 1000:7.1f} kB{flag}" + (f"  ({row.note})" if row.note else "")
        )
    print()
    print("chart JSON per chart (kB):")
    for row in [bare, *rows]:
        sizes = ", ".join(f"{key} {size / 1000:.1f}" for key, size in row.chart_bytes.items())
        print(f"  {row.name}: {sizes or 'no chart'}")
    time_row = next((row for row in rows if row.name == "time_response"), None)
    if time_row and time_row.to_chart_ms:
        ratio = statistics.median(time_row.to_chart_ms) / bare_median
        verdict = "meets" if ratio <= 1.2 else "misses"
        print(f"\ntime page / bare app, median key press to chart: {ratio:.2f} ({verdict} ≤ 1.2)")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--presses", type=int, default=25, help="measured presses per page (≥ 20)")
    parser.add_argument("--pages", default="", help="comma-separated url paths (default: all)")
    options = parser.parse_args()
    load_before = os.getloadavg()
    with tempfile.TemporaryDirectory() as folder:
        bare_script = Path(folder) / "bare_app.py"
        bare_script.write_text(BARE_APP)
        app, app_url = _start_streamlit(REPO / "app.py", REPO)
        bare, bare_url = _start_streamlit(bare_script, Path(folder))
        try:
            with sync_playwright() as playwright:
                browser = playwright.chromium.launch(executable_path=CHROMIUM, args=CHROMIUM_ARGS)
                context = browser.new_context(viewport={"width": 1600, "height": 1000})
                context.add_init_script(INIT_SCRIPT)
                scout = context.new_page()
                _open(scout, app_url)  # also warms the server's imports
                pages = _nav_links(scout)
                scout.close()
                wanted = set(filter(None, options.pages.split(",")))
                bare_tab, bare_row, _ = _prepare(context, bare_url, "", "bare app", BARE_LABEL)
                rows = []
                pages.sort(key=lambda link: link[0] != "")  # the time page (default) first
                for path, _title in pages:
                    name = path or "time_response"
                    if wanted and name not in wanted:
                        continue
                    print(f"measuring {name} …", file=sys.stderr)
                    page, row, label = _prepare(context, app_url, path, name, MASS_LABEL)
                    if not rows:  # the time page (or the first one asked for) beside the bare app
                        _measure(
                            [(bare_tab, bare_row, BARE_LABEL), (page, row, label)],
                            options.presses,
                        )
                    else:
                        _measure([(page, row, label)], options.presses)
                    rows.append(row)
                    page.close()
                browser.close()
        finally:
            serve.stop_processes(app, bare)
    _print_table(rows, bare_row, load_before, os.getloadavg())


if __name__ == "__main__":
    main()
