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


# -- a process supervisord gives up on (FATAL), and whom everything runs as --------------------

import json  # noqa: E402
import pwd  # noqa: E402
import shutil  # noqa: E402
import subprocess  # noqa: E402
import tempfile  # noqa: E402
import xmlrpc.client  # noqa: E402

import serve  # noqa: E402


def _supervisord(folder: Path, programs: str, user: str | None = None) -> subprocess.Popen:
    """A real supervisord on ``folder``'s socket running ``programs`` (config sections)."""
    conf = folder / "supervisord.conf"
    conf.write_text(
        f"""[supervisord]
nodaemon=true
{f"user={user}" if user else ""}
logfile={folder / "supervisord.log"}
pidfile={folder / "supervisord.pid"}
childlogdir={folder}
[unix_http_server]
file={folder / "supervisor.sock"}
chmod=0700
[rpcinterface:supervisor]
supervisor.rpcinterface_factory = supervisor.rpcinterface:make_main_rpcinterface
{programs}"""
    )
    if user:
        for path in [folder, *folder.iterdir()]:
            shutil.chown(path, user, None)
    return subprocess.Popen(
        [sys.executable, "-m", "supervisor.supervisord", "-n", "-c", str(conf)],
        cwd=folder,
        stdout=subprocess.DEVNULL,
        stderr=(folder / "stderr.log").open("ab"),
    )


def _states(folder: Path, names: set[str], timeout_s: float = 20.0) -> dict[str, dict]:
    """supervisord's process info once every program of ``names`` left STARTING."""
    deadline = time.monotonic() + timeout_s
    while time.monotonic() < deadline:
        try:
            infos = {
                info["name"]: info
                for info in watch.supervisor_rpc(folder / "supervisor.sock").getAllProcessInfo()
            }
            if names <= set(infos) and all(
                infos[name]["statename"] not in ("STARTING", "BACKOFF") for name in names
            ):
                return infos
        except (OSError, xmlrpc.client.Error):
            pass
        time.sleep(0.2)
    raise AssertionError(f"supervisord did not settle within {timeout_s} s")


def test_a_fatal_process_is_reported_in_the_log_the_status_file_and_on_the_console(
    tmp_path, capsys
):
    """Before, a process supervisord gave up on was in watch.log only when started again, and
    nowhere a teacher looks."""
    supervisor = _supervisord(
        tmp_path,
        """[program:app-0]
command=/bin/false
startsecs=1
startretries=0
autorestart=false
[program:app-1]
command=/bin/sleep 60
""",
    )
    try:
        infos = _states(tmp_path, {"app-0", "app-1"})
        assert infos["app-0"]["statename"] == "FATAL"  # supervisord's own verdict
        status_path = tmp_path / watch.STATUS_FILE
        watch.watch(
            {"app-0": serve.free_port(), "app-1": serve.free_port()},
            tmp_path / "supervisor.sock",
            rounds=1,
            status_path=status_path,
        )
    finally:
        serve.stop_processes(supervisor)
    logged = capsys.readouterr().out
    assert "app-0 is FATAL" in logged and "Exited too quickly" in logged, logged
    status = json.loads(status_path.read_text())
    assert status["fatal"] == ["app-0"]
    assert status["processes"]["app-1"]["state"] == "RUNNING"
    assert status["processes"]["app-1"]["pid"] == infos["app-1"]["pid"]
    fatal, lines = serve.fatal_changes(status, set())
    assert fatal == {"app-0"} and len(lines) == 1
    assert "app-0 is FATAL" in lines[0] and "app-0.log" in lines[0]
    assert serve.fatal_changes(status, fatal) == (fatal, [])  # said once
    status["fatal"], status["processes"]["app-0"]["state"] = [], "RUNNING"
    assert serve.fatal_changes(status, fatal) == (set(), ["sdofweb: app-0 is RUNNING again"])


def test_nginx_serves_the_processes_state_to_this_machine_only():
    text = serve.nginx_config(
        [9001, 9002],
        listen="0.0.0.0",
        port=8080,
        run_dir=Path("/run/x"),
        static_dir=serve.streamlit_static_dir(),
        max_upload_mb=20,
    )
    block = text[text.index(f"location = {serve.PROCESSES_PATH} {{") :]
    block = block[: block.index("}")]
    assert "allow 127.0.0.1;" in block and "deny all;" in block
    assert f"alias /run/x/{watch.STATUS_FILE};" in block


@pytest.mark.parametrize(
    ("requested", "euid", "sudo_user", "expected"),
    [
        (None, 1000, None, None),  # a teacher's own account: nothing to switch
        (None, 0, "teacher", "teacher"),  # sudo python deploy/serve.py: back to the teacher
        ("sdofweb", 0, "teacher", "sdofweb"),
        ("root", 0, None, None),  # root only when named
    ],
)
def test_the_account_everything_runs_as(requested, euid, sudo_user, expected):
    assert serve.account_to_run_as(requested, euid, sudo_user) == expected


def test_root_is_refused_unless_named(tmp_path, monkeypatch, capsys):
    with pytest.raises(ValueError, match="--user"):
        serve.account_to_run_as(None, 0, None)
    with pytest.raises(ValueError, match="root"):
        serve.account_to_run_as("nobody", 1000, None)  # only root can switch
    monkeypatch.setattr(serve.os, "geteuid", lambda: 0)
    monkeypatch.delenv("SUDO_USER", raising=False)
    assert serve.main(["--run-dir", str(tmp_path / "run")]) == 2
    assert "started as root" in capsys.readouterr().err
    assert not (tmp_path / "run").exists()  # nothing written, nothing started
    # writing the folder only (an image's build step) is allowed: the service's account runs it
    assert serve.main(["--configure-only", "--run-dir", str(tmp_path / "run")]) == 0


def test_supervisord_is_told_to_switch_to_the_account(tmp_path):
    if os.geteuid() != 0:
        pytest.skip("only root can hand a folder to another account")
    run = serve.Deployment(processes=1, run_dir=tmp_path / "run", user="nobody")
    conf = run.configure()
    import configparser

    parsed = configparser.ConfigParser(interpolation=None)
    parsed.read(conf)
    assert parsed["supervisord"]["user"] == "nobody"
    owner = pwd.getpwnam("nobody").pw_uid
    assert all(path.stat().st_uid == owner for path in [run.run_dir, *run.run_dir.rglob("*")])
    plain = serve.Deployment(processes=1, run_dir=tmp_path / "plain")
    parsed = configparser.ConfigParser(interpolation=None)
    parsed.read(plain.configure())
    assert "user" not in parsed["supervisord"]


def _reachable_by_all(path: Path) -> bool:
    """Whether any account can reach ``path``: every folder above it searchable by all."""
    return all(folder.stat().st_mode & 0o001 for folder in path.resolve().parents)


def test_supervisord_and_its_programs_run_as_the_account():
    if os.geteuid() != 0:
        pytest.skip("only root can switch to another account")
    if not (_reachable_by_all(Path(sys.executable)) and _reachable_by_all(Path(watch.__file__))):
        pytest.skip(
            f"{sys.executable} or the repository lies in a folder another account cannot "
            "enter (e.g. /root): supervisord could not import itself once switched"
        )
    folder = Path(tempfile.mkdtemp(prefix="sdofweb-test-user-"))
    folder.chmod(0o755)
    supervisor = _supervisord(folder, "[program:app-0]\ncommand=/bin/sleep 60\n", user="nobody")
    try:
        infos = _states(folder, {"app-0"})
        nobody = pwd.getpwnam("nobody").pw_uid

        def uid(pid: int) -> int:
            line = next(
                row
                for row in Path(f"/proc/{pid}/status").read_text().splitlines()
                if row.startswith("Uid:")
            )
            return int(line.split()[2])  # effective

        assert uid(supervisor.pid) == nobody and uid(infos["app-0"]["pid"]) == nobody
    finally:
        serve.stop_processes(supervisor)
        shutil.rmtree(folder, ignore_errors=True)
