"""Every ``approx(..., rel=r)`` in the tests states its absolute tolerance too.

``pytest.approx(x, rel=r)`` keeps its default ``abs=1e-12``: an assertion on a value below about
1e-12 then cannot fail (returning 0 passes). This reads every test module with ``ast`` and names
each call that passes ``rel=`` without ``abs=``.
"""

import ast
from pathlib import Path

TESTS = (
    next(p for p in Path(__file__).resolve().parents if (p / "pyproject.toml").exists()) / "tests"
)


def _calls_without_abs(source: str) -> list[int]:
    """Line numbers of ``approx(...)`` calls in ``source`` that pass ``rel=`` but not ``abs=``."""
    lines = []
    for node in ast.walk(ast.parse(source)):
        if not isinstance(node, ast.Call):
            continue
        name = (
            node.func.attr if isinstance(node.func, ast.Attribute) else getattr(node.func, "id", "")
        )
        keywords = {keyword.arg for keyword in node.keywords}
        if name == "approx" and "rel" in keywords and "abs" not in keywords:
            lines.append(node.lineno)
    return lines


def test_the_scan_finds_a_hidden_absolute_floor():
    source = (
        "import pytest\nfrom pytest import approx\n"
        "assert 0.0 == pytest.approx(1e-20, rel=1e-15)\n"
        "assert 0.0 == approx(1e-20, rel=1e-15)\n"
        "assert 1e-20 == pytest.approx(1e-20, rel=1e-15, abs=0)\n"
        "assert 1e-20 == pytest.approx(1e-20, abs=0)\n"
    )
    assert _calls_without_abs(source) == [3, 4]


def test_every_relative_approx_states_its_absolute_tolerance():
    modules = sorted(TESTS.rglob("*.py"))
    assert Path(__file__).resolve() in modules
    offenders = [
        f"{path.relative_to(TESTS.parent)}:{line}"
        for path in modules
        for line in _calls_without_abs(path.read_text(encoding="utf-8"))
    ]
    assert not offenders, "approx(..., rel=...) without abs= (it defaults to 1e-12): " + ", ".join(
        offenders
    )
