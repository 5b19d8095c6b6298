"""Exercises: predict, then check. A seeded system, answers read as people type them and checked
within a tolerance, hints that name the usual mistakes, then the worked solution and the chart."""

import streamlit as st

from sdofweb.app.content.exercises import WORKING_FIGURES
from sdofweb.app.ui import exercise as exercise_ui
from sdofweb.app.ui import shell

shell.ensure()

st.title("Exercises: predict, then check")
# Folded, so that the answer's feedback and the tries stay on one screen after a check.
st.expander("How it works: hints, three tries, the seed", icon=":material/help:").markdown(
    f"Work the answer out on paper, keeping {WORKING_FIGURES} significant figures or more in every "
    "step, type it, then check it. A wrong answer gets a hint; the worked "
    "solution and the chart open when you are right, when you ask after a try, or after three "
    "tries. The seed makes your system: the same seed always gives the same numbers, and the link "
    "in the address bar opens this exercise with this seed anywhere. The sidebar's system is not "
    "used here; a link under the solution opens yours in the app."
)
exercise = exercise_ui.choose_exercise()
st.caption(f"Paper {exercise.section} · seed {exercise.seed}")
st.markdown(exercise.question)
progress = exercise_ui.answer_form(exercise)
exercise_ui.worked_solution(exercise, progress)
