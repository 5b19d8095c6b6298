"""Guide: the paper's sequence step by step, each with its key equation and links into the app."""

import streamlit as st

from sdofweb.app import ui
from sdofweb.app.content import guide
from sdofweb.app.ui import shell

shell.ensure()

st.title("Guide: SDOF vibration in eight steps")
st.markdown(
    "The steps follow the paper, from periodic motion to the lab. Each link opens a page with "
    "that step's system already set (the link holds the values, so you can bookmark or share it); "
    "change one value at a time from there. On every page the sidebar has **What to notice on "
    "this page** and a **Glossary of symbols**."
)
for number, step in enumerate(guide.STEPS, start=1):
    st.subheader(f"{number}. {step.title}", anchor=f"step-{number}")
    st.caption(f"Paper {step.section}")
    st.markdown(step.text)
    ui.display_equation(step.equation)
    for link in step.links:
        st.page_link(
            link.path,
            label=link.label,
            query_params=link.query or None,
            icon=":material/arrow_forward:",
        )
