"""A class of N students on the class store: joining, answering, and the teacher's dashboard.

Each of P worker processes (as the app's K processes would) opens the same database and plays
N/P students: every student joins, then sends one try (right, a usual mistake or nonsense, in
turn) at a random moment within the answering window; meanwhile the main process reads the
dashboard every 2 s as the teacher's page does. Printed: the time of a join and of a try (median,
p95, max), the dashboard's read time and how far it lagged behind the last try, the CPU seconds
per try (workers and dashboard), and the load average beside them. The database is a SQLite
file (the default) or a PostgreSQL URL given with ``--url``.

    python bench/class_store.py --students 300 --processes 2 --window 30
"""

from __future__ import annotations

import argparse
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


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--students", type=int, default=300)
    parser.add_argument("--processes", type=int, default=2)
    parser.add_argument("--join", type=float, default=20.0, help="joining time, s")
    parser.add_argument("--window", type=float, default=30.0, help="answering window, s")
    parser.add_argument("--url", default=None, help="database URL (default: a new SQLite file)")
    args = parser.parse_args()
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
    reads = []
    dashboard_cpu = time.process_time()
    end = start + args.join + args.window + 5.0
    while time.time() < end:
        began = time.perf_counter()
        store.summary(started.code, started.token)
        reads.append(time.perf_counter() - began)
        time.sleep(2.0)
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
        f"dashboard read ({len(reads)} reads, every 2 s): {_quantiles(reads)}; "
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
