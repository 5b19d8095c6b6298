"""Plotly figures of the oscillator's responses: core results in, ``go.Figure`` out.

Figures are plain ``go.Figure`` objects with axis domains (cheaper to build than
``make_subplots``), numpy arrays in every trace (Plotly encodes them as base64), uniformly sampled
traces given by ``x0`` and ``dx`` instead of a repeated time array, transparent backgrounds and no
fixed font colour, so that they follow the host's light or dark theme. Colours: Okabe–Ito.

The package's modules each draw one page's figures; the two main figures live in ``_time`` and
``_frequency`` and the class dashboard's in ``_room`` (private: their helpers are the charts' own),
the shared style and :class:`PlainFigure` in ``_base``; what the rest of the app uses of them is
re-exported here.
"""

from sdofweb.app.charts._base import PlainFigure
from sdofweb.app.charts._frequency import (
    FREQUENCY_HEIGHT,
    FRF_FAMILY_ZETAS,
    frequency_response_figure,
)
from sdofweb.app.charts._room import CATEGORY_LABELS, answers_figure, spread_figure
from sdofweb.app.charts._time import time_response_figure

__all__ = [
    "CATEGORY_LABELS",
    "FREQUENCY_HEIGHT",
    "FRF_FAMILY_ZETAS",
    "PlainFigure",
    "answers_figure",
    "frequency_response_figure",
    "spread_figure",
    "time_response_figure",
]
