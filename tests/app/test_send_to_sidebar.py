"""A page can load computed m, c, k into the shared sidebar (ui.send_to_sidebar)."""

from streamlit.testing.v1 import AppTest

from sdofweb.app.parameters import QUANTITIES

SCRIPT = """
import streamlit as st
from sdofweb.app import ui
from sdofweb.app.ui import _sidebar
_sidebar.sidebar()
_sidebar.sync_url()
st.button("Use in sidebar", key="load", on_click=ui.send_to_sidebar, kwargs=VALUES)
st.write(ui.current_config().oscillator.k)
"""


def run_with(values: dict) -> AppTest:
    at = AppTest.from_string(SCRIPT.replace("VALUES", repr(values)), default_timeout=30).run()
    at.button(key="load").click().run()
    assert not at.exception
    return at


def test_values_reach_the_sidebar_and_the_url():
    at = run_with({"m": 5.0, "k": 123.0, "c": 3.5})
    assert at.session_state["m"] == 5.0
    assert at.session_state["k"] == 123.0
    assert at.session_state["c"] == 3.5
    assert at.session_state["damping_mode"] == "c"
    assert at.query_params["k"] in ("123", ["123"])
    assert not at.info


def test_damping_given_as_zeta_switches_to_c():
    at = AppTest.from_string(SCRIPT.replace("VALUES", repr({"c": 2.0})), default_timeout=30)
    at.session_state["more_controls"] = True  # the box with the damping switch, open
    at.run()
    at.radio(key="damping_mode_choice").set_value("zeta").run()
    at.button(key="load").click().run()
    assert at.session_state["damping_mode"] == "c" and at.session_state["c"] == 2.0


def test_out_of_range_values_are_clipped_and_the_sidebar_says_so():
    too_stiff = QUANTITIES["k"].maximum * 10.0
    at = run_with({"k": too_stiff})
    assert at.session_state["k"] == QUANTITIES["k"].maximum
    assert len(at.info) == 1 and "clipped" in at.info[0].value and "k = " in at.info[0].value
