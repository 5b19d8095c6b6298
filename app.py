"""sdofweb: the Streamlit entry point (`streamlit run app.py`).

The sidebar is built here, before the page runs, so its widgets keep their values across pages.
"""

import streamlit as st

from sdofweb import ui

st.set_page_config(page_title="sdofweb: SDOF vibrations", layout="wide")
navigation = st.navigation(
    [
        st.Page(
            "app_pages/time_response.py",
            title="Time response",
            icon=":material/show_chart:",
            default=True,
        ),
        st.Page(
            "app_pages/frequency_response.py",
            title="Frequency response",
            icon=":material/equalizer:",
        ),
    ]
)
ui.sidebar()
navigation.run()
