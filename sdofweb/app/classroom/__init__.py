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
table): a list of steps is all its tables need; alembic would earn its place with branches of
migrations or autogeneration, which this schema does not have.

A student's latest upload on the Identify page is kept too (its bytes, at most
:data:`UPLOAD_BYTES`, the page's upload limit), so that it outlives a reload and an app process
restart; it is the student's alone and is deleted with their class.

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

from sdofweb.app.classroom._answers import BURST, MAX_STUDENTS, MAX_TRIES, TRIES_PER_S
from sdofweb.app.classroom._base import (
    TEACHER_KEY_ENV,
    is_listed_teacher,
    signed_in_teacher_key,
    teacher_token,
)
from sdofweb.app.classroom._questions import MAX_CHOICES
from sdofweb.app.classroom._records import (
    CATEGORIES,
    ClassError,
    Follow,
    KeptUpload,
    NotTeacher,
    Question,
    RateLimited,
    Started,
    Student,
    Summary,
    Try,
    clean_text,
    escape_markdown,
)
from sdofweb.app.classroom._schema import (
    CODE_LENGTH,
    DATABASE_ENV,
    MIGRATIONS,
    NICKNAME_LENGTH,
    PROMPT_LENGTH,
    TYPED_LENGTH,
    UPLOAD_BYTES,
    UPLOAD_NAME_LENGTH,
    answers,
    class_sessions,
    configured_url,
    default_url,
    follows,
    make_engine,
    questions,
    schema_version,
    settings,
    students,
    uploads,
)
from sdofweb.app.classroom._sessions import CODE_ALPHABET, SESSION_HOURS
from sdofweb.app.classroom._store import ClassStore, main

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
    "UPLOAD_BYTES",
    "UPLOAD_NAME_LENGTH",
    "ClassError",
    "ClassStore",
    "Follow",
    "KeptUpload",
    "NotTeacher",
    "Question",
    "RateLimited",
    "Started",
    "Student",
    "Summary",
    "Try",
    "answers",
    "class_sessions",
    "clean_text",
    "configured_url",
    "default_url",
    "escape_markdown",
    "follows",
    "is_listed_teacher",
    "main",
    "make_engine",
    "questions",
    "schema_version",
    "settings",
    "signed_in_teacher_key",
    "students",
    "teacher_token",
    "uploads",
]
