"""The Exercises page's Streamlit pieces: the exercise and seed (kept in the URL), the answer form
with its feedback and tries, and the worked solution.

The page's own URL parameters are ``exercise`` and ``seed`` (``?exercise=regime&seed=3``), beside
the sidebar's. A link sets them on the session's first run, and again whenever the URL holds other
values than the page last wrote (a followed link, the browser's back button); otherwise the
widgets rule, and every run writes them back into the URL. Returning to the page from another one
keeps the last exercise and seed. Tries are kept per exercise and seed for the session
(:class:`~sdofweb.app.content.feedback.Progress`).
"""

from __future__ import annotations

from collections.abc import Sequence

import streamlit as st

from sdofweb.app import charts, regimes
from sdofweb.app.content import exercises
from sdofweb.app.content.answer_sheet import DEFAULT_SEED, exercise_from_query, exercise_query
from sdofweb.app.content.exercises import Exercise, precision_text
from sdofweb.app.content.feedback import TRIES_BEFORE_SOLUTION, Line, Progress, assess
from sdofweb.app.ui import chart

__all__ = [
    "answer_form",
    "choose_exercise",
    "feedback",
    "solution",
    "worked_solution",
]

_CHOICE = "_exercise_choice"  # (kind, seed) last shown, for a return to the page
_WRITTEN = "_exercise_written"  # the exercise and seed parameters the page last put in the URL
_PROGRESS = "_exercise_progress"  # (kind, seed) → Progress
_ICONS = {"right": ":material/check_circle:", "wrong": ":material/cancel:"}


def choose_exercise() -> Exercise:
    """The exercise and seed pickers (loaded from the URL when a link asks), and their exercise.

    A link's ignored values are named in a warning; the choice is written back into the URL's
    ``exercise`` and ``seed``.

    Returns
    -------
    Exercise
        :func:`~sdofweb.app.content.exercises.make_exercise` of the exercise and seed picked.
    """
    state = st.session_state
    url = {name: st.query_params[name] for name in ("exercise", "seed") if name in st.query_params}
    if url and url != state.get(_WRITTEN):
        parsed = exercise_from_query(url)
        state["exercise_kind"], state["exercise_seed"] = parsed.kind, parsed.seed
        if parsed.ignored:
            reasons = "; ".join(item.reason for item in parsed.ignored)
            st.warning(f"Some link values were ignored: {reasons}.", icon=":material/warning:")
    kind, seed = state.get(_CHOICE, (next(iter(exercises.KINDS)), DEFAULT_SEED))
    state.setdefault("exercise_kind", kind)
    state.setdefault("exercise_seed", seed)
    kinds = list(exercises.KINDS)
    choice_column, seed_column = st.columns([0.7, 0.3], vertical_alignment="bottom")
    kind = choice_column.selectbox(
        "Exercise",
        options=kinds,
        format_func=lambda key: f"{kinds.index(key) + 1}. {exercises.KINDS[key][0]}",
        key="exercise_kind",
    )
    seed = int(
        seed_column.number_input(
            "Seed (your own system)",
            min_value=0,
            max_value=exercises.MAX_SEED,
            step=1,
            key="exercise_seed",
        )
    )
    state[_CHOICE] = (kind, seed)
    written = exercise_query(kind, seed)
    if url != written:
        st.query_params.update(written)
    state[_WRITTEN] = written
    return exercises.make_exercise(kind, seed)


def _progress(exercise: Exercise) -> Progress:
    every = st.session_state.setdefault(_PROGRESS, {})
    return every.setdefault((exercise.kind, exercise.seed), Progress())


def answer_form(exercise: Exercise) -> Progress:
    """The boxes, "Check my answer", the feedback, and the button that opens the solution.

    Parameters
    ----------
    exercise : Exercise
        The exercise answered (its kind and seed key the boxes and the session's progress).

    Returns
    -------
    Progress
        The student's work on this exercise and seed, after this run's check if any.
    """
    progress = _progress(exercise)
    stem = f"{exercise.kind}-{exercise.seed}"
    with st.form(key=f"form-{stem}"):
        typed = []
        # Side by side: the feedback and the tries below stay on one screen after a check.
        columns = st.columns(len(exercise.answers), vertical_alignment="bottom")
        for index, (answer, column) in enumerate(zip(exercise.answers, columns, strict=True)):
            key = f"answer-{stem}-{index}"
            if key not in st.session_state and progress.typed is not None:
                st.session_state[key] = progress.typed[index]  # back on this exercise
            if answer.choices:
                typed.append(column.radio(answer.label, answer.choices, index=None, key=key))
            else:
                typed.append(  # how precisely to work in each entry's help: a line under the
                    column.text_input(  # entries pushed the feedback below a laptop's fold
                        answer.label,
                        key=key,
                        placeholder=answer.placeholder,
                        help=precision_text(exercise),
                    )
                )
        if st.form_submit_button("Check my answer", type="primary", key=f"check-{stem}"):
            progress.check(exercise, typed)
    if progress.typed is None:
        return progress
    feedback(assess(exercise, progress.typed, revealed=progress.solution_open))
    if not progress.solution_open and progress.tries:
        left = TRIES_BEFORE_SOLUTION - progress.tries
        with st.container(horizontal=True, vertical_alignment="center"):  # one row: in view
            st.button(
                "Show the worked solution",
                key=f"solution-{stem}",
                on_click=progress.ask_for_solution,
                icon=":material/lightbulb:",
            )
            st.caption(
                f"Try {progress.tries} of {TRIES_BEFORE_SOLUTION}: the worked solution opens "
                f"after {left} more, or now if you ask.",
                width="content",
            )
    return progress


def feedback(lines: Sequence[Line]) -> None:
    """The feedback on each box: a request in yellow, a verdict in green or red, what was read.

    Parameters
    ----------
    lines : sequence of Line
        From :func:`~sdofweb.app.content.feedback.assess`.
    """
    for line in lines:
        if line.kind == "request":
            st.warning(line.text, icon=":material/edit:")
            continue
        (st.success if line.kind == "right" else st.error)(line.text, icon=_ICONS[line.kind])
        if line.note:
            st.caption(line.note)
    if any(line.kind == "request" for line in lines):
        st.caption("Not counted as a try: a check counts once every box holds a number.")


def worked_solution(exercise: Exercise, progress: Progress) -> None:
    """The worked solution, the chart of the system and a link to it, once the solution is open.

    Parameters
    ----------
    exercise : Exercise
        The exercise: its solution lines, chart, caption and configuration.
    progress : Progress
        The student's work on it; nothing is drawn until ``progress.solution_open``.
    """
    if not progress.solution_open:
        return
    st.subheader("Worked solution")
    if not progress.solved and not progress.asked:
        st.caption(f"After {TRIES_BEFORE_SOLUTION} tries, here is how it goes.")
    solution(exercise, chart_key="exercise_chart")


def solution(exercise: Exercise, *, chart_key: str) -> None:
    """The worked solution's lines, the chart of the system and a link to it.

    Parameters
    ----------
    exercise : Exercise
        The exercise: its solution lines, chart, caption and configuration.
    chart_key : str
        The chart's element key.
    """
    for line in exercise.solution:
        st.latex(line)
    config = exercise.config
    if exercise.chart == "frequency":
        figure = charts.frequency_response_figure(config.oscillator, config.omega)
    else:
        figure = charts.time_response_figure(
            config.response(), envelope=regimes.free_envelope(config)
        )
    chart(figure, key=chart_key, caption=exercise.caption)
    st.page_link(
        "pages/time_response.py",
        label="Open this system on the Time response page",
        query_params=config.to_query(),
        icon=":material/arrow_forward:",
    )
