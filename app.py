"""sdofweb: the Streamlit entry point (`streamlit run app.py`).

The sidebar is built here, before the page runs, so its widgets keep their values across pages.
The pages live in ``app_pages/``: a folder named ``pages/`` beside this file would make Streamlit
run a session's first script run in its legacy multipage mode. The pages have no icons: a page
icon becomes the favicon, which Streamlit fetches from the internet.
"""

import streamlit as st

from sdofweb import ui

ui.import_page_libraries()  # before any figure: a half-imported pandas breaks Plotly
st.set_page_config(page_title="sdofweb: SDOF vibrations", layout="wide")
navigation = st.navigation(
    {
        "Learn": [
            st.Page("app_pages/guide.py", title="Guide"),
            st.Page("app_pages/exercises.py", title="Exercises"),
        ],
        "Response": [
            st.Page("app_pages/time_response.py", title="Time response", default=True),
            st.Page("app_pages/frequency_response.py", title="Frequency response"),
        ],
        "Phenomena": [
            st.Page("app_pages/damping_regimes.py", title="Damping regimes"),
            st.Page("app_pages/forced_vibration.py", title="Forced vibration"),
            st.Page("app_pages/energy_phase.py", title="Energy and phase plane"),
            st.Page("app_pages/animation.py", title="Animation"),
        ],
        "Models": [
            st.Page("app_pages/stiffness_elements.py", title="Stiffness elements"),
            st.Page("app_pages/dry_friction.py", title="Dry friction"),
            st.Page("app_pages/hysteretic_damping.py", title="Hysteretic damping"),
            st.Page("app_pages/any_excitation.py", title="Any excitation"),
        ],
        "Lab": [
            st.Page("app_pages/identify.py", title="Identify from a free decay"),
            st.Page("app_pages/beams.py", title="Beams and mode shapes"),
        ],
    }
)
ui.follow_link()
ui.learning_aids(navigation.url_path or "time_response")  # the default page's url_path is ""
ui.sidebar()
ui.release_memory()
navigation.run()
