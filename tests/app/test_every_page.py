"""Every page in app.py's navigation runs under AppTest on the defaults and with every sidebar
quantity at its minimum, then at its maximum: no exception, no error, a page title.

The pages are read from app.py itself, so a page is tested the day it is added.
"""

from __future__ import annotations

import re
from pathlib import Path

import pytest
from streamlit.testing.v1 import AppTest

from sdofweb.app.content import latex
from sdofweb.app.derived import derived_quantities
from sdofweb.app.parameters import QUANTITIES, Config
from sdofweb.app.ui import shell

ROOT = Path(__file__).resolve().parents[2]
APP = ROOT / "app.py"
PAGES = [entry.path for entry in shell.PAGES]
ENDS = {
    "defaults": {},
    "all at minimum": {name: repr(q.minimum) for name, q in QUANTITIES.items()},
    "all at maximum": {name: repr(q.maximum) for name, q in QUANTITIES.items()},
}


def test_navigation_lists_every_page_file():
    assert sorted(PAGES) == sorted(
        str(path.relative_to(ROOT)) for path in (ROOT / "pages").glob("*.py")
    )


@pytest.mark.parametrize("ends", ENDS, ids=list(ENDS))
@pytest.mark.parametrize("page", PAGES)
def test_page_runs(page, ends):
    at = AppTest.from_file(str(APP), default_timeout=60)
    for name, value in ENDS[ends].items():
        at.query_params[name] = value
    at.run()
    at.switch_page(page).run()
    assert not at.exception, [e.value for e in at.exception]
    assert not at.error, [e.value for e in at.error]
    assert at.title, f"{page} shows no title"


HOSTILE = "<script>alert(1)</script>"


@pytest.mark.parametrize("page", PAGES)
def test_page_survives_a_hostile_link(page):
    """Every parameter hostile or broken: the page runs, warns, and shows none of it unescaped."""
    at = AppTest.from_file(str(APP), default_timeout=60)
    values = [HOSTILE, "nan", "-inf", "1e999", "", "１２", "0x10", "1_000", "%00"]
    for i, name in enumerate([*QUANTITIES, "damping_mode", "preset", "parts", HOSTILE]):
        at.query_params[name] = values[i % len(values)]
    at.run()
    at.switch_page(page).run()
    assert not at.exception, [e.value for e in at.exception]
    shown = [
        str(getattr(element, "value", "") or getattr(element, "body", ""))
        for kind in ("markdown", "caption", "warning", "info", "error", "latex", "text", "title")
        for element in at.get(kind)
    ]
    assert not any("<script" in text.lower() for text in shown)


#: The two places that hand HTML to the browser, both of the app's own making: the style sheet
#: (a file of the package) and the derived table, whose symbols are HTML built from constant
#: LaTeX names (checked by test_derived_table_html_is_subscripts_only).
RAW_HTML_SITES = {
    ("sdofweb/app/ui/shell.py", "st.html("): 1,
    ("sdofweb/app/ui/_chrome.py", "unsafe_allow_html"): 1,
}


def test_no_raw_html_from_the_app():
    """Nothing in the app renders raw HTML (unsafe_allow_html, st.html or components) but the
    sites of :data:`RAW_HTML_SITES`, each once.

    Every module of the pages and the package is read, subpackages included (the Streamlit calls
    live in sdofweb/app/ui/ and any later subpackage).
    """
    sources = [APP, *(ROOT / "pages").rglob("*.py"), *(ROOT / "sdofweb").rglob("*.py")]
    package = ROOT / "sdofweb"
    nested = [source for source in sources if package in source.parents[1:]]
    assert any("import streamlit" in source.read_text() for source in nested)
    found = {}
    for source in sources:
        text = source.read_text()
        for forbidden in ("unsafe_allow_html", "st.html(", "components.html", "components.v1"):
            if forbidden in text:
                found[str(source.relative_to(ROOT)), forbidden] = text.count(forbidden)
    assert found == RAW_HTML_SITES


def test_derived_table_html_is_subscripts_only():
    """The derived table's HTML: its symbols, from the app's constant names, carry no tag but
    <sub> and no entity but the table-safe bar."""
    symbols = [item.symbol for item in derived_quantities(Config())]
    assert len(symbols) >= 10
    for symbol in symbols:
        html = latex.symbol_html(symbol)
        assert set(re.findall(r"</?(\w+)", html)) <= {"sub"}, html
        assert set(re.findall(r"&[^;]*;", html)) <= {"&#124;"}, html
        assert "<" not in re.sub(r"</?sub>", "", html), html
