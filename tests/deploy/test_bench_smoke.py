"""A short smoke run of the classroom load bench: three sessions for three seconds, one process,
and the two visitors after a 1 s session TTL."""

import json
import subprocess
import sys
from pathlib import Path

REPO = Path(__file__).resolve().parents[2]


def test_classroom_bench_runs_a_tiny_class_and_stops_by_itself(tmp_path):
    figures = tmp_path / "figures.json"
    run = subprocess.run(
        [
            sys.executable,
            str(REPO / "bench" / "classroom.py"),
            "--sessions",
            "3",
            "--interval",
            "1",
            "--duration",
            "3",
            "--ramp",
            "1",
            "--ttl",
            "1",
            "--timeout",
            "20",
            "--hard-cap",
            "90",
            "--json",
            str(figures),
        ],
        capture_output=True,
        text=True,
        timeout=120,
        cwd=REPO,
    )
    assert run.returncode == 0, run.stdout + run.stderr
    (report,) = json.loads(figures.read_text())
    assert report["sessions"] == 3 and report["failures"] == []
    assert report["reruns_completed"] == report["reruns_scheduled"] >= 6
    assert report["moves_failed"] == 0
    assert 0 < report["latency_median_s"] <= report["latency_p95_s"] <= report["latency_p99_s"]
    assert report["latency_p99_s"] <= report["latency_max_s"]
    assert report["rss_before_mb"] > 10 and report["cpu_seconds_per_rerun"] > 0
    # the app process's own CPU over the class's stay (page loads too) is at least the drive's
    assert report["app_cpu_seconds_per_rerun"] >= report["cpu_seconds_per_rerun"] > 0
    assert report["rss_after_ttl_mb"] > 10  # the visitors after the TTL came and went
    assert "reruns completed" in run.stdout


def test_a_move_that_never_completed_is_a_failure(tmp_path):
    """Moves every 20 ms, far faster than a rerun: most are never sent (the student's previous
    move is still running). The bench printed "failures: 0" for them; each is a failure now."""
    figures = tmp_path / "figures.json"
    run = subprocess.run(
        [
            sys.executable,
            str(REPO / "bench" / "classroom.py"),
            *("--sessions", "2", "--interval", "0.02", "--duration", "2", "--ramp", "1"),
            *("--ttl", "-1", "--timeout", "20", "--hard-cap", "90", "--json", str(figures)),
        ],
        capture_output=True,
        text=True,
        timeout=120,
        cwd=REPO,
    )
    (report,) = json.loads(figures.read_text())
    missed = report["reruns_scheduled"] - report["reruns_completed"]
    assert missed > 0 and report["moves_failed"] == missed
    assert f"failures: {missed} moves did not complete" in run.stdout
    assert run.returncode == 1
