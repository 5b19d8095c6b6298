"""The class dashboard's figures (sdofweb.app.charts._room) and the escaping of visitors' text.

Counts are checked against numbers written in the test; the histogram's bins against where a
ratio must fall by hand (1 in the bin centred on the key); every figure is rebuilt with Plotly's
validation on. Escaping is checked by rendering with markdown-it-py (a CommonMark renderer,
not Streamlit's code) and comparing with the text typed.
"""

from __future__ import annotations

import base64
import html
import math

import numpy as np
import plotly.graph_objects as go
from hypothesis import example, given
from hypothesis import strategies as st
from markdown_it import MarkdownIt

from sdofweb.app.charts import _room as room
from sdofweb.app.classroom import escape_markdown


def _validated(figure: go.Figure) -> dict:
    """The figure's dict, after rebuilding it with validation (raises on a misspelt property)."""
    go.Figure(figure.to_dict())
    return figure.to_dict()


def test_the_answers_figure_shows_each_count_by_its_word():
    figure = _validated(room.answers_figure({"right": 12, "mistake": 5, "wrong": 0}))
    bars = figure["data"][0]
    assert dict(zip(bars["y"], bars["x"], strict=True)) == {
        "right": 12,
        "a usual mistake": 5,
        "another wrong value": 0,
        "nothing readable": 0,
    }
    assert list(bars["text"]) == [str(x) for x in bars["x"]]  # the count is written, not only drawn
    assert bars["y"][-1] == "right"  # Plotly draws the last category on top
    assert figure["layout"]["xaxis"]["title"]["text"] == "students"


def _bin(ratio: float) -> int:
    """The histogram bin of a ratio, by hand: bins of 0.1 in log10 from -2.05."""
    return math.floor((math.log10(ratio) + 2.05) / 0.1)


def test_the_spread_puts_a_right_answer_in_the_bin_of_the_key():
    figure = _validated(room.spread_figure([1.0, 1.009, 0.992, 53.3 / 7.303, 0.0, -1.0, 1e3]))
    histogram = figure["data"][0]
    histogram["x"] = np.frombuffer(
        base64.b64decode(histogram["x"]["bdata"]), histogram["x"]["dtype"]
    )
    xbins = histogram["xbins"]
    assert (xbins["start"], xbins["size"]) == (-2.05, 0.1)
    kept = [10.0**x for x in histogram["x"]]
    assert len(kept) == 4  # 0, -1 and 1000 are not drawn
    assert {_bin(r) for r in kept[:3]} == {20}  # the bin from -0.05 to 0.05: the key's
    assert _bin(kept[3]) == 29  # k/m over ωn = ωn ≈ 7.3: log10 = 0.86, in 0.85 to 0.95
    assert "3 beyond 0.01 to 100 or ≤ 0, not drawn" in figure["layout"]["title"]["text"]
    assert figure["layout"]["shapes"][0]["x0"] == 0.0  # the key's line at answer/key = 1


def test_a_choice_shows_every_option_and_the_key_in_green():
    options = {"underdamped": 3, "critically damped": 0, "overdamped": 7}
    figure = _validated(room.spread_figure(choices=options, key="overdamped"))
    bars = figure["data"][0]
    assert dict(zip(bars["x"], bars["y"], strict=True)) == options
    colours = dict(zip(bars["x"], bars["marker"]["color"], strict=True))
    assert colours["overdamped"] == room.CATEGORY_COLOURS["right"]
    assert colours["underdamped"] != room.CATEGORY_COLOURS["right"]


_MARKDOWN = MarkdownIt("commonmark")


@given(st.text(max_size=40))
@example("**Ada** _x_ `c` [a](b) <b>Bob</b> # 1. \\*")
def test_escaped_text_renders_as_typed(text):
    """Whatever a nickname holds, CommonMark shows exactly those characters (HTML-escaped)."""
    text = " ".join(text.split())  # as stored: single spaces, no control characters
    text = "".join(ch for ch in text if ch.isprintable())
    rendered = _MARKDOWN.renderInline(escape_markdown(text))
    assert html.unescape(rendered) == text
