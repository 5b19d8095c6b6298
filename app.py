"""sdofweb: the Streamlit entry point (`streamlit run app.py`)."""

import streamlit as st

st.set_page_config(page_title="sdofweb: SDOF vibrations", layout="wide")
st.title("Single-degree-of-freedom vibrations")
