"""The app layer's modules, held to the core's rules: ``__all__`` lists exactly what a module
defines, and every exported function, class, method and property has a numpydoc docstring that
``numpydoc.validate`` accepts (the checks: ``tests/docstrings.py``)."""

from __future__ import annotations

import pytest
from docstrings import check_exports, docstring_errors, documented_objects, public_modules

MODULES = public_modules(app=True)
OBJECTS = documented_objects(MODULES)


@pytest.mark.parametrize("name", MODULES)
def test_every_public_module_exports_exactly_what_it_defines(name):
    check_exports(name)


@pytest.mark.parametrize("dotted", sorted(OBJECTS))
def test_exported_object_has_a_valid_numpydoc_docstring(dotted):
    assert docstring_errors(dotted, OBJECTS[dotted]) == []
