"""A class session's store: class codes, students, questions, every try, and "follow me".

A teacher starts a session and gets a short class code for the room and a teacher token for the
dashboard; students join with the code and get a random student id; the teacher pushes a question
(an exercise with one seed or a seed per student, or a quick prediction); every try a student
submits is judged as the Exercises page judges it (:func:`~sdofweb.app.content.feedback.assess`)
and stored with its category (right, a usual mistake by name, another wrong value, unreadable).
No Streamlit here: the Class page, the tests and the bench use the same :class:`ClassStore`.

The data lives in a database through SQLAlchemy Core: SQLite by default (a file in a folder beside
the app, WAL mode and a busy timeout so that several app processes on one machine share it), or
PostgreSQL (``postgresql+psycopg://...``) for several machines. The schema is created and
migrated when a store opens (:data:`MIGRATIONS`, the version kept in the ``schema_version``
table): a list of steps is all five tables need; alembic would earn its place with branches of
migrations or autogeneration, which this schema does not have.

Bounded and safe:

- a class code (6 characters of :data:`CODE_ALPHABET`, about 1e9 codes) lets a student join and
  nothing more: the dashboard, reveal, close, export, follow-me and deletion need the teacher
  token, an HMAC of the code under the server's teacher key (only its SHA-256 is stored);
- a student id (128 random bits) reads that student's own tries only;
- nicknames, typed answers and prediction texts are cut to :data:`NICKNAME_LENGTH`,
  :data:`TYPED_LENGTH` and :data:`PROMPT_LENGTH` characters, control characters removed; the page
  shows them through the app's Markdown escaping;
- a class holds at most :data:`MAX_STUDENTS` students, a student at most :data:`MAX_TRIES` tries
  per question, and each student's tries are rate limited in the database (a bucket of
  :data:`BURST` tries refilled at :data:`TRIES_PER_S`), so a flooding client is refused cheaply;
- sessions expire (:data:`SESSION_HOURS`) and their teacher can delete them with everything in
  them; expired ones are deleted when a new session starts.

>>> store = ClassStore("sqlite://")
>>> started = store.start_session("a teacher key")
>>> student = store.join(started.code, "Ada")
>>> question = store.push_exercise(started.code, started.token, "beat_period", seed=2)
>>> store.answer(student.id, question, ["no idea"]).category
'unreadable'
>>> summary = store.summary(started.code, started.token)
>>> summary.joined, summary.answered, summary.latest["unreadable"]
(1, 1, 1)
"""

from __future__ import annotations

import argparse
import contextlib
import csv
import hashlib
import hmac
import io
import json
import math
import os
import secrets
import time
import unicodedata
from collections import Counter
from collections.abc import Callable, Iterator, Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path

import sqlalchemy as sa
from sqlalchemy.engine import Connection, Engine

from sdofweb.app.content import answer_sheet, exercises
from sdofweb.app.content.exercises import Answer, Exercise, make_exercise
from sdofweb.app.content.feedback import Line, assess
from sdofweb.app.content.reading import read_answer
from sdofweb.app.parameters import Config

__all__ = [
    "BURST",
    "CATEGORIES",
    "CODE_ALPHABET",
    "CODE_LENGTH",
    "DATABASE_ENV",
    "MAX_CHOICES",
    "MAX_STUDENTS",
    "MAX_TRIES",
    "MIGRATIONS",
    "NICKNAME_LENGTH",
    "PROMPT_LENGTH",
    "SESSION_HOURS",
    "TEACHER_KEY_ENV",
    "TRIES_PER_S",
    "TYPED_LENGTH",
    "ClassError",
    "ClassStore",
    "Follow",
    "NotTeacher",
    "Question",
    "RateLimited",
    "Started",
    "Student",
    "Summary",
    "Try",
    "clean_text",
    "configured_url",
    "default_url",
    "escape_markdown",
    "main",
    "make_engine",
    "teacher_token",
]

#: Environment variable holding the database URL (``sqlite:///path`` or
#: ``postgresql+psycopg://user:password@host/db``); Streamlit's secrets may give it instead.
DATABASE_ENV = "SDOFWEB_CLASS_DB"
#: Environment variable holding the teacher key; Streamlit's secrets may give it instead.
TEACHER_KEY_ENV = "SDOFWEB_TEACHER_KEY"
#: The class code's characters: capitals and digits without the look-alikes 0/O and 1/I.
CODE_ALPHABET = "ABCDEFGHJKLMNPQRSTUVWXYZ23456789"
CODE_LENGTH = 6
NICKNAME_LENGTH = 24
#: Longest text kept per answer box (the reader itself refuses more than 60 characters).
TYPED_LENGTH = 60
PROMPT_LENGTH = 300
MAX_CHOICES = 6
MAX_STUDENTS = 1000
MAX_TRIES = 50
#: The rate limit: a student may send BURST tries at once, then TRIES_PER_S per second.
BURST = 5
TRIES_PER_S = 0.5
SESSION_HOURS = 12.0
#: A try's category: every box right; a usual mistake recognised (its name is kept too); a
#: readable wrong answer no usual mistake explains; nothing readable typed.
CATEGORIES = ("right", "mistake", "wrong", "unreadable")
_SETTING_TEACHER_KEY = "teacher_key"
_READ_ONLY = "classroom_read_only"  # execution option: the transaction only reads

_metadata = sa.MetaData()
schema_version = sa.Table(
    "schema_version", _metadata, sa.Column("version", sa.Integer, nullable=False)
)
settings = sa.Table(
    "settings",
    _metadata,
    sa.Column("name", sa.String(40), primary_key=True),
    sa.Column("value", sa.String(200), nullable=False),
)
class_sessions = sa.Table(
    "class_sessions",
    _metadata,
    sa.Column("id", sa.Integer, primary_key=True, autoincrement=True),
    sa.Column("code", sa.String(CODE_LENGTH), nullable=False, unique=True),
    sa.Column("teacher_hash", sa.String(64), nullable=False),
    sa.Column("created_at", sa.Float, nullable=False),
    sa.Column("expires_at", sa.Float, nullable=False, index=True),
)
students = sa.Table(
    "students",
    _metadata,
    sa.Column("id", sa.String(32), primary_key=True),
    sa.Column(
        "session_id",
        sa.Integer,
        sa.ForeignKey("class_sessions.id", ondelete="CASCADE"),
        nullable=False,
        index=True,
    ),
    sa.Column("number", sa.Integer, nullable=False),  # 1, 2, ... in joining order
    sa.Column("nickname", sa.String(NICKNAME_LENGTH), nullable=False),
    sa.Column("joined_at", sa.Float, nullable=False),
    sa.Column("allowance", sa.Float, nullable=False),  # the rate limit's bucket
    sa.Column("checked_at", sa.Float, nullable=False),
)
questions = sa.Table(
    "questions",
    _metadata,
    sa.Column("id", sa.Integer, primary_key=True, autoincrement=True),
    sa.Column(
        "session_id",
        sa.Integer,
        sa.ForeignKey("class_sessions.id", ondelete="CASCADE"),
        nullable=False,
        index=True,
    ),
    sa.Column("kind", sa.String(40), nullable=False),  # an exercise's kind, or "prediction"
    sa.Column("seed", sa.Integer),  # None: a seed per student (exercises only)
    sa.Column("prompt", sa.String(PROMPT_LENGTH), nullable=False),
    sa.Column("unit", sa.String(10), nullable=False),
    sa.Column("key", sa.String(80), nullable=False),
    sa.Column("tolerance", sa.Float, nullable=False),  # a prediction's relative tolerance
    sa.Column("choices", sa.Text, nullable=False),  # JSON list; empty for a number
    sa.Column("opened_at", sa.Float, nullable=False),
    sa.Column("revealed", sa.Boolean, nullable=False),
    sa.Column("closed", sa.Boolean, nullable=False),
)
answers = sa.Table(
    "answers",
    _metadata,
    sa.Column("id", sa.Integer, primary_key=True, autoincrement=True),
    sa.Column(
        "question_id",
        sa.Integer,
        sa.ForeignKey("questions.id", ondelete="CASCADE"),
        nullable=False,
    ),
    sa.Column(
        "student_id",
        sa.String(32),
        sa.ForeignKey("students.id", ondelete="CASCADE"),
        nullable=False,
    ),
    sa.Column("seed", sa.Integer, nullable=False),
    sa.Column("typed", sa.Text, nullable=False),  # JSON list, one entry per box
    sa.Column("category", sa.String(10), nullable=False),
    sa.Column("mistake", sa.String(80), nullable=False),
    sa.Column("ratio", sa.Float),  # first box: the number read over the key
    sa.Column("choice", sa.String(80)),  # first box: the choice made
    sa.Column("at", sa.Float, nullable=False),
    sa.Index("answers_by_question", "question_id", "student_id"),
)
follows = sa.Table(
    "follows",
    _metadata,
    sa.Column(
        "session_id",
        sa.Integer,
        sa.ForeignKey("class_sessions.id", ondelete="CASCADE"),
        primary_key=True,
    ),
    sa.Column("number", sa.Integer, nullable=False),  # 1, 2, ... one per press of "Follow me"
    sa.Column("page", sa.String(60), nullable=False),
    sa.Column("query", sa.Text, nullable=False),  # JSON object of URL parameters
    sa.Column("sent_at", sa.Float, nullable=False),
)


def _create_tables(connection: Connection) -> None:
    _metadata.create_all(connection, tables=[settings, class_sessions, students, questions])
    _metadata.create_all(connection, tables=[answers, follows])


#: The schema's migrations in order: step i brings the schema from version i to i + 1.
MIGRATIONS: tuple[Callable[[Connection], None], ...] = (_create_tables,)


class ClassError(ValueError):
    """What a student or teacher asked cannot be done; the message says why, for the page."""


class NotTeacher(ClassError):
    """The teacher token does not belong to the class code (or the session is gone)."""


class RateLimited(ClassError):
    """Tries came faster than the rate limit allows.

    Attributes
    ----------
    retry_after_s : float
        Seconds until the next try is accepted.
    """

    def __init__(self, retry_after_s: float) -> None:
        self.retry_after_s = retry_after_s
        super().__init__(f"too many tries at once: try again in {math.ceil(retry_after_s)} s")


@dataclass(frozen=True)
class Started:
    """A new class session: ``code`` for the room, ``token`` for the teacher's dashboard."""

    code: str
    token: str
    expires_at: float


@dataclass(frozen=True)
class Student:
    """A student in a class: the random ``id`` (their key to their tries), the class ``code``,
    their ``number`` in joining order and their optional ``nickname``."""

    id: str
    code: str
    number: int
    nickname: str


@dataclass(frozen=True)
class Question:
    """A question pushed to a class.

    Attributes
    ----------
    id : int
        Its number in the store.
    kind : str
        A key of :data:`~sdofweb.app.content.exercises.KINDS`, or ``"prediction"``.
    seed : int or None
        The exercise's seed for everyone; None for one seed per student (see :meth:`seed_for`).
    prompt, unit, key : str
        A prediction's question, its unit (one the answer reader knows) and its key (a number's
        text or a choice); empty for an exercise.
    tolerance : float
        A prediction's relative tolerance (0.1 accepts 10 % off the key).
    choices : tuple of str
        A prediction's choices; empty for a number.
    revealed, closed : bool
        Whether the teacher showed the key and the worked solution; closed it to new tries.
    """

    id: int
    kind: str
    seed: int | None
    prompt: str
    unit: str
    key: str
    tolerance: float
    choices: tuple[str, ...]
    revealed: bool
    closed: bool

    def seed_for(self, student_id: str) -> int:
        """The seed of ``student_id``'s system: the question's own, or one drawn from the ids.

        Parameters
        ----------
        student_id : str
            The student's id.

        Returns
        -------
        int
            0 … :data:`~sdofweb.app.content.exercises.MAX_SEED`; the same for the same student
            and question in every process.
        """
        if self.seed is not None:
            return self.seed
        digest = hashlib.sha256(f"{self.id}:{student_id}".encode()).digest()
        return int.from_bytes(digest[:8], "big") % (exercises.MAX_SEED + 1)

    def exercise_for(self, student_id: str) -> Exercise:
        """The exercise ``student_id`` answers: the seeded exercise, or the prediction as one.

        Parameters
        ----------
        student_id : str
            The student's id.

        Returns
        -------
        Exercise
            For a prediction: one answer (the prompt, its unit, choices and tolerance), no
            worked solution, and the default system.
        """
        if self.kind != "prediction":
            return make_exercise(self.kind, self.seed_for(student_id))
        value: float | str = self.key if self.choices else float(self.key)
        tolerance = 0.0 if self.choices else self.tolerance  # relative, as the exercises'
        answer = Answer(
            label=self.prompt,
            symbol="",
            unit=self.unit,
            value=value,
            choices=self.choices,
            tolerance=tolerance,
            hint="Think it through with the chart in mind, then try again.",
        )
        return Exercise(
            "prediction", 0, "Prediction", "", self.prompt, (answer,), (), Config(), "time", ""
        )


@dataclass(frozen=True)
class Try:
    """One stored try and its feedback: ``category`` (one of :data:`CATEGORIES`), the usual
    ``mistake``'s name or ``""``, and the feedback ``lines`` the student reads."""

    category: str
    mistake: str
    lines: tuple[Line, ...]


@dataclass(frozen=True)
class Follow:
    """The teacher's latest "Follow me": the ``page`` (URL path) and its ``query`` (the
    configuration's URL parameters); ``number`` counts the presses."""

    number: int
    page: str
    query: dict[str, str]


@dataclass(frozen=True)
class Summary:
    """The dashboard of the current question, for the teacher.

    Attributes
    ----------
    joined : int
        Students in the class.
    answered : int
        Students who sent at least one try to the question.
    latest : dict of str to int
        Students by the category of their latest try (keys of :data:`CATEGORIES`, all present).
    mistakes : dict of str to int
        For each usual mistake recognised: the students who made it at some try, most first.
    ratios : tuple of float
        For a number: each answering student's latest readable value over their key.
    choices : dict of str to int
        For a choice: students by their latest choice.
    tries : int
        Tries stored for the question.
    names : tuple of (str, str)
        (student's name, category of the latest try) for each answering student, in joining
        order; a student without a nickname is ``"student N"``.
    question : Question or None
        The question summed up; None before the first.
    """

    joined: int
    answered: int
    latest: dict[str, int]
    mistakes: dict[str, int]
    ratios: tuple[float, ...]
    choices: dict[str, int]
    tries: int
    names: tuple[tuple[str, str], ...] = ()
    question: Question | None = field(default=None)


def clean_text(text: object, limit: int) -> str:
    """``text`` as stored: a string of at most ``limit`` characters, without control characters,
    its runs of white space made single spaces.

    Parameters
    ----------
    text : object
        What was typed (anything else becomes ``""``).
    limit : int
        Most characters kept.

    Returns
    -------
    str
        Normalised to NFC, stripped.

    Examples
    --------
    >>> clean_text("  Ada\\x00  Lovelace\\n", 24)
    'Ada Lovelace'
    """
    if not isinstance(text, str):
        return ""
    text = unicodedata.normalize("NFC", text)
    kept = "".join(ch if unicodedata.category(ch)[0] != "C" else " " for ch in text)
    return " ".join(kept.split())[:limit].strip()


def escape_markdown(text: str) -> str:
    r"""``text`` shown literally by Streamlit's Markdown: every punctuation mark that Markdown or
    its extensions (``:emoji:``, ``$math$``, ``~~strike~~``) could read is backslash-escaped.

    Parameters
    ----------
    text : str
        A nickname or any other text a visitor typed.

    Returns
    -------
    str
        The text with a backslash before each ASCII punctuation mark (CommonMark removes it).

    Examples
    --------
    >>> escape_markdown("**Ada** <b>")
    '\\*\\*Ada\\*\\* \\<b\\>'
    """
    return "".join(f"\\{ch}" if ch in _MARKDOWN_PUNCTUATION else ch for ch in text)


_MARKDOWN_PUNCTUATION = frozenset("!\"#$%&'()*+,-./:;<=>?@[\\]^_`{|}~")


def teacher_token(teacher_key: str, code: str) -> str:
    """The teacher token of a class: HMAC-SHA-256 of the code under the teacher key, in hex.

    Whoever holds the key can open the dashboard of any class the server's key started (after a
    reload, the key and the code on the projector are enough); the code alone opens nothing.

    Parameters
    ----------
    teacher_key : str
        The server's teacher key.
    code : str
        The class code.

    Returns
    -------
    str
        64 hex digits.
    """
    return hmac.new(teacher_key.encode(), code.encode(), hashlib.sha256).hexdigest()


def _hash(token: str) -> str:
    return hashlib.sha256(token.encode()).hexdigest()


def default_url(folder: Path) -> str:
    """The default database: SQLite file ``classroom.sqlite3`` in ``folder`` (created).

    Parameters
    ----------
    folder : Path
        The data folder, e.g. ``data/`` beside ``app.py``.

    Returns
    -------
    str
        A ``sqlite:///`` URL with the absolute path.
    """
    folder.mkdir(parents=True, exist_ok=True)
    return f"sqlite:///{(folder / 'classroom.sqlite3').resolve()}"


def make_engine(url: str) -> Engine:
    """A SQLAlchemy engine for ``url``, set up for several processes sharing one database.

    SQLite: WAL journal (readers never wait for a writer), a 10 s busy timeout, foreign keys
    on, ``synchronous=NORMAL`` (a committed try survives the app process being killed), and
    every writing transaction ``BEGIN IMMEDIATE`` so that two writers queue instead of failing
    (a reading one is a plain ``BEGIN``: a snapshot that waits for no writer).
    PostgreSQL (``postgresql+psycopg://``): a connection pool with liveness checks.

    Parameters
    ----------
    url : str
        A SQLAlchemy database URL; ``"sqlite://"`` is a private in-memory database.

    Returns
    -------
    Engine
    """
    parsed = sa.engine.make_url(url)
    if parsed.get_backend_name() != "sqlite":
        return sa.create_engine(url, pool_pre_ping=True, pool_size=5, max_overflow=10)
    memory = parsed.database in (None, "", ":memory:")
    engine = sa.create_engine(
        url,
        connect_args={"check_same_thread": False, "timeout": 10.0},
        poolclass=sa.pool.StaticPool if memory else sa.pool.QueuePool,
    )

    @sa.event.listens_for(engine, "connect")
    def _connect(dbapi_connection, _record) -> None:  # type: ignore[no-untyped-def]
        dbapi_connection.isolation_level = None  # transactions begun below, not by the driver
        cursor = dbapi_connection.cursor()
        if not memory:
            cursor.execute("PRAGMA journal_mode=WAL")
        cursor.execute("PRAGMA busy_timeout=10000")
        cursor.execute("PRAGMA foreign_keys=ON")
        cursor.execute("PRAGMA synchronous=NORMAL")
        cursor.close()

    @sa.event.listens_for(engine, "begin")
    def _begin(connection) -> None:  # type: ignore[no-untyped-def]
        reading = connection.get_execution_options().get(_READ_ONLY, False)
        connection.exec_driver_sql("BEGIN" if reading else "BEGIN IMMEDIATE")

    return engine


def _json(value: object) -> str:
    return json.dumps(value, ensure_ascii=False, separators=(",", ":"))


def _question(row: sa.Row) -> Question:
    return Question(
        id=row.id,
        kind=row.kind,
        seed=row.seed,
        prompt=row.prompt,
        unit=row.unit,
        key=row.key,
        tolerance=row.tolerance,
        choices=tuple(json.loads(row.choices)),
        revealed=bool(row.revealed),
        closed=bool(row.closed),
    )


def _category(lines: Sequence[Line]) -> tuple[str, str]:
    """A try's category and mistake from its feedback lines."""
    if all(line.kind == "right" for line in lines):
        return "right", ""
    if all(line.kind == "request" for line in lines):
        return "unreadable", ""
    mistake = next((line.mistake for line in lines if line.mistake), "")
    return ("mistake", mistake) if mistake else ("wrong", "")


def _first_box(exercise: Exercise, typed: Sequence[str]) -> tuple[float | None, str | None]:
    """The first box's number over its key, or its choice (None where not readable)."""
    answer = exercise.answers[0]
    if answer.choices:
        return None, typed[0] if typed[0] in answer.choices else None
    value = read_answer(typed[0], answer.unit).value
    key = float(answer.value)
    if value is None or key == 0.0 or not math.isfinite(value / key):
        return None, None
    return value / key, None


def _spreadsheet_safe(text: str) -> str:
    """A text cell a spreadsheet shows as text: a leading ``= + - @`` would start a formula."""
    return f"'{text}" if text[:1] in ("=", "+", "-", "@", "\t", "\r") else text


class ClassStore:
    """The class sessions in one database (see the module's notes).

    Parameters
    ----------
    url : str
        The database URL (see :func:`make_engine`); the schema is migrated on opening.
    clock : callable
        Returns the time in s since the epoch (:func:`time.time`; tests pass their own).
    """

    def __init__(self, url: str, *, clock: Callable[[], float] = time.time) -> None:
        self.engine = make_engine(url)
        self.clock = clock
        self.migrate()

    @contextlib.contextmanager
    def _reading(self) -> Iterator[Connection]:
        """A connection in a transaction that only reads (on SQLite, a snapshot)."""
        with self.engine.connect().execution_options(**{_READ_ONLY: True}) as connection:
            with connection.begin():
                yield connection

    # ---- schema and settings -------------------------------------------------------------

    def migrate(self) -> int:
        """Bring the schema to the latest version; safe when several processes start at once.

        Returns
        -------
        int
            The schema's version, ``len(MIGRATIONS)``.
        """
        with self.engine.begin() as connection:
            if connection.dialect.name == "postgresql":  # one migrating process at a time
                connection.execute(sa.text("SELECT pg_advisory_xact_lock(27027)"))
            _metadata.create_all(connection, tables=[schema_version])
            version = connection.execute(sa.select(schema_version.c.version)).scalar()
            if version is None:
                connection.execute(schema_version.insert().values(version=0))
                version = 0
            for step in MIGRATIONS[version:]:
                step(connection)
            connection.execute(schema_version.update().values(version=len(MIGRATIONS)))
        return len(MIGRATIONS)

    def teacher_key(self, configured: str | None = None) -> str:
        """The server's teacher key: ``configured`` when given, else one the store made once.

        A made key is kept in the database, so every app process (and machine) sharing it knows
        the same key, and a restart keeps it.

        Parameters
        ----------
        configured : str or None
            The key from the server's secrets or environment.

        Returns
        -------
        str
            The key a teacher types on the Class page.
        """
        if configured:
            return configured
        with self.engine.begin() as connection:
            query = sa.select(settings.c.value).where(settings.c.name == _SETTING_TEACHER_KEY)
            key = connection.execute(query).scalar()
            if key is None:
                key = secrets.token_urlsafe(12)
                connection.execute(settings.insert().values(name=_SETTING_TEACHER_KEY, value=key))
        return str(key)

    # ---- sessions ------------------------------------------------------------------------

    def start_session(self, teacher_key: str, *, hours: float = SESSION_HOURS) -> Started:
        """Start a class session (deleting the expired ones first).

        Parameters
        ----------
        teacher_key : str
            The server's teacher key (see :meth:`teacher_key`); the caller has checked the
            teacher knows it.
        hours : float
            Lifetime of the session, h.

        Returns
        -------
        Started
            The class code and the teacher token.
        """
        if not teacher_key:
            raise ClassError("the teacher key is empty")
        now = self.clock()
        with self.engine.begin() as connection:
            connection.execute(class_sessions.delete().where(class_sessions.c.expires_at <= now))
            while True:
                code = "".join(secrets.choice(CODE_ALPHABET) for _ in range(CODE_LENGTH))
                taken = sa.select(class_sessions.c.id).where(class_sessions.c.code == code)
                if connection.execute(taken).first() is None:
                    break
            token = teacher_token(teacher_key, code)
            connection.execute(
                class_sessions.insert().values(
                    code=code,
                    teacher_hash=_hash(token),
                    created_at=now,
                    expires_at=now + hours * 3600.0,
                )
            )
        return Started(code, token, now + hours * 3600.0)

    def _session_id(self, connection: Connection, code: str) -> int | None:
        query = sa.select(class_sessions.c.id).where(
            class_sessions.c.code == str(code).strip().upper()[:CODE_LENGTH],
            class_sessions.c.expires_at > self.clock(),
        )
        return connection.execute(query).scalar()

    def _teachers(self, connection: Connection, code: str, token: str) -> int:
        """The session's id when ``token`` is its teacher's; else :class:`NotTeacher`."""
        query = sa.select(class_sessions.c.id, class_sessions.c.teacher_hash).where(
            class_sessions.c.code == str(code), class_sessions.c.expires_at > self.clock()
        )
        row = connection.execute(query).first()
        if row is None or not hmac.compare_digest(row.teacher_hash, _hash(str(token))):
            raise NotTeacher("this is not the teacher's key for that class, or the class ended")
        return int(row.id)

    def sessions_of(self, teacher_key: str) -> list[str]:
        """The codes of the open sessions that ``teacher_key`` started, newest first (a teacher
        who reloaded the page finds their class again by typing the key).

        Parameters
        ----------
        teacher_key : str
            The server's teacher key.

        Returns
        -------
        list of str
            Class codes whose stored hash is that of :func:`teacher_token` under the key.
        """
        query = (
            sa.select(class_sessions.c.code, class_sessions.c.teacher_hash)
            .where(class_sessions.c.expires_at > self.clock())
            .order_by(class_sessions.c.id.desc())
        )
        with self._reading() as connection:
            rows = connection.execute(query).all()
        return [
            row.code
            for row in rows
            if hmac.compare_digest(row.teacher_hash, _hash(teacher_token(teacher_key, row.code)))
        ]

    def is_teacher(self, code: str, token: str) -> bool:
        """Whether ``token`` opens the dashboard of class ``code`` (open and not expired)."""
        try:
            with self._reading() as connection:
                self._teachers(connection, code, token)
        except NotTeacher:
            return False
        return True

    def delete_session(self, code: str, token: str) -> None:
        """Delete the session and everything in it: students, questions, tries, follow-me."""
        with self.engine.begin() as connection:
            session_id = self._teachers(connection, code, token)
            connection.execute(class_sessions.delete().where(class_sessions.c.id == session_id))

    # ---- students ------------------------------------------------------------------------

    def join(self, code: str, nickname: str = "") -> Student:
        """A new student in class ``code``.

        Parameters
        ----------
        code : str
            The class code (case and surrounding spaces ignored).
        nickname : str
            Optional; cut to :data:`NICKNAME_LENGTH` characters (see :func:`clean_text`).

        Returns
        -------
        Student
            With a new random id.

        Raises
        ------
        ClassError
            If no open class has that code, or the class is full.
        """
        name = clean_text(nickname, NICKNAME_LENGTH)
        now = self.clock()
        with self.engine.begin() as connection:
            session_id = self._session_id(connection, code)
            if session_id is None:
                raise ClassError("no open class has this code: check it with your teacher")
            count = connection.execute(
                sa.select(sa.func.count()).where(students.c.session_id == session_id)
            ).scalar_one()
            if count >= MAX_STUDENTS:
                raise ClassError(f"this class is full ({MAX_STUDENTS} students)")
            student_id = secrets.token_hex(16)
            connection.execute(
                students.insert().values(
                    id=student_id,
                    session_id=session_id,
                    number=count + 1,
                    nickname=name,
                    joined_at=now,
                    allowance=float(BURST),
                    checked_at=now,
                )
            )
        return Student(student_id, str(code).strip().upper(), count + 1, name)

    def student(self, student_id: str) -> Student | None:
        """The student with this id, if their class is still open (a reload finds them)."""
        query = (
            sa.select(students.c.number, students.c.nickname, class_sessions.c.code)
            .join(class_sessions, students.c.session_id == class_sessions.c.id)
            .where(students.c.id == str(student_id)[:32])
            .where(class_sessions.c.expires_at > self.clock())
        )
        with self._reading() as connection:
            row = connection.execute(query).first()
        return None if row is None else Student(str(student_id), row.code, row.number, row.nickname)

    # ---- questions -----------------------------------------------------------------------

    def _push(self, code: str, token: str, **values: object) -> int:
        with self.engine.begin() as connection:
            session_id = self._teachers(connection, code, token)
            connection.execute(
                questions.update().where(questions.c.session_id == session_id).values(closed=True)
            )
            result = connection.execute(
                questions.insert().values(
                    session_id=session_id,
                    opened_at=self.clock(),
                    revealed=False,
                    closed=False,
                    **values,
                )
            )
            return int(result.inserted_primary_key[0])  # type: ignore[index]  # an INSERT's key

    def push_exercise(self, code: str, token: str, kind: str, seed: int | None) -> int:
        """Push an exercise to the class (closing the question before it).

        Parameters
        ----------
        code, token : str
            The class and its teacher token.
        kind : str
            A key of :data:`~sdofweb.app.content.exercises.KINDS`.
        seed : int or None
            One seed for everyone, or None for a seed per student.

        Returns
        -------
        int
            The question's id.

        Raises
        ------
        ValueError
            If ``kind`` or ``seed`` is not an exercise's (from
            :func:`~sdofweb.app.content.exercises.make_exercise`).
        """
        make_exercise(kind, answer_sheet.DEFAULT_SEED if seed is None else seed)  # validates
        return self._push(
            code,
            token,
            kind=kind,
            seed=seed,
            prompt="",
            unit="",
            key="",
            tolerance=0.0,
            choices="[]",
        )

    def push_prediction(
        self,
        code: str,
        token: str,
        prompt: str,
        key: float | str,
        *,
        unit: str = "",
        tolerance: float = 0.1,
        choices: Sequence[str] = (),
    ) -> int:
        """Push a quick prediction: a number (within ``tolerance`` of ``key``) or a choice.

        Parameters
        ----------
        code, token : str
            The class and its teacher token.
        prompt : str
            The question, e.g. "ζ doubles: by what factor does the peak amplitude change?".
        key : float or str
            The right number (in ``unit``) or the right one of ``choices``.
        unit : str
            A unit the answer reader knows (``""`` for a ratio).
        tolerance : float
            Relative tolerance of a number, > 0 (0.1 accepts 10 % off the key).
        choices : sequence of str
            2 to :data:`MAX_CHOICES` choices; empty for a number.

        Returns
        -------
        int
            The question's id.

        Raises
        ------
        ClassError
            Naming what is wrong: an empty prompt, a key not finite or not among the choices,
            a tolerance not in (0, 1], too few or too many choices, an unknown unit.
        """
        text = clean_text(prompt, PROMPT_LENGTH)
        options = tuple(dict.fromkeys(clean_text(c, 80) for c in choices if clean_text(c, 80)))
        if not text:
            raise ClassError("the prediction needs a question")
        try:
            read_answer("1", unit)
        except ValueError as error:
            raise ClassError(str(error)) from None
        if options:
            if not 2 <= len(options) <= MAX_CHOICES:
                raise ClassError(f"a choice needs 2 to {MAX_CHOICES} options, got {len(options)}")
            key_text = clean_text(key, 80)
            if key_text not in options:
                raise ClassError("the key must be one of the choices")
        else:
            number = float(key) if not isinstance(key, str) else read_answer(key, unit).value
            if number is None or not math.isfinite(number):
                raise ClassError(f"the key must be a finite number, got {key!r}")
            if not (math.isfinite(tolerance) and 0.0 < tolerance <= 1.0):
                raise ClassError(f"tolerance must be in (0, 1], got {tolerance!r}")
            key_text = repr(float(number))
        return self._push(
            code,
            token,
            kind="prediction",
            seed=0,
            prompt=text,
            unit=unit,
            key=key_text,
            tolerance=float(tolerance) if not options else 0.0,
            choices=_json(list(options)),
        )

    def current_question(self, code: str) -> Question | None:
        """The latest question pushed to class ``code`` (closed or not), or None."""
        with self._reading() as connection:
            session_id = self._session_id(connection, code)
            if session_id is None:
                return None
            row = connection.execute(
                sa.select(questions)
                .where(questions.c.session_id == session_id)
                .order_by(questions.c.id.desc())
                .limit(1)
            ).first()
        return None if row is None else _question(row)

    def _set_flag(self, code: str, token: str, **flags: bool) -> None:
        with self.engine.begin() as connection:
            session_id = self._teachers(connection, code, token)
            latest = (
                sa.select(sa.func.max(questions.c.id))
                .where(questions.c.session_id == session_id)
                .scalar_subquery()
            )
            connection.execute(questions.update().where(questions.c.id == latest).values(**flags))

    def reveal(self, code: str, token: str) -> None:
        """Show the key and the worked solution of the current question to everyone."""
        self._set_flag(code, token, revealed=True)

    def close(self, code: str, token: str) -> None:
        """Close the current question to new tries."""
        self._set_flag(code, token, closed=True)

    def stamp(self, code: str) -> tuple[object, ...]:
        """What a student's screen depends on: the current question, whether it is revealed or
        closed, and the follow-me count; changes when the screen must be drawn again (one
        small read, for a watcher polling every few seconds)."""
        with self._reading() as connection:
            session_id = self._session_id(connection, code)
            if session_id is None:
                return (None, None)
            question = connection.execute(
                sa.select(questions.c.id, questions.c.revealed, questions.c.closed)
                .where(questions.c.session_id == session_id)
                .order_by(questions.c.id.desc())
                .limit(1)
            ).first()
            follow = connection.execute(
                sa.select(follows.c.number).where(follows.c.session_id == session_id)
            ).scalar()
        shown = (
            None
            if question is None
            else (question.id, bool(question.revealed), bool(question.closed))
        )
        return (shown, follow)

    # ---- answers -------------------------------------------------------------------------

    def answer(self, student_id: str, question_id: int, typed: Sequence[str | None]) -> Try:
        """Judge and store one try of a student at a question.

        Parameters
        ----------
        student_id : str
            The student's id.
        question_id : int
            The question (it must be their class's, open).
        typed : sequence of str or None
            What is in each box (a text or a choice; None when no choice was made), cut to
            :data:`TYPED_LENGTH` characters.

        Returns
        -------
        Try
            The category, the mistake's name and the feedback lines.

        Raises
        ------
        ClassError
            If the student or the question is unknown, the question is not the class's or is
            closed, the number of boxes is wrong or the student has :data:`MAX_TRIES` tries.
        RateLimited
            When the student's tries come faster than the rate limit.
        """
        now = self.clock()
        with self.engine.begin() as connection:
            row = connection.execute(
                sa.select(questions, students.c.id.label("student"))
                .join(students, students.c.session_id == questions.c.session_id)
                .join(class_sessions, class_sessions.c.id == questions.c.session_id)
                .where(questions.c.id == int(question_id), students.c.id == str(student_id)[:32])
                .where(class_sessions.c.expires_at > now)
            ).first()
            if row is None:
                raise ClassError("this question is not your class's, or the class ended")
            question = _question(row)
            if question.closed:
                raise ClassError("the teacher closed this question")
            exercise = question.exercise_for(row.student)
            texts = [clean_text(text, TYPED_LENGTH) if text is not None else "" for text in typed]
            if len(texts) != len(exercise.answers):
                raise ClassError(f"expected {len(exercise.answers)} answers, got {len(texts)}")
            earlier = connection.execute(
                sa.select(sa.func.count()).where(
                    answers.c.question_id == question.id, answers.c.student_id == row.student
                )
            ).scalar_one()
            if earlier >= MAX_TRIES:
                raise ClassError(f"{MAX_TRIES} tries is the most a question takes")
            self._spend(connection, row.student, now)
            boxes = [
                None if answer.choices and not text else text
                for text, answer in zip(texts, exercise.answers, strict=True)
            ]
            lines = assess(exercise, boxes)
            category, mistake = _category(lines)
            ratio, choice = _first_box(exercise, texts)
            connection.execute(
                answers.insert().values(
                    question_id=question.id,
                    student_id=row.student,
                    seed=question.seed_for(row.student) if question.kind != "prediction" else 0,
                    typed=_json(texts),
                    category=category,
                    mistake=mistake,
                    ratio=ratio,
                    choice=choice,
                    at=now,
                )
            )
        return Try(category, mistake, lines)

    def _spend(self, connection: Connection, student_id: str, now: float) -> None:
        """Take one try from the student's bucket in one conditional UPDATE, or refuse."""
        filled = students.c.allowance + (now - students.c.checked_at) * TRIES_PER_S
        capped = sa.case((filled > BURST, float(BURST)), else_=filled)
        spent = connection.execute(
            students.update()
            .where(students.c.id == student_id, capped >= 1.0)
            .values(allowance=capped - 1.0, checked_at=now)
        )
        if spent.rowcount == 1:
            return
        allowance = connection.execute(
            sa.select(capped).where(students.c.id == student_id)
        ).scalar_one()
        raise RateLimited((1.0 - float(allowance)) / TRIES_PER_S)

    def tries(self, student_id: str, question_id: int) -> list[tuple[str, ...]]:
        """What the student typed at each try of the question, oldest first (their own only)."""
        query = (
            sa.select(answers.c.typed)
            .where(answers.c.student_id == str(student_id)[:32])
            .where(answers.c.question_id == int(question_id))
            .order_by(answers.c.id)
        )
        with self._reading() as connection:
            return [tuple(json.loads(typed)) for typed in connection.execute(query).scalars()]

    # ---- the teacher's dashboard ---------------------------------------------------------

    def summary(self, code: str, token: str) -> Summary:
        """The dashboard of the current question (see :class:`Summary`).

        Raises
        ------
        NotTeacher
            Unless ``token`` is the class's teacher token.
        """
        with self._reading() as connection:
            session_id = self._teachers(connection, code, token)
            roster = {
                row.id: row.nickname or f"student {row.number}"
                for row in connection.execute(
                    sa.select(students.c.id, students.c.number, students.c.nickname)
                    .where(students.c.session_id == session_id)
                    .order_by(students.c.number)
                )
            }
            row = connection.execute(
                sa.select(questions)
                .where(questions.c.session_id == session_id)
                .order_by(questions.c.id.desc())
                .limit(1)
            ).first()
            tries = (
                []
                if row is None
                else connection.execute(
                    sa.select(
                        answers.c.student_id,
                        answers.c.category,
                        answers.c.mistake,
                        answers.c.ratio,
                        answers.c.choice,
                    )
                    .where(answers.c.question_id == row.id)
                    .order_by(answers.c.id)
                ).all()
            )
        latest: dict[str, sa.Row] = {}
        made: dict[str, set[str]] = {}
        readable: dict[str, sa.Row] = {}
        for attempt in tries:
            latest[attempt.student_id] = attempt
            if attempt.mistake:
                made.setdefault(attempt.mistake, set()).add(attempt.student_id)
            if attempt.category != "unreadable":
                readable[attempt.student_id] = attempt
        categories = Counter(attempt.category for attempt in latest.values())
        mistakes = sorted(made.items(), key=lambda item: (-len(item[1]), item[0]))
        return Summary(
            joined=len(roster),
            answered=len(latest),
            latest={name: categories.get(name, 0) for name in CATEGORIES},
            mistakes={name: len(who) for name, who in mistakes},
            ratios=tuple(a.ratio for a in readable.values() if a.ratio is not None),
            choices=dict(Counter(a.choice for a in readable.values() if a.choice is not None)),
            tries=len(tries),
            names=tuple(
                (name, latest[student].category)
                for student, name in roster.items()
                if student in latest
            ),
            question=None if row is None else _question(row),
        )

    def results_csv(self, code: str, token: str) -> str:
        """Every try of the session as CSV, one row per try, for the teacher.

        Columns: ``question, exercise, seed, student, nickname, try, typed, category, mistake,
        time`` (UTC, ISO 8601); text cells that a spreadsheet would read as a formula start with
        an apostrophe.

        Raises
        ------
        NotTeacher
            Unless ``token`` is the class's teacher token.
        """
        with self._reading() as connection:
            session_id = self._teachers(connection, code, token)
            rows = connection.execute(
                sa.select(
                    questions.c.id.label("question"),
                    questions.c.kind,
                    questions.c.prompt,
                    answers.c.seed,
                    students.c.id.label("student"),
                    students.c.number,
                    students.c.nickname,
                    answers.c.typed,
                    answers.c.category,
                    answers.c.mistake,
                    answers.c.at,
                )
                .join(answers, answers.c.question_id == questions.c.id)
                .join(students, students.c.id == answers.c.student_id)
                .where(questions.c.session_id == session_id)
                .order_by(answers.c.id)
            ).all()
        out = io.StringIO()
        writer = csv.writer(out, lineterminator="\n")
        writer.writerow(
            [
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
        )
        numbers = {q: i for i, q in enumerate(dict.fromkeys(r.question for r in rows), start=1)}
        count: Counter[tuple[int, str]] = Counter()
        for r in rows:
            count[(r.question, r.student)] += 1
            writer.writerow(
                [
                    numbers[r.question],
                    _spreadsheet_safe(r.prompt) if r.kind == "prediction" else r.kind,
                    r.seed,
                    r.number,
                    _spreadsheet_safe(r.nickname),
                    count[(r.question, r.student)],
                    _spreadsheet_safe(" | ".join(json.loads(r.typed))),
                    r.category,
                    r.mistake,
                    time.strftime("%Y-%m-%dT%H:%M:%SZ", time.gmtime(r.at)),
                ]
            )
        return out.getvalue()

    # ---- follow me -----------------------------------------------------------------------

    def follow(self, code: str, token: str, page: str, query: Mapping[str, str]) -> int:
        """Send the teacher's page and configuration to the class ("Follow me").

        Parameters
        ----------
        code, token : str
            The class and its teacher token.
        page : str
            The page's URL path, e.g. ``"time_response"``.
        query : Mapping of str to str
            The configuration's URL parameters (``Config.to_query()``).

        Returns
        -------
        int
            The number of this press (1 for the first).
        """
        values = {str(k)[:20]: str(v)[:40] for k, v in list(query.items())[:40]}
        with self.engine.begin() as connection:
            session_id = self._teachers(connection, code, token)
            number = connection.execute(
                sa.select(follows.c.number).where(follows.c.session_id == session_id)
            ).scalar()
            row = {"page": str(page)[:60], "query": _json(values), "sent_at": self.clock()}
            if number is None:
                number = 1
                connection.execute(follows.insert().values(session_id=session_id, number=1, **row))
            else:
                number += 1
                connection.execute(
                    follows.update()
                    .where(follows.c.session_id == session_id)
                    .values(number=number, **row)
                )
        return int(number)

    def following(self, code: str) -> Follow | None:
        """The teacher's latest "Follow me" in class ``code``, or None."""
        with self._reading() as connection:
            session_id = self._session_id(connection, code)
            if session_id is None:
                return None
            row = connection.execute(
                sa.select(follows).where(follows.c.session_id == session_id)
            ).first()
        return None if row is None else Follow(row.number, row.page, json.loads(row.query))


def configured_url(environ: Mapping[str, str], folder: Path) -> str:
    """The database URL the server uses: :data:`DATABASE_ENV` if set, else :func:`default_url`.

    Parameters
    ----------
    environ : Mapping of str to str
        The environment (``os.environ``).
    folder : Path
        The data folder of the default SQLite file.

    Returns
    -------
    str
    """
    return environ.get(DATABASE_ENV) or default_url(folder)


def main(argv: Sequence[str] | None = None) -> int:
    """``python -m sdofweb.app.classroom``: print the teacher key of the class database.

    The key is :data:`TEACHER_KEY_ENV` when set, else the one the database keeps (made on first
    use). The database is :data:`DATABASE_ENV`'s, else ``data/classroom.sqlite3`` in the working
    folder, as the app finds it when started there.

    Returns
    -------
    int
        The exit status, 0.
    """
    parser = argparse.ArgumentParser(description="Print the teacher key of the class database.")
    parser.parse_args(argv)
    store = ClassStore(configured_url(os.environ, Path("data")))
    print(store.teacher_key(os.environ.get(TEACHER_KEY_ENV)))
    store.engine.dispose()
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
