"""The package ships ``py.typed``, so its annotations must hold: mypy, in its default mode and
with the settings of pyproject.toml, finds no error in the core, the app layer, the pages or
``app.py`` (the files pyproject.toml lists)."""

from __future__ import annotations

import tomllib
from pathlib import Path

import typecheck

ROOT = Path(__file__).resolve().parents[2]


def test_mypy_checks_the_package_the_pages_and_the_entry_point():
    files = tomllib.loads((ROOT / "pyproject.toml").read_text())["tool"]["mypy"]["files"]
    assert {"sdofweb", "pages", "app.py"} <= set(files)


def test_mypy_finds_no_error():
    """The check itself runs beside the other tests from the start of the session (typecheck)."""
    report, errors, status = typecheck.result(typecheck.report_path())
    assert status == 0, report + errors
    assert report.startswith("Success"), report
