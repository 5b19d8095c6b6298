"""Figures kept by the app's shared store (:mod:`sdofweb.app.memo`): built once, drawn by many.

What the store keeps of a figure is a :class:`SharedFigure`: the built figure, which nobody
changes afterwards, with the dict Plotly sends to a browser computed once. Plotly's
``Figure.to_dict`` deep-copies a figure and walks it to encode its arrays on every call, and
``st.plotly_chart`` calls it every time a session draws the figure: measured here, 1.0 ms for the
time chart (2 ms to build) and 9.7 ms for the frequency chart with its 15 animation frames (7 ms
to build). A shared figure's ``to_dict`` returns a copy of the dict it holds: 0.04 and 0.25 ms.
The other ways of sharing cost more: ``st.cache_data`` unpickles its value on every hit (4.3 ms
for the time chart), and a dict handed to ``st.plotly_chart`` is validated by Plotly (4.7 ms).

Sharing one figure between sessions is safe because nothing writes to it: Streamlit only reads
it (its ``to_dict`` gives every caller containers of its own), and the pages only draw it;
``tests/app/test_figure_cache.py`` holds both.

Plotly only, no Streamlit.
"""

from __future__ import annotations

from typing import Any

import plotly.graph_objects as go

from sdofweb.app.memo import array_bytes

__all__ = ["SharedFigure", "held_bytes", "prepared"]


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


def prepared(value: Any) -> Any:
    """What the shared store keeps of a value: a figure as a :class:`SharedFigure`, else itself.

    Parameters
    ----------
    value : object
        A value just computed, which its maker does not keep.

    Returns
    -------
    object
        ``value``, a figure among them turned into a shared one (the same object).
    """
    return SharedFigure.share(value) if isinstance(value, go.Figure) else value


def held_bytes(value: Any) -> int:
    """What a kept value counts for in the shared store's byte bound.

    Parameters
    ----------
    value : object
        A value as :func:`prepared` returns it.

    Returns
    -------
    int
        A shared figure's :attr:`SharedFigure.nbytes`, else the bytes of the value's numpy arrays
        (:func:`sdofweb.app.memo.array_bytes`).
    """
    return value.nbytes if isinstance(value, SharedFigure) else array_bytes(value)
