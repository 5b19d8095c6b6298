"""The class store (sdofweb.app.classroom) on SQLite and on a real PostgreSQL server.

Every test runs twice through the ``database_url`` fixture (tests/conftest.py): a SQLite file,
then a fresh database on a throwaway PostgreSQL server (skipped with a message when Debian's
postgresql is not installed, a failure under SDOFWEB_REQUIRE_POSTGRES=1). The oracles are
independent of the store: keys from the exercise's own numbers by hand (ωn = √(k/m)), counts
from a model of the room written in the test, the rate limit's bucket computed by hand.
"""

from __future__ import annotations

import csv
import io
import math
import re
import threading

import pytest
import sqlalchemy as sa
from hypothesis import given, settings
from hypothesis import strategies as st

from sdofweb.app import classroom
from sdofweb.app.classroom import (
    ClassError,
    ClassStore,
    NotTeacher,
    RateLimited,
    _answers,
    _records,
    _schema,
    _sessions,
)
from sdofweb.app.content.exercises import make_exercise

KEY = "a teacher key"


class Clock:
    """A clock the test moves by hand, s since the epoch."""

    def __init__(self, now: float = 1.8e9) -> None:
        self.now = now

    def __call__(self) -> float:
        return self.now


@pytest.fixture
def clock():
    return Clock()


@pytest.fixture
def store(database_url, clock):
    opened = ClassStore(database_url, clock=clock)
    yield opened
    opened.engine.dispose()


def _omega_n(seed: int) -> float:
    """ωn of the natural-frequency exercise by hand, from the numbers its question prints."""
    config = make_exercise("natural_frequency", seed).config
    return math.sqrt(config.k / config.m)


def _boxes(seed: int, omega: float) -> list[str]:
    """The natural-frequency exercise's two boxes: ωn as given, and its right period."""
    return [f"{omega:.6g}", f"{2 * math.pi / _omega_n(seed):.6g}"]


def test_a_class_code_is_short_and_opens_no_dashboard(store):
    started = store.start_session(KEY)
    assert re.fullmatch(f"[{_sessions.CODE_ALPHABET}]{{6}}", started.code)
    assert started.token == classroom.teacher_token(KEY, started.code)
    assert store.is_teacher(started.code, started.token)
    for guess in (started.code, "", classroom.teacher_token("another key", started.code)):
        assert not store.is_teacher(started.code, guess)
        with pytest.raises(NotTeacher):
            store.summary(started.code, guess)
        with pytest.raises(NotTeacher):
            store.push_exercise(started.code, guess, "regime", 1)
    with pytest.raises(NotTeacher):  # the token of one class opens no other
        store.summary(store.start_session(KEY).code, started.token)


def test_only_the_token_hash_is_stored(store):
    started = store.start_session(KEY)
    with store.engine.connect() as connection:
        row = connection.execute(sa.select(_schema.class_sessions)).one()
    assert started.token not in tuple(str(value) for value in row)
    assert KEY not in tuple(str(value) for value in row)


def test_students_join_with_the_code_in_any_case_and_a_clean_nickname(store):
    started = store.start_session(KEY)
    ada = store.join(f"  {started.code.lower()} ", "  Ada\x00\n  Lovelace " + "x" * 40)
    assert ada.nickname == ("Ada Lovelace " + "x" * 40)[: classroom.NICKNAME_LENGTH].strip()
    assert len(ada.nickname) <= classroom.NICKNAME_LENGTH
    bob = store.join(started.code)
    assert (ada.number, bob.number, bob.nickname) == (1, 2, "")
    assert len(ada.id) == 32 and ada.id != bob.id
    assert store.student(ada.id) == ada
    assert store.student("0" * 32) is None
    with pytest.raises(ClassError, match="no open class"):
        store.join("ZZZZZZ")


def test_answers_are_judged_as_the_exercises_page_judges_them(store):
    started = store.start_session(KEY)
    question = store.push_exercise(started.code, started.token, "natural_frequency", 7)
    student = store.join(started.code)
    omega = _omega_n(7)
    config = make_exercise("natural_frequency", 7).config
    right = store.answer(student.id, question, _boxes(7, omega))
    root_forgotten = store.answer(student.id, question, _boxes(7, config.k / config.m))
    nonsense = store.answer(student.id, question, ["banana", "<script>"])
    wrong = store.answer(student.id, question, _boxes(7, 1.37 * omega))
    assert (right.category, right.mistake) == ("right", "")
    assert (root_forgotten.category, root_forgotten.mistake) == (
        "mistake",
        "square root forgotten",
    )
    assert nonsense.category == "unreadable"
    assert (wrong.category, wrong.mistake) == ("wrong", "")
    assert [line.kind for line in root_forgotten.lines] == ["wrong", "right"]
    assert store.tries(student.id, question) == [
        tuple(_boxes(7, omega)),
        tuple(_boxes(7, config.k / config.m)),
        ("banana", "<script>"),
        tuple(_boxes(7, 1.37 * omega)),
    ]


def test_the_dashboard_counts_the_room(store):
    started = store.start_session(KEY)
    question = store.push_exercise(started.code, started.token, "natural_frequency", 7)
    config = make_exercise("natural_frequency", 7).config
    omega = _omega_n(7)
    room = [store.join(started.code, name) for name in ("Ada", "", "", "Cy", "")]
    store.answer(room[0].id, question, _boxes(7, omega))
    store.answer(room[1].id, question, _boxes(7, config.k / config.m))
    store.answer(room[2].id, question, _boxes(7, config.k / config.m))
    store.answer(room[2].id, question, _boxes(7, omega))  # corrected
    store.answer(room[3].id, question, ["?", "?"])
    summary = store.summary(started.code, started.token)
    assert (summary.joined, summary.answered, summary.tries) == (5, 4, 5)
    assert summary.latest == {"right": 2, "mistake": 1, "wrong": 0, "unreadable": 1}
    assert summary.mistakes == {"square root forgotten": 2}
    assert sorted(summary.ratios) == pytest.approx(
        [1.0, 1.0, config.k / config.m / omega], rel=1e-5, abs=0.0
    )
    assert summary.names == (
        ("Ada", "right"),
        ("student 2", "mistake"),
        ("student 3", "right"),
        ("Cy", "unreadable"),
    )


def test_one_seed_per_student_is_stable_and_differs(database_url, clock):
    store = ClassStore(database_url, clock=clock)
    started = store.start_session(KEY)
    question_id = store.push_exercise(started.code, started.token, "natural_frequency", None)
    room = [store.join(started.code) for _ in range(6)]
    question = store.current_question(started.code)
    assert question is not None and question.id == question_id
    seeds = [question.seed_for(student.id) for student in room]
    assert len(set(seeds)) == 6
    for student, seed in zip(room, seeds, strict=True):
        assert store.answer(student.id, question_id, _boxes(seed, _omega_n(seed))).category == (
            "right"
        )
    again = ClassStore(database_url, clock=clock).current_question(started.code)
    assert again is not None
    assert [again.seed_for(student.id) for student in room] == seeds
    assert store.summary(started.code, started.token).latest["right"] == 6


def test_a_prediction_by_number_and_by_choice(store, clock):
    started = store.start_session(KEY)
    student = store.join(started.code)
    # ζ doubles: the peak amplification 1/(2ζ√(1−ζ²)) at small ζ halves, a factor 0.5.
    number = store.push_prediction(
        started.code, started.token, "ζ doubles: the peak amplitude's factor?", 0.5, tolerance=0.1
    )
    assert [store.answer(student.id, number, [t]).category for t in ("0.54", "0.56", "x")] == [
        "right",
        "wrong",
        "unreadable",
    ]
    assert store.summary(started.code, started.token).latest == {
        "right": 0,
        "mistake": 0,
        "wrong": 0,
        "unreadable": 1,
    }
    choice = store.push_prediction(
        started.code,
        started.token,
        "ζ doubles: the peak amplitude",
        "halves",
        choices=["doubles", "halves", "stays"],
    )
    clock.now += 60.0  # past the rate limit
    assert store.answer(student.id, choice, ["doubles"]).category == "wrong"
    assert store.answer(student.id, choice, [None]).category == "unreadable"
    assert store.answer(student.id, choice, ["halves"]).category == "right"
    with pytest.raises(ClassError, match="closed"):  # pushing the second closed the first
        store.answer(student.id, number, ["0.5"])
    summary = store.summary(started.code, started.token)
    assert summary.choices == {"halves": 1}
    for bad in (
        {"prompt": "", "key": 1.0},
        {"prompt": "p", "key": math.nan},
        {"prompt": "p", "key": 1.0, "tolerance": 0.0},
        {"prompt": "p", "key": "c", "choices": ["a", "b"]},
        {"prompt": "p", "key": "a", "choices": ["a"]},
        {"prompt": "p", "key": 1.0, "unit": "furlong"},
    ):
        with pytest.raises(ClassError):
            store.push_prediction(started.code, started.token, **bad)


def test_reveal_close_and_the_stamp_a_watcher_reads(store):
    started = store.start_session(KEY)
    assert store.stamp(started.code) == (None, None)
    question = store.push_exercise(started.code, started.token, "regime", 3)
    stamps = [store.stamp(started.code)]
    store.reveal(started.code, started.token)
    stamps.append(store.stamp(started.code))
    store.close(started.code, started.token)
    stamps.append(store.stamp(started.code))
    store.follow(started.code, started.token, "time_response", {"m": "2"})
    stamps.append(store.stamp(started.code))
    assert len(set(stamps)) == 4
    current = store.current_question(started.code)
    assert current is not None and (current.id, current.revealed, current.closed) == (
        question,
        True,
        True,
    )
    with pytest.raises(ClassError, match="closed"):
        store.answer(store.join(started.code).id, question, ["underdamped"])


def test_the_dashboard_stamp_moves_exactly_when_the_summary_does(store):
    """Each event the dashboard shows moves the stamp; reads, a watcher's look, a follow-me and
    the other class's tries do not (the summary would be the same, so it is not read again)."""
    started = store.start_session(KEY)
    other = store.start_session(KEY)
    other_question = store.push_exercise(other.code, other.token, "regime", 3)
    stamps = [store.dashboard_stamp(started.code)]

    def moved() -> bool:
        stamps.append(store.dashboard_stamp(started.code))
        return stamps[-1] != stamps[-2]

    ada = store.join(started.code, "Ada")
    assert moved()  # joined: 1
    question = store.push_exercise(started.code, started.token, "regime", 3)
    assert moved()
    store.answer(ada.id, question, ["no idea"])
    assert moved()  # a try
    store.answer(ada.id, question, ["underdamped"])
    assert moved()  # another try of the same student: the Tries count changed
    store.summary(started.code, started.token)
    store.stamp(started.code)
    store.follow(started.code, started.token, "time_response", {"m": "2"})
    store.answer(store.join(other.code).id, other_question, ["underdamped"])
    assert not moved()
    store.reveal(started.code, started.token)
    assert moved()
    store.close(started.code, started.token)
    assert moved()
    assert len(set(stamps)) == len(stamps) - 1  # no stamp came back
    store.delete_session(started.code, started.token)
    assert store.dashboard_stamp(started.code) == (None,)


def test_a_student_answers_only_their_own_class(store):
    first, second = store.start_session(KEY), store.start_session(KEY)
    question = store.push_exercise(first.code, first.token, "regime", 3)
    outsider = store.join(second.code)
    with pytest.raises(ClassError, match="not your class"):
        store.answer(outsider.id, question, ["underdamped"])
    with pytest.raises(ClassError):
        store.answer("not an id", question, ["underdamped"])
    assert store.summary(first.code, first.token).tries == 0


def test_a_flooding_student_is_slowed(store, clock):
    started = store.start_session(KEY)
    question = store.push_exercise(started.code, started.token, "regime", 3)
    student = store.join(started.code)
    for _ in range(_answers.BURST):
        store.answer(student.id, question, ["overdamped"])
    with pytest.raises(RateLimited) as refused:
        store.answer(student.id, question, ["overdamped"])
    assert refused.value.retry_after_s == pytest.approx(1.0 / _answers.TRIES_PER_S, abs=1e-9)
    clock.now += 1.0 / _answers.TRIES_PER_S
    store.answer(student.id, question, ["overdamped"])
    assert store.summary(started.code, started.token).tries == _answers.BURST + 1
    other = store.join(started.code)  # another student is not slowed
    store.answer(other.id, question, ["overdamped"])


def test_tries_per_question_are_bounded(store, clock):
    started = store.start_session(KEY)
    question = store.push_exercise(started.code, started.token, "regime", 3)
    student = store.join(started.code)
    for _ in range(_answers.MAX_TRIES):
        clock.now += 10.0
        store.answer(student.id, question, ["overdamped"])
    clock.now += 10.0
    with pytest.raises(ClassError, match="most"):
        store.answer(student.id, question, ["overdamped"])


def test_sessions_expire_and_the_teacher_deletes_them(store, clock):
    old = store.start_session(KEY, hours=1.0)
    student = store.join(old.code)
    question = store.push_exercise(old.code, old.token, "regime", 3)
    store.answer(student.id, question, ["overdamped"])
    clock.now += 3601.0
    with pytest.raises(ClassError):
        store.join(old.code)
    assert store.student(student.id) is None
    assert not store.is_teacher(old.code, old.token)
    kept = store.start_session(KEY)  # deletes the expired one and all it held
    with store.engine.connect() as connection:
        count = {
            table.name: connection.execute(sa.select(sa.func.count()).select_from(table)).scalar()
            for table in (_schema.class_sessions, _schema.students, _schema.answers)
        }
    assert count == {"class_sessions": 1, "students": 0, "answers": 0}
    store.join(kept.code)
    store.delete_session(kept.code, kept.token)
    with pytest.raises(ClassError):
        store.join(kept.code)
    with store.engine.connect() as connection:
        assert connection.execute(sa.select(sa.func.count(_schema.students.c.id))).scalar() == 0


def test_the_csv_holds_every_try_and_no_formula(store):
    started = store.start_session(KEY)
    question = store.push_exercise(started.code, started.token, "regime", 3)
    student = store.join(started.code, "=HYPERLINK(1)")
    store.answer(student.id, question, ["overdamped"])
    store.answer(student.id, question, ["underdamped"])
    store.push_prediction(started.code, started.token, "-1 or +1?", 1.0)
    rows = list(csv.reader(io.StringIO(store.results_csv(started.code, started.token))))
    assert rows[0] == [
        "question",
        "exercise",
        "seed",
        "student",
        "nickname",
        "try",
        "typed",
        "category",
        "mistake",
        "time",
    ]
    assert [row[:6] for row in rows[1:]] == [
        ["1", "regime", "3", "1", "'=HYPERLINK(1)", "1"],
        ["1", "regime", "3", "1", "'=HYPERLINK(1)", "2"],
    ]
    assert {row[7] for row in rows[1:]} <= set(_records.CATEGORIES)


def test_follow_me_counts_the_presses(store):
    started = store.start_session(KEY)
    assert store.following(started.code) is None
    assert store.follow(started.code, started.token, "time_response", {"m": "2", "k": "8"}) == 1
    assert store.follow(started.code, started.token, "energy_phase", {"m": "3"}) == 2
    follow = store.following(started.code)
    assert follow == _records.Follow(2, "energy_phase", {"m": "3"})
    with pytest.raises(NotTeacher):
        store.follow(started.code, started.code, "guide", {})


def test_the_store_outlives_its_process(database_url, clock):
    """A new store on the same database (a restarted process) finds the students and tries."""
    first = ClassStore(database_url, clock=clock)
    started = first.start_session(first.teacher_key())
    student = first.join(started.code, "Ada")
    question = first.push_exercise(started.code, started.token, "regime", 3)
    first.answer(student.id, question, ["overdamped"])
    first.engine.dispose()
    second = ClassStore(database_url, clock=clock)
    assert second.teacher_key() == first.teacher_key()
    assert second.student(student.id) == student
    assert second.tries(student.id, question) == [("overdamped",)]
    assert second.summary(started.code, started.token).answered == 1
    with second.engine.connect() as connection:
        assert connection.execute(sa.select(_schema.schema_version.c.version)).scalars().all() == [
            len(_schema.MIGRATIONS)
        ]


def test_writers_in_parallel_lose_nothing(database_url):
    """Eight threads with a store each (as eight app processes would have) answer at once."""
    setup = ClassStore(database_url)
    started = setup.start_session(KEY)
    question = setup.push_exercise(started.code, started.token, "regime", 3)
    room = [setup.join(started.code) for _ in range(8)]
    errors: list[BaseException] = []

    def answer_all(student) -> None:
        store = ClassStore(database_url)
        try:
            for choice in ("overdamped", "underdamped", "critically damped", "overdamped"):
                store.answer(student.id, question, [choice])
        except BaseException as error:
            errors.append(error)
        finally:
            store.engine.dispose()

    threads = [threading.Thread(target=answer_all, args=(student,)) for student in room]
    for thread in threads:
        thread.start()
    for thread in threads:
        thread.join()
    assert not errors, errors
    summary = setup.summary(started.code, started.token)
    assert (summary.answered, summary.tries) == (8, 32)


# ---- property: the dashboard equals a model of the room, no try is lost -------------------

_TYPED = {  # what a student of the regime exercise (seed 3: underdamped) may send
    "right": "underdamped",
    "wrong": "overdamped",
    "unreadable": None,
}
_ACTIONS = st.lists(
    st.tuples(
        st.integers(0, 4),  # which student
        st.sampled_from(sorted(_TYPED)),  # what they send
        st.sampled_from([0.0, 0.5, 1.0, 2.5]),  # seconds since the previous try
    ),
    max_size=25,
)


def _check_against_model(store: ClassStore, clock: Clock, actions) -> None:
    started = store.start_session(KEY)
    question = store.push_exercise(started.code, started.token, "regime", 3)
    assert make_exercise("regime", 3).answers[0].value == "underdamped"
    room = [store.join(started.code) for _ in range(5)]
    bucket = {s.id: (float(_answers.BURST), clock.now) for s in room}
    stored: dict[str, list[str]] = {s.id: [] for s in room}
    for index, sent, wait in actions:
        clock.now += wait
        student = room[index]
        allowance, checked = bucket[student.id]
        filled = min(float(_answers.BURST), allowance + (clock.now - checked) * 0.5)
        if filled >= 1.0:
            assert store.answer(student.id, question, [_TYPED[sent]]).category == sent
            bucket[student.id] = (filled - 1.0, clock.now)
            stored[student.id].append(sent)
        else:
            with pytest.raises(RateLimited):
                store.answer(student.id, question, [_TYPED[sent]])
    summary = store.summary(started.code, started.token)
    latest = [tries[-1] for tries in stored.values() if tries]
    assert summary.tries == sum(len(tries) for tries in stored.values())
    assert summary.answered == len(latest)
    assert summary.latest == {name: latest.count(name) for name in _records.CATEGORIES}
    for student in room:
        assert [t[0] for t in store.tries(student.id, question)] == [
            _TYPED[sent] or "" for sent in stored[student.id]
        ]


@settings(max_examples=30)
@given(actions=_ACTIONS)
def test_property_sqlite_counts_equal_a_model(actions):
    assert _answers.TRIES_PER_S == 0.5  # the model's rate
    clock = Clock()
    store = ClassStore("sqlite://", clock=clock)
    _check_against_model(store, clock, actions)
    store.engine.dispose()


@pytest.fixture(scope="module")
def postgres_store(postgres_url):
    import databases

    clock = Clock()
    store = ClassStore(databases.new_database(postgres_url), clock=clock)
    yield store, clock
    store.engine.dispose()


@settings(max_examples=8)
@given(actions=_ACTIONS)
def test_property_postgresql_counts_equal_a_model(postgres_store, actions):
    store, clock = postgres_store  # one database; each example is a class of its own
    _check_against_model(store, clock, actions)


def test_a_key_finds_the_classes_it_started_and_no_other(store, clock):
    first, other, second = (store.start_session(k) for k in (KEY, "another key", KEY))
    assert store.sessions_of(KEY) == [second.code, first.code]  # newest first
    assert store.sessions_of("another key") == [other.code]
    clock.now += _sessions.SESSION_HOURS * 3600.0 + 1.0
    assert store.sessions_of(KEY) == []  # expired


# ---- a student's kept upload --------------------------------------------------------------


def _upload_rows(store: ClassStore) -> int:
    with store.engine.connect() as connection:
        return connection.execute(sa.select(sa.func.count()).select_from(_schema.uploads)).scalar()


def test_a_students_upload_is_kept_for_them_alone_and_replaced(store):
    started = store.start_session(KEY)
    ada, bob = store.join(started.code, "Ada"), store.join(started.code, "Bob")
    record = bytes(range(256)) * 4096  # 1 MiB holding every byte value, NUL included
    store.keep_upload(ada.id, "  Raw Data.zip\x00", record)
    kept = store.kept_upload(ada.id)
    assert (kept.name, kept.data) == ("Raw Data.zip", record)
    assert store.kept_upload(bob.id) is None
    assert store.kept_upload("0" * 32) is None
    store.keep_upload(ada.id, "second.csv", b"t,x\n0,1\n")
    assert (store.kept_upload(ada.id).name, store.kept_upload(ada.id).data) == (
        "second.csv",
        b"t,x\n0,1\n",
    )
    assert _upload_rows(store) == 1  # the latest file only
    store.forget_upload(ada.id)
    assert store.kept_upload(ada.id) is None
    assert _upload_rows(store) == 0


def test_an_upload_over_the_limit_or_of_no_class_is_refused(store):
    started = store.start_session(KEY)
    ada = store.join(started.code)
    assert classroom.UPLOAD_BYTES == 20_000_000  # the Identify page's limit, 20 MB
    with pytest.raises(ClassError, match=r"20\.0 MB, more than the 20 MB"):
        store.keep_upload(ada.id, "huge.csv", b"x" * (classroom.UPLOAD_BYTES + 1))
    with pytest.raises(ClassError, match="join again"):
        store.keep_upload("f" * 32, "a.csv", b"1,2")
    assert _upload_rows(store) == 0


def test_an_upload_goes_with_its_class(store, clock):
    ended, expiring = store.start_session(KEY), store.start_session(KEY, hours=1.0)
    ada, bob = store.join(ended.code), store.join(expiring.code)
    store.keep_upload(ada.id, "a.csv", b"1,2")
    store.keep_upload(bob.id, "b.csv", b"3,4")
    store.delete_session(ended.code, ended.token)
    assert store.kept_upload(ada.id) is None
    assert _upload_rows(store) == 1
    clock.now += 3601.0
    assert store.kept_upload(bob.id) is None  # expired: not given back
    store.start_session(KEY)  # deletes the expired classes, and their uploads with them
    assert _upload_rows(store) == 0


def test_an_upload_outlives_the_store_and_a_database_of_version_1_is_migrated(database_url, clock):
    """A database made before uploads were kept (schema version 1) gets the table on opening,
    keeping its classes; a new store (a restarted process) gives a kept upload back."""
    engine = _schema.make_engine(database_url)
    with engine.begin() as connection:
        _schema.MIGRATIONS[0](connection)
        _schema.schema_version.create(connection)
        connection.execute(_schema.schema_version.insert().values(version=1))
    engine.dispose()
    old = sa.inspect(_schema.make_engine(database_url)).get_table_names()
    assert "uploads" not in old and "students" in old
    first = ClassStore(database_url, clock=clock)
    student = first.join(first.start_session(KEY).code)
    first.keep_upload(student.id, "decay.csv", b"t,x\n0,1\n")
    first.engine.dispose()
    second = ClassStore(database_url, clock=clock)
    assert second.kept_upload(student.id).data == b"t,x\n0,1\n"
    with second.engine.connect() as connection:
        version = connection.execute(sa.select(_schema.schema_version.c.version)).scalar()
    assert version == len(_schema.MIGRATIONS) == 2
    second.engine.dispose()
