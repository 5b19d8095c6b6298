"""Time and memory of reading and identifying measured records, each case in a fresh process.

Run: ``python bench/records.py`` (about a minute). For each file it prints the CPU time of
:func:`sdofweb.measurement.table_layout` and then of
:func:`~sdofweb.measurement.suggested_read_options` with :func:`~sdofweb.measurement.read_record`
(what the Identify page does with an upload; both functions parse the file), of
:func:`sdofweb.identification.identify_free_decay` on the record read, the process's peak RSS
growth over its RSS after the imports, and the outcome (the record's size, or the first words of
the one-line message).

Files:

* 200,000 rows of ``t,x`` (a decaying 5 Hz cosine at 1 kHz, about 3.6 MB);
* a 19.99 MB valid file of the same kind (about 1.1 million rows, just under the cap);
* one 10 MB line of 2.5 million comma-separated numbers (the issue's hostile file);
* 10 MB in one line without any delimiter.
"""

from __future__ import annotations

import json
import subprocess
import sys
import time
from pathlib import Path

REPO = Path(__file__).resolve().parent.parent

_CASE = r"""
import json, resource, sys, time
import numpy as np
from sdofweb import identification, measurement

def rss_mb():
    return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024

def rows(n):
    t = np.arange(n) * 1e-3
    x = 0.004 * np.exp(-0.3 * t) * np.cos(2 * np.pi * 5.0 * t)
    body = "\n".join(f"{a:.3f},{b:.6e}" for a, b in zip(t, x))
    return ("t,x\n" + body + "\n").encode()

kind = sys.argv[1]
if kind == "rows-200k":
    data = rows(200_000)
elif kind == "valid-19.99MB":
    data = rows(1_200_000)
    data = data[: data.rfind(b"\n", 0, 19_990_000) + 1]
elif kind == "one-line-2.5M-columns":
    data = (",".join(["1.5"] * 2_500_000) + "\n").encode()
else:
    data = b"7" * 10_000_000 + b"\n"
base = rss_mb()
out = {"bytes": len(data)}
begin = time.process_time()
try:
    layout = measurement.table_layout(data)
    out["layout_s"] = time.process_time() - begin
    begin = time.process_time()
    options = measurement.suggested_read_options(layout)
    record = measurement.read_record(data, **options)
except ValueError as error:
    out["layout_s" if "layout_s" not in out else "read_s"] = time.process_time() - begin
    out["outcome"] = str(error)
else:
    out["read_s"] = time.process_time() - begin
    begin = time.process_time()
    try:
        identification.identify_free_decay(record.t, record.y)
        out["outcome"] = f"{record.t.size} samples identified"
    except ValueError as error:
        out["outcome"] = str(error)
    out["identify_s"] = time.process_time() - begin
out["rss_growth_mb"] = rss_mb() - base
print(json.dumps(out))
"""

CASES = ("rows-200k", "valid-19.99MB", "one-line-2.5M-columns", "one-line-no-delimiter")


def run(kind: str) -> dict:
    """One case in a fresh interpreter, so that peak RSS is that case's alone."""
    done = subprocess.run(
        [sys.executable, "-c", _CASE, kind],
        cwd=REPO,
        capture_output=True,
        text=True,
        check=True,
    )
    return json.loads(done.stdout)


def main() -> None:
    with open("/proc/loadavg") as handle:
        load = handle.read().split()[:3]
    print(f"load average {' '.join(load)}")
    print(
        f"{'file':24} {'MB':>6} {'layout s':>8} {'read s':>7} {'fit s':>6} {'RSS +MB':>8}  outcome"
    )
    for kind in CASES:
        begin = time.perf_counter()
        result = run(kind)
        read, identify = result.get("read_s"), result.get("identify_s")
        print(
            f"{kind:24} {result['bytes'] / 1e6:6.2f} {result['layout_s']:8.3f} "
            f"{'—' if read is None else f'{read:.3f}':>7} "
            f"{'—' if identify is None else f'{identify:.3f}':>6} "
            f"{result['rss_growth_mb']:8.0f}  {result['outcome'][:70]}"
            f"  (wall {time.perf_counter() - begin:.1f} s)"
        )


if __name__ == "__main__":
    main()
