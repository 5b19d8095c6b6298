"""What one sidebar slider move costs the server: CPU from ``/proc``, script runs, objects built.

    python bench/slider_move.py                         # 200 moves of c on the time page
    python bench/slider_move.py --before /tmp/old-tree  # the same on another checkout, alternating
    python bench/slider_move.py --slider x0 --random      # every move to a new value
    python bench/slider_move.py --slider omega --page forced_vibration

Each tree (this checkout, and with ``--before`` another one, e.g. ``git archive main`` unpacked)
gets one Streamlit process with the production flags (``deploy/config.toml``) and one session
spoken over Streamlit's websocket (``bench/streamlit_session.py``), which opens the page and then
moves the slider back and forth between two neighbouring values, as a key press does (so the
charts of both values are soon shared, ``sdofweb.app.ui.memo``), or with ``--random`` to a random
value of its range each time (every chart new). The trees' moves alternate in blocks of 10, so
that a change of the machine's load falls on both alike.

For each tree it prints:

* server CPU per move: user plus system time of the process from ``/proc/<pid>/stat`` over the
  measured moves, divided by their number (the clock tick is 10 ms, so take 100 moves or more);
* script runs per move: the ``script_finished`` messages a move receives (a run preempted by a
  callback's rerun counts);
* objects built per move: ``Config`` and ``Oscillator`` objects and ``current_config()`` calls,
  counted in a second process of the same tree whose classes are wrapped to count (so its CPU is
  not the one reported).

The load average is printed beside the figures. Everything runs on loopback and stops by itself.
"""

from __future__ import annotations

import argparse
import asyncio
import json
import os
import random
import subprocess
import sys
import tempfile
import textwrap
import time
from pathlib import Path

HERE = Path(__file__).resolve().parent
REPO = HERE.parent
sys.path[:0] = [str(HERE), str(REPO / "deploy")]

import serve  # noqa: E402  (deploy/serve.py: configuration flags, health check)
from classroom import cpu_seconds  # noqa: E402
from streamlit_session import RunResult, StreamlitSession  # noqa: E402

BLOCK = 10  # moves of one tree before the other's turn
PLAIN_SLIDERS = {"x0": (-1.0, 1.0, 0.001), "v0": (-10.0, 10.0, 0.01)}  # key: min, max, step
RANDOM = random.Random(23)

#: Run in the counting process before Streamlit starts: wraps the classes and ``current_config``
#: to count, and writes the counts to ``$SDOFWEB_COUNTS`` every 50 ms.
COUNTING_BOOTSTRAP = textwrap.dedent(
    """
    import collections, functools, json, os, sys, threading, time

    counts = collections.Counter()

    def counting(name, function):
        @functools.wraps(function)
        def wrapper(*args, **kwargs):
            counts[name] += 1
            return function(*args, **kwargs)
        return wrapper

    from sdofweb import oscillator
    from sdofweb.app import parameters, ui
    from sdofweb.app.ui import _sidebar

    for cls in (parameters.Config, oscillator.Oscillator):
        method = "__post_init__" if "__post_init__" in vars(cls) else "__init__"
        setattr(cls, method, counting(cls.__name__, getattr(cls, method)))
    original = _sidebar.current_config
    wrapped = counting("current_config", original)
    for module in list(sys.modules.values()):  # every module that imported it by name
        if getattr(module, "current_config", None) is original:
            module.current_config = wrapped

    def dump():
        path = os.environ["SDOFWEB_COUNTS"]
        while True:
            time.sleep(0.05)
            with open(path + ".tmp", "w") as file:
                json.dump(dict(counts), file)
            os.replace(path + ".tmp", path)

    threading.Thread(target=dump, daemon=True).start()
    from streamlit.web import cli
    sys.argv = ["streamlit", *sys.argv[1:]]
    sys.exit(cli.main())
    """
)


class Server:
    """One Streamlit process serving ``app.py`` of ``tree`` (counting objects if ``counts``)."""

    def __init__(self, tree: Path, counts: Path | None = None) -> None:
        self.tree = tree
        self.counts = counts
        self.port = serve.free_port()
        self.url = f"http://127.0.0.1:{self.port}"
        flags = serve.streamlit_flags(serve.load_config())
        arguments = ["run", "app.py", *flags, "--server.port", str(self.port)]
        if counts is None:
            command = [sys.executable, "-m", "streamlit", *arguments]
        else:
            command = [sys.executable, "-c", COUNTING_BOOTSTRAP, *arguments]
        environment = {
            **serve.app_environment("bench"),
            "PYTHONPATH": str(tree),
            **({"SDOFWEB_COUNTS": str(counts)} if counts else {}),
        }
        self.process = subprocess.Popen(
            command, cwd=tree, env=environment, stdout=subprocess.DEVNULL, stderr=subprocess.STDOUT
        )
        serve.wait_healthy(self.url, self.process, serve.HEALTH_TIMEOUT_S)

    def read_counts(self) -> dict[str, int]:
        """The counting process's counts so far (after its next 50 ms dump)."""
        time.sleep(0.2)
        return json.loads(self.counts.read_text()) if self.counts and self.counts.exists() else {}

    def stop(self) -> None:
        serve.stop_processes(self.process)


class Session(StreamlitSession):
    """A session that also keeps each select slider's options, and counts the runs it sees."""

    def __init__(self, *args, **kwargs) -> None:
        super().__init__(*args, **kwargs)
        self.options: dict[str, list[str]] = {}
        self.finished = 0

    def _remember(self, kind, element, fragment_id) -> None:
        if kind == "slider" and element.options:
            self.options[element.id.rsplit("-", 1)[-1]] = list(element.options)
        super()._remember(kind, element, fragment_id)

    def _handle(self, message) -> None:
        if message.WhichOneof("type") == "script_finished":
            self.finished += 1
        super()._handle(message)

    async def move(self, key: str, step: int | None) -> RunResult:
        """Move the slider ``key`` by ``step`` grid places (plain or select slider), or with
        ``step=None`` to a random place of its grid."""
        widget = self.widgets[key]
        if widget.HasField("double_array_value"):
            low, high, grid = PLAIN_SLIDERS[key]
            if step is None:
                value = RANDOM.uniform(low, high)
            else:
                value = min(max(widget.double_array_value.data[0] + step * grid, low), high)
            return await self.set_slider(key, round(value / grid) * grid)
        options = self.options[key]
        if step is None:
            index = RANDOM.randrange(len(options))
        else:
            index = options.index(widget.string_array_value.data[0]) + step
        widget.string_array_value.data[:] = [options[min(max(index, 0), len(options) - 1)]]
        return await self.rerun(fragment_id=self.widget_fragments.get(key, ""))


async def _open(server: Server, page: str) -> Session:
    session = Session(server.url, timeout_s=60.0)
    session.page_name = page
    await session.open()
    result = await session.rerun()
    if not result.ok:
        raise RuntimeError(f"{server.tree}: the page failed to open: {result.exceptions}")
    return session


async def _moves(
    session: Session, key: str, count: int, done: int, *, random_values: bool = False
) -> None:
    for index in range(done, done + count):
        step = None if random_values else 1 if index % 2 == 0 else -1
        result = await session.move(key, step)
        if not result.ok:
            raise RuntimeError(f"a move failed: {result.exceptions}")


async def measure(
    trees: list[Path], *, slider: str, page: str, moves: int, random_values: bool = False
) -> list[dict]:
    """CPU per move (alternating trees), then runs and objects per move in counting processes."""
    servers = [Server(tree) for tree in trees]
    try:
        sessions = [await _open(server, page) for server in servers]
        for session in sessions:  # warm up: imports, caches, the figures of both values
            await _moves(session, slider, 6, 0)
        cpu = [0.0] * len(trees)
        runs = [0] * len(trees)
        load_before = os.getloadavg()
        for done in range(0, moves, BLOCK):
            for i, (server, session) in enumerate(zip(servers, sessions, strict=True)):
                start, finished = cpu_seconds([server.process.pid]), session.finished
                await _moves(session, slider, BLOCK, done, random_values=random_values)
                cpu[i] += cpu_seconds([server.process.pid]) - start
                runs[i] += session.finished - finished
        load_after = os.getloadavg()
        for session in sessions:
            await session.close()
    finally:
        for server in servers:
            server.stop()
    results = []
    for i, tree in enumerate(trees):
        with tempfile.TemporaryDirectory() as folder:
            server = Server(tree, counts=Path(folder) / "counts.json")
            try:
                session = await _open(server, page)
                await _moves(session, slider, 6, 0)
                before = server.read_counts()
                counted = 20
                await _moves(session, slider, counted, 0, random_values=random_values)
                after = server.read_counts()
                await session.close()
            finally:
                server.stop()
        per_move = {name: (after.get(name, 0) - before.get(name, 0)) / counted for name in after}
        results.append(
            {
                "tree": str(tree),
                "moves": moves,
                "cpu_ms_per_move": 1e3 * cpu[i] / moves,
                "script_runs_per_move": runs[i] / moves,
                "objects_per_move": per_move,
                "load_average_before": load_before,
                "load_average_after": load_after,
            }
        )
    return results


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--slider", default="c", help="sidebar slider key (c, m, k, x0, v0 ...)")
    parser.add_argument("--page", default="", help="url path of the page (default: the root)")
    parser.add_argument("--moves", type=int, default=200, help="measured moves per tree")
    parser.add_argument("--before", type=Path, help="another checkout to measure alongside")
    parser.add_argument("--random", action="store_true", help="each move to a random value")
    parser.add_argument("--json", type=Path, help="write the figures to this file")
    args = parser.parse_args(argv)
    trees = ([args.before.resolve()] if args.before else []) + [REPO]
    results = asyncio.run(
        measure(
            trees, slider=args.slider, page=args.page, moves=args.moves, random_values=args.random
        )
    )
    for result in results:
        counted = ", ".join(
            f"{name} {value:g}" for name, value in result["objects_per_move"].items()
        )
        print(
            f"{result['tree']}: {result['cpu_ms_per_move']:.1f} ms CPU per move of "
            f"{args.slider} ({result['moves']} moves), {result['script_runs_per_move']:g} script "
            f"runs per move; per move: {counted}"
        )
    loads = results[0]["load_average_before"], results[0]["load_average_after"]
    print(
        "load average before "
        + " ".join(f"{x:.2f}" for x in loads[0])
        + ", after "
        + " ".join(f"{x:.2f}" for x in loads[1])
    )
    if args.json:
        args.json.write_text(json.dumps(results, indent=2))
    return 0


if __name__ == "__main__":
    sys.exit(main())
