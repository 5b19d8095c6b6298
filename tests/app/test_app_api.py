"""The app layer's modules, held to the core's rules where they are API: a public module's
``__all__`` lists exactly what it defines, and every exported function, class, method and
property has a numpydoc docstring that ``numpydoc.validate`` accepts. A private module (a part of
its name starts with ``_``) is the app's own business: it and what it offers the rest of the app
carry a docstring, nothing more (the checks: ``tests/docstrings.py``)."""

from __future__ import annotations

import pytest
from docstrings import (
    check_exports,
    docstring_errors,
    documented_objects,
    private_modules,
    public_modules,
    undocumented,
)

MODULES = public_modules(app=True)
OBJECTS = documented_objects(MODULES)


@pytest.mark.parametrize("name", MODULES)
def test_every_public_module_exports_exactly_what_it_defines(name):
    check_exports(name)


@pytest.mark.parametrize("dotted", sorted(OBJECTS))
def test_exported_object_has_a_valid_numpydoc_docstring(dotted):
    assert docstring_errors(dotted, OBJECTS[dotted]) == []


@pytest.mark.parametrize("name", private_modules(app=True))
def test_private_module_and_what_it_defines_have_docstrings(name):
    assert undocumented(name) == []


def test_the_app_has_private_modules():
    """The rule above sees the app's internals (the sidebar, the two main charts' builders)."""
    assert {"sdofweb.app.ui._sidebar", "sdofweb.app.charts._time"} <= set(private_modules(app=True))
