"""ui.memo's rule: a value of the parameters alone is shared by every session (from its second
request on); a value kept per session stays in it, the last SESSION_ENTRIES of each name."""

from __future__ import annotations

import pytest
from streamlit.testing.v1 import AppTest

from sdofweb.app.ui import _memo


def _script() -> None:
    import streamlit as st

    from sdofweb.app import ui

    calls = st.session_state.setdefault("calls", [])
    shared = st.session_state["shared"]
    for key in st.session_state["keys"]:
        value = ui.memo(
            "test_memo",
            key,
            lambda key=key: calls.append(key) or ("value of", key),
            across_sessions=shared,
        )
        assert value == ("value of", key)


def session(keys: list[int], *, shared: bool) -> list[int]:
    """The keys whose value a new session computed, asking for ``keys`` in one run."""
    at = AppTest.from_function(_script, default_timeout=30)
    at.session_state["keys"] = keys
    at.session_state["shared"] = shared
    at.run()
    assert not at.exception, [e.value for e in at.exception]
    return at.session_state["calls"]


@pytest.fixture(autouse=True)
def empty_store():
    _memo.SHARED.clear()
    yield
    _memo.SHARED.clear()


def test_a_session_keeps_the_last_two_values_of_a_name():
    assert _memo.SESSION_ENTRIES == 2
    # 1, 2 computed; 1 found; 3 computed and 2, the least recent, dropped; 1 found; 2 computed
    assert session([1, 2, 1, 3, 1, 2], shared=False) == [1, 2, 3, 2]


def test_what_a_session_keeps_no_other_session_sees():
    assert session([7, 7], shared=False) == [7]
    assert session([7], shared=False) == [7]
    assert _memo.SHARED.stats().entries == 0


def test_a_shared_value_is_kept_from_its_second_request_and_found_by_other_sessions():
    assert session([5], shared=True) == [5]  # asked once: computed, not kept
    assert session([5], shared=True) == [5]  # asked again: computed and kept
    assert session([5, 5], shared=True) == []  # another session finds it
    assert _memo.SHARED.stats().entries == 1
