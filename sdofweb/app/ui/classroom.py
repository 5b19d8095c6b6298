"""The Class page's Streamlit pieces: joining, the student's question and tries, the teacher's
dashboard, and "Follow me" on every page.

Who is who, for this browser tab's session:

- a **student** joined with the class code (typed, or from the student link ``/classroom?code=…``
  the QR code holds) and got a random id. The id is kept in the Class page's URL
  (``?student=…``), so a reload, a lost connection or another app process finds the student and
  every try again in the database; nothing else identifies a student (no account, an optional
  nickname);
- a **teacher** typed the server's teacher key (:func:`teacher_key`: the setting
  ``SDOFWEB_TEACHER_KEY`` or the secret ``teacher_key``, else a key the database keeps, printed in
  the server's log and by ``python -m sdofweb.app.classroom``). The key starts a class and
  reopens the classes it started; the session then holds the class code and its teacher token.
  The token never appears in a URL: a reload asks for the key again;
- or, where the secrets configure Streamlit's sign-in (an ``[auth]`` section for an OpenID
  Connect provider) and list ``teacher_emails``, a **teacher** signed in with ``st.login`` as one
  of those addresses. Such a teacher gets a key of their own
  (:func:`~sdofweb.app.classroom.signed_in_teacher_key`), so their classes are theirs alone, and a
  reload finds them signed in still.

The database is :func:`store`'s: the setting ``SDOFWEB_CLASS_DB`` or the secret
``class_database`` (a SQLAlchemy URL, e.g. ``postgresql+psycopg://user:password@host/db``),
else ``data/classroom.sqlite3`` in the folder the server was started in.
"""

from __future__ import annotations

import hmac
import os
import sys
from collections.abc import Mapping
from pathlib import Path

import streamlit as st

from sdofweb.app import _sharing as sharing
from sdofweb.app import classroom
from sdofweb.app.charts import CATEGORY_LABELS, answers_figure, spread_figure
from sdofweb.app.classroom import ClassError, ClassStore, Question, RateLimited
from sdofweb.app.content import answer_sheet, exercises
from sdofweb.app.content.feedback import assess
from sdofweb.app.parameters import QUANTITIES, Config
from sdofweb.app.ui import _share as share
from sdofweb.app.ui import chart
from sdofweb.app.ui import exercise as exercise_ui

__all__ = [
    "DASHBOARD_S",
    "PAGE_PATH",
    "WATCH_S",
    "follow_control",
    "join_form",
    "store",
    "student",
    "student_view",
    "system_line",
    "teacher",
    "teacher_key",
    "teacher_sign_in",
    "teacher_view",
    "watch",
]

#: The Class page's URL path.
PAGE_PATH = "classroom"
#: Seconds between two looks of a student's screen at the class (a new question, a reveal, a
#: "Follow me"), and between two updates of the teacher's dashboard.
WATCH_S = 2.0
DASHBOARD_S = 2.0

_STUDENT = "_class_student"  # session state: the Student, once joined
_TEACHER = "_class_teacher"  # session state: (code, token) of the class the teacher shows
_KEY = "_class_key"  # session state: the teacher key, once typed right
_FOLLOW_SEEN = "_class_follow_seen"  # the "Follow me" count this student has acted on
_SHOWN = "_class_shown"  # what the student's Class page showed: (question, revealed, closed)
_FOLLOWING = "class_follow"  # the student's toggle: follow the teacher's screen


def _secret_value(name: str) -> object:
    """A value of Streamlit's secrets (``.streamlit/secrets.toml``) as read, None without it."""
    try:
        return st.secrets.get(name)
    except FileNotFoundError:  # no secrets file at all
        return None


def _secret(name: str) -> str | None:
    """A text of Streamlit's secrets, None without it."""
    value = _secret_value(name)
    return str(value) if value else None


def _listed_teachers() -> tuple[str, ...] | None:
    """The addresses of the teachers ``st.login`` recognises (the secret ``teacher_emails``);
    None unless the secrets configure Streamlit's sign-in (``[auth]``) and list them."""
    listed = _secret_value("teacher_emails")
    if not _secret_value("auth") or not listed:
        return None
    if isinstance(listed, str):
        listed = [listed]
    if not isinstance(listed, (list, tuple)):
        return None
    return tuple(str(address) for address in listed if str(address).strip())


def _database_url() -> str:
    return (
        os.environ.get(classroom.DATABASE_ENV)
        or _secret("class_database")
        or classroom.default_url(Path("data"))
    )


@st.cache_resource(show_spinner=False)
def _open(url: str) -> ClassStore:
    return ClassStore(url)


def store() -> ClassStore:
    """The class store of this server (opened, and migrated, once per process).

    Returns
    -------
    ClassStore
        The store on the server's database (:func:`~sdofweb.app.classroom._schema.configured_url`).
    """
    return _open(_database_url())


@st.cache_resource(show_spinner=False)
def _server_key(url: str, configured: str | None) -> str:
    key = _open(url).teacher_key(configured)
    if not configured:
        print(f"sdofweb: the Class page's teacher key is {key}", file=sys.stderr, flush=True)
    return key


def teacher_key() -> str:
    """The server's teacher key: ``SDOFWEB_TEACHER_KEY``, else the secret ``teacher_key``, else
    the one the database keeps (printed in the server's log the first time it is asked for).

    Returns
    -------
    str
        The key a teacher types to start a class.
    """
    configured = os.environ.get(classroom.TEACHER_KEY_ENV) or _secret("teacher_key")
    return _server_key(_database_url(), configured)


# ---- who is who ---------------------------------------------------------------------------


def student() -> classroom.Student | None:
    """The student this session is, if any: joined here, or found by the URL's ``student``.

    Returns
    -------
    Student or None
        The student, or None for a session that has not joined a class.
    """
    state = st.session_state
    known = state.get(_STUDENT)
    if known is not None:
        return known
    student_id = st.query_params.get("student")
    if not student_id:
        return None
    found = store().student(student_id)
    if found is None:
        st.warning(
            "This student link's class has ended, or the link is not whole: join again with the "
            "class code.",
            icon=":material/warning:",
        )
        del st.query_params["student"]
        return None
    _became_student(found)
    return found


def _became_student(found: classroom.Student) -> None:
    state = st.session_state
    state[_STUDENT] = found
    state[_FOLLOW_SEEN] = store().stamp(found.code)[1]  # follow the next press, not the last
    state.setdefault(_FOLLOWING, True)


def teacher() -> tuple[str, str] | None:
    """The class this session's teacher runs, if any.

    Returns
    -------
    tuple of str or None
        (class code, teacher token), or None when this session started no class.
    """
    return st.session_state.get(_TEACHER)


def _name(found: classroom.Student) -> str:
    return (
        classroom.escape_markdown(found.nickname) if found.nickname else f"student {found.number}"
    )


# ---- joining ------------------------------------------------------------------------------


def join_form() -> None:
    """The code (filled in from the student link) and an optional nickname; joining puts the
    student's id into the URL."""
    with st.form("join"):
        code = st.text_input(
            "Class code",
            value=str(st.query_params.get("code", ""))[: classroom.CODE_LENGTH],
            max_chars=classroom.CODE_LENGTH,
            placeholder="e.g. K7QP2M",
            key="join_code",
        )
        nickname = st.text_input(
            "Nickname (optional: the teacher may show it)",
            max_chars=classroom.NICKNAME_LENGTH,
            key="join_nickname",
        )
        pressed = st.form_submit_button("Join the class", type="primary")
    st.caption("No account and no personal data: the class code and a nickname if you like.")
    if not pressed:
        return
    try:
        joined = store().join(code, nickname)
    except ClassError as error:
        st.error(f"{error}.", icon=":material/error:")
        return
    _became_student(joined)
    # The student's view puts the id into the URL: changed here, in the run that reruns, the
    # URL made the browser send every sidebar slider at its minimum on the next interaction.
    st.rerun()


def _signed_in_key() -> str | None:
    """Where the secrets configure it, sign-in with the institution's account (``st.login``):
    the key of a listed teacher signed in; otherwise None, after the sign-in button or, for
    someone signed in but not listed, a warning and a button to sign out."""
    teachers = _listed_teachers()
    if teachers is None:
        return None
    if not st.user.is_logged_in:
        if st.button("Sign in with your institution's account", icon=":material/login:"):
            st.login()
        return None
    email = st.user.get("email")
    if classroom.is_listed_teacher(email, teachers):
        return classroom.signed_in_teacher_key(teacher_key(), str(email))
    shown = classroom.escape_markdown(str(email or "an account without an address"))
    st.warning(
        f"Signed in as {shown}, which is not one of this server's teachers.",
        icon=":material/warning:",
    )
    if st.button("Sign out", icon=":material/logout:"):
        st.logout()
    return None


def teacher_sign_in() -> None:
    """Sign-in with the institution's account where configured, or the teacher key; then: start a
    class, or reopen one this teacher started."""
    state = st.session_state
    signed_in = None if _KEY in state else _signed_in_key()
    if signed_in is not None:
        state[_KEY] = signed_in
    if _KEY not in state:
        with st.form("teacher_key_form"):
            typed = st.text_input("Teacher key", type="password", key="teacher_key_typed")
            pressed = st.form_submit_button("Sign in as the teacher")
        st.caption(
            "The teacher key is printed in the server's log, by `python -m "
            "sdofweb.app.classroom`, or set as `SDOFWEB_TEACHER_KEY` (see the README)."
        )
        if not pressed:
            return
        if not hmac.compare_digest(typed.strip().encode(), teacher_key().encode()):
            st.error("That is not this server's teacher key.", icon=":material/error:")
            return
        state[_KEY] = typed.strip()
        st.rerun()
    key = state[_KEY]
    if st.button("Start a class", type="primary", icon=":material/play_arrow:"):
        started = store().start_session(key)
        state[_TEACHER] = (started.code, started.token)
        st.rerun()
    open_codes = store().sessions_of(key)
    if open_codes:
        st.caption("Or show a class you started:")
        for code in open_codes[:10]:
            if st.button(f"Class {code}", key=f"reopen-{code}"):
                state[_TEACHER] = (code, classroom.teacher_token(key, code))
                st.rerun()


# ---- the student --------------------------------------------------------------------------


def student_view(found: classroom.Student) -> None:
    """The student's class: the current question, the answer boxes, the feedback and every
    try sent, the key and worked solution once revealed.

    Parameters
    ----------
    found : Student
        This session's student.
    """
    if st.query_params.get("student") != found.id:
        st.query_params["student"] = found.id  # back on the page: a reload finds the student
    st.markdown(f"**Class {found.code}** · you are {_name(found)}")
    question = store().current_question(found.code)
    st.session_state[_SHOWN] = _shown(question)
    if question is None:
        st.info(
            "You are in. The teacher's question will appear here.", icon=":material/hourglass_top:"
        )
        return
    exercise = question.exercise_for(found.id)
    if question.kind != "prediction":
        st.subheader(exercise.title)
        st.caption(f"Paper {exercise.section} · seed {exercise.seed}")
        st.markdown(exercise.question)
    else:
        st.subheader("Predict")
    tries = store().tries(found.id, question.id)
    stem = f"class-{question.id}"
    with st.form(key=f"form-{stem}"):
        typed = []
        for index, answer in enumerate(exercise.answers):
            key = f"{stem}-{index}"
            if key not in st.session_state and tries:
                last = tries[-1][index]
                st.session_state[key] = (last or None) if answer.choices else last
            if answer.choices:
                typed.append(st.radio(answer.label, answer.choices, index=None, key=key))
            else:
                typed.append(
                    st.text_input(
                        answer.label,
                        key=key,
                        placeholder=answer.placeholder,
                        max_chars=classroom.TYPED_LENGTH,
                    )
                )
        pressed = st.form_submit_button(
            "Send my answer", type="primary", disabled=question.closed, key=f"send-{stem}"
        )
    if pressed:
        try:
            store().answer(found.id, question.id, typed)
        except RateLimited as error:
            st.warning(f"{error}.", icon=":material/timer:")
        except ClassError as error:
            st.error(f"{error}.", icon=":material/error:")
        tries = store().tries(found.id, question.id)
    if question.closed:
        st.info("The teacher closed this question.", icon=":material/lock:")
    if tries:
        boxes = [
            (text or None) if answer.choices else text
            for text, answer in zip(tries[-1], exercise.answers, strict=True)
        ]
        exercise_ui.feedback(assess(exercise, boxes, revealed=question.revealed))
        count = len(tries)
        st.caption(f"{count} {'try' if count == 1 else 'tries'} sent; every one is kept.")
    if question.revealed:
        _revealed(question, exercise)


def _revealed(question: Question, exercise: exercises.Exercise) -> None:
    st.subheader("The key")
    for answer in exercise.answers:
        key = answer.value if answer.choices else answer.with_unit(float(answer.value))
        st.markdown(f"{classroom.escape_markdown(answer.label)}: **{key}**")
    if question.kind != "prediction":
        st.subheader("Worked solution")
        exercise_ui.solution(exercise, chart_key=f"class_chart_{question.id}")


def _shown(question: Question | None) -> tuple[int, bool, bool] | None:
    return None if question is None else (question.id, question.revealed, question.closed)


def watch(page_path: str, pages: Mapping[str, str]) -> None:
    """For a student, under the page: the "Follow the teacher" toggle, and a look at the class
    every :data:`WATCH_S` s: a new "Follow me" opens the teacher's page with the teacher's
    system (while the toggle is on); on the Class page a new question, a reveal or a close
    draws the page again. Does nothing for anyone else.

    Parameters
    ----------
    page_path : str
        The current page's URL path (``""`` for the default page).
    pages : Mapping of str to str
        Page file (``"pages/time_response.py"``) by URL path, for the pages a teacher may send.
    """
    found = st.session_state.get(_STUDENT)
    if found is None:
        return
    st.divider()
    toggle, back = st.columns([0.5, 0.5])
    toggle.toggle(
        f"Follow the teacher (class {found.code})",
        key=_FOLLOWING,
        help="While on, the teacher's Follow me opens the teacher's page and system here.",
    )
    if page_path != PAGE_PATH:
        back.page_link(
            f"pages/{PAGE_PATH}.py",
            label="Back to the class question",
            query_params={"student": found.id},
            icon=":material/groups:",
        )
    st.fragment(_look, run_every=WATCH_S)(found.code, page_path, dict(pages))


def _look(code: str, page_path: str, pages: dict[str, str]) -> None:
    state = st.session_state
    question, follow = store().stamp(code)
    if follow != state.get(_FOLLOW_SEEN):
        state[_FOLLOW_SEEN] = follow
        sent = store().following(code)
        if sent is not None and state.get(_FOLLOWING, True) and sent.page in pages:
            st.switch_page(pages[sent.page], query_params=sent.query)
    if page_path == PAGE_PATH and question != state.get(_SHOWN):
        st.rerun(scope="app")


# ---- the teacher --------------------------------------------------------------------------


def system_line(config: Config) -> None:
    """A caption with the sidebar's system, which the teacher's Follow me sends (the Class page
    lists every sidebar control: its greyed-out sliders lost their values in the browser
    whenever the page's polling fragment ran, so they stay live here).

    Parameters
    ----------
    config : Config
        The sidebar's configuration.
    """
    parts = [
        f"{QUANTITIES[name].label} = {value}" if name in QUANTITIES else f"{name} = {value}"
        for name, value in config.to_query().items()
        if name != "damping_mode"
    ]
    if config.duration_follows:
        parts.append("the duration follows the system")
    st.caption("The sidebar's system (what a teacher's Follow me sends): " + "; ".join(parts) + ".")


def follow_control(page_path: str, query: Mapping[str, str]) -> None:
    """For a teacher showing a class: a sidebar button that sends this page and the sidebar's
    system to every student following ("Follow me"). Not on the Class page itself.

    Parameters
    ----------
    page_path : str
        The current page's URL path (``""`` for the default page).
    query : Mapping of str to str
        The sidebar's configuration as URL parameters.
    """
    shown = teacher()
    if shown is None or page_path == PAGE_PATH:
        return
    if st.sidebar.button(
        "Follow me", key="follow_me", icon=":material/cast:", width="stretch", type="primary"
    ):
        code, token = shown
        try:
            number = store().follow(code, token, page_path or "time_response", query)
        except ClassError as error:
            st.sidebar.error(f"{error}.", icon=":material/error:")
            return
        st.toast(f"Follow me #{number} sent to class {code}.", icon=":material/cast:")


def teacher_view(code: str, token: str) -> None:
    """The teacher's class: the code, the student link and its QR code, the question to ask,
    the live dashboard, reveal, close, the CSV of every try, ending the class.

    Parameters
    ----------
    code, token : str
        The class and its teacher token.
    """
    if not store().is_teacher(code, token):
        st.session_state.pop(_TEACHER, None)
        st.warning("This class has ended.", icon=":material/warning:")
        return
    link = share.current_link(PAGE_PATH, {"code": code})
    st.fragment(_dashboard, run_every=DASHBOARD_S)(code, token, link)
    with st.expander("Ask the room", expanded=store().current_question(code) is None):
        _ask(code, token)
    st.caption(
        "Follow me: open any page, set the system in the sidebar, and press Follow me there: "
        "every student following sees that page with your values."
    )


def _act(action, code: str, token: str) -> None:  # type: ignore[no-untyped-def]
    try:
        action(code, token)
    except ClassError as error:
        st.error(f"{error}.", icon=":material/error:")


@st.dialog("Join the class", width="large")
def _join_dialog(link, code: str) -> None:  # type: ignore[no-untyped-def]
    st.markdown(f"## Class code **{code}**")
    share.link_and_qr(link)


def _dashboard(code: str, token: str, link: sharing.SharedLink) -> None:
    """The counts, the actions, the figures and the usual mistakes (redrawn every
    :data:`DASHBOARD_S` s, and at once after an action)."""
    summary = store().summary(code, token)
    question = summary.question
    counts = st.columns([1.3, 1, 1, 1, 1])
    counts[0].metric("Class code", code)
    counts[1].metric("Joined", summary.joined)
    counts[2].metric("Answered", summary.answered)
    counts[3].metric("Right", summary.latest["right"])
    counts[4].metric("Tries", summary.tries)
    st.caption(f"Students open `{link.url}`, scan the QR code, or type the code on the Class page.")
    actions = st.columns(6)
    if actions[0].button("QR code", icon=":material/qr_code_2:", width="stretch"):
        _join_dialog(link, code)
    if actions[1].button("Reveal the key", icon=":material/visibility:", width="stretch"):
        _act(store().reveal, code, token)
        st.rerun(scope="fragment")
    if actions[2].button("Close", icon=":material/lock:", width="stretch"):
        _act(store().close, code, token)
        st.rerun(scope="fragment")
    actions[3].toggle("Names", key="class_show_names")
    actions[4].download_button(
        "CSV",
        data=lambda: store().results_csv(code, token),
        file_name=f"class-{code}.csv",
        mime="text/csv",
        icon=":material/download:",
        width="stretch",
        on_click="ignore",
        help="Every try of the class: question, exercise, seed, student, typed, category.",
    )
    if actions[5].button("End class", icon=":material/delete:", width="stretch"):
        store().delete_session(code, token)
        st.session_state.pop(_TEACHER, None)
        st.rerun(scope="app")
    if question is None:
        title = "No question yet: ask the room below."
    elif question.kind == "prediction":
        title = f"Prediction: {classroom.escape_markdown(question.prompt)}"
    else:
        kind = exercises.KINDS[question.kind][0]
        seed = "a seed per student" if question.seed is None else f"seed {question.seed}"
        title = f"{kind} ({seed})"
    if question is not None:
        title += " · " + ("closed" if question.closed else "open")
        title += " · key shown" if question.revealed else ""
    st.markdown(f"**{title}**")
    if question is None:
        return
    figures = st.columns(2)
    with figures[0]:
        chart(answers_figure(summary.latest), key="class_answers", caption=_caption(summary))
    with figures[1]:
        options = _options(question)
        if options:
            choices = {option: summary.choices.get(option, 0) for option in options}
            key = question.key if question.revealed else ""
            figure = spread_figure(choices=choices, key=key)
            spread = ", ".join(f"{n} chose {option}" for option, n in choices.items())
        else:
            figure = spread_figure(summary.ratios)
            spread = _spread_caption(summary.ratios)
        chart(figure, key="class_spread", caption=spread)
    if summary.mistakes:
        st.markdown(
            "**Usual mistakes:** "
            + "; ".join(f"{n} · {name}" for name, n in summary.mistakes.items())
        )
    if st.session_state.get("class_show_names") and summary.names:
        st.dataframe(
            {
                "student": [name for name, _ in summary.names],
                "latest try": [CATEGORY_LABELS[kind] for _, kind in summary.names],
            },
            hide_index=True,
        )


def _options(question: Question) -> tuple[str, ...]:
    """The options of the question's first box (a choice), or ``()`` for a number."""
    if question.kind == "prediction":
        return question.choices
    seed = answer_sheet.DEFAULT_SEED if question.seed is None else question.seed
    return exercises.make_exercise(question.kind, seed).answers[0].choices


def _caption(summary: classroom.Summary) -> str:
    parts = [f"{summary.latest[name]} {CATEGORY_LABELS[name]}" for name in CATEGORY_LABELS]
    return f"Latest try of the {summary.answered} students who answered: " + ", ".join(parts) + "."


def _spread_caption(ratios: tuple[float, ...]) -> str:
    if not ratios:
        return "No readable number yet."
    near = sum(1 for ratio in ratios if abs(ratio - 1.0) <= 0.01)
    return (
        f"{len(ratios)} readable numbers; {near} within 1 % of the key (answer/key = 1), "
        f"{sum(1 for r in ratios if r < 0.99)} below it, "
        f"{sum(1 for r in ratios if r > 1.01)} above."
    )


def _ask(code: str, token: str) -> None:
    """Push an exercise (one seed, or one per student) or a quick prediction to the room."""
    what = st.radio(
        "Question", ["An exercise", "A prediction"], horizontal=True, key="class_ask_kind"
    )
    if what == "An exercise":
        with st.form("class_push_exercise"):
            kinds = list(exercises.KINDS)
            kind = st.selectbox(
                "Exercise",
                kinds,
                format_func=lambda key: exercises.KINDS[key][0],
                key="class_exercise_kind",
            )
            per_student = st.toggle("A seed per student", key="class_per_student")
            seed = st.number_input(
                "Seed for everyone",
                min_value=0,
                max_value=exercises.MAX_SEED,
                value=answer_sheet.DEFAULT_SEED,
                step=1,
                key="class_exercise_seed",
            )
            if st.form_submit_button("Ask the room", type="primary"):
                store().push_exercise(code, token, kind, None if per_student else int(seed))
                st.rerun()
        return
    with st.form("class_push_prediction"):
        prompt = st.text_input(
            "Question",
            value="ζ doubles: by what factor does the resonant peak amplitude change?",
            max_chars=classroom.PROMPT_LENGTH,
            key="class_prompt",
        )
        options = st.text_input(
            "Choices, separated by | (leave empty for a number)",
            key="class_choices",
            placeholder="halves | stays | doubles",
        )
        key = st.text_input("Key (the number, or the right choice)", value="0.5", key="class_key")
        unit = st.selectbox(
            "Unit of a number", ["", "rad/s", "s", "m", "mm", "°"], key="class_unit"
        )
        tolerance = st.number_input(
            "Tolerance of a number (relative)",
            min_value=0.01,
            max_value=1.0,
            value=0.1,
            step=0.01,
            key="class_tolerance",
        )
        if st.form_submit_button("Ask the room", type="primary"):
            choices = [part for part in options.split("|") if part.strip()]
            try:
                store().push_prediction(
                    code, token, prompt, key, unit=unit, tolerance=tolerance, choices=choices
                )
            except ClassError as error:
                st.error(f"{error}.", icon=":material/error:")
                return
            st.rerun()
