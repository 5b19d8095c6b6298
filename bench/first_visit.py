"""A fresh student's first visit in headless Chromium: bytes downloaded, time to the first chart.

Usage::

    python bench/first_visit.py [--visits 5] [--processes 2]

The script starts the app twice on free loopback ports: one ``streamlit run app.py`` (the README's
single process, with the production configuration) and the deployment of ``deploy/serve.py``
(K processes behind nginx). Against each it opens the root link in fresh browser profiles (a new
context each time: empty cache, no cookies) and records, through the Chrome DevTools protocol:

* files: the HTTP responses of the visit, and their bytes on the wire (``encodedDataLength``:
  headers plus the body as sent, compressed or not) and as decoded;
* websocket: the bytes of the Streamlit messages the page received (payloads as delivered to the
  page, i.e. after any websocket compression is undone);
* time to first chart: from ``page.goto`` to the first Plotly chart holding its data
  (``_fullData``), with the page's later requests then allowed to finish (network idle);
* the same again in the same profile (a student coming back: the cache), and in fresh profiles
  throttled to ``--mbit`` (default 8 Mbit/s, about one student's share of a 300 Mbit/s access
  point among forty).

Both figures are what a student on a shared Wi-Fi waits for. The load average is printed with them.
"""

from __future__ import annotations

import argparse
import base64
import os
import shutil
import statistics
import sys
import tempfile
import time
from dataclasses import dataclass, field
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
sys.path[:0] = [str(REPO / "bench"), str(REPO / "deploy")]

import serve  # noqa: E402
from interaction import CHROMIUM, CHROMIUM_ARGS  # noqa: E402

FIRST_CHART = """() => {
    const plot = document.querySelector("[data-testid=stPlotlyChart] .js-plotly-plot");
    return Boolean(plot && plot._fullData && plot._fullData.length);
}"""
TIMEOUT_MS = 60_000


@dataclass
class Response:
    """One HTTP response of the visit."""

    url: str
    status: int
    headers: dict[str, str]  # lower-case names
    wire_bytes: int = 0  # headers and body as received
    body_bytes: int = 0  # body after content decoding


@dataclass
class Visit:
    """What one fresh browser profile downloaded before and just after its first chart."""

    first_chart_s: float
    responses: list[Response] = field(default_factory=list)
    websocket_bytes: int = 0
    policy_violations: list[str] = field(default_factory=list)

    @property
    def wire_bytes(self) -> int:
        """All HTTP bytes received, headers included."""
        return sum(response.wire_bytes for response in self.responses)

    @property
    def body_bytes(self) -> int:
        """The same bodies, uncompressed."""
        return sum(response.body_bytes for response in self.responses)


def _frame_bytes(frame: dict) -> int:
    payload = frame["payloadData"]
    return len(base64.b64decode(payload)) if frame["opcode"] == 2 else len(payload.encode())


def visits(
    browser, url: str, count: int = 1, *, mbit_s: float | None = None, init_script: str = ""
) -> list[Visit]:
    """Open ``url`` ``count`` times in one fresh context of ``browser`` (Playwright): the first
    visit with an empty cache, the others as a student coming back to the link. With ``mbit_s``,
    the page's downloads are throttled to that many Mbit/s (with 20 ms of latency), as one
    student's share of a classroom's Wi-Fi. An ``init_script`` that collects
    Content-Security-Policy violations in ``window.__policyViolations`` has them reported."""
    context = browser.new_context(viewport={"width": 1280, "height": 720})
    if init_script:
        context.add_init_script(init_script)
    try:
        page = context.new_page()
        devtools = context.new_cdp_session(page)
        devtools.send("Network.enable")
        if mbit_s is not None:
            rate = mbit_s * 1e6 / 8  # bytes/s
            conditions = {"offline": False, "latency": 20, "downloadThroughput": rate}
            devtools.send(
                "Network.emulateNetworkConditions", {**conditions, "uploadThroughput": rate}
            )
        by_id: dict[str, Response] = {}
        websocket = [0]

        def on_response(event: dict) -> None:
            reply = event["response"]
            headers = {name.lower(): value for name, value in reply["headers"].items()}
            by_id[event["requestId"]] = Response(reply["url"], reply["status"], headers)

        def on_data(event: dict) -> None:
            if event["requestId"] in by_id:
                by_id[event["requestId"]].body_bytes += event["dataLength"]

        def on_finished(event: dict) -> None:
            if event["requestId"] in by_id:
                by_id[event["requestId"]].wire_bytes = int(event["encodedDataLength"])

        def on_frame(event: dict) -> None:
            websocket[0] += _frame_bytes(event["response"])

        devtools.on("Network.responseReceived", on_response)
        devtools.on("Network.dataReceived", on_data)
        devtools.on("Network.loadingFinished", on_finished)
        devtools.on("Network.webSocketFrameReceived", on_frame)
        measured = []
        for _ in range(count):
            by_id.clear()
            websocket[0] = 0
            started = time.perf_counter()
            page.goto(url, timeout=TIMEOUT_MS)
            page.wait_for_function(FIRST_CHART, polling=10, timeout=TIMEOUT_MS)
            first_chart_s = time.perf_counter() - started
            page.wait_for_load_state("networkidle", timeout=TIMEOUT_MS)
            page.wait_for_timeout(500)  # the last frames and finished events
            violations = page.evaluate("window.__policyViolations || []")
            measured.append(Visit(first_chart_s, list(by_id.values()), websocket[0], violations))
        return measured
    finally:
        context.close()


def _row(name: str, visits: list[Visit]) -> str:
    last = visits[-1]
    gzipped = sum(1 for r in last.responses if r.headers.get("content-encoding") == "gzip")
    times = [visit.first_chart_s for visit in visits]
    return (
        f"| {name} | {len(last.responses)} ({gzipped} gzip) | {last.wire_bytes / 1e6:.2f} MB | "
        f"{last.body_bytes / 1e6:.2f} MB | {last.websocket_bytes / 1e6:.2f} MB | "
        f"{statistics.median(times):.2f} s ({min(times):.2f} to {max(times):.2f}) |"
    )


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--visits", type=int, default=5, help="fresh profiles per server")
    parser.add_argument("--processes", type=int, default=2, help="K behind nginx")
    parser.add_argument(
        "--mbit", type=float, default=8.0, help="one student's Wi-Fi share for the throttled rows"
    )
    args = parser.parse_args(argv)
    from playwright.sync_api import sync_playwright

    port = serve.free_port()
    single = serve.start_app(
        port, flags=serve.streamlit_flags(serve.load_config()), cookie_secret="bench"
    )
    deployment = serve.Deployment(
        processes=args.processes,
        port=serve.free_port(),
        run_dir=Path(tempfile.mkdtemp(prefix="sdofweb-first-visit-")),
    )
    try:
        serve.wait_healthy(f"http://127.0.0.1:{port}", single, serve.HEALTH_TIMEOUT_S)
        deployment.start()
        backends = [f"http://127.0.0.1:{app_port}/" for app_port in deployment.app_ports]
        targets = {  # name: (the students' URL, the app processes to warm first)
            "one `streamlit run`": (f"http://127.0.0.1:{port}/", [f"http://127.0.0.1:{port}/"]),
            f"deployment (nginx, K={args.processes})": (f"{deployment.url}/", backends),
        }
        rows = []
        with sync_playwright() as playwright:
            browser = playwright.chromium.launch(executable_path=CHROMIUM, args=CHROMIUM_ARGS)
            for name, (url, warm) in targets.items():
                for backend in warm:  # the teacher's tab: each process imports the app once
                    visits(browser, backend)
                fresh = [visits(browser, url, 2) for _ in range(args.visits)]
                rows.append(_row(name, [pair[0] for pair in fresh]))
                rows.append(_row(f"{name}, coming back", [pair[1] for pair in fresh]))
                slow = [visits(browser, url, mbit_s=args.mbit)[0] for _ in range(args.visits)]
                rows.append(_row(f"{name}, at {args.mbit:g} Mbit/s", slow))
            browser.close()
    finally:
        deployment.stop()
        serve.stop_processes(single)
        shutil.rmtree(deployment.run_dir, ignore_errors=True)
    print(f"load average {os.getloadavg()[0]:.2f}, {args.visits} fresh profiles per server\n")
    print("| served by | files | HTTP on the wire | uncompressed | websocket | first chart |")
    print("|---|---|---|---|---|---|")
    print("\n".join(rows))
    return 0


if __name__ == "__main__":
    sys.exit(main())
