"""Each page's list of the sidebar controls it uses is true: moving a listed control changes what
the page shows, and moving any other control changes nothing on it.

Each control is moved through the link (a greyed-out widget cannot be moved in AppTest, as in a
browser), from a driven, damped start with a set duration, and the page's main area is compared
element by element with the start's.
"""

from __future__ import annotations

from pathlib import Path

import pytest
from streamlit.testing.v1 import AppTest

from sdofweb.app import parameters
from sdofweb.app.ui import shell

ROOT = Path(__file__).resolve().parents[2]
APP = str(ROOT / "app.py")
#: A start where every control can matter: driven, damped, away from resonance.
START = {
    "m": "2",
    "k": "8",
    "c": "1",
    "x0": "0.3",
    "v0": "0.5",
    "P0": "1",
    "omega": "1.5",
    "duration": "20",
}
#: One move of each control, as URL parameters.
MOVES = {
    "m": {"m": "3"},
    "k": {"k": "12"},
    "damping": {"c": "2"},
    "x0": {"x0": "0.2"},
    "v0": {"v0": "0.3"},
    "P0": {"P0": "2"},
    "omega": {"omega": "2.5"},
    "duration": {"duration": "30"},
    "parts": {"parts": "1"},
}
#: Page widgets set first, so that the page reads all it can: a harmonic force on a moving start.
PAGE_SETUP = {
    "any_excitation": (("selectbox", "ex_kind", "harmonic"), ("toggle", "ex_rest", False))
}


def _elements(node) -> list[bytes]:
    """Every element and block of ``node``'s tree, serialised, in order."""
    proto = getattr(node, "proto", None)
    if proto is not None and "deferred_file_id" in proto.DESCRIPTOR.fields_by_name:
        proto = type(proto).FromString(proto.SerializeToString())  # a copy: AppTest's own stays
        proto.ClearField("deferred_file_id")  # a CSV written on click: a new id on every run
    found = [proto.SerializeToString(deterministic=True)] if proto is not None else []
    for child in getattr(node, "children", {}).values():
        found += _elements(child)
    return found


def _main_area(entry: shell.PageEntry, query: dict[str, str]) -> list[bytes]:
    at = AppTest.from_file(APP, default_timeout=30)
    for name, value in query.items():
        at.query_params[name] = value
    at.switch_page(entry.path).run()  # the first run is the page's, with the link's values
    for kind, key, value in PAGE_SETUP.get(entry.url_path, ()):
        getattr(at, kind)(key=key).set_value(value).run()
    assert not at.exception, [e.value for e in at.exception]
    return _elements(at.main)


def test_every_control_has_a_move():
    assert set(MOVES) == set(parameters.CONTROLS)


@pytest.mark.parametrize("entry", shell.PAGES, ids=lambda entry: entry.url_path)
def test_a_page_changes_with_exactly_the_controls_it_lists(entry):
    before = _main_area(entry, START)
    unchanged = [
        c
        for c in MOVES
        if c in entry.controls and _main_area(entry, {**START, **MOVES[c]}) == before
    ]
    assert unchanged == [], f"listed for {entry.url_path} but change nothing there"
    others = {
        name: value for c in MOVES if c not in entry.controls for name, value in MOVES[c].items()
    }
    # All the others moved at once: if together they change nothing, none of them does.
    assert not others or _main_area(entry, {**START, **others}) == before, (
        f"not listed: {sorted(others)}"
    )
