"""The public API: the exported names, a light import, numpydoc docstrings for every parameter."""

from __future__ import annotations

import inspect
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
    return [
        name
        for name, parameter in inspect.signature(function).parameters.items()
        if name not in ("self", "cls")
        and parameter.kind not in (parameter.VAR_POSITIONAL, parameter.VAR_KEYWORD)
    ]


def exported(kind):
    return [
        getattr(sdofweb, name) for name in sorted(sdofweb.__all__) if kind(getattr(sdofweb, name))
    ]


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
    doc = inspect.getdoc(function)
    assert doc, f"{where} has no docstring"
    found = sections(doc)
    assert found[""] and found[""][0].strip(), f"{where}: no summary line"
    params = parameters_of(function)
    if params:
        assert "Parameters" in found, f"{where}: no Parameters section"
        missing = set(params) - documented_names(found["Parameters"])
        assert not missing, f"{where}: parameters not documented: {sorted(missing)}"
    assert "Returns" in found and any(line.strip() for line in found["Returns"]), (
        f"{where}: no Returns section"
    )


@pytest.mark.parametrize("function", FUNCTIONS, ids=lambda f: f.__name__)
def test_public_functions_have_numpydoc_parameters_and_returns(function):
    check_function_docstring(function, function.__name__)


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
