"""release_memory: the app's periodic garbage collection, which production otherwise lacks."""

from __future__ import annotations

import gc
import weakref

import pytest

from sdofweb.app.ui import _process as ui


class Node:
    """An object in a reference cycle, which only the cyclic collector frees."""

    def __init__(self) -> None:
        self.partner = self


def _orphan_cycle() -> weakref.ref:
    return weakref.ref(Node())


@pytest.fixture
def collector_idle():
    """Automatic collection off, so that only release_memory can free a cycle."""
    gc.disable()
    yield
    gc.enable()


def test_release_frees_reference_cycles_once_the_interval_has_passed(monkeypatch, collector_idle):
    monkeypatch.setattr(ui, "_last_release_s", ui.time.monotonic() - ui.RELEASE_INTERVAL_S - 1)
    cycle = _orphan_cycle()
    ui.release_memory()
    assert cycle() is None


def test_release_waits_for_the_interval(monkeypatch, collector_idle):
    monkeypatch.setattr(ui, "_last_release_s", ui.time.monotonic() - ui.RELEASE_INTERVAL_S - 1)
    ui.release_memory()
    cycle = _orphan_cycle()
    ui.release_memory()  # right after a release: nothing is collected
    assert cycle() is not None
    gc.collect()


def test_release_trims_the_c_heap_where_glibc_offers_it(monkeypatch):
    calls = []
    monkeypatch.setattr(ui, "_MALLOC_TRIM", calls.append)
    monkeypatch.setattr(ui, "_last_release_s", ui.time.monotonic() - ui.RELEASE_INTERVAL_S - 1)
    ui.release_memory()
    assert calls == [0]
