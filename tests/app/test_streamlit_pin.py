"""The Streamlit that ``ui.shell`` relies on: inside the range pyproject.toml pins, with the
private page flag that lets the page fragment run its page again.

Streamlit lets the page that ``st.navigation`` returns run once per run of the app: its
``StreamlitPage.run`` refuses unless the private ``_can_be_called`` is set, and clears it. The
page runs in a keyed fragment (``shell._run_page``), and a rerun of that fragment alone (every
sidebar slider move) calls ``run`` on the same page object again, so the shell sets the flag
first. There is no public way to do it, so the pin is the tested minor and these tests say when a
new one breaks it (the AppTests that move a sidebar slider and read the page hold it too:
tests/app/test_app.py, test_time_window.py).
"""

from __future__ import annotations

import inspect
import tomllib
from importlib.metadata import version
from pathlib import Path

from packaging.requirements import Requirement
from packaging.version import Version
from streamlit.navigation.page import StreamlitPage

from sdofweb.app.ui import shell

PYPROJECT = Path(__file__).resolve().parents[2] / "pyproject.toml"


def _streamlit_requirement() -> Requirement:
    extras = tomllib.loads(PYPROJECT.read_text())["project"]["optional-dependencies"]
    requirements = [Requirement(text) for text in extras["app"]]
    (found,) = [requirement for requirement in requirements if requirement.name == "streamlit"]
    return found


def test_the_installed_streamlit_is_inside_the_pinned_range():
    requirement = _streamlit_requirement()
    assert requirement.specifier.contains(Version(version("streamlit"))), (
        f"streamlit {version('streamlit')} is outside {requirement}: run "
        "tests/app/test_streamlit_pin.py and tests/app/test_app.py with it, then widen the pin"
    )


def test_the_pin_is_one_minor_release():
    """An upper bound, and the lowest version allowed shares its major.minor with the highest."""
    specifier = _streamlit_requirement().specifier
    bounds = {bound.operator: Version(bound.version) for bound in specifier}
    assert set(bounds) == {">=", "<"}, f"streamlit{specifier}: want >=X.Y,<X.(Y+1)"
    lowest, below = bounds[">="], bounds["<"]
    assert (below.major, below.minor, below.micro) == (lowest.major, lowest.minor + 1, 0)


def test_a_page_runs_only_while_its_private_flag_is_set_and_clears_it():
    """What the shell sets is what ``StreamlitPage.run`` checks and clears."""
    run = inspect.getsource(StreamlitPage.run)
    assert "if not self._can_be_called:" in run
    assert "self._can_be_called = False" in run
    assert "page._can_be_called = True" in inspect.getsource(shell._run_page)
