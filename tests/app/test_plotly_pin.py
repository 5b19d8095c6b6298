"""The Plotly that ``charts.base.figure`` relies on: inside the range pyproject.toml pins, with the
private Figure attributes that skip validation (bench/figures.py: validated figures cost 2 to 7
times as much to build).

Plotly documents neither ``_validate=False`` nor ``_frame_objs``; a Plotly outside the pinned range
may drop them, so the pin is the tested minor and these tests say when a new one breaks them.
"""

from __future__ import annotations

import tomllib
from importlib.metadata import version
from pathlib import Path

import numpy as np
import plotly.graph_objects as go
import pytest
from packaging.requirements import Requirement
from packaging.version import Version
from plotly_spec import decode

from sdofweb.app.charts import base

PYPROJECT = Path(__file__).resolve().parents[2] / "pyproject.toml"


def _plotly_requirement() -> Requirement:
    extras = tomllib.loads(PYPROJECT.read_text())["project"]["optional-dependencies"]
    (found,) = [Requirement(text) for text in extras["app"] if Requirement(text).name == "plotly"]
    return found


def test_the_installed_plotly_is_inside_the_pinned_range():
    requirement = _plotly_requirement()
    assert requirement.specifier.contains(Version(version("plotly"))), (
        f"plotly {version('plotly')} is outside {requirement}: run tests/app/test_plotly_pin.py "
        "and bench/figures.py with it, then widen the pin"
    )


def test_the_pin_is_one_minor_release():
    """An upper bound, and the lowest version allowed shares its major.minor with the highest."""
    specifier = _plotly_requirement().specifier
    bounds = {bound.operator: Version(bound.version) for bound in specifier}
    assert set(bounds) == {">=", "<"}, f"plotly{specifier}: want >=X.Y,<X.(Y+1)"
    lowest, below = bounds[">="], bounds["<"]
    assert (below.major, below.minor, below.micro) == (lowest.major, lowest.minor + 1, 0)


def test_figure_skips_validation():
    """``_validate=False`` is what makes ``base.figure`` fast: a misspelt property goes through
    unchecked (the chart tests rebuild every figure with validation on to catch it)."""
    built = base.figure([{"type": "scatter", "y": np.ones(3), "colour": "red"}], {"heigth": 1})
    assert built.to_dict()["data"][0]["colour"] == "red"
    assert built.to_dict()["layout"]["heigth"] == 1
    with pytest.raises(ValueError, match="colour"):
        go.Figure(built.to_dict())


def test_figure_attaches_unvalidated_frames():
    """Frames go in ``_frame_objs`` unvalidated: they reach ``to_dict()`` and ``frames``, with
    their typeless traces left as they are."""
    frames = [{"name": f"f {i}", "data": [{"y": np.full(2, i), "base": 1}]} for i in range(3)]
    built = base.figure([{"type": "bar", "y": np.zeros(2)}], {}, frames)
    assert [frame.name for frame in built.frames] == ["f 0", "f 1", "f 2"]
    sent = built.to_dict()["frames"]
    assert [frame["data"][0]["base"] for frame in sent] == [1, 1, 1]
    np.testing.assert_array_equal(decode(sent[2]["data"][0]["y"]), [2, 2])
