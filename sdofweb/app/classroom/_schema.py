"""The class store's database: the engine for SQLite or PostgreSQL, the tables and their
migrations, and where the server finds its database."""

from __future__ import annotations

import json
from collections.abc import Callable, Mapping
from pathlib import Path

import sqlalchemy as sa
from sqlalchemy.engine import Connection, Engine

from sdofweb.measurement import MAX_BYTES

__all__ = [
    "CODE_LENGTH",
    "DATABASE_ENV",
    "MIGRATIONS",
    "NICKNAME_LENGTH",
    "PROMPT_LENGTH",
    "TYPED_LENGTH",
    "UPLOAD_BYTES",
    "UPLOAD_NAME_LENGTH",
    "answers",
    "class_sessions",
    "configured_url",
    "default_url",
    "follows",
    "make_engine",
    "questions",
    "schema_version",
    "settings",
    "students",
    "uploads",
]

#: Environment variable holding the database URL (``sqlite:///path`` or
#: ``postgresql+psycopg://user:password@host/db``); Streamlit's secrets may give it instead.
DATABASE_ENV = "SDOFWEB_CLASS_DB"
CODE_LENGTH = 6
NICKNAME_LENGTH = 24
#: Longest text kept per answer box (the reader itself refuses more than 60 characters).
TYPED_LENGTH = 60
PROMPT_LENGTH = 300
#: Largest upload kept for a student, bytes: the Identify page's upload limit.
UPLOAD_BYTES = MAX_BYTES
UPLOAD_NAME_LENGTH = 120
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

uploads = sa.Table(
    "uploads",
    _metadata,
    sa.Column(
        "student_id",
        sa.String(32),
        sa.ForeignKey("students.id", ondelete="CASCADE"),
        primary_key=True,  # a student's latest upload only
    ),
    sa.Column("name", sa.String(UPLOAD_NAME_LENGTH), nullable=False),
    sa.Column("data", sa.LargeBinary, nullable=False),
    sa.Column("stored_at", sa.Float, nullable=False),
)


def _create_tables(connection: Connection) -> None:
    _metadata.create_all(connection, tables=[settings, class_sessions, students, questions])
    _metadata.create_all(connection, tables=[answers, follows])


def _create_uploads(connection: Connection) -> None:
    _metadata.create_all(connection, tables=[uploads])


#: The schema's migrations in order: step i brings the schema from version i to i + 1.
MIGRATIONS: tuple[Callable[[Connection], None], ...] = (_create_tables, _create_uploads)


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
        The engine, configured as above.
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
        A SQLAlchemy database URL.
    """
    return environ.get(DATABASE_ENV) or default_url(folder)
