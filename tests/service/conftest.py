"""Shared pieces of the service tests: in-process clients, live servers (service/local.py)
on SQLite or PostgreSQL."""

from __future__ import annotations

import itertools
import warnings

import pytest

from documents.requests.sweep import SweepRequest
from service.app import create_app
from service.local import Server
from service.settings import Settings
from sweeps.executors import Serial
from sweeps.run import run_sweep
from tests.postgres import running_postgres
from tests.service.examples import tiny_sweep

with warnings.catch_warnings():  # starlette's note about its httpx client, not ours
    warnings.filterwarnings("ignore", message="Using `httpx` with `starlette.testclient`")
    from fastapi.testclient import TestClient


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


@pytest.fixture(scope="module")
def tiny_sweep_result() -> dict:
    """A real result of the tiny sweep at 50 rpm, for a job marked succeeded by hand."""
    return run_sweep(SweepRequest.model_validate(tiny_sweep(50.0)), Serial()).to_dict()


@pytest.fixture(scope="session")
def postgres():
    """A PostgreSQL server on loopback for the session (tests/postgres.py)."""
    yield from running_postgres()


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
