"""A class of N students on the class store: joining, answering, and the teacher's dashboard.

Each of P worker processes (as the app's K processes would) opens the same database and plays
N/P students: every student joins, then sends one try (right, a usual mistake or nonsense, in
turn) at a random moment within the answering window; meanwhile the main process reads the
dashboard as the teacher's page does: the class's stamp every second, the summary when the stamp
moved. Printed: the time of a join and of a try (median, p95, max), the dashboard's read time
(stamp and summary) and how far it lagged behind the last try, the CPU seconds
per try (workers and dashboard), and the load average beside them. The database is a SQLite
file (the default) or a PostgreSQL URL given with ``--url``.

    python bench/class_store.py --students 300 --processes 2 --window 30

With ``--through-app`` the class goes through the deployment instead (``deploy/serve.py``: K app
processes behind nginx, one SQLite file): each student is a real Streamlit session over the
websocket (``bench/streamlit_session.py``, as a browser speaks it) that opens the student link
``/classroom?code=...``, presses "Join the class", reruns the page's class watch every 2 s as the
browser does (the fragment's ``run_every``), and at its moment types its answer and presses "Send my
answer"; the teacher is a session on the same page, signed in with the teacher key, whose dashboard
reruns every second (its ``run_every``) and whose "Tries" count is read at each rerun. Printed: join
and answer times (median, p95, max; an answer's time is from the press to the page's "1 try sent"),
how long after a try was stored the dashboard showed it (median, p95, max), every try stored or not,
the app processes' CPU per answer from ``/proc`` (the whole class, joins and watches included), and
the CPU of the dashboard per answer: a dashboard refresh's CPU, measured with the teacher's session
alone on the processes after the class (less the processes' idle CPU), times the class's refreshes
(from the first join to the end), divided by the answers. Exit status 1 when a try is missing, a
student failed, or the dashboard lagged more than 2 s behind a try.

    python bench/class_store.py --through-app --students 300 --processes 2 --join 60 --window 30
"""

from __future__ import annotations

import argparse
import asyncio
import json
import math
import multiprocessing
import os
import random
import resource
import statistics
import sys
import tempfile
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from sdofweb.app import classroom
from sdofweb.app.classroom import ClassStore
from sdofweb.app.content.exercises import make_exercise

KEY = "bench key"


def _answers(number: int) -> list[str]:
    config = make_exercise("natural_frequency", 1).config
    omega = math.sqrt(config.k / config.m)
    period = 2 * math.pi / omega
    return [
        [f"{omega:.4f}", f"{period:.4f}"],  # right
        [f"{omega * omega:.4f}", f"{period:.4f}"],  # k/m: square root forgotten
        ["banana", "soon"],  # nonsense
    ][number % 3]


def _play(
    url: str,
    code: str,
    question: int,
    numbers: list[int],
    join_s: float,
    window_s: float,
    start: float,
    out,
) -> None:
    store = ClassStore(url)
    rng = random.Random(numbers[0])
    joins, students = [], []
    for index, number in enumerate(numbers):  # spread over the joining time
        time.sleep(max(0.0, start + join_s * index / len(numbers) - time.time()))
        began = time.perf_counter()
        students.append((number, store.join(code, f"s{number}")))
        joins.append(time.perf_counter() - began)
    answer_start = start + join_s
    moments = sorted((answer_start + rng.uniform(0, window_s), n, s) for n, s in students)
    tries = []
    for moment, number, student in moments:
        time.sleep(max(0.0, moment - time.time()))
        began = time.perf_counter()
        store.answer(student.id, question, _answers(number))
        tries.append(time.perf_counter() - began)
    usage = resource.getrusage(resource.RUSAGE_SELF)
    out.put((joins, tries, usage.ru_utime + usage.ru_stime))
    store.engine.dispose()


def _quantiles(values: list[float]) -> str:
    ordered = sorted(values)
    p95 = ordered[min(len(ordered) - 1, int(0.95 * len(ordered)))]
    median = statistics.median(ordered)
    return f"median {median * 1e3:.1f} ms, p95 {p95 * 1e3:.1f} ms, max {ordered[-1] * 1e3:.1f} ms"


# -- the class through nginx and Streamlit --------------------------------------------------

#: What the Class page says once a student's first try is stored.
FIRST_TRY = "1 try sent; every one is kept."
#: How far the dashboard may lag behind a stored try (it looks at the class every second).
DASHBOARD_BOUND_S = 2.0


def _quantile(values: list[float], q: float) -> float:
    ordered = sorted(values)
    return ordered[min(len(ordered) - 1, int(q * len(ordered)))] if ordered else float("nan")


async def _student(url, code, number, join_at, answer_at, end_at, timeout_s, seen) -> None:
    """One student: join at ``join_at``, watch, answer at ``answer_at``, watch until ``end_at``
    (``time.time()`` seconds); what happened goes into ``seen`` (a dict of lists)."""
    from streamlit_session import StreamlitSession

    await asyncio.sleep(max(0.0, join_at - time.time()))
    session = StreamlitSession(url, timeout_s=timeout_s)
    session.page_name, session.query_string = "classroom", f"code={code}"
    try:
        began = time.perf_counter()
        await session.open()
        if not (await session.rerun()).ok:
            raise RuntimeError("the student link's page did not run")
        if not (await session.press("Join the class")).ok or "student=" not in session.query_string:
            raise RuntimeError(f"not joined: {session.query_string}")
        seen["join_s"].append(time.perf_counter() - began)
        answered = False
        while time.time() < end_at:
            if not answered and time.time() >= answer_at:
                question = next(k for k in session.widgets if k.startswith("class-"))
                stem = question.rsplit("-", 1)[0]
                for index, text in enumerate(_answers(number)):
                    session.set_text(f"{stem}-{index}", text)
                began = time.perf_counter()
                run = await session.press("Send my answer")
                stored_at = time.time()
                if not run.ok or FIRST_TRY not in session.captions:
                    raise RuntimeError(f"the try was not confirmed: {session.captions}")
                seen["answer_s"].append(time.perf_counter() - began)
                seen["stored_at"].append(stored_at)
                answered = True
                continue
            interval = min(session.auto_reruns.values(), default=2.0)
            wake = time.time() + interval
            if not answered:
                wake = min(wake, answer_at)
            await asyncio.sleep(max(0.0, min(wake, end_at) - time.time()))
            if time.time() >= end_at or (not answered and time.time() >= answer_at):
                continue
            for fragment in list(session.auto_reruns):
                began = time.perf_counter()
                if not (await session.rerun(fragment_id=fragment, auto=True)).ok:
                    raise RuntimeError("the class watch did not run")
                seen["watch_s"].append(time.perf_counter() - began)
    except Exception as failed:  # every failure is counted, and the class goes on
        seen["failures"].append(f"student {number}: {type(failed).__name__}: {failed}")
    finally:
        await session.close()


async def _teacher(url, code, key, until, timeout_s, shown, ready=None) -> None:
    """The teacher's dashboard: sign in, reopen the class, rerun the dashboard as the browser
    does until ``until``; ``shown`` gets (time, tries shown, rerun seconds) at each refresh,
    and ``ready()`` is called once the dashboard is drawn."""
    from streamlit_session import StreamlitSession

    session = StreamlitSession(url, timeout_s=timeout_s)
    session.page_name = "classroom"
    await session.open()
    for _ in range(3):  # a fresh process may first draw the start page (see ui.shell.ensure)
        await session.rerun()
        if "Sign in as the teacher" in session.buttons:
            break
    session.set_text("teacher_key_typed", key)
    signed_in = await session.press("Sign in as the teacher")
    for _ in range(3):  # the sign-in's own rerun may draw the start page: open the Class page
        if f"Class {code}" in session.buttons:
            break
        signed_in = await session.rerun()
    if f"Class {code}" not in session.buttons:
        raise RuntimeError(
            f"the teacher could not reopen class {code}: {signed_in.exceptions}, "
            f"{session.captions}, buttons {sorted(session.buttons)}"
        )
    await session.press(f"Class {code}")
    if ready is not None:
        ready()
    try:
        while time.time() < until:
            interval = min(session.auto_reruns.values(), default=2.0)
            await asyncio.sleep(interval)
            for fragment in list(session.auto_reruns):
                began = time.perf_counter()
                run = await session.rerun(fragment_id=fragment, auto=True)
                if run.ok and "Tries" in session.metrics:
                    shown.append(
                        (time.time(), int(session.metrics["Tries"]), time.perf_counter() - began)
                    )
    finally:
        await session.close()


def through_the_app(args) -> int:
    """Play the class through a deployment of ``args.processes`` app processes; 0 if every
    try was stored and shown on the dashboard within 2 s, else 1."""
    sys.path[:0] = [str(Path(__file__).resolve().parents[1] / "deploy"), str(Path(__file__).parent)]
    import serve
    from classroom import cpu_seconds

    folder = Path(tempfile.mkdtemp(prefix="sdofweb-bench-class-app-"))
    folder.chmod(0o755)
    database = f"sqlite:///{folder / 'classroom.sqlite3'}"
    os.environ[classroom.DATABASE_ENV] = database  # the app processes inherit it
    os.environ[classroom.TEACHER_KEY_ENV] = KEY
    deployment = serve.Deployment(
        processes=args.processes, port=serve.free_port(), run_dir=folder / "run"
    )
    loads = [Path("/proc/loadavg").read_text().split()[0]]
    try:
        deployment.start()
        store = ClassStore(database)
        started = store.start_session(KEY)
        store.push_exercise(started.code, started.token, "natural_frequency", 1)
        pids = deployment.app_pids()

        async def warm(port: int) -> None:  # a process's first run differs (ui.shell.ensure)
            from streamlit_session import StreamlitSession

            visitor = StreamlitSession(f"http://127.0.0.1:{port}", timeout_s=args.timeout)
            visitor.page_name = "classroom"
            await visitor.open()
            await visitor.rerun()
            await visitor.close()

        for port in deployment.app_ports:
            asyncio.run(warm(port))
        seen = {"join_s": [], "answer_s": [], "watch_s": [], "stored_at": [], "failures": []}
        shown: list[tuple[float, int, float]] = []
        rng = random.Random(1)
        start = time.time() + 3.0
        answer_from = start + args.join
        end = answer_from + args.window + 3.0

        async def the_class() -> None:
            teacher = asyncio.create_task(
                _teacher(deployment.url, started.code, KEY, end, args.timeout, shown)
            )
            await asyncio.gather(
                *(
                    _student(
                        deployment.url,
                        started.code,
                        number,
                        start + args.join * number / args.students,
                        answer_from + rng.uniform(0, args.window),
                        end,
                        args.timeout,
                        seen,
                    )
                    for number in range(args.students)
                )
            )
            await teacher

        cpu_before, own_before = cpu_seconds(pids), time.process_time()
        asyncio.run(the_class())
        class_cpu = cpu_seconds(pids) - cpu_before
        own_cpu = time.process_time() - own_before
        loads.append(Path("/proc/loadavg").read_text().split()[0])
        # the dashboard's own cost: the teacher alone, then nobody, for the same time
        alone: list[tuple[float, int, float]] = []
        quiet_s = args.dashboard_alone
        at_ready: list[tuple[float, float]] = []
        asyncio.run(
            _teacher(
                deployment.url,
                started.code,
                KEY,
                time.time() + quiet_s + 5.0,  # signing in takes a few seconds of it
                args.timeout,
                alone,
                lambda: at_ready.append((time.time(), cpu_seconds(pids))),
            )
        )
        teacher_cpu = cpu_seconds(pids) - at_ready[0][1]
        teacher_s = time.time() - at_ready[0][0]
        cpu_before, idle_began = cpu_seconds(pids), time.time()
        time.sleep(quiet_s)
        idle_cpu_per_s = (cpu_seconds(pids) - cpu_before) / (time.time() - idle_began)
        summary = store.summary(started.code, started.token)
        store.engine.dispose()
    finally:
        deployment.stop()
    refresh_cpu = max(0.0, teacher_cpu - idle_cpu_per_s * teacher_s) / max(1, len(alone))
    stored = sorted(seen["stored_at"])
    lags = []
    for count, at in enumerate(stored, start=1):
        later = [when for when, tries, _ in shown if when >= at and tries >= count]
        lags.append(min(later) - at if later else float("inf"))
    answers = max(1, len(stored))
    report = {
        "students": args.students,
        "processes": args.processes,
        "join_window_s": args.join,
        "answer_window_s": args.window,
        "joined": len(seen["join_s"]),
        "answered": len(stored),
        "failures": seen["failures"],
        "stored_tries": summary.tries,
        "stored_answered": summary.answered,
        "join_s": [
            statistics.median(seen["join_s"] or [math.nan]),
            _quantile(seen["join_s"], 0.95),
            max(seen["join_s"], default=math.nan),
        ],
        "answer_s": [
            statistics.median(seen["answer_s"] or [math.nan]),
            _quantile(seen["answer_s"], 0.95),
            max(seen["answer_s"], default=math.nan),
        ],
        "watch_s": [
            statistics.median(seen["watch_s"] or [math.nan]),
            _quantile(seen["watch_s"], 0.95),
        ],
        "dashboard_lag_s": [
            statistics.median(lags or [math.nan]),
            _quantile(lags, 0.95),
            max(lags, default=math.nan),
        ],
        "dashboard_refreshes": len(shown),
        "bench_cpu_s": own_cpu,
        "app_cpu_per_answer_s": class_cpu / answers,
        "dashboard_refresh_cpu_s": refresh_cpu,
        "dashboard_cpu_per_answer_s": refresh_cpu * len(shown) / answers,
        "load_average": loads,
    }
    print(
        f"through the deployment: {args.students} students on K = {args.processes} behind nginx, "
        f"joining over {args.join:.0f} s, answering within {args.window:.0f} s; load average "
        f"{loads[0]} -> {loads[1]} on {os.cpu_count()} cores"
    )
    print(
        f"joined {report['joined']} of {args.students}: " + _quantiles(seen["join_s"] or [math.nan])
    )
    print(
        f"answered {len(stored)} (press to '1 try sent'): "
        + _quantiles(seen["answer_s"] or [math.nan])
    )
    print(
        f"stored: {summary.tries} tries from {summary.answered} students (expected {args.students})"
    )
    print(
        f"dashboard: {len(shown)} refreshes; a stored try shown after "
        + _quantiles([lag for lag in lags if math.isfinite(lag)] or [math.nan])
        + f"; {sum(not math.isfinite(lag) for lag in lags)} never shown"
    )
    print(
        f"CPU (app processes, /proc): {report['app_cpu_per_answer_s'] * 1e3:.0f} ms per answer for "
        f"the whole class (joins and watches included); the dashboard "
        f"{refresh_cpu * 1e3:.1f} ms a refresh, {report['dashboard_cpu_per_answer_s'] * 1e3:.2f} "
        f"ms per answer"
    )
    print(
        f"the bench's own CPU during the class: {own_cpu:.1f} s "
        f"({own_cpu / (end - start) * 100:.0f} % of one core; on the same machine it competes "
        "with the app processes)"
    )
    for failure in seen["failures"][:10]:
        print(f"failure: {failure}")
    if args.json:
        Path(args.json).write_text(json.dumps(report, indent=2, default=str))
    complete = summary.tries == args.students and not seen["failures"]
    return 0 if complete and max(lags, default=0.0) <= DASHBOARD_BOUND_S else 1


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--students", type=int, default=300)
    parser.add_argument("--processes", type=int, default=2)
    parser.add_argument("--join", type=float, default=20.0, help="joining time, s")
    parser.add_argument("--window", type=float, default=30.0, help="answering window, s")
    parser.add_argument("--url", default=None, help="database URL (default: a new SQLite file)")
    parser.add_argument(
        "--through-app",
        action="store_true",
        help="through nginx and Streamlit (deploy/serve.py with --processes app processes)",
    )
    parser.add_argument("--timeout", type=float, default=60.0, help="seconds a rerun may take")
    parser.add_argument("--json", help="write the figures of --through-app to this file")
    parser.add_argument(
        "--dashboard-alone",
        type=float,
        default=10.0,
        help="seconds of the teacher's dashboard alone after the class (its CPU per refresh)",
    )
    args = parser.parse_args()
    if args.through_app:
        sys.exit(through_the_app(args))
    folder = tempfile.mkdtemp(prefix="sdofweb-bench-class-")
    url = args.url or f"sqlite:///{Path(folder) / 'classroom.sqlite3'}"
    store = ClassStore(url)
    started = store.start_session(KEY)
    question = store.push_exercise(started.code, started.token, "natural_frequency", 1)
    out = multiprocessing.Queue()
    numbers = list(range(args.students))
    start = time.time() + 2.0
    workers = [
        multiprocessing.Process(
            target=_play,
            args=(
                url,
                started.code,
                question,
                numbers[i :: args.processes],
                args.join,
                args.window,
                start,
                out,
            ),
        )
        for i in range(args.processes)
    ]
    for worker in workers:
        worker.start()
    reads, summaries, stamp = [], 0, None
    dashboard_cpu = time.process_time()
    end = start + args.join + args.window + 5.0
    while time.time() < end:
        began = time.perf_counter()
        moved = store.dashboard_stamp(started.code)
        if moved != stamp:
            stamp = moved
            store.summary(started.code, started.token)
            summaries += 1
        reads.append(time.perf_counter() - began)
        time.sleep(1.0)
    dashboard_cpu = time.process_time() - dashboard_cpu
    results = [out.get() for _ in workers]
    for worker in workers:
        worker.join()
    began = time.perf_counter()
    summary = store.summary(started.code, started.token)
    final_read = time.perf_counter() - began
    joins = [t for r in results for t in r[0]]
    tries = [t for r in results for t in r[1]]
    worker_cpu = sum(r[2] for r in results)
    expected_right = len([n for n in numbers if n % 3 == 0])
    print(
        f"database: {url.split('://')[0]}, {args.students} students in {args.processes} "
        f"processes, joining over {args.join:.0f} s, answering within {args.window:.0f} s"
    )
    print(
        f"load average at the end: {Path('/proc/loadavg').read_text().split()[:3]}, "
        f"cores: {os.cpu_count()}"
    )
    print(f"join: {_quantiles(joins)}")
    print(f"try (judged and stored): {_quantiles(tries)}")
    print(
        f"dashboard read ({len(reads)} looks every second, {summaries} summaries): "
        f"{_quantiles(reads)}; "
        f"after the last try: {final_read * 1e3:.1f} ms"
    )
    print(
        f"stored: {summary.joined} joined, {summary.answered} answered, {summary.tries} tries, "
        f"{summary.latest['right']} right (expected {expected_right}), mistakes {summary.mistakes}"
    )
    print(
        f"CPU per try: workers {worker_cpu / len(tries) * 1e3:.1f} ms (join included), "
        f"dashboard {dashboard_cpu / len(tries) * 1e3:.2f} ms"
    )
    store.engine.dispose()


if __name__ == "__main__":
    main()
