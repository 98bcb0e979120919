"""Shared pieces of the service tests: a short optimize request, in-process and live servers."""

from __future__ import annotations

import itertools
import json
import os
import signal
import socket
import subprocess
import sys
import time
import urllib.error
import urllib.request
import warnings
from pathlib import Path

import pytest

from service.app import create_app
from service.settings import Settings
from tests.optimizer.requests import request, short_case
from tests.postgres import PostgresServer

with warnings.catch_warnings():  # starlette's note about its httpx client, not ours
    warnings.filterwarnings("ignore", message="Using `httpx` with `starlette.testclient`")
    from fastapi.testclient import TestClient

ROOT = Path(__file__).resolve().parents[2]
JOB_TIMEOUT_S = 240.0


def optimize_request(max_iterations: int = 2, seed: int = 0) -> dict:
    """A shock-sub optimization of a 1 s simulation (6 + 6 modes): seconds, not minutes."""
    return request(
        short_case(1.0),
        {"shock_sub_stiffness_n_m": {"min": 5e5, "max": 5e7}},
        constraints={"resonance_modes": 1, "rotary_harmonics": [5]},
        options={
            "max_iterations": max_iterations,
            "starts": 1,
            "max_evaluations": 3,
            "seed": seed,
        },
    )


@pytest.fixture
def make_client(tmp_path):
    """A factory of in-process clients on a fresh SQLite file, no workers unless asked."""
    clients = []

    def make(peer: str = "127.0.0.1", **overrides) -> TestClient:
        """A client calling from ``peer`` (loopback by default) to http://127.0.0.1."""
        settings = Settings(
            **{"database_url": f"sqlite:///{tmp_path}/jobs.db", "workers": 0, **overrides}
        )
        client = TestClient(create_app(settings), base_url="http://127.0.0.1", client=(peer, 50000))
        client.__enter__()  # runs the lifespan: tables, requeue, workers
        clients.append(client)
        return client

    yield make
    for client in clients:
        client.__exit__(None, None, None)


@pytest.fixture
def client(make_client) -> TestClient:
    return make_client()


def _free_port() -> int:
    with socket.socket() as sock:
        sock.bind(("127.0.0.1", 0))
        return sock.getsockname()[1]


class Server:
    """`python -m uvicorn service.app:app` on a free port, on the given database (a SQLite
    file, or a store's URL), listening on ``host`` (loopback by default; it is always
    called on 127.0.0.1). Outcomes waiting for the database spool beside the log."""

    def __init__(
        self, database: Path | str, log: Path, host: str = "127.0.0.1", **env: str
    ) -> None:
        self.port = _free_port()
        self.base = f"http://127.0.0.1:{self.port}"
        env = {
            **os.environ,
            "BHA_DATABASE_URL": database if isinstance(database, str) else f"sqlite:///{database}",
            "BHA_WORKERS": "1",
            "BHA_SPOOL_DIR": str(log.parent / "spool"),
            **env,
        }
        self.log = log.open("ab")
        args = ["service.app:app", "--host", host, "--port", str(self.port)]
        self.process = subprocess.Popen(
            [sys.executable, "-m", "uvicorn", *args],
            cwd=ROOT,
            env=env,
            stdout=self.log,
            stderr=subprocess.STDOUT,
            start_new_session=True,  # its own process group: kill_all reaches every child
        )
        deadline = time.monotonic() + 60
        while time.monotonic() < deadline:
            if self.process.poll() is not None:
                raise RuntimeError(f"server exited: {log.read_text()[-3000:]}")
            try:
                if self.call("GET", "/healthz")[0] == 200:
                    return
            except OSError:
                time.sleep(0.2)
        raise RuntimeError("server did not answer /healthz within 60 s")

    def call(self, method: str, path: str, body: dict | None = None) -> tuple[int, dict, dict]:
        data = None if body is None else json.dumps(body).encode()
        request = urllib.request.Request(self.base + path, data=data, method=method)
        request.add_header("Content-Type", "application/json")
        try:
            with urllib.request.urlopen(request, timeout=120) as response:
                return response.status, dict(response.headers), json.loads(response.read())
        except urllib.error.HTTPError as exc:
            return exc.code, dict(exc.headers), json.loads(exc.read())

    def job(self, job_id: str) -> dict:
        status, _, doc = self.call("GET", f"/v1/jobs/{job_id}")
        assert status == 200, doc
        return doc

    def wait(self, job_id: str, statuses: set[str], timeout_s: float = JOB_TIMEOUT_S) -> dict:
        deadline = time.monotonic() + timeout_s
        while time.monotonic() < deadline:
            doc = self.job(job_id)
            if doc["status"] in statuses:
                return doc
            time.sleep(0.2)
        raise AssertionError(f"job {job_id} still {doc['status']} after {timeout_s} s")

    def kill_all(self) -> None:
        """SIGKILL the server and its workers (a crash of the whole machine); a running job's
        process group ends itself within a second of its worker (service/worker.py)."""
        os.killpg(self.process.pid, signal.SIGKILL)
        self.process.wait(10)

    def stop(self) -> int:
        """SIGTERM (graceful: running jobs go back to the queue), SIGKILL if it hangs."""
        if self.process.poll() is None:
            self.process.send_signal(signal.SIGTERM)
            try:
                self.process.wait(30)
            except subprocess.TimeoutExpired:
                self.process.kill()
                self.process.wait(10)
        self.log.close()
        return self.process.returncode


@pytest.fixture(scope="session")
def postgres():
    """A PostgreSQL server on loopback for the session (tests/postgres.py)."""
    server = PostgresServer()
    yield server
    server.stop()


@pytest.fixture
def store_url(tmp_path) -> str:
    """The job store of a test's servers: a fresh SQLite file."""
    return f"sqlite:///{tmp_path}/bha.db"


@pytest.fixture(params=["sqlite", "postgresql"])
def new_store_url(request, tmp_path):
    """A factory of fresh job stores, the test run on each backend: SQLite files in their
    own folders of tmp_path (not made yet), new PostgreSQL databases."""
    count = itertools.count()

    def make() -> str:
        if request.param == "sqlite":
            return f"sqlite:///{tmp_path}/store-{next(count)}/jobs.db"
        return request.getfixturevalue("postgres").database_url()

    return make


@pytest.fixture
def server_factory(tmp_path, store_url):
    """Starts servers on one store, ``store_url`` (extra BHA_* variables as keywords)."""
    servers: list[Server] = []

    def start(**env: str) -> Server:
        servers.append(Server(store_url, tmp_path / "server.log", **env))
        return servers[-1]

    yield start
    for server in servers:
        server.stop()
