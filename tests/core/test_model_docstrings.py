"""Every public function of the elements, friction, hysteretic and excitation modules has docs."""

from __future__ import annotations

import inspect

import pytest

from sdofweb import elements, excitation, friction, hysteretic

MODULES = (elements, excitation, friction, hysteretic)


def public_functions():
    for module in MODULES:
        for name, item in vars(module).items():
            if name.startswith("_") or getattr(item, "__module__", None) != module.__name__:
                continue
            if inspect.isfunction(item):
                yield f"{module.__name__}.{name}", item
            elif inspect.isclass(item):
                for method_name, method in vars(item).items():
                    if inspect.isfunction(method) and not method_name.startswith("_"):
                        yield f"{module.__name__}.{name}.{method_name}", method


@pytest.mark.parametrize(("name", "function"), list(public_functions()))
def test_numpydoc_sections_name_every_parameter(name, function):
    doc = inspect.getdoc(function) or ""
    assert "Returns\n-------" in doc, name
    parameters = [p for p in inspect.signature(function).parameters if p not in ("self", "cls")]
    if parameters:
        assert "Parameters\n----------" in doc, name
    for parameter in parameters:
        assert f"\n{parameter} :" in doc, f"{name}: {parameter} undocumented"
