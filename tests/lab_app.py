"""Entry point for the lab pages' tests: app.py's navigation and sidebar plus the lab pages."""

from pathlib import Path

import streamlit as st

from sdofweb import ui

ROOT = Path(__file__).resolve().parent.parent
PAGES = {
    "identify": "Lab: identify from a free decay",
    "beams": "Beams: natural frequencies and mode shapes",
}

st.set_page_config(page_title="sdofweb: SDOF vibrations", layout="wide")
navigation = st.navigation(
    [st.Page(str(ROOT / "app_pages" / "time_response.py"), title="Time response", default=True)]
    + [
        st.Page(str(ROOT / "app_pages" / f"{name}.py"), title=title)
        for name, title in PAGES.items()
    ]
)
ui.sidebar()
navigation.run()
