"""Figures shared by every session of one app process: built once for identical inputs.

A class mostly opens the teacher's link, so many sessions draw the same charts. A
:class:`FigureCache` keeps the figures built lately, keyed on everything they are built from
(the sidebar's :class:`~sdofweb.app.parameters.Config` and the page's own inputs), so that a
session asking for a figure another session has drawn gets it without building it again.

Sharing one figure between sessions is safe because nothing writes to it once built: Streamlit's
``st.plotly_chart`` only reads a figure (``Figure.to_dict`` returns a deep copy, which it then
encodes); ``tests/app/test_figure_cache.py`` holds that. So the cache keeps the figure object
itself. Measured for the time chart (501 points a trace, about 2.5 ms to build): ``st.cache_data``
unpickles its value on every hit, 4.3 ms for this figure; a figure's dict handed to
``st.plotly_chart`` is validated by Plotly, 4.7 ms; a shared figure costs Streamlit's own
encoding only, 1.0 ms.

Plotly only, no Streamlit. The standard library's :class:`collections.OrderedDict` gives the
least-recently-used order; ``functools.lru_cache`` bounds only the number of entries, and a
byte bound is needed as well, since one figure holds from 15 kB to over 1 MB of arrays.
"""

from __future__ import annotations

import threading
from collections import OrderedDict
from collections.abc import Callable, Hashable
from dataclasses import dataclass

import numpy as np
import plotly.graph_objects as go

__all__ = ["CacheStats", "FigureCache", "figure_bytes"]


def figure_bytes(figure: go.Figure) -> int:
    """Bytes of numeric data (numpy arrays) in the figure's traces and frames.

    The figure's resident size is about three times this (measured with ``tracemalloc``: 49 kB
    for the time chart's 15 kB of arrays, 186 kB for the frequency chart's 73 kB).

    Parameters
    ----------
    figure : plotly.graph_objects.Figure
        A figure.

    Returns
    -------
    int
        The arrays' bytes added up.
    """
    parts = [trace.to_plotly_json() for trace in figure.data]
    parts += [frame.to_plotly_json() for frame in figure.frames]
    total = 0
    while parts:
        item = parts.pop()
        if isinstance(item, np.ndarray):
            total += item.nbytes
        elif isinstance(item, dict):
            parts.extend(item.values())
        elif isinstance(item, (list, tuple)):
            parts.extend(item)
    return total


@dataclass(frozen=True)
class CacheStats:
    """What a :class:`FigureCache` holds and has served.

    Attributes
    ----------
    entries : int
        Figures held.
    nbytes : int
        Their :func:`figure_bytes` added up.
    hits, misses : int
        Requests served from the cache, and requests that built their figure.
    """

    entries: int
    nbytes: int
    hits: int
    misses: int


class FigureCache:
    """A bounded, thread-safe, least-recently-used store of figures by the inputs they show.

    Streamlit runs every session's reruns on threads of their own, so every access takes a lock;
    a figure is built outside it, so that one session's build does not hold up another's hit.
    Two sessions missing the same key at once both build it, and the figure built first is kept.

    Parameters
    ----------
    max_entries : int
        Most figures held.
    max_bytes : int
        Most :func:`figure_bytes` held, added up over the figures. A figure larger than this is
        returned but not kept.
    """

    def __init__(self, *, max_entries: int, max_bytes: int) -> None:
        if max_entries < 1:
            raise ValueError(f"max_entries must be at least 1, got {max_entries!r}")
        if max_bytes < 1:
            raise ValueError(f"max_bytes must be at least 1, got {max_bytes!r}")
        self.max_entries = max_entries
        self.max_bytes = max_bytes
        self._figures: OrderedDict[Hashable, tuple[go.Figure, int]] = OrderedDict()
        self._nbytes = 0
        self._hits = 0
        self._misses = 0
        self._lock = threading.Lock()

    def get(self, key: Hashable, build: Callable[[], go.Figure]) -> go.Figure:
        """The figure for ``key``: the one held, or ``build()``'s, which is then kept.

        Parameters
        ----------
        key : hashable
            Everything the figure is built from, and a name that tells the figure apart from
            other figures built from the same values. Keys are compared with ``==``.
        build : callable
            Builds the figure (called with no arguments, only on a miss).

        Returns
        -------
        plotly.graph_objects.Figure
            The figure, shared with every other caller of the same key: read it, never change it.
        """
        with self._lock:
            held = self._figures.get(key)
            if held is not None:
                self._figures.move_to_end(key)
                self._hits += 1
                return held[0]
            self._misses += 1
        figure = build()
        size = figure_bytes(figure)
        if size > self.max_bytes:
            return figure
        with self._lock:
            held = self._figures.get(key)
            if held is not None:  # another session built it meanwhile
                return held[0]
            self._figures[key] = (figure, size)
            self._nbytes += size
            while len(self._figures) > self.max_entries or self._nbytes > self.max_bytes:
                _, (_, dropped) = self._figures.popitem(last=False)
                self._nbytes -= dropped
        return figure

    def stats(self) -> CacheStats:
        """What the cache holds and has served so far."""
        with self._lock:
            return CacheStats(len(self._figures), self._nbytes, self._hits, self._misses)

    def clear(self) -> None:
        """Drop every figure and reset the counts."""
        with self._lock:
            self._figures.clear()
            self._nbytes = self._hits = self._misses = 0
