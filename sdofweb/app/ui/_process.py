"""What a server process does for all its sessions: give memory back, import the libraries
that sessions would otherwise race to import.
"""

from __future__ import annotations

import ctypes
import gc
import importlib
import sys
import threading
import time

__all__ = [
    "PAGE_LIBRARIES",
    "RELEASE_INTERVAL_S",
    "import_page_libraries",
    "release_memory",
]


RELEASE_INTERVAL_S = 10.0


_release_lock = threading.Lock()


_last_release_s = time.monotonic()


_MALLOC_TRIM = getattr(ctypes.CDLL(None), "malloc_trim", None) if sys.platform == "linux" else None


def release_memory() -> None:
    """Collect garbage and give freed heap memory back, at most every ``RELEASE_INTERVAL_S``.

    Streamlit's collection after every rerun (``runner.postScriptGC``) is off in production: it
    took 40 % of the server's CPU under classroom load. Without any, the reference cycles of
    sessions that have expired wait for a full collection that an idle server never reaches. And
    glibc's ``malloc`` keeps the freed pages inside its heap unless asked (``malloc_trim``; other
    C libraries have no such call and skip that step). One call costs about 0.1 s of CPU, so about
    1 % of a core at this interval. Called from ``app.py`` on every rerun.
    """
    global _last_release_s
    if time.monotonic() - _last_release_s < RELEASE_INTERVAL_S:
        return
    if not _release_lock.acquire(blocking=False):
        return  # another session's rerun is at it
    try:
        _last_release_s = time.monotonic()
        gc.collect()
        if _MALLOC_TRIM is not None:
            _MALLOC_TRIM(0)
    finally:
        _release_lock.release()


#: Libraries a page loads on first use that other sessions' code may find half-imported.
PAGE_LIBRARIES = ("pandas", "pyarrow")  # both loaded by st.data_editor (Stiffness elements)


def import_page_libraries() -> None:
    """Import every library of :data:`PAGE_LIBRARIES` before this run builds anything.

    Plotly's validators look for pandas in ``sys.modules`` without importing it. While one
    session's first ``st.data_editor`` imports pandas, every session building a figure on another
    thread finds the module half-initialised and fails ("partially initialized module 'pandas'
    has no attribute 'Series'"). An ``import`` waits for an import running on another thread to
    finish, so importing here, from ``app.py`` at the start of every run, gives every session the
    whole module. Only the first run of a process pays for it: about 0.45 s, and 71 MB of
    resident memory that the process's first visit to Stiffness elements would add anyway.
    """
    for name in PAGE_LIBRARIES:
        importlib.import_module(name)
