"""A job outlasts its database being locked: writes are retried, a heartbeat is skipped,
and an outcome the store cannot take waits on disk until a worker records it.

The outage is real: another connection holds SQLite's write lock (BEGIN IMMEDIATE) while
the job runs. Only the engine's busy timeout is cut from 10 s to 50 ms, so a write fails
at once instead of waiting for the lock."""

from __future__ import annotations

import sqlite3
import threading
import time

import pytest
from sqlalchemy import event

from documents.requests.sweep import SweepRequest
from model.examples import short_case
from service import documents, spool, store
from service.settings import Settings
from service.worker import WorkerPool, run_job

SWEEP = {"case": short_case(0.5), "grid": {"rotary_speed_rpm": [45.0, 55.0, 65.0, 75.0]}}


def _impatient(engine) -> list[Exception]:
    """The engine's SQLite busy timeout cut to 50 ms; the errors its statements raise."""

    @event.listens_for(engine, "connect")
    def _busy_timeout(dbapi_connection, _record) -> None:
        dbapi_connection.execute("PRAGMA busy_timeout=50")

    errors: list[Exception] = []
    event.listen(engine, "handle_error", lambda context: errors.append(context.original_exception))
    engine.dispose()  # the connection made before has the long timeout
    return errors


@pytest.fixture
def claimed(tmp_path):
    """A claimed sweep job on a fresh SQLite file, its engine, and the settings used."""
    settings = Settings(
        database_url=f"sqlite:///{tmp_path}/jobs.db", poll_interval_s=0.1, workers=1
    )
    engine = store.connect(settings.database_url)
    request = documents.canonical_json(SweepRequest.model_validate(SWEEP))
    store.create(engine, request, documents.request_sha256(request), kind="sweep", starts_total=4)
    yield engine, store.claim_next(engine), settings
    engine.dispose()


def _lock(tmp_path) -> sqlite3.Connection:
    """Another connection holding the database's write lock until it commits."""
    locker = sqlite3.connect(tmp_path / "jobs.db", isolation_level=None, check_same_thread=False)
    locker.execute("BEGIN IMMEDIATE")
    return locker


def recorded_by_a_worker(engine, job: store.Job, settings: Settings) -> None:
    """Run a worker pool on ``settings`` until ``job`` is no longer running (20 s at most):
    its loop records the outcomes kept in the spool."""
    workers = WorkerPool(settings)
    workers.start()
    try:
        deadline = time.monotonic() + 20.0
        while store.get(engine, job.id).status == "running" and time.monotonic() < deadline:
            time.sleep(0.1)
    finally:
        workers.stop()


def test_a_job_runs_on_through_a_locked_database(claimed, tmp_path):
    engine, job, settings = claimed
    errors = _impatient(engine)
    locker = _lock(tmp_path)
    threading.Timer(1.5, locker.execute, ("COMMIT",)).start()  # the outage ends after 1.5 s
    outcome = run_job(engine, job, settings.model_copy(update={"store_retry_s": 10.0}), bool)
    locker.close()
    assert outcome == "succeeded (None)", outcome
    assert any("database is locked" in str(e) for e in errors)  # writes did fail, and were retried
    done = store.get(engine, job.id)
    assert done.status == "succeeded" and len(done.result["points"]) == 4
    assert not settings.spool_path().exists()


def test_an_outcome_the_store_refused_is_recorded_by_a_worker_later(claimed, tmp_path):
    engine, job, settings = claimed
    _impatient(engine)
    locker = _lock(tmp_path)  # for the whole run: the outcome cannot be written
    outcome = run_job(engine, job, settings.model_copy(update={"store_retry_s": 0.3}), bool)
    assert outcome.startswith("succeeded (None) (kept in "), outcome
    (kept,) = settings.spool_path().glob("*.json")
    assert kept.parent == tmp_path / "spool"  # the default: beside the database
    assert store.get(engine, job.id).status == "running"  # reads go on in WAL mode
    locker.execute("COMMIT")
    locker.close()

    recorded_by_a_worker(engine, job, settings)
    done = store.get(engine, job.id)
    assert done.status == "succeeded" and len(done.result["points"]) == 4
    assert done.starts_done == done.starts_total == 4
    assert not kept.exists()

    # An outcome kept for a job that has finished since is dropped, not applied.
    stale = spool.keep(settings.spool_path(), job, "failed", None, "a stale outcome")
    assert spool.replay(engine, settings.spool_path()) == 0 and not stale.exists()
    assert store.get(engine, job.id) == done
