"""A job outlasts its PostgreSQL server going away, as the SQLite store's does its lock
(test_store_outage.py): writes are retried over a restart of the server, and an outcome
the store cannot take waits on disk until a worker records it once the server is back.
The API answers 503 (JSON, database_unavailable) while the server is away.

The outage is real: the server of this module is shut down (fast: clients cut off) and
started again on the same cluster."""

from __future__ import annotations

import threading
import time

import pytest
from sqlalchemy import event

from documents.requests.sweep import SweepRequest
from model.examples import short_case
from service import documents, store
from service.settings import Settings
from service.worker import run_job
from tests.postgres import running_postgres
from tests.service.test_store_outage import recorded_by_a_worker

SWEEP = {"case": short_case(0.5), "grid": {"rotary_speed_rpm": [45.0, 55.0, 65.0, 75.0]}}


@pytest.fixture(scope="module")
def server():
    """A PostgreSQL server of this module's own: its outages disturb no other test."""
    yield from running_postgres()


@pytest.fixture
def claimed(server, tmp_path):
    """A claimed sweep job on a fresh database of ``server``, its engine, the settings and
    the errors the engine's statements raised."""
    settings = Settings(
        database_url=server.database_url(),
        poll_interval_s=0.1,
        workers=1,
        spool_dir=str(tmp_path / "spool"),
    )
    engine = store.connect(settings.database_url)
    request = documents.canonical_json(SweepRequest.model_validate(SWEEP))
    store.create(engine, request, documents.request_sha256(request), kind="sweep", starts_total=4)
    errors: list[Exception] = []
    event.listen(engine, "handle_error", lambda context: errors.append(context.original_exception))
    yield engine, store.claim_next(engine), settings, errors
    engine.dispose()


def test_a_job_runs_on_through_a_restart_of_the_server(server, claimed):
    engine, job, settings, errors = claimed

    def outage() -> None:
        server.halt()
        time.sleep(1.5)
        server.start()

    threading.Timer(0.2, outage).start()
    outcome = run_job(engine, job, settings.model_copy(update={"store_retry_s": 20.0}), bool)
    assert outcome == "succeeded (None)", outcome
    assert errors  # writes did fail, and were retried
    done = store.get(engine, job.id)
    assert done.status == "succeeded" and len(done.result["points"]) == 4
    assert not settings.spool_path().exists()


def test_an_outcome_kept_while_the_server_was_away_is_served_once_it_is_back(
    server, claimed, make_client
):
    engine, job, settings, _ = claimed
    client = make_client(database_url=settings.database_url)
    server.halt()
    try:
        outcome = run_job(engine, job, settings.model_copy(update={"store_retry_s": 0.3}), bool)
        assert outcome.startswith("succeeded (None) (kept in "), outcome
        for path in ("/healthz", f"/v1/jobs/{job.id}"):
            response = client.get(path)
            assert response.status_code == 503, response.text
            assert response.json()["detail"][0]["type"] == "database_unavailable"
    finally:
        server.start()

    recorded_by_a_worker(engine, job, settings)
    response = client.get(f"/v1/jobs/{job.id}")
    assert response.status_code == 200
    done = response.json()
    assert done["status"] == "succeeded" and len(done["result"]["points"]) == 4
    assert not list(settings.spool_path().glob("*.json"))
