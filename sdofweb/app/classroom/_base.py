"""Teacher tokens, and the connection helpers every part of the class store uses."""

from __future__ import annotations

import contextlib
import hashlib
import hmac
from collections.abc import Callable, Iterator, Sequence

import sqlalchemy as sa
from sqlalchemy.engine import Connection, Engine

from sdofweb.app.classroom._records import NotTeacher
from sdofweb.app.classroom._schema import _READ_ONLY, CODE_LENGTH, class_sessions

__all__ = [
    "TEACHER_KEY_ENV",
    "is_listed_teacher",
    "signed_in_teacher_key",
    "teacher_token",
]

#: Environment variable holding the teacher key; Streamlit's secrets may give it instead.
TEACHER_KEY_ENV = "SDOFWEB_TEACHER_KEY"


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


def is_listed_teacher(email: object, teachers: Sequence[str]) -> bool:
    """Whether an address the identity provider vouched for is one of the server's teachers.

    Parameters
    ----------
    email : object
        ``st.user.email`` after ``st.login`` (anything but a non-empty string is nobody).
    teachers : sequence of str
        The addresses of the server's teachers (the secret ``teacher_emails``).

    Returns
    -------
    bool
        True when ``email`` is among ``teachers``, compared without case and surrounding spaces.

    Examples
    --------
    >>> is_listed_teacher("Ada@Uni.example ", ["ada@uni.example"])
    True
    >>> is_listed_teacher("", [""])
    False
    """
    if not isinstance(email, str) or not email.strip():
        return False
    address = email.strip().casefold()
    return any(address == str(teacher).strip().casefold() for teacher in teachers)


def signed_in_teacher_key(server_key: str, email: str) -> str:
    """The teacher key of a teacher recognised by their institution's sign-in (``st.login``).

    Each signed-in teacher has a key of their own, an HMAC of their address under the server's
    key: the classes they start are theirs alone (:meth:`ClassStore.sessions_of` finds them after
    a reload), and nobody learns the server's key.

    Parameters
    ----------
    server_key : str
        The server's teacher key.
    email : str
        The teacher's address, as the identity provider gave it (case is ignored).

    Returns
    -------
    str
        64 hex digits, the same for the same teacher on every process sharing the server's key.
    """
    message = f"signed-in:{email.strip().casefold()}".encode()
    return hmac.new(server_key.encode(), message, hashlib.sha256).hexdigest()


def _hash(token: str) -> str:
    return hashlib.sha256(token.encode()).hexdigest()


class _Connected:
    """The store's database connection and the look-ups every part of it uses: the class
    session of a code, and of a code with its teacher token. :class:`ClassStore` sets
    ``engine`` and ``clock``."""

    engine: Engine
    clock: Callable[[], float]

    @contextlib.contextmanager
    def _reading(self) -> Iterator[Connection]:
        """A connection in a transaction that only reads (on SQLite, a snapshot)."""
        with self.engine.connect().execution_options(**{_READ_ONLY: True}) as connection:
            with connection.begin():
                yield connection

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
