"""Class sessions: the teacher key, class codes, starting, finding and deleting a session."""

from __future__ import annotations

import hmac
import secrets

import sqlalchemy as sa

from sdofweb.app.classroom._base import _Connected, _hash, teacher_token
from sdofweb.app.classroom._records import ClassError, NotTeacher, Started
from sdofweb.app.classroom._schema import CODE_LENGTH, class_sessions, settings

__all__ = [
    "CODE_ALPHABET",
    "SESSION_HOURS",
]

#: The class code's characters: capitals and digits without the look-alikes 0/O and 1/I.
CODE_ALPHABET = "ABCDEFGHJKLMNPQRSTUVWXYZ23456789"
SESSION_HOURS = 12.0
_SETTING_TEACHER_KEY = "teacher_key"


class _Sessions(_Connected):
    """The teacher key, and class sessions started, found and deleted (part of
    :class:`ClassStore`)."""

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
        """Whether ``token`` opens the dashboard of class ``code`` (open and not expired).

        Parameters
        ----------
        code : str
            The class code.
        token : str
            The teacher token the class was started with.

        Returns
        -------
        bool
            True when ``token`` is the teacher's and the class is open.
        """
        try:
            with self._reading() as connection:
                self._teachers(connection, code, token)
        except NotTeacher:
            return False
        return True

    def delete_session(self, code: str, token: str) -> None:
        """Delete the session and everything in it: students, questions, tries, follow-me.

        Parameters
        ----------
        code : str
            The class code.
        token : str
            The teacher token the class was started with.
        """
        with self.engine.begin() as connection:
            session_id = self._teachers(connection, code, token)
            connection.execute(class_sessions.delete().where(class_sessions.c.id == session_id))
