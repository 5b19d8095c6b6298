"""The layering of docs/architecture.md, held by the import-linter contracts in pyproject.toml: the
core never imports the app layer, only the app's ui imports Streamlit, only its charts import
Plotly, and nothing below the ui imports it."""

from __future__ import annotations

from pathlib import Path

from importlinter.cli import lint_imports

ROOT = Path(__file__).resolve().parents[2]


def test_import_contracts_are_kept(monkeypatch):
    monkeypatch.chdir(ROOT)
    monkeypatch.syspath_prepend(str(ROOT))
    assert lint_imports(config_filename=str(ROOT / "pyproject.toml"), no_cache=True) == 0
