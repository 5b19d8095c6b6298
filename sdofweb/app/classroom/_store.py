"""The class store: every part of it on one database, migrated when it opens; and the command
that prints the server's teacher key."""

from __future__ import annotations

import argparse
import os
import time
from collections.abc import Callable, Sequence
from pathlib import Path

import sqlalchemy as sa

from sdofweb.app.classroom._answers import _Answers
from sdofweb.app.classroom._base import TEACHER_KEY_ENV
from sdofweb.app.classroom._questions import _Questions
from sdofweb.app.classroom._schema import (
    MIGRATIONS,
    _metadata,
    configured_url,
    make_engine,
    schema_version,
)
from sdofweb.app.classroom._sessions import _Sessions
from sdofweb.app.classroom._summaries import _Summaries
from sdofweb.app.classroom._uploads import _Uploads

__all__ = [
    "ClassStore",
    "main",
]


class ClassStore(_Sessions, _Questions, _Answers, _Summaries, _Uploads):
    """The class sessions in one database (see :mod:`sdofweb.app.classroom`).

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


def main(argv: Sequence[str] | None = None) -> int:
    """``python -m sdofweb.app.classroom``: print the teacher key of the class database.

    The key is :data:`TEACHER_KEY_ENV` when set, else the one the database keeps (made on first
    use). The database is :data:`DATABASE_ENV`'s, else ``data/classroom.sqlite3`` in the working
    folder, as the app finds it when started there.

    Parameters
    ----------
    argv : sequence of str, optional
        The command's arguments (default: ``sys.argv[1:]``).

    Returns
    -------
    int
        The exit status, 0.
    """
    parser = argparse.ArgumentParser(
        prog="python -m sdofweb.app.classroom",
        description="Print the teacher key of the class database.",
    )
    parser.parse_args(argv)
    store = ClassStore(configured_url(os.environ, Path("data")))
    print(store.teacher_key(os.environ.get(TEACHER_KEY_ENV)))
    store.engine.dispose()
    return 0
