"""A student's uploaded record, kept so that it outlives a reload and an app process restart."""

from __future__ import annotations

import sqlalchemy as sa

from sdofweb.app.classroom._base import _Connected
from sdofweb.app.classroom._records import ClassError, KeptUpload, clean_text
from sdofweb.app.classroom._schema import (
    UPLOAD_BYTES,
    UPLOAD_NAME_LENGTH,
    class_sessions,
    students,
    uploads,
)

__all__ = []


class _Uploads(_Connected):
    """Each student's latest upload, in the database beside their tries (part of
    :class:`ClassStore`); deleted with the student's class, or when the class expires."""

    def keep_upload(self, student_id: str, name: str, data: bytes) -> None:
        """Keep ``data`` as the student's upload, in place of the one kept before.

        Parameters
        ----------
        student_id : str
            The student's id (from :meth:`join`); their class must be open.
        name : str
            The file's name as uploaded (cut to :data:`UPLOAD_NAME_LENGTH` characters, see
            :func:`clean_text`).
        data : bytes
            The file's bytes, at most :data:`UPLOAD_BYTES`.

        Raises
        ------
        ClassError
            If the file is larger than :data:`UPLOAD_BYTES`, or the student is unknown or their
            class ended.
        """
        raw = bytes(data)
        if len(raw) > UPLOAD_BYTES:
            raise ClassError(
                f"the file is {len(raw) / 1e6:.1f} MB, more than the {UPLOAD_BYTES / 1e6:g} MB "
                "a class keeps"
            )
        now = self.clock()
        with self.engine.begin() as connection:
            known = connection.execute(
                sa.select(students.c.id)
                .join(class_sessions, students.c.session_id == class_sessions.c.id)
                .where(students.c.id == str(student_id)[:32], class_sessions.c.expires_at > now)
            ).scalar()
            if known is None:
                raise ClassError("this student's class ended: join again with the class code")
            connection.execute(uploads.delete().where(uploads.c.student_id == known))
            connection.execute(
                uploads.insert().values(
                    student_id=known,
                    name=clean_text(name, UPLOAD_NAME_LENGTH) or "record",
                    data=raw,
                    stored_at=now,
                )
            )

    def kept_upload(self, student_id: str) -> KeptUpload | None:
        """The student's kept upload, if any and their class is open (their own only).

        Parameters
        ----------
        student_id : str
            The student's id.

        Returns
        -------
        KeptUpload or None
            The file's name and bytes as kept, or None.
        """
        query = (
            sa.select(uploads.c.name, uploads.c.data, uploads.c.stored_at)
            .join(students, uploads.c.student_id == students.c.id)
            .join(class_sessions, students.c.session_id == class_sessions.c.id)
            .where(uploads.c.student_id == str(student_id)[:32])
            .where(class_sessions.c.expires_at > self.clock())
        )
        with self._reading() as connection:
            row = connection.execute(query).first()
        return None if row is None else KeptUpload(row.name, bytes(row.data), row.stored_at)

    def forget_upload(self, student_id: str) -> None:
        """Delete the student's kept upload (the student removed the file from the picker).

        Parameters
        ----------
        student_id : str
            The student's id.
        """
        with self.engine.begin() as connection:
            connection.execute(uploads.delete().where(uploads.c.student_id == str(student_id)[:32]))
