"""A short smoke run of the class bench through the deployment (``bench/class_store.py
--through-app``): two students join through nginx and Streamlit, answer, and the teacher's
dashboard shows both tries. Needs Debian's nginx (skipped with a message without it)."""

import json
import math
import os
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[2]


def test_the_class_bench_plays_a_tiny_class_through_the_deployment(tmp_path):
    if shutil.which("nginx") is None:
        if os.environ.get("SDOFWEB_REQUIRE_NGINX") == "1":
            pytest.fail("nginx is missing but SDOFWEB_REQUIRE_NGINX=1")
        pytest.skip("nginx not found: apt-get install -y nginx to run the deployment tests")
    figures = tmp_path / "figures.json"
    run = subprocess.run(
        [
            sys.executable,
            str(REPO / "bench" / "class_store.py"),
            "--through-app",
            *("--students", "2", "--processes", "2", "--join", "1", "--window", "2"),
            *("--dashboard-alone", "2", "--timeout", "30", "--json", str(figures)),
        ],
        capture_output=True,
        text=True,
        timeout=240,
        cwd=REPO,
    )
    assert figures.exists(), run.stdout + run.stderr
    report = json.loads(figures.read_text())
    assert report["failures"] == [], report
    assert report["joined"] == report["answered"] == 2
    assert report["stored_tries"] == report["stored_answered"] == 2  # read back from the database
    median, p95, worst = report["dashboard_lag_s"]
    assert 0 <= median <= p95 <= worst and math.isfinite(worst)  # both tries were shown
    assert report["dashboard_refreshes"] >= 2
    assert report["app_cpu_per_answer_s"] > 0 and report["dashboard_refresh_cpu_s"] >= 0
    assert "stored: 2 tries from 2 students" in run.stdout
    assert run.returncode == (0 if worst <= 2.0 else 1), run.stdout
