"""deploy/watch.py's judgement of an app process: hung (killed soon), busy (spared), gone."""

from __future__ import annotations

import math
import os
import sys
import time
from pathlib import Path

import pytest
from hypothesis import given
from hypothesis import strategies as st

sys.path.insert(0, str(Path(__file__).resolve().parents[2] / "deploy"))

import watch


def _silence(cpu_per_probe_s: float, probes: int, pid: int = 7) -> list[str]:
    """Verdicts of ``probes`` unanswered probes of PROBE_TIMEOUT_S each, back to back, the
    process using ``cpu_per_probe_s`` of CPU during each."""
    verdict = watch.Verdict()
    out = []
    for n in range(probes):
        started = n * watch.PROBE_TIMEOUT_S
        out.append(
            verdict.observe(
                pid, False, started, started + watch.PROBE_TIMEOUT_S, cpu_per_probe_s * (n + 1)
            )
        )
    return out


def test_a_process_that_answers_is_left_alone():
    verdict = watch.Verdict()
    assert verdict.observe(7, True, 0.0, 0.01, 0.0) == "ok"
    assert verdict.silent_since is None


def test_a_stopped_process_is_hung_after_two_silent_seconds():
    assert _silence(0.0, 2) == ["waiting", "stalled"]


def test_a_busy_process_is_spared_until_thirty_silent_seconds():
    """A process serving a class uses a core's worth of CPU while it answers late."""
    verdicts = _silence(0.5, 31)
    assert set(verdicts[:29]) == {"waiting"}
    assert verdicts[29] == "unresponsive"  # the 30th probe ends 30 s after the silence began


def test_an_answer_or_a_new_pid_starts_the_count_again():
    verdict = watch.Verdict()
    assert verdict.observe(7, False, 0.0, 1.0, 0.0) == "waiting"
    assert verdict.observe(7, True, 1.0, 1.1, 0.0) == "ok"
    assert verdict.observe(7, False, 1.1, 2.1, 0.0) == "waiting"  # 1 s of silence, not 2.1
    assert verdict.observe(8, False, 2.1, 3.1, 0.0) == "waiting"  # restarted: a new process


def test_a_process_that_is_gone_counts_as_stalled():
    verdict = watch.Verdict()
    verdict.observe(7, False, 0.0, 1.0, 1.0)
    assert verdict.observe(7, False, 1.0, 2.0, math.nan) == "stalled"


@given(
    cpu=st.floats(0.0, 10.0),
    answered=st.lists(st.booleans(), min_size=1, max_size=40),
)
def test_nothing_is_killed_before_two_seconds_of_silence(cpu, answered):
    """Whatever the answers and CPU, a kill comes only after STALLED_S s without an answer."""
    verdict = watch.Verdict()
    silent_from = None
    for n, ok in enumerate(answered):
        started = n * watch.PROBE_TIMEOUT_S
        now = started + watch.PROBE_TIMEOUT_S
        silent_from = None if ok else (started if silent_from is None else silent_from)
        said = verdict.observe(7, ok, started, now, cpu * n)
        if said in ("stalled", "unresponsive"):
            assert now - silent_from >= watch.STALLED_S
            return


def test_cpu_seconds_reads_what_the_kernel_counts():
    deadline = time.process_time() + 0.3
    while time.process_time() < deadline:  # use some CPU
        pass
    times = os.times()
    assert watch.cpu_seconds(os.getpid()) == pytest.approx(times.user + times.system, abs=0.05)
    assert math.isnan(watch.cpu_seconds(2**22 + 12345))  # above pid_max: never a process
