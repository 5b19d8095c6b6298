"""The core's public API: the exported names, a light import, and each module as an attribute of
the package (their docstrings: ``test_docstrings.py``)."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pytest
from docstrings import check_exports, public_modules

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


@pytest.mark.parametrize("name", public_modules(app=False))
def test_every_public_module_exports_exactly_what_it_defines(name):
    check_exports(name)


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
