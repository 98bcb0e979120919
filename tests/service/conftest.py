"""Shared pieces of the service tests: a short optimize request, an in-process client."""

from __future__ import annotations

import warnings

import pytest

from service.app import create_app
from service.settings import Settings
from tests.optimizer.requests import request, short_case

with warnings.catch_warnings():  # starlette's note about its httpx client, not ours
    warnings.filterwarnings("ignore", message="Using `httpx` with `starlette.testclient`")
    from fastapi.testclient import TestClient


def optimize_request(max_iterations: int = 2, seed: int = 0) -> dict:
    """A shock-sub optimization of a 1 s simulation (6 + 6 modes): seconds, not minutes."""
    return request(
        short_case(1.0),
        {"shock_sub_stiffness_n_m": {"min": 5e5, "max": 5e7}},
        constraints={"resonance_modes": 1, "rotary_harmonics": [5]},
        options={"max_iterations": max_iterations, "starts": 1, "seed": seed},
    )


@pytest.fixture
def make_client(tmp_path):
    """A factory of in-process clients on a fresh SQLite file, no workers unless asked."""
    clients = []

    def make(**overrides) -> TestClient:
        settings = Settings(
            **{"database_url": f"sqlite:///{tmp_path}/jobs.db", "workers": 0, **overrides}
        )
        client = TestClient(create_app(settings))
        client.__enter__()  # runs the lifespan: tables, requeue, workers
        clients.append(client)
        return client

    yield make
    for client in clients:
        client.__exit__(None, None, None)


@pytest.fixture
def client(make_client) -> TestClient:
    return make_client()
