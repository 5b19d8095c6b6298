"""The charts' figures (``charts._base.PlainFigure``) send what Plotly itself would: for every main
chart, its dict equals the dict of the figure Plotly builds from the same plain dicts with every
property validated (Plotly's public API, an independent encoder); each numpy dtype is encoded as
Plotly's own ``to_dict`` encodes it; Streamlit draws the figure through its ``to_dict``; and
reading ``data`` or ``layout`` validates, so a misspelt property fails there."""

from __future__ import annotations

import base64
import json
import sys
from pathlib import Path

import numpy as np
import plotly.graph_objects as go
import plotly.io
import pytest
from hypothesis import given
from hypothesis.extra import numpy as hnp
from plotly.utils import PlotlyJSONEncoder

from sdofweb.app.charts import _base as base

sys.path.insert(0, str(Path(__file__).resolve().parents[2] / "bench"))
import figures as bench_figures  # bench/figures.py: the main chart of each page


def _plotly_own(spec: dict) -> dict:
    """Plotly's dict of the figure of ``spec``, built with every property validated."""
    spec = dict(spec)
    if "frames" in spec:
        spec["frames"] = [base._typed_frame(frame, spec["data"]) for frame in spec["frames"]]
    own = go.Figure(spec).to_dict()
    for frame in own.get("frames", []):  # the types named for validation only
        for trace in frame["data"]:
            trace.pop("type")
    return own


def _sent(figure: dict) -> dict:
    """The figure as the browser receives it (its JSON, parsed), without ``layout.template`` and
    empty layout lists: the charts send ``{}`` (Streamlit's theme), which Plotly's validation
    writes as an empty scatter default, and Plotly's validation drops an empty list of
    annotations or shapes (which draws nothing)."""
    sent = json.loads(plotly.io.to_json(figure, validate=False))
    sent["layout"].pop("template")
    sent["layout"] = {key: value for key, value in sent["layout"].items() if value != []}
    return sent


@pytest.mark.parametrize("chart", list(bench_figures.CHARTS), ids=str)
def test_every_main_chart_sends_what_plotly_builds_from_the_same_dicts(chart, monkeypatch):
    built = []
    plain = base.figure

    def capture(traces, layout, frames=None):
        figure = plain(traces, layout, frames)
        built.append(figure)
        return figure

    monkeypatch.setattr(base, "figure", capture)
    figure = bench_figures.CHARTS[chart]()
    assert isinstance(figure, base.PlainFigure) and built == [figure]
    ours = figure.to_dict()
    assert ours["layout"]["template"] == {}
    assert _sent(ours) == _sent(_plotly_own(figure._spec))
    assert plotly.io.to_json(figure) == plotly.io.to_json(ours, validate=False)


ARRAYS = [
    np.arange(5),  # int64 within int8: Plotly narrows it
    np.array([1, 2**40]),  # int64 beyond int32: sent as a list
    np.array([-300, 40_000]),  # int64 within int32
    np.arange(4, dtype=np.uint64),
    np.ones((2, 3)),  # two dimensions: a shape
    np.linspace(0.0, 1.0, 7, dtype=np.float32),
    np.arange(10.0)[::3],  # not contiguous
    np.array([], dtype=float),
    np.array([True, False]),
    np.array(["a", "b"]),
]


@pytest.mark.parametrize("values", ARRAYS, ids=lambda v: f"{v.dtype}{v.shape}")
def test_each_array_is_encoded_as_plotly_encodes_it(values):
    own = go.Figure({"data": [{"type": "scatter", "customdata": values}]}).to_dict()
    ours = base.figure([{"type": "scatter", "customdata": values}], {}).to_dict()
    sent = [json.dumps(f["data"][0]["customdata"], cls=PlotlyJSONEncoder) for f in (ours, own)]
    assert sent[0] == sent[1]


@given(
    hnp.arrays(
        hnp.floating_dtypes(sizes=(32, 64), endianness="="),
        hnp.array_shapes(min_side=0, max_dims=2, max_side=9),
    )
)
def test_a_float_array_comes_back_bit_for_bit(values):
    encoded = base.typed_array(values)
    if values.size == 0:
        assert encoded is values
        return
    decoded = np.frombuffer(base64.b64decode(encoded["bdata"]), dtype=encoded["dtype"])
    assert decoded.tobytes() == np.ascontiguousarray(values).tobytes()
    assert decoded.reshape(values.shape).dtype == values.dtype


def test_a_range_is_sent_as_given_and_an_array_in_a_list_too():
    ours = base.figure(
        [{"type": "scatter", "y": np.ones(2), "z": [np.zeros(2)]}],
        {"xaxis": {"range": np.array([0.0, 1.0])}},
    ).to_dict()
    own = go.Figure({"data": [{"type": "scatter", "y": np.ones(2)}]}).to_dict()
    assert ours["data"][0]["y"] == own["data"][0]["y"]
    assert isinstance(ours["layout"]["xaxis"]["range"], np.ndarray)
    assert isinstance(ours["data"][0]["z"][0], np.ndarray)


def test_each_dict_is_new_and_the_figure_is_unchanged_by_what_is_done_to_it():
    figure = base.figure([{"type": "scatter", "y": np.ones(3)}], {"height": 300})
    drawn = figure.to_dict()
    drawn["layout"]["height"] = 1
    drawn["data"].clear()
    assert figure.to_dict()["layout"]["height"] == 300 and len(figure.to_dict()["data"]) == 1


def test_reading_a_figure_validates_it_so_a_misspelt_property_fails():
    figure = base.figure([{"type": "scatter", "y": np.ones(3), "colour": "red"}], {"heigth": 1})
    assert figure.to_dict()["data"][0]["colour"] == "red"  # drawing does not validate
    with pytest.raises(ValueError, match="colour"):
        figure.data  # noqa: B018


def test_frames_keep_their_typeless_traces_and_read_as_plotly_frames():
    frames = [{"name": f"f {i}", "data": [{"y": np.full(2, i), "base": 1}]} for i in range(3)]
    figure = base.figure([{"type": "bar", "y": np.zeros(2)}], {}, frames)
    assert [frame.name for frame in figure.frames] == ["f 0", "f 1", "f 2"]
    sent = figure.to_dict()["frames"]
    assert [frame["data"][0]["base"] for frame in sent] == [1, 1, 1]
    assert "type" not in sent[0]["data"][0]
