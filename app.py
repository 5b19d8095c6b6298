"""sdofweb: the Streamlit entry point (`streamlit run app.py`).

The sidebar is built here, before the page runs, so its widgets keep their values across pages.
"""

import time

import streamlit as st

from sdofweb import ui

started = time.perf_counter()
st.set_page_config(page_title="sdofweb: SDOF vibrations", page_icon="〰️", layout="wide")
navigation = st.navigation(
    [
        st.Page("app_pages/time_response.py", title="Time response", icon="📈", default=True),
        st.Page("app_pages/frequency_response.py", title="Frequency response", icon="📊"),
    ]
)
ui.sidebar()
navigation.run()
st.session_state["_sdofweb_server_ms"] = 1e3 * (time.perf_counter() - started)
