"""Watch every app process the way a student meets it, and have supervisord restart one that hangs.

    python deploy/watch.py --run-dir RUN_DIR app-0=PORT app-1=PORT ...

supervisord starts this program beside the app processes and nginx (``deploy/serve.py`` writes
it into ``supervisord.conf``). supervisord itself only sees a process exit: a process that is
alive but never answers (stopped, deadlocked, its event loop blocked) stays RUNNING, the kernel
still accepts connections on its port, and nginx keeps sending students to it. So every
:data:`PROBE_INTERVAL_S` this program asks each process's ``/_stcore/health`` on its loopback port,
with a :data:`PROBE_TIMEOUT_S` timeout, and reads the CPU time the process has used from
``/proc/PID/stat``. A process is killed (SIGKILL through supervisord, which starts it again at
once) when it has not answered for

- :data:`STALLED_S` seconds and used less than :data:`STALLED_CPU_S` of CPU meanwhile: it is
  not working, only hanging (a busy process answers late but keeps using CPU, and is spared); or
- :data:`UNRESPONSIVE_S` seconds whatever it did (a loop that never lets the server answer).

Killing closes its sockets: nginx sees its websockets end and passes each reconnecting browser to
another process (``proxy_next_upstream``), so a student on a hung process is moved within about
:data:`STALLED_S` plus a reconnect. A process supervisord gave up on (FATAL) is reported in this
program's log and started again every :data:`FATAL_RETRY_S` seconds.

After every round the state of each app process is written to ``status.json`` in the run folder
(:func:`write_status`): ``deploy/serve.py`` prints on its console when a process becomes FATAL
or runs again, and nginx serves the file to this machine only at ``/_sdofweb/processes``.
"""

from __future__ import annotations

import argparse
import concurrent.futures
import json
import os
import sys
import time
import urllib.request
import xmlrpc.client
from dataclasses import dataclass
from pathlib import Path

#: Seconds between two rounds of probes.
PROBE_INTERVAL_S = 0.5
#: Seconds a health probe may take; a process serving a class answers well within it (its
#: event loop answers health between reruns, which run on threads of their own).
PROBE_TIMEOUT_S = 1.0
#: Seconds without an answer, with (almost) no CPU used, after which a process is hung.
STALLED_S = 2.0
#: CPU seconds below which a process that does not answer is taken as doing nothing.
STALLED_CPU_S = 0.02
#: Seconds without an answer after which a process is killed even while it uses CPU.
UNRESPONSIVE_S = 30.0
#: Seconds between two attempts to start a process that supervisord marked FATAL.
FATAL_RETRY_S = 30.0
#: The file in the run folder that holds every app process's state (:func:`write_status`).
STATUS_FILE = "status.json"


def cpu_seconds(pid: int) -> float:
    """CPU time (user + system, seconds) process ``pid`` has used, from ``/proc/PID/stat``;
    ``nan`` when there is no such process."""
    try:
        stat = Path(f"/proc/{pid}/stat").read_text()
    except OSError:
        return float("nan")
    fields = stat.rsplit(")", 1)[1].split()  # after the command name, which may hold spaces
    return (int(fields[11]) + int(fields[12])) / os.sysconf("SC_CLK_TCK")


def answers(port: int, timeout_s: float = PROBE_TIMEOUT_S) -> bool:
    """Whether the app on ``127.0.0.1:port`` answers its health check ``ok`` within
    ``timeout_s`` seconds."""
    try:
        with urllib.request.urlopen(
            f"http://127.0.0.1:{port}/_stcore/health", timeout=timeout_s
        ) as reply:
            return reply.read() == b"ok"
    except OSError:
        return False


@dataclass
class Verdict:
    """What the probes of one process have shown so far (:meth:`observe` keeps it)."""

    pid: int = 0
    silent_since: float | None = None  # when the first probe of the current silence started
    cpu_at_silence: float = 0.0

    def observe(self, pid: int, answered: bool, started: float, now: float, cpu_s: float) -> str:
        """Take one probe into account and say what to do with the process.

        Parameters
        ----------
        pid : int
            The process's id now (a new one starts a new record).
        answered : bool
            Whether the probe started at ``started`` was answered.
        started, now : float
            Monotonic seconds: when the probe started, and now.
        cpu_s : float
            The process's CPU time now, in seconds (:func:`cpu_seconds`).

        Returns
        -------
        str
            ``"ok"``, ``"waiting"`` (silent, not yet long enough), ``"stalled"`` (silent for
            :data:`STALLED_S` s using under :data:`STALLED_CPU_S` s of CPU) or
            ``"unresponsive"`` (silent for :data:`UNRESPONSIVE_S` s).
        """
        if pid != self.pid:
            self.pid, self.silent_since = pid, None
        if answered:
            self.silent_since = None
            return "ok"
        if self.silent_since is None:
            self.silent_since, self.cpu_at_silence = started, cpu_s
        silent_s = now - self.silent_since
        if silent_s >= UNRESPONSIVE_S:
            return "unresponsive"
        used = cpu_s - self.cpu_at_silence
        if silent_s >= STALLED_S and not used >= STALLED_CPU_S:  # nan (gone): stalled too
            return "stalled"
        return "waiting"


def supervisor_rpc(socket_path: Path):
    """supervisord's XML-RPC interface (``supervisor`` namespace) on its unix socket."""
    from supervisor.xmlrpc import SupervisorTransport

    transport = SupervisorTransport(None, None, f"unix://{socket_path}")
    return xmlrpc.client.ServerProxy("http://127.0.0.1", transport=transport).supervisor


def log(message: str) -> None:
    """One line on standard output (supervisord writes it to ``watch.log``)."""
    stamp = time.strftime("%Y-%m-%d %H:%M:%S")
    print(f"{stamp} watch: {message}", flush=True)


def write_status(path: Path, infos: dict[str, dict], ports: dict[str, int], now: float) -> None:
    """Write the state of every app process to ``path`` (JSON, replaced in one step).

    Parameters
    ----------
    path : Path
        The file (``status.json`` in the run folder).
    infos : dict
        supervisord's process info by program name (``getAllProcessInfo``).
    ports : dict
        The app processes' program names and ports.
    now : float
        Seconds since the epoch, written as ``"checked"``.

    The file holds ``{"checked": ..., "processes": {name: {"state", "pid", "port",
    "description"}}, "fatal": [names]}``; a program supervisord does not know is ``"UNKNOWN"``.
    """
    processes = {
        name: {
            "state": infos.get(name, {}).get("statename", "UNKNOWN"),
            "pid": infos.get(name, {}).get("pid", 0),
            "port": port,
            "description": infos.get(name, {}).get("description", ""),
        }
        for name, port in ports.items()
    }
    status = {
        "checked": now,
        "processes": processes,
        "fatal": [name for name, state in processes.items() if state["state"] == "FATAL"],
    }
    partial = path.with_name(path.name + ".new")
    partial.write_text(json.dumps(status, indent=2))
    partial.replace(path)


def watch(
    ports: dict[str, int],
    socket_path: Path,
    *,
    rounds: int | None = None,
    status_path: Path | None = None,
) -> None:
    """Probe every process of ``ports`` (program name -> loopback port) until stopped.

    Parameters
    ----------
    ports : dict
        supervisord program name of each app process and its port.
    socket_path : Path
        supervisord's unix socket.
    rounds : int, optional
        Stop after this many rounds (default: never).
    status_path : Path, optional
        Where :func:`write_status` writes after every round (default: nowhere).
    """
    verdicts = {name: Verdict() for name in ports}
    fatal_tried: dict[str, float] = {}
    done = 0
    with concurrent.futures.ThreadPoolExecutor(max_workers=len(ports)) as pool:
        while rounds is None or done < rounds:
            round_started = time.monotonic()
            try:
                infos = {
                    info["name"]: info for info in supervisor_rpc(socket_path).getAllProcessInfo()
                }
            except (OSError, xmlrpc.client.Error) as failed:
                log(f"supervisord does not answer: {failed}")
                time.sleep(1.0)
                continue
            running = {
                name: infos[name]["pid"]
                for name in ports
                if name in infos and infos[name]["statename"] == "RUNNING"
            }
            if status_path is not None:
                write_status(status_path, infos, ports, time.time())
            for name in ports:
                state = infos.get(name, {}).get("statename")
                if state == "FATAL" and round_started - fatal_tried.get(name, -1e9) > FATAL_RETRY_S:
                    fatal_tried[name] = round_started
                    why = infos[name].get("description", "")
                    log(
                        f"{name} is FATAL (supervisord gave up starting it: {why}); "
                        "starting it again"
                    )
                    try:
                        supervisor_rpc(socket_path).startProcess(name, False)
                    except xmlrpc.client.Error as refused:
                        log(f"{name} did not start: {refused}")
            started = time.monotonic()
            probes = {name: pool.submit(answers, ports[name]) for name in running}
            for name, probe in probes.items():
                answered = probe.result()
                pid = running[name]
                verdict = verdicts[name].observe(
                    pid, answered, started, time.monotonic(), cpu_seconds(pid)
                )
                if verdict in ("stalled", "unresponsive"):
                    silent = time.monotonic() - verdicts[name].silent_since
                    log(
                        f"{name} (pid {pid}, port {ports[name]}) {verdict}: no answer for "
                        f"{silent:.1f} s; killing it for supervisord to start again"
                    )
                    try:
                        supervisor_rpc(socket_path).signalProcess(name, "KILL")
                    except xmlrpc.client.Error as refused:
                        log(f"{name} could not be killed: {refused}")
                    verdicts[name] = Verdict()
            done += 1
            time.sleep(max(0.0, PROBE_INTERVAL_S - (time.monotonic() - round_started)))


def _program(text: str) -> tuple[str, int]:
    name, _, port = text.partition("=")
    return name, int(port)


def main(argv: list[str] | None = None) -> int:
    """Watch the app processes named on the command line (``NAME=PORT``)."""
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--run-dir", type=Path, required=True, help="the deployment's run folder")
    parser.add_argument("programs", nargs="+", type=_program, metavar="NAME=PORT")
    args = parser.parse_args(argv)
    ports = dict(args.programs)
    log(f"watching {', '.join(f'{name} on {port}' for name, port in ports.items())}")
    watch(ports, args.run_dir / "supervisor.sock", status_path=args.run_dir / STATUS_FILE)
    return 0


if __name__ == "__main__":
    sys.exit(main())
