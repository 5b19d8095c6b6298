"""Class: a class session. The teacher starts it, pushes a question and watches the room answer;
students join with the code or the QR code, answer, and keep every try through a reload."""

import streamlit as st

from sdofweb.app import ui
from sdofweb.app.ui import classroom as class_ui
from sdofweb.app.ui import shell

shell.ensure()

st.title("Class: the room answers")
shown = class_ui.teacher()
found = None if shown else class_ui.student()
if shown is not None:
    class_ui.teacher_view(*shown)
elif found is not None:
    class_ui.student_view(found)
else:
    st.markdown(
        "Join your teacher's class with the code on the screen, answer the question pushed to "
        "the room, and see the feedback. Every try is kept: a reload brings it back."
    )
    class_ui.join_form()
    with st.expander("I am the teacher"):
        class_ui.teacher_sign_in()
class_ui.system_line(ui.current_config())
