"""Exercises: predict, then check. A seeded system, answers checked within a tolerance, the
worked solution and the chart."""

import streamlit as st

from sdofweb.app import charts, ui
from sdofweb.app.content import exercises
from sdofweb.app.ui import shell

shell.ensure()

st.title("Exercises: predict, then check")
st.markdown(
    "Work the answer out on paper, type it, then check it: the chart and the worked solution "
    "appear once you have answered. The seed makes your system: the same seed always gives the "
    "same numbers, so your teacher can give everyone their own. The sidebar's system is not used "
    "here; a link under the solution opens yours in the app."
)
kinds = list(exercises.KINDS)
choice_column, seed_column = st.columns([0.7, 0.3], vertical_alignment="bottom")
kind = choice_column.selectbox(
    "Exercise",
    options=kinds,
    format_func=lambda key: f"{kinds.index(key) + 1}. {exercises.KINDS[key][0]}",
    key="exercise_kind",
)
seed = seed_column.number_input(
    "Seed (your own system)",
    min_value=0,
    max_value=exercises.MAX_SEED,
    value=1,
    step=1,
    key="exercise_seed",
)
exercise = exercises.make_exercise(kind, int(seed))
st.caption(f"Paper {exercise.section} · seed {exercise.seed}")
st.markdown(exercise.question)

stem = f"{kind}-{exercise.seed}"
with st.form(key=f"form-{stem}"):
    typed = []
    for index, answer in enumerate(exercise.answers):
        key = f"answer-{stem}-{index}"
        if answer.choices:
            typed.append(st.radio(answer.label, answer.choices, index=None, key=key))
        else:
            text = st.text_input(answer.label, key=key, placeholder="e.g. 0.125 or 1.2e-3")
            typed.append(exercises.parse_answer(text) if text.strip() else None)
    st.caption("A number is right within 1 % of the key (a phase lag within 1 % or 0.5°).")
    if st.form_submit_button("Check my answer", type="primary"):
        st.session_state[f"checked-{stem}"] = True
if not st.session_state.get(f"checked-{stem}"):
    st.stop()

for answer, given in zip(exercise.answers, typed, strict=True):
    key_text = answer.value if answer.choices else answer.with_unit(answer.value)
    if given is None:
        st.warning(
            f"**No answer read** for {answer.label}: type one plain number such as 0.125 or "
            f"1.2e-3 (a decimal point, no units). The key is {key_text}.",
            icon=":material/help:",
        )
        continue
    verdict = "Right" if answer.check(given) else "Not yet"
    if answer.choices:
        detail = f"you chose {given}; the key is {key_text}"
    else:
        error = exercises.relative_error(given, answer.value)
        detail = f"you gave {answer.with_unit(given)}, the key is {key_text} ({error:+.2%} off)"
    message = f"**{verdict}** — {answer.label}: {detail}; accepted {answer.tolerance_text}."
    if verdict == "Right":
        st.success(message, icon=":material/check_circle:")
    else:
        st.error(message, icon=":material/cancel:")

st.subheader("Worked solution")
for line in exercise.solution:
    st.latex(line)
osc = exercise.config.oscillator
if exercise.chart == "frequency":
    figure = charts.frequency_response_figure(osc, exercise.config.omega)
else:
    start = osc.free_amplitude_phase(exercise.config.x0, exercise.config.v0)
    envelope = (
        (start[0], osc.sigma) if osc.c > 0.0 and start and not exercise.config.forced else None
    )
    figure = charts.time_response_figure(exercise.config.response(), envelope=envelope)
ui.chart(figure, key="exercise_chart", caption=exercise.caption)
st.page_link(
    "pages/time_response.py",
    label="Open this system on the Time response page",
    query_params=exercise.config.to_query(),
    icon=":material/arrow_forward:",
)
