"""Every function, class, method and property the core exports has a numpydoc docstring that
``numpydoc.validate`` accepts (the checks: ``tests/docstrings.py``). numpydoc is a test tool,
not a dependency of the core: without it these tests are skipped."""

from __future__ import annotations

import pytest
from docstrings import CHECKS, docstring_errors, documented_objects, public_modules

pytest.importorskip("numpydoc", reason="numpydoc (the test extra) validates the docstrings")

OBJECTS = documented_objects(public_modules(app=False))


@pytest.mark.parametrize("dotted", sorted(OBJECTS))
def test_exported_object_has_a_valid_numpydoc_docstring(dotted):
    assert docstring_errors(dotted, OBJECTS[dotted]) == []


def undocumented_time(osc, t):
    """Return the response of ``osc`` (t is not documented).

    Parameters
    ----------
    osc : Oscillator
        The system.

    Returns
    -------
    float
        A number.
    """
    return t


def no_returns(osc):
    """Return a number (but say nothing of it).

    Parameters
    ----------
    osc : Oscillator
        The system.
    """
    return osc


def draws(osc) -> None:
    """Draw the system.

    Parameters
    ----------
    osc : Oscillator
        The system.
    """


def test_the_checks_see_what_is_missing():
    """A parameter left out, a value returned without a Returns section: each is found, and a
    function that returns nothing needs none."""
    assert {"PR01", "RT01", "SS01", "GL08"} <= CHECKS
    here = __name__
    errors = docstring_errors(f"{here}.undocumented_time", undocumented_time)
    assert [error[:4] for error in errors] == ["PR01"] and "'t'" in errors[0]
    assert [e[:4] for e in docstring_errors(f"{here}.no_returns", no_returns)] == ["RT01"]
    assert docstring_errors(f"{here}.draws", draws) == []
