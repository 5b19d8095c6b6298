"""Entry point for the model pages' tests: app.py's navigation plus the model pages."""

from pathlib import Path

import streamlit as st

from sdofweb import ui

ROOT = Path(__file__).resolve().parent.parent
PAGES = ("stiffness_elements", "dry_friction", "hysteretic_damping", "any_excitation")

st.set_page_config(page_title="sdofweb: SDOF vibrations", layout="wide")
navigation = st.navigation(
    [st.Page(str(ROOT / "app_pages" / "time_response.py"), default=True)]
    + [st.Page(str(ROOT / "app_pages" / f"{name}.py")) for name in PAGES]
)
ui.sidebar()
navigation.run()
