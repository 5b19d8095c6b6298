"""Figures shared by every session of one app process: built once for identical inputs.

A class mostly opens the teacher's link, so many sessions draw the same charts. A
:class:`FigureCache` keeps the figures built lately, keyed on everything they are built from
(the sidebar's :class:`~sdofweb.app.parameters.Config` and the page's own inputs), so that a
session asking for a figure another session has drawn gets it without building it again.

What it keeps is a :class:`SharedFigure`: the built figure, which nobody changes afterwards, with
the dict Plotly sends to a browser computed once. Plotly's ``Figure.to_dict`` deep-copies a figure
and walks it to encode its arrays on every call, and ``st.plotly_chart`` calls it every time a
session draws the figure: measured here, 1.0 ms for the time chart (2 ms to build) and 9.7 ms
for the frequency chart with its 15 animation frames (7 ms to build). A shared figure's
``to_dict`` returns a copy of the dict it holds: 0.04 and 0.25 ms. The other ways of sharing cost
more: ``st.cache_data`` unpickles its value on every hit (4.3 ms for the time chart), and a dict
handed to ``st.plotly_chart`` is validated by Plotly (4.7 ms).

A figure is kept from its second request on. One asked for once (a student dragging a slider to
a value nobody else picks) is not kept: every figure kept lives long for Python's garbage
collector, and a stream of them made its full collections six times as frequent, each stopping
every session of the process (with 90 students dragging sliders to random values, a p95 of
1.6 s instead of 0.14 s without sharing).

Sharing one figure between sessions is safe because nothing writes to it: Streamlit only reads
it (its ``to_dict`` gives every caller containers of its own), and the pages only draw it;
``tests/app/test_figure_cache.py`` holds both.

Plotly only, no Streamlit. The standard library's :class:`collections.OrderedDict` gives the
least-recently-used order; ``functools.lru_cache`` bounds only the number of entries, and a
byte bound is needed as well, since one figure is from 30 kB to over 1 MB.
"""

from __future__ import annotations

import threading
from collections import OrderedDict
from collections.abc import Callable, Hashable
from dataclasses import dataclass
from typing import Any

import plotly.graph_objects as go

__all__ = ["CacheStats", "FigureCache", "SharedFigure"]


def _copy_tree(item: Any) -> Any:
    """A copy of nested dicts and lists; their leaves (strings and numbers) are shared."""
    if isinstance(item, dict):
        return {key: _copy_tree(value) for key, value in item.items()}
    if isinstance(item, list):
        return [_copy_tree(value) for value in item]
    return item


def _array_text_bytes(item: Any) -> int:
    """Characters of the base64 text of every typed array (``{"dtype", "bdata"}``) in ``item``."""
    if isinstance(item, dict):
        own = len(item["bdata"]) if isinstance(item.get("bdata"), str) else 0
        return own + sum(_array_text_bytes(value) for value in item.values())
    if isinstance(item, list):
        return sum(_array_text_bytes(value) for value in item)
    return 0


class SharedFigure(go.Figure):
    """A figure that nobody changes once built, drawn by many sessions.

    :meth:`to_dict` returns a copy of the dict the figure had when it was shared (what Plotly's
    own ``to_dict`` would return), without Plotly's deep copy and array encoding. Everything that
    turns a figure into JSON goes through ``to_dict``: ``st.plotly_chart``,
    ``plotly.io.to_json``, ``Figure.to_json``. The figure's ``data``, ``layout`` and ``frames``
    are those of the figure built; changing them would not change what is drawn, so do not.

    Parameters
    ----------
    data, layout, frames, skip_invalid : see plotly.graph_objects.Figure
        As for a Plotly figure; a shared figure is made by :meth:`share`
        from a built one, not by this constructor.
    """

    _sent: dict

    @classmethod
    def share(cls, figure: go.Figure) -> SharedFigure:
        """Turn a freshly built figure into a shared one (the same object, no copy).

        Parameters
        ----------
        figure : plotly.graph_objects.Figure
            The figure, which its builder does not keep.

        Returns
        -------
        SharedFigure
            ``figure`` itself, now of this class.
        """
        sent = figure.to_dict()
        figure.__class__ = cls
        figure._sent = sent
        return figure  # type: ignore[return-value]  # its class is now cls

    def to_dict(self) -> dict:
        """The figure as Plotly sends it (arrays as base64 typed arrays), in new containers.

        Returns
        -------
        dict
            ``{"data": [...], "layout": {...}}``, and ``"frames"`` if it has any.
        """
        return _copy_tree(self._sent)

    @property
    def nbytes(self) -> int:
        """Characters of the base64 text of its arrays: most of its JSON, and about a quarter of
        the memory it holds (measured with ``tracemalloc``: the time chart's 20 kB of array text
        are in 28 kB of JSON and 78 kB resident; the frequency chart's 98 kB, 129 kB, 353 kB)."""
        return _array_text_bytes(self._sent)


@dataclass(frozen=True)
class CacheStats:
    """What a :class:`FigureCache` holds and has served.

    Attributes
    ----------
    entries : int
        Figures held.
    nbytes : int
        Their :attr:`SharedFigure.nbytes` added up.
    hits, misses : int
        Requests served from the cache, and requests that built their figure.
    """

    entries: int
    nbytes: int
    hits: int
    misses: int


class FigureCache:
    """A bounded, thread-safe, least-recently-used store of figures by the inputs they show.

    A figure is kept when its key is asked for again: the hashes of the last ``4 * max_entries``
    keys that were not held are remembered (a hash that two keys share only keeps a figure
    earlier). Streamlit runs every session's reruns on threads of their own, so every access
    takes a lock; a figure is built outside it, so that one session's build does not hold up
    another's hit. Two sessions missing the same key at once both build it, and the figure
    built first is kept.

    Parameters
    ----------
    max_entries : int
        Most figures held.
    max_bytes : int
        Most :attr:`SharedFigure.nbytes` held, added up over the figures.
    """

    def __init__(self, *, max_entries: int, max_bytes: int) -> None:
        if max_entries < 1:
            raise ValueError(f"max_entries must be at least 1, got {max_entries!r}")
        if max_bytes < 1:
            raise ValueError(f"max_bytes must be at least 1, got {max_bytes!r}")
        self.max_entries = max_entries
        self.max_bytes = max_bytes
        self._figures: OrderedDict[Hashable, tuple[SharedFigure, int]] = OrderedDict()
        self._asked: OrderedDict[int, None] = OrderedDict()  # hashes of keys not held
        self._nbytes = 0
        self._hits = 0
        self._misses = 0
        self._lock = threading.Lock()

    def get(self, key: Hashable, build: Callable[[], go.Figure]) -> go.Figure:
        """The figure for ``key``: the one held, or ``build()``'s, which is kept if ``key`` was
        asked for lately.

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
            The figure: a :class:`SharedFigure` when kept, shared with every other caller of the
            same key (draw it, never change it). A figure larger than ``max_bytes`` is not kept.
        """
        with self._lock:
            held = self._figures.get(key)
            if held is not None:
                self._figures.move_to_end(key)
                self._hits += 1
                return held[0]
            self._misses += 1
            digest = hash(key)
            asked_before = digest in self._asked
            if asked_before:
                del self._asked[digest]
            else:
                self._asked[digest] = None
                while len(self._asked) > 4 * self.max_entries:
                    self._asked.popitem(last=False)
        if not asked_before:
            return build()
        figure = SharedFigure.share(build())
        size = figure.nbytes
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
        """What the cache holds and has served so far.

        Returns
        -------
        CacheStats
            Figures held, bytes of their arrays' text, hits and misses.
        """
        with self._lock:
            return CacheStats(len(self._figures), self._nbytes, self._hits, self._misses)

    def clear(self) -> None:
        """Drop every figure and reset the counts."""
        with self._lock:
            self._figures.clear()
            self._asked.clear()
            self._nbytes = self._hits = self._misses = 0
