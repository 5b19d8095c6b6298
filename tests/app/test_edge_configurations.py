"""Every page at the edges a link or the sliders reach: critical damping exactly and 1e-9 either
side, undamped resonance at an irrational ωn, the largest damping ratio the sliders give, the
corners of the sliders' ranges and subnormal values in a link. No page raises or shows an error.

One AppTest per page runs every configuration in turn: the sidebar reads the URL on a
session's first run only, so the test forgets that it has read it (the session key
``_sdofweb_ready``) before each new link. A run costs about 0.2 s instead of about 1 s for a
fresh session.
"""

from __future__ import annotations

import math
from pathlib import Path

import pytest
from streamlit.testing.v1 import AppTest

from sdofweb.app.parameters import QUANTITIES
from sdofweb.app.ui import shell

ROOT = Path(__file__).resolve().parents[2]
APP = ROOT / "app.py"
PAGES = [entry.path for entry in shell.PAGES]
TINY = "1e-320"  # subnormal: below every MIN_POSITIVE of the core


def _q(name: str, end: str) -> str:
    return repr(getattr(QUANTITIES[name], end))


#: Each a link's query, by what it reaches.
EDGES: dict[str, dict[str, str]] = {
    "zeta = 1 exactly, driven at omega_n": {
        "damping_mode": "zeta",
        "m": "1",
        "k": "1",
        "zeta": "1",
        "P0": "1",
        "omega": "1",
    },
    "zeta = 1 - 1e-9, free": {
        "damping_mode": "zeta",
        "m": "1",
        "k": "1",
        "zeta": repr(1 - 1e-9),
        "x0": "0.3",
        "v0": "0.5",
    },
    "zeta = 1 + 1e-9, driven": {
        "damping_mode": "zeta",
        "m": "1",
        "k": "1",
        "zeta": repr(1 + 1e-9),
        "P0": "1",
        "omega": "0.5",
        "parts": "1",
    },
    "c = c_c to rounding, m = 2, k = 288": {"m": "2", "k": "288", "c": "48", "v0": "-1"},
    "undamped resonance at omega_n = sqrt 2": {
        "m": "1",
        "k": "2",
        "c": "0",
        "P0": "1",
        "omega": repr(math.sqrt(2.0)),
        "parts": "1",
    },
    "undamped resonance at omega_n = 0.2": {
        "m": "1",
        "k": "0.04",
        "c": "0",
        "P0": "1",
        "omega": "0.2",
    },
    "largest zeta of the zeta slider, driven fast": {
        "damping_mode": "zeta",
        "zeta": _q("zeta", "maximum"),
        "P0": "1",
        "omega": _q("omega", "maximum"),
    },
    "largest zeta the c slider reaches (5e6)": {
        "m": _q("m", "minimum"),
        "k": _q("k", "minimum"),
        "c": _q("c", "maximum"),
        "x0": _q("x0", "minimum"),
        "v0": _q("v0", "maximum"),
        "P0": _q("P0", "maximum"),
        "omega": "1",
    },
    "light and stiff, undamped, driven slow": {
        "m": _q("m", "minimum"),
        "k": _q("k", "maximum"),
        "c": "0",
        "x0": _q("x0", "maximum"),
        "v0": _q("v0", "minimum"),
        "P0": _q("P0", "maximum"),
        "omega": "0.01",
    },
    "heavy and soft, lightly damped, driven fast": {
        "m": _q("m", "maximum"),
        "k": _q("k", "minimum"),
        "c": "0.01",
        "P0": "0.01",
        "omega": _q("omega", "maximum"),
        "duration": _q("duration", "maximum"),
    },
    "subnormal values in the link": {
        "c": TINY,
        "x0": TINY,
        "v0": "-" + TINY,
        "P0": TINY,
        "omega": TINY,
        "duration": TINY,
    },
    "subnormal zeta in the link": {"damping_mode": "zeta", "zeta": TINY, "x0": "-" + TINY},
}


@pytest.mark.parametrize("page", PAGES)
def test_page_renders_at_every_edge(page):
    at = AppTest.from_file(str(APP), default_timeout=60)
    failures = {}
    for edge, query in EDGES.items():
        at.query_params.clear()
        for name, value in query.items():
            at.query_params[name] = value
        if "_sdofweb_ready" in at.session_state:
            del at.session_state["_sdofweb_ready"]
        at.switch_page(page).run()
        problems = [e.value for e in at.exception] + [e.value for e in at.error]
        if problems:
            failures[edge] = problems
        assert at.title, f"{page} shows no title at {edge}"
    assert not failures, failures


def test_the_sweep_reads_each_link():
    """The reused session really takes each configuration, as the link gives it (the ζ slider
    holds 1 − 1e-9 and 1 + 1e-9, not a rounded neighbour)."""
    at = AppTest.from_file(str(APP), default_timeout=60)
    for query in (
        EDGES["undamped resonance at omega_n = sqrt 2"],
        EDGES["zeta = 1 exactly, driven at omega_n"],
        EDGES["zeta = 1 - 1e-9, free"],
        EDGES["zeta = 1 + 1e-9, driven"],
    ):
        at.query_params.clear()
        for name, value in query.items():
            at.query_params[name] = value
        if "_sdofweb_ready" in at.session_state:
            del at.session_state["_sdofweb_ready"]
        at.switch_page("pages/time_response.py").run()
        for name in ("m", "k", "zeta", "omega"):
            if name in query:
                assert at.session_state[name] == float(query[name]), name
