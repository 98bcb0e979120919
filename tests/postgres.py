"""A real PostgreSQL server for the tests: a throwaway cluster on loopback.

Debian's ``postgresql`` package (scripts/system-packages.sh installs it) provides the
server; the cluster lives in a temporary folder, listens on 127.0.0.1 at a free port with
trust authentication, and is removed when stopped. The server refuses to run as root, so
under root the cluster belongs to the ``postgres`` user the package creates.
"""

from __future__ import annotations

import glob
import os
import pwd
import shutil
import signal
import subprocess
import tempfile
import time
import uuid
from collections.abc import Iterator
from pathlib import Path

import psycopg

from service.local import end_process, free_port


def running_postgres() -> Iterator[PostgresServer]:
    """A fixture's server: started for the fixture's scope, stopped (its cluster removed)
    at the end of it."""
    server = PostgresServer()
    yield server
    server.stop()


def _bindir() -> Path:
    """The newest installed server's bin folder (/usr/lib/postgresql/<version>/bin)."""
    found = sorted(glob.glob("/usr/lib/postgresql/*/bin/initdb"), key=_version)
    if not found:
        raise RuntimeError(
            "no PostgreSQL server: /usr/lib/postgresql/*/bin/initdb is missing "
            "(sh scripts/system-packages.sh installs Debian's postgresql)"
        )
    return Path(found[-1]).parent


def _version(initdb: str) -> int:
    return int(Path(initdb).parts[-3])


class PostgresServer:
    """A PostgreSQL cluster started on loopback; ``database_url()`` makes a fresh database,
    ``halt()`` and ``start()`` take the server away and bring it back (an outage)."""

    def __init__(self) -> None:
        bindir = _bindir()
        self.root = Path(tempfile.mkdtemp(prefix="bha-postgres-"))
        self.port = free_port()
        user = "postgres" if os.geteuid() == 0 else None  # initdb and postgres refuse root
        if user is not None:
            account = pwd.getpwnam(user)
            os.chown(self.root, account.pw_uid, account.pw_gid)
        data = self.root / "data"
        subprocess.run(
            [bindir / "initdb", "-D", data, "-U", "postgres", "--auth=trust", "-E", "UTF8"],
            user=user,
            check=True,
            capture_output=True,
        )
        self._command = [bindir / "postgres", "-D", data, *self._options()]
        self._user = user
        self.log = (self.root / "server.log").open("ab")
        self.start()

    def _options(self) -> list[str]:
        settings = {
            "listen_addresses": "127.0.0.1",
            "port": str(self.port),
            "unix_socket_directories": str(self.root),
            "fsync": "off",  # a test cluster: durability is not under test here
            "synchronous_commit": "off",
            "full_page_writes": "off",
            "max_connections": "200",
        }
        return [arg for key, value in settings.items() for arg in ("-c", f"{key}={value}")]

    def start(self) -> None:
        """Start the server (again, after halt: its databases as they were)."""
        self.process = subprocess.Popen(
            self._command,
            user=self._user,
            stdout=self.log,
            stderr=subprocess.STDOUT,
            start_new_session=True,
        )
        self._wait_ready()

    def _admin(self) -> psycopg.Connection:
        return psycopg.connect(
            host="127.0.0.1", port=self.port, user="postgres", dbname="postgres", autocommit=True
        )

    def _wait_ready(self, timeout_s: float = 30.0) -> None:
        deadline = time.monotonic() + timeout_s
        while True:
            if self.process.poll() is not None:
                raise RuntimeError(f"postgres exited: {(self.root / 'server.log').read_text()}")
            try:
                self._admin().close()
                return
            except psycopg.OperationalError:
                if time.monotonic() > deadline:
                    raise
                time.sleep(0.1)

    def database_url(self) -> str:
        """A SQLAlchemy URL of a new, empty database of this server."""
        name = "bha_" + uuid.uuid4().hex[:12]
        with self._admin() as conn:
            conn.execute(f'CREATE DATABASE "{name}"')
        return f"postgresql+psycopg://postgres@127.0.0.1:{self.port}/{name}"

    def halt(self) -> None:
        """Fast shutdown (SIGINT: clients disconnected at once); the cluster is kept."""
        end_process(self.process, signal.SIGINT)

    def stop(self) -> None:
        """Halt the server and remove the cluster."""
        self.halt()
        self.log.close()
        shutil.rmtree(self.root, ignore_errors=True)
