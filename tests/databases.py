"""Throwaway databases for the class store's tests: a SQLite file, and a real PostgreSQL server
started from Debian's binaries (``postgresql-15``) in a temporary folder.

Without the binaries the PostgreSQL cases are skipped with a message; with
``SDOFWEB_REQUIRE_POSTGRES=1`` (set by ``.ci/run``) they fail instead.
"""

from __future__ import annotations

import contextlib
import glob
import os
import pwd
import shutil
import socket
import subprocess
import tempfile
import time
import uuid
from collections.abc import Iterator
from pathlib import Path

import pytest
import sqlalchemy as sa

REQUIRE_ENV = "SDOFWEB_REQUIRE_POSTGRES"
#: Where Debian puts each major version's server binaries.
BINARIES = "/usr/lib/postgresql/*/bin/initdb"


def postgres_binaries() -> Path | None:
    """The folder of the newest PostgreSQL server binaries installed, or None."""
    found = sorted(glob.glob(BINARIES), key=lambda path: int(Path(path).parts[-3]))
    return Path(found[-1]).parent if found else None


def missing_postgres(reason: str) -> None:
    """Skip the test for ``reason``, or fail it when PostgreSQL is required."""
    if os.environ.get(REQUIRE_ENV) == "1":
        pytest.fail(f"{reason}, but {REQUIRE_ENV}=1", pytrace=False)
    pytest.skip(f"{reason}: install Debian's postgresql (apt-get install postgresql) to run it")


def _free_port() -> int:
    with socket.socket() as probe:
        probe.bind(("127.0.0.1", 0))
        return int(probe.getsockname()[1])


def _as_postgres_user() -> tuple[dict[str, object], str]:
    """Popen arguments that run a command as a non-root user (the server refuses root)."""
    if os.geteuid() != 0:
        return {}, pwd.getpwuid(os.geteuid()).pw_name
    user = pwd.getpwnam("postgres" if _has_user("postgres") else "nobody")
    return {"user": user.pw_uid, "group": user.pw_gid, "extra_groups": []}, user.pw_name


def _has_user(name: str) -> bool:
    try:
        pwd.getpwnam(name)
    except KeyError:
        return False
    return True


@contextlib.contextmanager
def postgres_server() -> Iterator[str]:
    """A PostgreSQL server of its own on a free loopback port, trusting local connections.

    Yields
    ------
    str
        The URL of its ``postgres`` database for SQLAlchemy with psycopg 3.
    """
    binaries = postgres_binaries()
    if binaries is None:
        missing_postgres(f"no PostgreSQL server binaries at {BINARIES}")
    assert binaries is not None
    as_user, user = _as_postgres_user()
    folder = Path(tempfile.mkdtemp(prefix="sdofweb-pg-"))
    data = folder / "data"
    if as_user:
        os.chown(folder, int(as_user["user"]), int(as_user["group"]))  # type: ignore[call-overload]
    port = _free_port()
    run = {"check": True, "capture_output": True, **as_user}
    try:
        subprocess.run(
            [binaries / "initdb", "-D", data, "-A", "trust", "-U", user, "--no-sync", "-E", "UTF8"],
            **run,
        )
        options = f"-p {port} -k {folder} -c listen_addresses=127.0.0.1 -c fsync=off"
        subprocess.run(
            [binaries / "pg_ctl", "-D", data, "-o", options, "-l", folder / "log", "-w", "start"],
            **run,
        )
    except subprocess.CalledProcessError as error:
        shutil.rmtree(folder, ignore_errors=True)
        missing_postgres(f"PostgreSQL did not start: {error.stderr.decode()[-300:]}")
    try:
        yield f"postgresql+psycopg://{user}@127.0.0.1:{port}/postgres"
    finally:
        subprocess.run(
            [binaries / "pg_ctl", "-D", data, "-m", "immediate", "-w", "stop"],
            capture_output=True,
            **as_user,
        )
        shutil.rmtree(folder, ignore_errors=True)


def new_database(server_url: str) -> str:
    """A new empty database on the server at ``server_url``; returns its URL."""
    name = f"t_{uuid.uuid4().hex[:12]}"
    engine = sa.create_engine(server_url, isolation_level="AUTOCOMMIT")
    with engine.connect() as connection:
        connection.execute(sa.text(f'CREATE DATABASE "{name}"'))
    engine.dispose()
    return str(sa.engine.make_url(server_url).set(database=name))


def wait_for(condition, timeout_s: float = 10.0, step_s: float = 0.05) -> None:
    """Poll ``condition()`` until it is true, or fail after ``timeout_s``."""
    end = time.monotonic() + timeout_s
    while not condition():
        if time.monotonic() > end:
            raise AssertionError(f"not true within {timeout_s} s")
        time.sleep(step_s)
