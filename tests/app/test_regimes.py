"""The regime and resonance decisions of the pages: made by the core's predicates, nowhere else.

The Energy page once decided undamped resonance with ``osc.k == osc.m * omega * omega`` and
crashed at m = 1, k = 0.04, c = 0, ω = 0.2 (0.2² is not 0.04 in float64); the Forced page chose
its build-up envelope with a ``math.isclose`` of its own.
"""

from __future__ import annotations

import ast
import math
from pathlib import Path

import pytest

from sdofweb import Oscillator
from sdofweb.app import regimes
from sdofweb.frequency import in_tune, undamped_resonance

ROOT = Path(__file__).resolve().parents[2]

#: Names that carry a system's physics: a comparison of one of them for equality, or an
#: ``isclose`` on it, is a regime or resonance decision of its own.
PHYSICS_NAMES = {
    "m",
    "k",
    "c",
    "omega",
    "omega_n",
    "omega_d",
    "zeta",
    "beta",
    "sigma",
    "zeta_now",
    "c_critical",
    "period",
    "period_d",
    "regime_zeta",
}
#: Comparisons that are no decision about physics, by file and a piece of the line, with why.
ALLOWED = {
    # which drawn curve of a family is the sidebar's system
    ("sdofweb/app/charts/teaching.py", "math.isclose(c.oscillator.zeta, zeta_now"),
    # the legend entry drawn once, on the family's first curve (a constant of the module)
    ("sdofweb/app/charts/_frequency.py", "zeta == FRF_FAMILY_ZETAS[0]"),
    # whether two configurations are the same one (a preset's name), and g's printed label
    ("sdofweb/app/parameters.py", "math.isclose(getattr(self, name), getattr(other, name)"),
    ("sdofweb/app/parameters.py", "math.isclose(self.oscillator.c, other.oscillator.c"),
    ("sdofweb/app/parameters.py", "math.isclose(g, value"),
    # whether the sidebar still holds the m and k an element sent to it
    ("sdofweb/app/ui/models.py", "sent[1:] == (config.m, config.k)"),
    ("pages/stiffness_elements.py", "attached != config.m"),
}


def _names(node: ast.AST) -> set[str]:
    found = set()
    for sub in ast.walk(node):
        if isinstance(sub, ast.Name):
            found.add(sub.id)
        elif isinstance(sub, ast.Attribute):
            found.add(sub.attr)
    return found


def _is_zero(node: ast.AST) -> bool:
    return isinstance(node, ast.Constant) and node.value in (0, 0.0) and node.value is not False


def float_decisions(source: str) -> list[tuple[int, str]]:
    """Lines of ``source`` that compare a physics quantity with == / != (but against an exact 0)
    or call an ``isclose`` on one, each with the line's text."""
    lines = source.splitlines()
    found = []
    for node in ast.walk(ast.parse(source)):
        if isinstance(node, ast.Compare):
            operands = [node.left, *node.comparators]
            for op, left, right in zip(node.ops, operands, operands[1:], strict=False):
                if not isinstance(op, (ast.Eq, ast.NotEq)) or _is_zero(left) or _is_zero(right):
                    continue
                if (_names(left) | _names(right)) & PHYSICS_NAMES:
                    found.append((node.lineno, lines[node.lineno - 1]))
        elif isinstance(node, ast.Call):
            function = node.func
            name = (
                function.attr
                if isinstance(function, ast.Attribute)
                else getattr(function, "id", "")
            )
            if name == "isclose" and set().union(*map(_names, node.args)) & PHYSICS_NAMES:
                found.append((node.lineno, lines[node.lineno - 1]))
    return found


def _app_sources():
    skip = {  # the class store: SQL expressions (column == value), not physics
        *(str(path.relative_to(ROOT)) for path in (ROOT / "sdofweb/app/classroom").glob("*.py")),
        "sdofweb/app/content/answers.py",
        "sdofweb/app/content/exercises.py",
        "sdofweb/app/ui/exercise.py",
    }  # marking, not regimes
    for path in [
        ROOT / "app.py",
        *(ROOT / "pages").rglob("*.py"),
        *(ROOT / "sdofweb/app").rglob("*.py"),
    ]:
        relative = str(path.relative_to(ROOT))
        if relative not in skip:
            yield relative, path.read_text()


def test_no_page_or_app_module_compares_floats_for_a_regime():
    found = [
        f"{path}:{line}: {text.strip()}"
        for path, source in _app_sources()
        for line, text in float_decisions(source)
        if not any(path == where and piece in text for where, piece in ALLOWED)
    ]
    assert not found, found


@pytest.mark.parametrize(
    "source",
    [
        "steady = not (osc.c == 0.0 and osc.k == osc.m * omega * omega)",
        "at_resonance = math.isclose(omega, osc.omega_n, rel_tol=1e-9)",
        "if osc.zeta == 1.0: pass",
        "if np.isclose(beta, 1): pass",
    ],
)
def test_the_scan_sees_the_decisions_it_bans(source):
    assert float_decisions(source)


def test_the_scan_allows_an_exact_zero():
    assert not float_decisions("if osc.c == 0.0 or omega == 0: pass")


@pytest.mark.parametrize(
    ("m", "k", "omega"),
    [
        (1.0, 0.04, 0.2),
        (1.0, 2.0, math.sqrt(2.0)),
        (10.0, 100.0, math.sqrt(10.0)),
        (3.0, 0.27, 0.3),
    ],
)
def test_undamped_resonance_where_floats_disagree(m, k, omega):
    """ω = ωn as the slider or a link gives it, where k == m ω² is False in float64."""
    osc = Oscillator(m=m, c=0.0, k=k)
    assert regimes.forced_story(osc, omega) == "undamped resonance"
    assert not regimes.has_steady_state(osc, omega)
    damped = Oscillator(m=m, c=0.01 * osc.c_critical, k=k)
    assert in_tune(damped, omega) and regimes.forced_story(damped, omega) == "build-up"
    assert regimes.has_steady_state(damped, omega)


def test_stories_off_resonance():
    undamped = Oscillator(m=1.0, c=0.0, k=1.0)
    assert regimes.forced_story(undamped, 0.9) == "beats"
    assert regimes.forced_story(undamped, 1.0 * (1 + 1e-12)) == "beats"
    assert not undamped_resonance(undamped, 1.0 * (1 + 1e-12))
    heavy = Oscillator.from_zeta(m=1.0, k=1.0, zeta=0.5)
    assert regimes.forced_story(heavy, 1.0) is None
    assert regimes.forced_story(Oscillator.from_zeta(m=1.0, k=1.0, zeta=0.1), 1.1) is None


APP = ROOT / "app.py"


@pytest.mark.parametrize(
    ("page", "query"),
    [
        ("pages/energy_phase.py", {"m": "1", "k": "0.04", "c": "0", "P0": "1", "omega": "0.2"}),
        (
            "pages/energy_phase.py",
            {"m": "1", "k": "2", "c": "0", "P0": "1", "omega": "1.4142135623730951"},
        ),
        ("pages/forced_vibration.py", {"m": "1", "k": "0.04", "c": "0", "P0": "1", "omega": "0.2"}),
    ],
)
def test_pages_at_undamped_resonance_in_floats(page, query):
    from streamlit.testing.v1 import AppTest

    at = AppTest.from_file(str(APP), default_timeout=60)
    for name, value in query.items():
        at.query_params[name] = value
    at.run()
    at.switch_page(page).run()
    assert not at.exception, [e.value for e in at.exception]
