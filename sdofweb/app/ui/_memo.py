"""The app's one way to keep what it computes: :func:`memo`.

The rule, decided where each value is asked for (``across_sessions``):

- **shared between sessions**: values computed from the app's parameters alone (the sidebar's
  configuration, a page's own numbers and choices). A class mostly opens the teacher's link, so
  many sessions ask for the same charts. They are kept in :data:`SHARED`, one bounded store for
  the process (:class:`sdofweb.app._store.SharedStore`), a value from its second request on (a
  figure, a :class:`~sdofweb.app.charts._base.PlainFigure`, holds its JSON form already).
- **per session**: values computed from what a visitor uploads or pastes, which no other session
  may see. They are kept in the visitor's ``st.session_state``, the last
  :data:`SESSION_ENTRIES` of each name, and end with the session. Nothing is written to disk.

Either way a value is handed out as it was kept, never copied: keep only values nobody changes
(the core's results are frozen, their arrays read-only; a figure is only drawn).
"""

from __future__ import annotations

from collections import OrderedDict
from collections.abc import Callable, Hashable
from typing import Any, TypeVar

import streamlit as st

from sdofweb.app._store import SharedStore, array_bytes
from sdofweb.app.charts import PlainFigure

__all__ = ["SESSION_ENTRIES", "SHARED", "held_bytes", "memo"]

_T = TypeVar("_T")


def held_bytes(value: Any) -> int:
    """What a value counts for in :data:`SHARED`'s byte bound.

    Parameters
    ----------
    value : object
        A value to keep.

    Returns
    -------
    int
        A figure's :attr:`~sdofweb.app.charts._base.PlainFigure.nbytes` (its arrays' base64 text),
        also inside a tuple or list (a page keeps a motion with its chart), else the bytes of the
        value's numpy arrays (:func:`sdofweb.app._store.array_bytes`).
    """
    if isinstance(value, PlainFigure):
        return value.nbytes
    if isinstance(value, (tuple, list)):
        return sum(held_bytes(item) for item in value)
    return array_bytes(value)


#: The values shared by every session of this process: up to 256 values and 8 MB (a figure
#: counted by its arrays' base64 text, any other value by its numpy arrays' bytes), about 32 MB
#: resident. A class on the teacher's values needs a few dozen; a class dragging sliders
#: anywhere shares few anyway.
SHARED = SharedStore(max_entries=256, max_bytes=8_000_000, size=held_bytes)

#: Values of each name a session keeps: the one shown and the one before (a setting changed
#: and changed back costs nothing).
SESSION_ENTRIES = 2

_SESSION_SLOT = "_sdofweb_memo"  # session state: {name: OrderedDict(inputs: value)}


def memo(name: str, inputs: Hashable, compute: Callable[[], _T], *, across_sessions: bool) -> _T:
    """``compute()``'s value for ``inputs``, kept by the rule of the module.

    Parameters
    ----------
    name : str
        Names the value among the app's, e.g. ``"time_response"``.
    inputs : hashable
        Everything ``compute`` uses: the :class:`~sdofweb.app.parameters.Config` and the page's
        own inputs, or a file's fingerprint and the options it is read with. Two requests get the
        same value exactly when their names and inputs are equal (``==``), so nothing ``compute``
        uses may be left out.
    compute : callable
        Computes the value (called with no arguments, only when none is kept).
    across_sessions : bool
        True for a value of the app's parameters alone (shared by every session, in
        :data:`SHARED`); False for one computed from what the visitor uploaded or pasted (kept in
        this session only).

    Returns
    -------
    object
        The value kept or just computed: draw it or read it, never change it.

    Raises
    ------
    Exception
        Whatever ``compute`` raises; nothing is kept then.
    """
    if across_sessions:
        return SHARED.get((name, inputs), compute)
    kept = st.session_state.setdefault(_SESSION_SLOT, {}).setdefault(name, OrderedDict())
    if inputs in kept:
        kept.move_to_end(inputs)
        return kept[inputs]
    value = compute()
    kept[inputs] = value
    while len(kept) > SESSION_ENTRIES:
        kept.popitem(last=False)
    return value
