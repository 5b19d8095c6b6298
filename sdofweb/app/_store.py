"""A bounded store of values computed from the app's parameters, shared by every session.

The app keeps what it computes in one of two places, and :func:`sdofweb.app.ui.memo` is the only
way in to both: values computed from the sidebar's and the pages' parameters alone are shared by
every session of the process, in a :class:`SharedStore` (a class opening the teacher's link asks
for the same charts); values computed from what a visitor uploads or pastes stay in the visitor's
session. This module holds the shared store; it imports neither Streamlit nor Plotly (what a
figure counts for comes in through ``size``).

A value is kept from its second request on. One asked for once (a student dragging a slider to a
value nobody else picks) is not kept: every value kept lives long for Python's garbage collector,
and a stream of them made its full collections six times as frequent, each stopping every session
of the process (with 90 students dragging sliders to random values, a p95 of 1.6 s instead of 0.14
s without sharing). Kept values are shared, never copied: only values nobody changes belong here
(the core's results are frozen, with read-only arrays; a figure is only drawn).

The standard library's :class:`collections.OrderedDict` gives the least-recently-used order;
``functools.lru_cache`` bounds only the number of entries, and a byte bound is needed as well,
since one value is from a few kB to over 1 MB.
"""

from __future__ import annotations

import dataclasses
import threading
from collections import OrderedDict
from collections.abc import Callable, Hashable
from dataclasses import dataclass
from typing import Any, TypeVar

import numpy as np

__all__ = ["SharedStore", "StoreStats", "array_bytes"]

_T = TypeVar("_T")


def array_bytes(value: object) -> int:
    """Bytes of the numpy arrays in ``value``, through tuples, lists, dicts and dataclasses.

    Parameters
    ----------
    value : object
        A value to keep.

    Returns
    -------
    int
        The arrays' ``nbytes`` added up (0 for a value holding none).
    """
    if isinstance(value, np.ndarray):
        return int(value.nbytes)
    if isinstance(value, (tuple, list)):
        return sum(array_bytes(item) for item in value)
    if isinstance(value, dict):
        return sum(array_bytes(item) for item in value.values())
    if dataclasses.is_dataclass(value) and not isinstance(value, type):
        return sum(array_bytes(getattr(value, f.name)) for f in dataclasses.fields(value))
    return 0


@dataclass(frozen=True)
class StoreStats:
    """What a :class:`SharedStore` holds and has served.

    Attributes
    ----------
    entries : int
        Values held.
    nbytes : int
        Their sizes added up (as the store's ``size`` measures them).
    hits, misses : int
        Requests served from the store, and requests that computed their value.
    """

    entries: int
    nbytes: int
    hits: int
    misses: int


class SharedStore:
    """A bounded, thread-safe, least-recently-used store of values by the inputs they come from.

    A value is kept when its key is asked for again: the hashes of the last ``4 * max_entries``
    keys that were not held are remembered (a hash that two keys share only keeps a value
    earlier). Streamlit runs every session's reruns on threads of their own, so every access
    takes a lock; a value is computed outside it, so that one session's work does not hold up
    another's hit. Two sessions missing the same key at once both compute it, and the value
    computed first is kept.

    Parameters
    ----------
    max_entries : int
        Most values held.
    max_bytes : int
        Most bytes held (each value's ``size``), added up over the values.
    size : callable, optional
        The bytes a kept value counts for (default: :func:`array_bytes`).
    """

    def __init__(
        self,
        *,
        max_entries: int,
        max_bytes: int,
        size: Callable[[Any], int] = array_bytes,
    ) -> None:
        if max_entries < 1:
            raise ValueError(f"max_entries must be at least 1, got {max_entries!r}")
        if max_bytes < 1:
            raise ValueError(f"max_bytes must be at least 1, got {max_bytes!r}")
        self.max_entries = max_entries
        self.max_bytes = max_bytes
        self._size = size
        self._values: OrderedDict[Hashable, tuple[Any, int]] = OrderedDict()
        self._asked: OrderedDict[int, None] = OrderedDict()  # hashes of keys not held
        self._nbytes = 0
        self._hits = 0
        self._misses = 0
        self._lock = threading.Lock()

    def get(self, key: Hashable, compute: Callable[[], _T]) -> _T:
        """The value for ``key``: the one held, or ``compute()``'s, which is kept if ``key`` was
        asked for lately.

        Parameters
        ----------
        key : hashable
            Everything the value is computed from, and a name that tells it apart from other
            values computed from the same inputs. Keys are compared with ``==``.
        compute : callable
            Computes the value (called with no arguments, only on a miss).

        Returns
        -------
        object
            The value, shared with every other caller of the same key: use it, never change
            it. A value larger than ``max_bytes`` is not kept.
        """
        with self._lock:
            held = self._values.get(key)
            if held is not None:
                self._values.move_to_end(key)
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
            return compute()
        value = compute()
        size = self._size(value)
        if size > self.max_bytes:
            return value
        with self._lock:
            held = self._values.get(key)
            if held is not None:  # another session computed it meanwhile
                return held[0]
            self._values[key] = (value, size)
            self._nbytes += size
            while len(self._values) > self.max_entries or self._nbytes > self.max_bytes:
                _, (_, dropped) = self._values.popitem(last=False)
                self._nbytes -= dropped
        return value

    def stats(self) -> StoreStats:
        """What the store holds and has served so far.

        Returns
        -------
        StoreStats
            Values held, their bytes, hits and misses.
        """
        with self._lock:
            return StoreStats(len(self._values), self._nbytes, self._hits, self._misses)

    def clear(self) -> None:
        """Drop every value and reset the counts."""
        with self._lock:
            self._values.clear()
            self._asked.clear()
            self._nbytes = self._hits = self._misses = 0
