"""The layering of docs/architecture.md, held by the import-linter contracts in pyproject.toml:
the core never imports the app layer, only the Streamlit layers (the app's ui and the pages)
import Streamlit, only the charts import Plotly, pages use the public modules, and nothing in the
package imports a page."""

from __future__ import annotations

import tomllib
from pathlib import Path

import grimp
from importlinter.cli import lint_imports

ROOT = Path(__file__).resolve().parents[2]


def test_import_contracts_are_kept(monkeypatch):
    monkeypatch.chdir(ROOT)
    monkeypatch.syspath_prepend(str(ROOT))
    assert lint_imports(config_filename=str(ROOT / "pyproject.toml"), no_cache=True) == 0


def test_the_contracts_see_every_page(monkeypatch):
    """The graph the contracts check holds every page file, so a page cannot slip outside them."""
    monkeypatch.chdir(ROOT)
    monkeypatch.syspath_prepend(str(ROOT))
    config = tomllib.loads((ROOT / "pyproject.toml").read_text())["tool"]["importlinter"]
    graph = grimp.build_graph(*config["root_packages"])
    pages = {f"pages.{path.stem}" for path in (ROOT / "pages").glob("*.py")}
    assert len(pages) >= 14
    assert pages <= graph.modules
