"""The package ships ``py.typed``, so its annotations must hold: mypy, in its default mode and
with the settings of pyproject.toml, finds no error in the core or the app layer."""

from __future__ import annotations

from pathlib import Path

from mypy import api as mypy_api

ROOT = Path(__file__).resolve().parents[2]


def test_mypy_finds_no_error_in_the_package():
    report, errors, status = mypy_api.run(
        ["--config-file", str(ROOT / "pyproject.toml"), str(ROOT / "sdofweb")]
    )
    assert status == 0, report + errors
    assert report.startswith("Success"), report
