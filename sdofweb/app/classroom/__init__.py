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
migrated when a store opens (``MIGRATIONS``, the version kept in the ``schema_version``
table): a list of steps is all five tables need; alembic would earn its place with branches of
migrations or autogeneration, which this schema does not have.

Bounded and safe:

- a class code (6 characters of ``CODE_ALPHABET``, about 1e9 codes) lets a student join and
  nothing more: the dashboard, reveal, close, export, follow-me and deletion need the teacher
  token, an HMAC of the code under the server's teacher key (only its SHA-256 is stored);
- a student id (128 random bits) reads that student's own tries only;
- nicknames, typed answers and prediction texts are cut to :data:`NICKNAME_LENGTH`,
  :data:`TYPED_LENGTH` and :data:`PROMPT_LENGTH` characters, control characters removed; the page
  shows them through the app's Markdown escaping;
- a class holds at most ``MAX_STUDENTS`` students, a student at most ``MAX_TRIES`` tries
  per question, and each student's tries are rate limited in the database (a bucket of
  ``BURST`` tries refilled at ``TRIES_PER_S``), so a flooding client is refused cheaply;
- sessions expire (``SESSION_HOURS``) and their teacher can delete them with everything in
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

from sdofweb.app.classroom._base import (
    TEACHER_KEY_ENV,
    is_listed_teacher,
    signed_in_teacher_key,
    teacher_token,
)
from sdofweb.app.classroom._records import (
    ClassError,
    NotTeacher,
    Question,
    RateLimited,
    Student,
    Summary,
    escape_markdown,
)
from sdofweb.app.classroom._schema import (
    CODE_LENGTH,
    DATABASE_ENV,
    NICKNAME_LENGTH,
    PROMPT_LENGTH,
    TYPED_LENGTH,
    default_url,
)
from sdofweb.app.classroom._store import ClassStore, main

__all__ = [
    "CODE_LENGTH",
    "DATABASE_ENV",
    "NICKNAME_LENGTH",
    "PROMPT_LENGTH",
    "TEACHER_KEY_ENV",
    "TYPED_LENGTH",
    "ClassError",
    "ClassStore",
    "NotTeacher",
    "Question",
    "RateLimited",
    "Student",
    "Summary",
    "default_url",
    "escape_markdown",
    "is_listed_teacher",
    "main",
    "signed_in_teacher_key",
    "teacher_token",
]
