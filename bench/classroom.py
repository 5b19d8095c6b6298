"""A whole class at once: N real Streamlit sessions dragging sliders, measured on the server.

    python bench/classroom.py                                  # 60 sessions, one app process
    python bench/classroom.py --processes 2                    # the same, then K=2 behind nginx
    python bench/classroom.py --url http://127.0.0.1:8080 --pid 1234 --pid 1235
    python bench/classroom.py --sessions 5 --duration 6        # a smoke run

Each session speaks Streamlit's own websocket protocol (``bench/streamlit_session.py``): it loads
the page, runs the script once (the page load), then moves the ``x0`` or ``v0`` slider every
``--interval`` seconds (each session at its own random phase) for ``--duration`` seconds, to a
random value of the slider's grid (``--values random``: every chart is new, the worst case for the
figures the sessions share) or to one of ``--choices`` values (``--values teacher``: a class doing
what the teacher says), sending the state of every widget as the browser does, and the id of the
slider's fragment (a sidebar slider reruns its own fragment, whose callback reruns the page's).
Latency is measured from sending ``rerun_script`` to receiving ``script_finished``; a rerun counts
as completed when it finished successfully, drew no exception, redrew the chart and the page shows
the value sent. Every scheduled move that did not complete is a failure: one that failed, one
never sent because the student's last move was still running at the end of the drive, and every
move of a session that never loaded. Server CPU and RSS are read from ``/proc`` before the
sessions open, while they run and after they close. The CPU per move is given twice: the app
processes' own (``/proc/PID/stat`` of the apps, from the first session opening to the last
closing, page loads included, divided by the moves completed, the teacher's tab's too) and the
bench's figure (every server process, nginx included, during the drive only). With
``--teacher-tab`` a real Chromium tab (1280x720) is open on the page throughout, as the
teacher's projector, and presses a key on its mass slider every ``--teacher-every`` seconds: key
press to chart redrawn is reported. After closing, the bench waits for Streamlit's
disconnected-session time ``server.disconnectedSessionTTL`` (default 120 s; the app process this
bench starts gets ``--ttl``, 10 s by default), then lets two more visitors come and go 12 s
apart: the session store drops expired sessions only when it is next written to (the first
visitor's leaving), and the app gives memory back on a rerun at most every 10 s
(``sdofweb.app.ui.release_memory``; the second visitor).

Everything runs on loopback and stops by itself: a hard cap (``--hard-cap``, default: the phases'
sum plus two minutes) ends the run, and every process the bench started, whatever happens.
Exit status 0 when every move completed, 1 otherwise, 2 when the hard cap was hit.
"""

from __future__ import annotations

import argparse
import asyncio
import json
import math
import os
import random
import signal
import statistics
import sys
import threading
import time
from dataclasses import asdict, dataclass, field
from pathlib import Path

HERE = Path(__file__).resolve().parent
REPO = HERE.parent
sys.path[:0] = [str(HERE), str(REPO / "deploy")]

import serve  # noqa: E402  (deploy/serve.py: configuration flags, process start, nginx)
from streamlit_session import SessionError, StreamlitSession  # noqa: E402

CLOCK_TICKS = os.sysconf("SC_CLK_TCK")
RELEASE_PAUSE_S = 12.0  # s between the two visitors after the TTL (see classroom())
DRIVEN_SLIDERS = {"x0": (-1.0, 1.0, 0.001), "v0": (-10.0, 10.0, 0.01)}  # key: min, max, step


def slider_values(values: str, choices: int) -> dict[str, list[float]]:
    """The values each driven slider is moved to: every grid value (``"random"``), or
    ``choices`` evenly spaced ones that the teacher names (``"teacher"``)."""
    grids = {}
    for key, (low, high, step) in DRIVEN_SLIDERS.items():
        count = round((high - low) / step) + 1 if values == "random" else choices
        grid = [low + (high - low) * i / max(1, count - 1) for i in range(count)]
        grids[key] = [round(value / step) * step for value in grid]
    return grids


class HardCapReached(Exception):
    """The run took longer than its hard time cap."""


# -- the server, seen from /proc ------------------------------------------------------------


def cpu_seconds(pids: list[int]) -> float:
    """User plus system CPU time of the processes, in seconds (0 for a process that is gone)."""
    total = 0
    for pid in pids:
        try:
            fields = Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()
        except OSError:
            continue
        total += int(fields[11]) + int(fields[12])  # utime, stime (fields 14 and 15 of stat)
    return total / CLOCK_TICKS


def rss_mb(pids: list[int]) -> float:
    """Resident set size of the processes added up, in MB (10^6 bytes)."""
    total_kb = 0
    for pid in pids:
        try:
            status = Path(f"/proc/{pid}/status").read_text()
        except OSError:
            continue
        for line in status.splitlines():
            if line.startswith("VmRSS:"):
                total_kb += int(line.split()[1])
    return total_kb * 1024 / 1e6


@dataclass
class Sampler:
    """Samples CPU use and RSS of the server processes once a second in the background."""

    pids: list[int]
    cpu_percent: list[float] = field(default_factory=list)
    rss: list[float] = field(default_factory=list)

    async def run(self) -> None:
        """Sample until cancelled (CPU in % of one core)."""
        last_cpu, last_time = cpu_seconds(self.pids), time.perf_counter()
        while True:
            await asyncio.sleep(1.0)
            cpu, now = cpu_seconds(self.pids), time.perf_counter()
            self.cpu_percent.append(100.0 * (cpu - last_cpu) / (now - last_time))
            self.rss.append(rss_mb(self.pids))
            last_cpu, last_time = cpu, now


# -- one student ----------------------------------------------------------------------------


@dataclass
class StudentLog:
    """What one session did."""

    page_load_s: float | None = None
    latencies_s: list[float] = field(default_factory=list)
    scheduled: int = 0
    sent: int = 0
    in_flight: bool = False
    failures: list[str] = field(default_factory=list)


async def student(
    index: int,
    url: str,
    *,
    start_at: float,
    drive_from: float,
    drive_until: float,
    interval: float,
    timeout_s: float,
    values: dict[str, list[float]],
    log: StudentLog,
    closing: asyncio.Event,
) -> None:
    """Open a session at ``start_at``, move sliders from ``drive_from`` to ``drive_until`` to
    values drawn from ``values`` (by slider key)."""
    rng = random.Random(index)
    session = StreamlitSession(url, timeout_s=timeout_s)
    # the moves this student makes, whatever happens to the session (a failed load misses all)
    first_at = drive_from + rng.uniform(0.0, interval)
    log.scheduled = max(0, math.ceil((drive_until - first_at) / interval))
    await asyncio.sleep(max(0.0, start_at - time.perf_counter()))
    try:
        await session.open()
        page = await session.rerun()
        log.page_load_s = page.latency_s
        if not page.ok:
            log.failures.append(f"page load: status {page.status}, {page.exceptions}")
            return
        for step in range(log.scheduled):
            # a student whose last move is still being drawn waits for it (as the tab does);
            # moves that would start after the end of the drive are missed, not sent late
            await asyncio.sleep(max(0.0, first_at + step * interval - time.perf_counter()))
            if time.perf_counter() >= drive_until:
                break
            key = "x0" if step % 2 == 0 else "v0"
            grid, now = DRIVEN_SLIDERS[key][2], session.slider_value(key)
            value = rng.choice([v for v in values[key] if abs(v - now) > grid / 2])  # a move
            log.in_flight = True
            log.sent += 1
            result = await session.set_slider(key, value)
            log.in_flight = False
            shown = session.slider_value(key)
            redrawn = "plotly_chart" in result.element_kinds  # the page ran, not the slider alone
            if result.ok and redrawn and abs(shown - value) <= grid / 2:
                log.latencies_s.append(result.latency_s)
            else:
                log.failures.append(
                    f"{key}={value:g}: status {result.status}, shown {shown:g}, chart redrawn"
                    f" {redrawn}, exceptions {result.exceptions}"
                )
    except (SessionError, OSError, TimeoutError) as error:
        log.failures.append(f"{type(error).__name__}: {error}")
    finally:
        await closing.wait()
        await session.close()


# -- the teacher's tab ----------------------------------------------------------------------


class TeacherTab(threading.Thread):
    """A headless Chromium tab (1280x720) open on ``url``, as the teacher's projector: it presses
    a key on the mass slider every ``every_s`` seconds while :attr:`pressing` is set and records
    the key press to chart redrawn (``bench/interaction.py``'s measure)."""

    def __init__(self, url: str, every_s: float) -> None:
        super().__init__(daemon=True)
        self.url, self.every_s = url, every_s
        self.ready, self.pressing, self.done = (
            threading.Event(),
            threading.Event(),
            threading.Event(),
        )
        self.key_to_chart_s: list[float] = []
        self.error = ""

    def run(self) -> None:
        """Open the tab, press while asked, close it when :attr:`done` is set."""
        try:
            import interaction
            from playwright.sync_api import sync_playwright

            with sync_playwright() as playwright:
                browser = playwright.chromium.launch(
                    executable_path=interaction.CHROMIUM, args=interaction.CHROMIUM_ARGS
                )
                context = browser.new_context(viewport={"width": 1280, "height": 720})
                context.add_init_script(interaction.INIT_SCRIPT)
                page = context.new_page()
                interaction._open(page, self.url)
                self.ready.set()
                row, presses = interaction.Row("teacher"), 0
                while not self.done.wait(self.every_s):
                    if self.pressing.is_set():
                        key = "ArrowRight" if presses % 2 == 0 else "ArrowLeft"
                        interaction._press(page, interaction.MASS_LABEL, key, row, record=True)
                        presses += 1
                self.key_to_chart_s = [ms / 1e3 for ms in row.to_chart_ms]
                browser.close()
        except Exception as error:  # the class goes on; the report says what happened
            self.error = f"(the tab failed: {type(error).__name__}: {error})"[:300]
        finally:
            self.ready.set()


# -- one run --------------------------------------------------------------------------------


def _percentile(values: list[float], fraction: float) -> float:
    if not values:
        return float("nan")
    ordered = sorted(values)
    return ordered[min(len(ordered) - 1, int(fraction * len(ordered)))]


@dataclass
class Report:
    """The figures of one run (times in s, CPU in % of one core, memory in MB)."""

    label: str
    sessions: int
    values: str
    interval_s: float
    duration_s: float
    reruns_scheduled: int
    reruns_completed: int
    moves_failed: int  # scheduled and not completed: failed, never sent, or of a failed session
    moves_not_sent: int  # of those, never sent (the student's previous move still running)
    failures: list[str]
    page_load_median_s: float
    page_load_max_s: float
    latency_median_s: float
    latency_p95_s: float
    latency_p99_s: float
    latency_max_s: float
    reruns_per_s: float
    cpu_percent_mean: float
    cpu_seconds_per_rerun: float
    app_cpu_seconds_per_rerun: float
    nginx_cpu_percent: float
    rss_before_mb: float
    rss_sessions_open_mb: float
    rss_peak_mb: float
    rss_after_close_mb: float
    rss_after_ttl_mb: float | None
    per_session_mb: float
    load_average_start: tuple[float, float, float]
    load_average: tuple[float, float, float]
    client_cpu_percent: float
    teacher_tab_presses: int = 0
    teacher_key_to_chart_median_s: float = float("nan")
    teacher_key_to_chart_p95_s: float = float("nan")
    teacher_tab_error: str = ""

    @property
    def all_completed(self) -> bool:
        """Every scheduled move completed and nothing failed."""
        return not self.failures and self.moves_failed == 0

    def text(self) -> str:
        """A short human-readable summary."""
        ttl = "not waited" if self.rss_after_ttl_mb is None else f"{self.rss_after_ttl_mb:.1f} MB"
        lines = [
            f"== {self.label}: {self.sessions} sessions, a slider move every {self.interval_s:g} s"
            f" each to {self.values} values, for {self.duration_s:g} s",
            f"reruns completed      {self.reruns_completed} of {self.reruns_scheduled}"
            f" ({self.reruns_per_s:.1f}/s), failures: {self.moves_failed} moves did not"
            f" complete ({self.moves_not_sent} never sent)",
            f"latency               p50 {self.latency_median_s * 1e3:.0f} ms, p95"
            f" {self.latency_p95_s * 1e3:.0f} ms, p99 {self.latency_p99_s * 1e3:.0f} ms,"
            f" max {self.latency_max_s * 1e3:.0f} ms",
            f"page load             median {self.page_load_median_s * 1e3:.0f} ms,"
            f" max {self.page_load_max_s * 1e3:.0f} ms",
            f"server CPU            {self.cpu_percent_mean:.0f} % of one core during the drive"
            f" (nginx {self.nginx_cpu_percent:.0f} %)",
            f"CPU per move          {self.app_cpu_seconds_per_rerun * 1e3:.1f} ms from /proc of the"
            f" app processes (the class's whole stay), {self.cpu_seconds_per_rerun * 1e3:.1f} ms"
            f" the bench's figure (every server process, the drive only)",
            f"server RSS            before {self.rss_before_mb:.1f} MB, sessions open"
            f" {self.rss_sessions_open_mb:.1f} MB, peak {self.rss_peak_mb:.1f} MB,"
            f" after close {self.rss_after_close_mb:.1f} MB, after the TTL {ttl}",
            f"memory per session    {self.per_session_mb:.2f} MB",
            "load average          "
            + " ".join(f"{x:.2f}" for x in self.load_average_start)
            + " at the start, "
            + " ".join(f"{x:.2f}" for x in self.load_average)
            + f" at the end (this bench's own sessions: {self.client_cpu_percent:.0f} % of one"
            " core)",
            f"verdict               {'all reruns completed' if self.all_completed else 'FAILED'}",
        ]
        if self.teacher_tab_presses or self.teacher_tab_error:
            lines.insert(
                -1,
                f"teacher's tab         {self.teacher_tab_presses} key presses, to chart redrawn"
                f" p50 {self.teacher_key_to_chart_median_s * 1e3:.0f} ms, p95"
                f" {self.teacher_key_to_chart_p95_s * 1e3:.0f} ms {self.teacher_tab_error}",
            )
        lines += [f"  failure: {failure}" for failure in self.failures[:10]]
        return "\n".join(lines)


async def classroom(
    url: str,
    pids: list[int],
    *,
    label: str,
    sessions: int,
    interval: float,
    duration: float,
    ramp: float,
    ttl: float | None,
    timeout_s: float,
    values: str = "random",
    choices: int = 5,
    backends: list[str] | None = None,
    app_pids: list[int] | None = None,
    teacher_every_s: float | None = None,
) -> Report:
    """Run the class against ``url``; ``pids`` are the server processes to watch, ``app_pids``
    the app processes among them (default: all). With ``teacher_every_s``, a real browser tab
    is open as the teacher's (:class:`TeacherTab`).

    ``backends`` are the app processes' own URLs (default: ``url``). The teacher's tab before the
    class and the visitors after the TTL open each of them: every process imports the app on its
    first session, and drops its expired sessions only when its session store is written to.
    """
    for backend in backends or [url]:  # imports and caches in every process, as the teacher's tab
        warm = StreamlitSession(backend, timeout_s=timeout_s)
        await warm.open()
        await warm.rerun()
        for value in (0.1, 0.2, 0.3):
            await warm.set_slider("x0", value)
        await warm.close()
    app_pids = app_pids or pids
    teacher = None
    if teacher_every_s:
        teacher = TeacherTab(url, teacher_every_s)
        teacher.start()
        await asyncio.to_thread(teacher.ready.wait, 120)
    await asyncio.sleep(1.0)
    rss_before = rss_mb(pids)
    load_start = os.getloadavg()
    app_cpu_before = cpu_seconds(app_pids)

    logs = [StudentLog() for _ in range(sessions)]
    closing = asyncio.Event()
    now = time.perf_counter()
    drive_from = now + ramp + 1.0
    drive_until = drive_from + duration
    tasks = [
        asyncio.create_task(
            student(
                index,
                url,
                start_at=now + ramp * index / max(1, sessions),
                drive_from=drive_from,
                drive_until=drive_until,
                interval=interval,
                timeout_s=timeout_s,
                values=slider_values(values, choices),
                log=log,
                closing=closing,
            )
        )
        for index, log in enumerate(logs)
    ]
    await asyncio.sleep(max(0.0, drive_from - time.perf_counter()))
    sampler = Sampler(pids)
    sampling = asyncio.create_task(sampler.run())
    cpu_start, drive_start = cpu_seconds(pids), time.perf_counter()
    app_cpu_start = cpu_seconds(app_pids)
    client_cpu_start = time.process_time()
    if teacher:
        teacher.pressing.set()
    await asyncio.sleep(max(0.0, drive_until - time.perf_counter()))
    if teacher:
        teacher.pressing.clear()
    # let the last reruns end (bounded by the rerun timeout)
    settle_until = time.perf_counter() + timeout_s
    while time.perf_counter() < settle_until and any(log.in_flight for log in logs):
        await asyncio.sleep(0.05)
    cpu_used, drive_wall = cpu_seconds(pids) - cpu_start, time.perf_counter() - drive_start
    nginx_cpu = cpu_used - (cpu_seconds(app_pids) - app_cpu_start)
    client_cpu = time.process_time() - client_cpu_start
    sampling.cancel()
    await asyncio.sleep(1.0)
    rss_open = rss_mb(pids)
    closing.set()
    await asyncio.gather(*tasks, return_exceptions=True)
    app_cpu_stay = cpu_seconds(app_pids) - app_cpu_before
    if teacher:
        teacher.done.set()
        await asyncio.to_thread(teacher.join, 60)
    await asyncio.sleep(2.0)
    rss_closed = rss_mb(pids)
    rss_ttl = None
    if ttl is not None:
        await asyncio.sleep(ttl + 2.0)
        # two later visitors: the first one's leaving is a write to the session store, which
        # drops the expired sessions; the second one's page load comes after the app's
        # memory-release interval (sdofweb.app.ui.RELEASE_INTERVAL_S)
        for pause_s in (0.0, RELEASE_PAUSE_S):
            await asyncio.sleep(pause_s)
            for backend in backends or [url]:
                probe = StreamlitSession(backend, timeout_s=timeout_s)
                await probe.open()
                await probe.rerun()
                await probe.close()
        await asyncio.sleep(3.0)
        rss_ttl = rss_mb(pids)

    latencies = [x for log in logs for x in log.latencies_s]
    page_loads = [log.page_load_s for log in logs if log.page_load_s is not None]
    failures = [f"session {i}: {f}" for i, log in enumerate(logs) for f in log.failures]
    failures += [f"session {i}: never loaded" for i, log in enumerate(logs) if not log.page_load_s]
    scheduled = sum(log.scheduled for log in logs)
    pressed = teacher.key_to_chart_s if teacher else []
    return Report(
        label=label,
        sessions=sessions,
        values=values if values == "random" else f"{choices} {values}",
        interval_s=interval,
        duration_s=duration,
        reruns_scheduled=scheduled,
        reruns_completed=len(latencies),
        moves_failed=scheduled - len(latencies),
        moves_not_sent=sum(log.scheduled - log.sent for log in logs),
        failures=failures,
        page_load_median_s=statistics.median(page_loads) if page_loads else float("nan"),
        page_load_max_s=max(page_loads, default=float("nan")),
        latency_median_s=statistics.median(latencies) if latencies else float("nan"),
        latency_p95_s=_percentile(latencies, 0.95),
        latency_p99_s=_percentile(latencies, 0.99),
        latency_max_s=max(latencies, default=float("nan")),
        reruns_per_s=len(latencies) / drive_wall,
        cpu_percent_mean=100.0 * cpu_used / drive_wall,
        cpu_seconds_per_rerun=cpu_used / max(1, len(latencies)),
        app_cpu_seconds_per_rerun=app_cpu_stay / max(1, len(latencies) + len(pressed)),
        nginx_cpu_percent=100.0 * nginx_cpu / drive_wall,
        rss_before_mb=rss_before,
        rss_sessions_open_mb=rss_open,
        rss_peak_mb=max(sampler.rss, default=rss_open),
        rss_after_close_mb=rss_closed,
        rss_after_ttl_mb=rss_ttl,
        per_session_mb=(rss_open - rss_before) / sessions,
        load_average_start=load_start,
        load_average=os.getloadavg(),
        client_cpu_percent=100.0 * client_cpu / drive_wall,
        teacher_tab_presses=len(pressed),
        teacher_key_to_chart_median_s=statistics.median(pressed) if pressed else float("nan"),
        teacher_key_to_chart_p95_s=_percentile(pressed, 0.95),
        teacher_tab_error=teacher.error if teacher else "",
    )


# -- servers the bench starts ---------------------------------------------------------------


def _ttl_flags(ttl: float) -> tuple[str, ...]:
    return ("--server.disconnectedSessionTTL", str(int(ttl)))


def start_single(ttl: float, stack: list) -> tuple[str, list[int], list[str], list[int]]:
    """One app process with the production configuration; its URL and pid."""
    port = serve.free_port()
    process = serve.start_app(
        port,
        flags=serve.streamlit_flags(serve.load_config()),
        cookie_secret="bench",
        extra_flags=_ttl_flags(ttl),
    )

    stack.append(lambda: serve.stop_processes(process))
    url = f"http://127.0.0.1:{port}"
    serve.wait_healthy(url, process, serve.HEALTH_TIMEOUT_S)
    return url, [process.pid], [url], [process.pid]


def start_deployment(
    processes: int, ttl: float, stack: list
) -> tuple[str, list[int], list[str], list[int]]:
    """K app processes behind nginx: the URL, the pids of the apps and nginx, the apps' URLs,
    the apps' pids."""
    deployment = serve.Deployment(
        processes=processes, port=serve.free_port(), extra_flags=_ttl_flags(ttl)
    )
    stack.append(deployment.stop)
    deployment.start()
    nginx_pid = deployment.pids()["nginx"]
    children = Path(f"/proc/{nginx_pid}/task/{nginx_pid}/children")
    nginx_pids = [nginx_pid, *map(int, children.read_text().split())]
    backends = [f"http://127.0.0.1:{port}" for port in deployment.app_ports]
    apps = deployment.app_pids()
    return deployment.url, apps + nginx_pids, backends, apps


def _parse_args(argv: list[str] | None) -> argparse.Namespace:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--sessions", type=int, default=60, help="sessions (students)")
    parser.add_argument("--interval", type=float, default=2.0, help="s between slider moves")
    parser.add_argument("--duration", type=float, default=60.0, help="s of slider moves")
    parser.add_argument("--ramp", type=float, default=10.0, help="s over which sessions open")
    parser.add_argument("--url", help="drive this server instead of starting one")
    parser.add_argument("--pid", type=int, action="append", default=[], help="server pid (--url)")
    parser.add_argument(
        "--processes",
        type=int,
        default=0,
        help="also run against K app processes behind nginx (deploy/serve.py) and print the gain",
    )
    parser.add_argument(
        "--ttl",
        type=float,
        default=10.0,
        help="server.disconnectedSessionTTL (s) for servers the bench starts; with --url, the "
        "server's own TTL to wait for (negative: do not wait)",
    )
    parser.add_argument(
        "--values",
        choices=("random", "teacher"),
        default="random",
        help="each move goes to a random value of the slider's grid (every student's chart is "
        "new), or to one of --choices values the teacher names (students share charts)",
    )
    parser.add_argument("--choices", type=int, default=5, help="values per slider (teacher)")
    parser.add_argument("--timeout", type=float, default=30.0, help="s one rerun may take")
    parser.add_argument(
        "--teacher-tab",
        action="store_true",
        help="keep a real Chromium tab open as the teacher's, pressing a key on a slider",
    )
    parser.add_argument(
        "--teacher-every", type=float, default=3.0, help="s between the teacher tab's presses"
    )
    parser.add_argument(
        "--only-deployment",
        action="store_true",
        help="with --processes, run against the K processes behind nginx only",
    )
    parser.add_argument("--hard-cap", type=float, help="s after which the run is ended")
    parser.add_argument("--json", type=Path, help="write the figures to this file")
    return parser.parse_args(argv)


def _gain(one: Report, many: Report) -> str:
    return (
        f"== gain of {many.label} over {one.label}: p95 {one.latency_p95_s * 1e3:.0f} ->"
        f" {many.latency_p95_s * 1e3:.0f} ms ({one.latency_p95_s / many.latency_p95_s:.2f}x),"
        f" median {one.latency_median_s * 1e3:.0f} -> {many.latency_median_s * 1e3:.0f} ms"
        f" ({one.latency_median_s / many.latency_median_s:.2f}x), reruns completed"
        f" {one.reruns_completed} -> {many.reruns_completed}"
    )


def main(argv: list[str] | None = None) -> int:
    """Run the bench; see the module docstring."""
    args = _parse_args(argv)
    ttl = None if args.ttl < 0 else args.ttl
    runs = 1 + (args.processes > 0) - (args.processes > 0 and args.only_deployment)
    per_run = args.ramp + args.duration + 3 * args.timeout + (ttl or 0) + RELEASE_PAUSE_S + 30
    hard_cap = args.hard_cap or runs * per_run + 120

    def _cap(signum, frame):
        raise HardCapReached(f"hard time cap of {hard_cap:.0f} s reached")

    signal.signal(signal.SIGALRM, _cap)
    signal.setitimer(signal.ITIMER_REAL, hard_cap)
    # last resort if cleanup itself hangs: end the process 30 s after the cap
    last_resort = threading.Timer(hard_cap + 30, os._exit, args=(2,))
    last_resort.daemon = True
    last_resort.start()
    cleanup: list = []
    reports: list[Report] = []
    kwargs = dict(
        sessions=args.sessions,
        interval=args.interval,
        duration=args.duration,
        ramp=args.ramp,
        timeout_s=args.timeout,
        values=args.values,
        choices=args.choices,
        teacher_every_s=args.teacher_every if args.teacher_tab else None,
    )

    def run(url, pids, backends, app_pids, label) -> None:
        kwargs.update(label=label, ttl=ttl, backends=backends, app_pids=app_pids)
        reports.append(asyncio.run(classroom(url, pids, **kwargs)))
        print(reports[-1].text(), flush=True)

    try:
        if args.url:
            run(args.url, args.pid, [args.url], args.pid, f"server at {args.url}")
        elif not (args.processes and args.only_deployment):
            run(*start_single(ttl or 0, cleanup), "one app process")
        if args.processes and not args.url:
            while cleanup:
                cleanup.pop()()
            started = start_deployment(args.processes, ttl or 0, cleanup)
            run(*started, f"{args.processes} app processes behind nginx")
            if len(reports) == 2:
                print(_gain(reports[0], reports[1]), flush=True)
    except HardCapReached as error:
        print(f"bench stopped: {error}", file=sys.stderr)
        return 2
    finally:
        signal.setitimer(signal.ITIMER_REAL, 0)
        for stop in reversed(cleanup):
            stop()
        if args.json:
            args.json.write_text(json.dumps([asdict(report) for report in reports], indent=2))
        last_resort.cancel()
    return 0 if all(report.all_completed for report in reports) else 1


if __name__ == "__main__":
    sys.exit(main())
