"""The public API: the exported names, a light import, numpydoc docstrings for every parameter."""

from __future__ import annotations

import ast
import importlib
import inspect
import pkgutil
import re
import subprocess
import sys
from pathlib import Path

import pytest

import sdofweb

ROOT = Path(__file__).resolve().parents[2]

PROMISED = {
    "Oscillator",
    "free_response",
    "forced_response",
    "frequency_response",
    "identify_file",
    "Response",
    "ForcedResponse",
    "amplification",
    "amplification_peak",
    "phase_lag",
    "REGIMES",
}


def test_all_is_exactly_the_promised_names():
    assert sorted(sdofweb.__all__) == sorted(PROMISED)
    assert len(sdofweb.__all__) == len(set(sdofweb.__all__))
    for name in sdofweb.__all__:
        assert hasattr(sdofweb, name), name


def test_regimes_are_the_four_documented_strings():
    assert sdofweb.REGIMES == ("undamped", "underdamped", "critically damped", "overdamped")


def test_import_does_not_load_streamlit_or_plotly():
    """A fresh interpreter: ``import sdofweb`` leaves the app's layers unloaded."""
    code = (
        "import sys, sdofweb\n"
        "loaded = sorted({m.split('.')[0] for m in sys.modules} & {'streamlit', 'plotly'})\n"
        "print(','.join(loaded))\n"
    )
    done = subprocess.run(
        [sys.executable, "-c", code],
        cwd=ROOT,
        capture_output=True,
        text=True,
        check=True,
        timeout=60,
    )
    assert done.stdout.strip() == ""


# --- numpydoc docstrings --------------------------------------------------------------------


def sections(doc: str) -> dict[str, list[str]]:
    """The numpydoc sections of a docstring: header (underlined with dashes) -> its lines."""
    lines = inspect.cleandoc(doc).splitlines()
    found: dict[str, list[str]] = {"": []}
    current, underline = "", False
    for line, following in zip(lines, [*lines[1:], ""], strict=True):
        if underline:
            underline = False
            continue
        title, dashes = line.strip(), following.strip()
        if title and set(dashes) == {"-"} and len(dashes) == len(title):
            current, underline = title, True
            found[current] = []
        else:
            found[current].append(line)
    return found


def documented_names(lines: list[str]) -> set[str]:
    """Names of the entries ``name : type`` (or ``a, b : type``) at the start of a line."""
    names: set[str] = set()
    for line in lines:
        entry = re.match(r"^(\w+(?:\s*,\s*\w+)*)\s*:", line)
        if entry:
            names.update(part.strip() for part in entry.group(1).split(","))
    return names


def parameters_of(function) -> list[str]:
    """The public parameters (a private field such as ``Progress._last_try`` is not API)."""
    return [
        name
        for name, parameter in inspect.signature(function).parameters.items()
        if name not in ("self", "cls")
        and not name.startswith("_")
        and parameter.kind not in (parameter.VAR_POSITIONAL, parameter.VAR_KEYWORD)
    ]


def _public_modules(*, app: bool) -> list[str]:
    """Every public module of the core (all of sdofweb outside sdofweb.app, subpackages
    included), or of the app layer."""
    names = []
    for info in pkgutil.walk_packages(sdofweb.__path__, "sdofweb."):
        private = any(part.startswith("_") for part in info.name.split("."))
        if not private and info.name.startswith("sdofweb.app") == app:
            names.append(info.name)
    return names if app else ["sdofweb", *names]


PUBLIC_MODULES = _public_modules(app=False)
APP_MODULES = _public_modules(app=True)


def _defined_names(module) -> set[str]:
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


@pytest.mark.parametrize("name", PUBLIC_MODULES + APP_MODULES)
def test_every_public_module_exports_exactly_what_it_defines(name):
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
        assert set(module.__all__) == _defined_names(module), name


def exported(kind):
    """Every object of ``kind`` named in the ``__all__`` of a public module of the core or of the
    app layer, once, by name."""
    found = {}
    for name in PUBLIC_MODULES + APP_MODULES:
        module = importlib.import_module(name)
        for item in (getattr(module, attribute) for attribute in module.__all__):
            if kind(item) and getattr(item, "__module__", "").startswith("sdofweb"):
                found[f"{item.__module__}.{item.__qualname__}"] = item
    return [found[key] for key in sorted(found)]


FUNCTIONS = exported(inspect.isfunction)
CLASSES = exported(inspect.isclass)
METHODS = [
    (cls, name, member)
    for cls in CLASSES
    for name, member in vars(cls).items()
    if not name.startswith("_")
    and (isinstance(member, (staticmethod, classmethod)) or inspect.isfunction(member))
]
PROPERTIES = [
    (cls, name, member)
    for cls in CLASSES
    for name, member in vars(cls).items()
    if not name.startswith("_") and isinstance(member, property)
]


def check_function_docstring(function, where: str) -> None:
    """A summary line, a Parameters entry per parameter, and a Returns section unless the return
    annotation is ``None`` (the annotations are strings: ``from __future__ import annotations``)."""
    doc = inspect.getdoc(function)
    assert doc, f"{where} has no docstring"
    found = sections(doc)
    assert found[""] and found[""][0].strip(), f"{where}: no summary line"
    params = parameters_of(function)
    if params:
        assert "Parameters" in found, f"{where}: no Parameters section"
        missing = set(params) - documented_names(found["Parameters"])
        assert not missing, f"{where}: parameters not documented: {sorted(missing)}"
    if inspect.signature(function).return_annotation != "None":
        assert "Returns" in found and any(line.strip() for line in found["Returns"]), (
            f"{where}: no Returns section"
        )


@pytest.mark.parametrize("function", FUNCTIONS, ids=lambda f: f"{f.__module__}.{f.__name__}")
def test_public_functions_have_numpydoc_parameters_and_returns(function):
    check_function_docstring(function, f"{function.__module__}.{function.__name__}")


@pytest.mark.parametrize(
    "cls, name, member", METHODS, ids=[f"{cls.__name__}.{name}" for cls, name, _ in METHODS]
)
def test_public_methods_have_numpydoc_parameters_and_returns(cls, name, member):
    check_function_docstring(getattr(cls, name), f"{cls.__name__}.{name}")


@pytest.mark.parametrize("cls", CLASSES, ids=lambda c: c.__name__)
def test_public_classes_document_every_constructor_parameter(cls):
    """Each field is in Parameters or Attributes of the class or of a base class it inherits."""
    documented: set[str] = set()
    for klass in cls.__mro__:
        if klass.__module__.startswith("sdofweb") and klass.__doc__:
            found = sections(klass.__doc__)
            for header in ("Parameters", "Attributes"):
                documented |= documented_names(found.get(header, []))
    assert cls.__doc__ and sections(cls.__doc__)[""][0].strip()
    missing = set(parameters_of(cls)) - documented
    assert not missing, f"{cls.__name__}: not documented: {sorted(missing)}"


@pytest.mark.parametrize(
    "cls, name, member", PROPERTIES, ids=[f"{cls.__name__}.{name}" for cls, name, _ in PROPERTIES]
)
def test_public_properties_have_a_docstring(cls, name, member):
    assert member.__doc__ and member.__doc__.strip(), f"{cls.__name__}.{name}"


def test_the_docstring_checker_sees_what_is_missing():
    """The checker itself fails a function whose parameter is not documented."""

    def undocumented(osc, t):
        """Summary.

        Parameters
        ----------
        osc : Oscillator
            The system.

        Returns
        -------
        float
        """

    with pytest.raises(AssertionError, match=r"not documented: \['t'\]"):
        check_function_docstring(undocumented, "undocumented")

    def no_returns(osc):
        """Summary.

        Parameters
        ----------
        osc : Oscillator
            The system.
        """

    with pytest.raises(AssertionError, match="no Returns"):
        check_function_docstring(no_returns, "no_returns")

    def draws(osc) -> None:
        """Summary.

        Parameters
        ----------
        osc : Oscillator
            The system.
        """

    check_function_docstring(draws, "draws")  # returns nothing: no Returns section needed


def _core_modules() -> list[str]:
    """The public modules of the core: every ``sdofweb/*.py`` and package but the app layer."""
    names = []
    for path in sorted((ROOT / "sdofweb").iterdir()):
        name = path.stem if path.suffix == ".py" else path.name
        is_module = path.suffix == ".py" or (path / "__init__.py").exists()
        if is_module and not name.startswith("_") and name != "app":
            names.append(name)
    return names


def test_every_core_module_is_an_attribute_of_the_package():
    """``sw.energy``, ``sw.beams`` …: each loads on first use, without an import statement."""
    code = (
        "import sdofweb as sw\n"
        f"for name in {_core_modules()!r}:\n"
        "    assert getattr(sw, name).__name__ == 'sdofweb.' + name, name\n"
        "    assert name in dir(sw), name\n"
    )
    subprocess.run([sys.executable, "-c", code], cwd=ROOT, check=True, timeout=60)
    assert {"energy", "phenomena", "transmissibility", "beams"} <= set(_core_modules())
