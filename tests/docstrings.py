"""What a module promises, checked for the core (``tests/core/test_docstrings.py``,
``tests/core/test_api.py``) and for the app layer (``tests/app/test_app_api.py``).

A public module (no part of its dotted name starts with ``_``) is API: ``__all__`` lists exactly
the names the module defines, and each exported function, method, class and property has a
numpydoc docstring that ``numpydoc.validate`` accepts on the checks below. A private module
(``sdofweb.app.ui._sidebar``, ``sdofweb.app._store`` …) is not API: it and each function and
class it offers the rest of the package need a docstring saying what they are for, nothing
more.
"""

from __future__ import annotations

import ast
import importlib
import inspect
import pkgutil
from pathlib import Path

import sdofweb

#: numpydoc's checks that hold everywhere: a docstring with a one-line summary, every parameter
#: documented with a type and a description and none that does not exist, sections known and in
#: order, and a described Returns section for a function that returns a value.
CHECKS = {"GL06", "GL07", "GL08", "SS01", "PR01", "PR02", "PR04", "PR07", "RT01", "RT03"}


def _modules(*, app: bool) -> list[str]:
    """Every module of the core (all of ``sdofweb`` outside ``sdofweb.app``) or of the app layer,
    found on disk (nothing is imported: the core's list needs no Streamlit). A package's
    ``__main__`` (``python -m sdofweb.app.classroom``) is a command, not a module to import."""

    def walk(folder: Path, prefix: str) -> list[str]:
        found = []
        for info in pkgutil.iter_modules([str(folder)], prefix):
            if info.name.endswith(".__main__"):
                continue
            found.append(info.name)
            if info.ispkg:
                found += walk(folder / info.name.rpartition(".")[2], info.name + ".")
        return found

    names = walk(Path(sdofweb.__path__[0]), "sdofweb.")
    if app:
        return [name for name in names if name.startswith("sdofweb.app")]
    return ["sdofweb", *(name for name in names if not name.startswith("sdofweb.app"))]


def is_private(name: str) -> bool:
    """Whether the dotted module ``name`` is private: a part of it starts with ``_``."""
    return any(part.startswith("_") for part in name.split("."))


def public_modules(*, app: bool) -> list[str]:
    """Every public module of the core or of the app layer: the API."""
    return [name for name in _modules(app=app) if not is_private(name)]


def private_modules(*, app: bool) -> list[str]:
    """Every private module of the core or of the app layer: docstrings, no API."""
    return [name for name in _modules(app=app) if is_private(name)]


def undocumented(name: str) -> list[str]:
    """The module ``name`` itself and the functions and classes it offers the rest of the package
    (their names do not start with ``_``) that have no docstring."""
    module = importlib.import_module(name)
    missing = [] if (module.__doc__ or "").strip() else [name]
    for node in ast.parse(inspect.getsource(module)).body:
        if isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef, ast.ClassDef)):
            if not node.name.startswith("_") and not (ast.get_docstring(node) or "").strip():
                missing.append(f"{name}.{node.name}")
    return missing


def defined_names(module) -> set[str]:
    """The public names a module defines itself: functions, classes and constants."""
    tree = ast.parse(inspect.getsource(module))
    names = set()
    for node in tree.body:
        if isinstance(node, (ast.FunctionDef, ast.ClassDef)):
            names.add(node.name)
        elif isinstance(node, (ast.Assign, ast.AnnAssign)):
            targets = node.targets if isinstance(node, ast.Assign) else [node.target]
            names |= {target.id for target in targets if isinstance(target, ast.Name)}
    return {name for name in names if not name.startswith("_")}


def check_exports(name: str) -> None:
    """``__all__`` lists each public name the module defines (a helper is exported or private)
    and nothing it merely imports: ``from sdofweb.friction import *`` brings no ``np``."""
    module = importlib.import_module(name)
    assert hasattr(module, "__all__"), f"{name} has no __all__"
    assert len(module.__all__) == len(set(module.__all__))
    for exported_name in module.__all__:
        assert hasattr(module, exported_name), f"{name}.__all__ names a missing {exported_name}"
    namespace: dict = {}
    exec(f"from {name} import *", namespace)
    imported = {key for key, value in namespace.items() if inspect.ismodule(value)}
    assert not imported - {"SUBMODULES"}, f"{name} exports modules: {sorted(imported)}"
    if name != "sdofweb" and not hasattr(module, "__path__"):  # packages re-export
        assert set(module.__all__) == defined_names(module), name


def documented_objects(modules: list[str]) -> dict[str, object]:
    """Every function and class exported by ``modules`` (once, by the dotted name where it is
    defined), and the public methods and properties of those classes."""
    found: dict[str, object] = {}
    for name in modules:
        module = importlib.import_module(name)
        for item in (getattr(module, attribute) for attribute in module.__all__):
            is_code = inspect.isfunction(item) or inspect.isclass(item)
            if is_code and getattr(item, "__module__", "").startswith("sdofweb"):
                found[f"{item.__module__}.{item.__qualname__}"] = item
    objects: dict[str, object] = {}
    for dotted, item in sorted(found.items()):
        objects[dotted] = item
        if inspect.isclass(item):
            members = {  # its own and those of the package's classes it is built from
                name: member
                for base in reversed(item.__mro__)
                if base.__module__.startswith("sdofweb")
                for name, member in vars(base).items()
            }
            for member_name, member in members.items():
                is_member = isinstance(member, (staticmethod, classmethod, property))
                if not member_name.startswith("_") and (is_member or inspect.isfunction(member)):
                    objects[f"{dotted}.{member_name}"] = member
    return objects


def docstring_errors(dotted: str, target: object) -> list[str]:
    """numpydoc's findings on ``target``, named ``dotted``, of the kinds in CHECKS.

    A class documents its fields under Parameters or Attributes (of its own docstring or of a
    base class's): numpydoc asks for Parameters only, so its PR01 is replaced for classes by that
    rule.
    """
    from numpydoc.docscrape import NumpyDocString
    from numpydoc.validate import validate

    report = validate(dotted)
    errors = [f"{code}: {message}" for code, message in report["errors"] if code in CHECKS]
    if inspect.isclass(target):
        errors = [error for error in errors if not error.startswith("PR01")]
        documented: set[str] = set()
        for klass in target.__mro__:
            if klass.__module__.startswith("sdofweb") and klass.__doc__:
                doc = NumpyDocString(klass.__doc__)
                documented |= {
                    part.strip()
                    for section in ("Parameters", "Attributes")
                    for entry in doc[section]
                    for part in entry.name.split(",")
                }
        try:
            parameters = inspect.signature(target).parameters.items()
        except ValueError:  # an exception class built on a builtin: its message, no fields
            parameters = {}.items()
        fields = [
            name
            for name, parameter in parameters
            if not name.startswith("_")
            and parameter.kind not in (parameter.VAR_POSITIONAL, parameter.VAR_KEYWORD)
        ]
        missing = sorted(set(fields) - documented)
        if missing:
            errors.append(f"PR01: fields not documented: {missing}")
    return errors
