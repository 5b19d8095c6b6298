"""mypy over the files pyproject.toml lists, started early in a process of its own.

A full check from an empty cache takes about two minutes of one core and waits on nothing else,
so the test session starts it as soon as collection shows that ``tests/app/test_types.py`` will
ask for it (:func:`start`), and the test reads its result (:func:`result`) when its turn comes:
the check runs beside the other tests instead of after them. Run alone, the test starts it
itself.
"""

from __future__ import annotations

import json
import os
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
#: The environment variable through which the session's workers find the report.
REPORT_VARIABLE = "SDOFWEB_MYPY_REPORT"
#: The test asking for the check; its collection starts it.
TEST_ID = "tests/app/test_types.py::test_mypy_finds_no_error"
#: Runs mypy's API and writes (report, errors, status) as JSON, replacing the file at once.
_CHECK = (
    "import json, os, sys\n"
    "from mypy import api\n"
    "report = sys.argv[1]\n"
    "found = api.run(['--config-file', sys.argv[2]])\n"
    "with open(report + '.part', 'w') as out:\n"
    "    json.dump(found, out)\n"
    "os.replace(report + '.part', report)\n"
)


def report_path() -> Path:
    """The session's report file: named in the environment, or made and named there now.

    Returns
    -------
    Path
        Where the check writes its JSON result. Workers started after this call inherit it.
    """
    named = os.environ.get(REPORT_VARIABLE)
    if named is None:
        named = str(Path(tempfile.mkdtemp(prefix="sdofweb-mypy-")) / "report.json")
        os.environ[REPORT_VARIABLE] = named
    return Path(named)


def remove_report() -> None:
    """Remove the session's report and its folder, and forget its name."""
    named = os.environ.pop(REPORT_VARIABLE, None)
    if named is not None:
        shutil.rmtree(Path(named).parent, ignore_errors=True)


def start(report: Path) -> subprocess.Popen[bytes]:
    """Start the check in a process of its own, writing its result to ``report``.

    Parameters
    ----------
    report : Path
        The JSON file the result goes to.

    Returns
    -------
    subprocess.Popen
        The running check.
    """
    marker = report.with_suffix(".started")
    marker.touch()
    return subprocess.Popen(
        [sys.executable, "-c", _CHECK, str(report), str(ROOT / "pyproject.toml")], cwd=ROOT
    )


def result(report: Path, timeout_s: float = 900.0) -> tuple[str, str, int]:
    """The check's (report, errors, exit status), waiting for it, or running it now if no one
    started it.

    Parameters
    ----------
    report : Path
        The JSON file the result goes to.
    timeout_s : float
        How long to wait for a check started elsewhere, in s.

    Returns
    -------
    tuple of (str, str, int)
        mypy's standard output, standard error and exit status.
    """
    if not report.with_suffix(".started").exists():
        start(report).wait()
    deadline = time.monotonic() + timeout_s
    while not report.exists():
        if time.monotonic() > deadline:
            raise TimeoutError(f"mypy wrote no result to {report} in {timeout_s} s")
        time.sleep(0.5)
    found, errors, status = json.loads(report.read_text())
    return found, errors, status
