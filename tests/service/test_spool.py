"""A spool directory the service cannot write is reported, never a dead worker: an outcome
neither the job store nor the spool takes is logged as lost and its job runs again; a
worker leaves a read-only spool's outcomes where they are, runs the queue on, and records
them once the spool can be written again; /healthz says which it is.

The read-only directory is real and holds as root (whom file modes do not stop):
`chattr +i` (immutable: no file made or removed in it), else mode 0555."""

from __future__ import annotations

import contextlib
import logging
import os
import subprocess
import time
from collections.abc import Iterator
from pathlib import Path

import pytest

from documents.requests.sweep import SweepRequest
from model.examples import short_case
from service import documents, spool, store
from service.settings import Settings
from service.worker import _check_spool, run_job
from tests.service.test_store_outage import _impatient, _lock

ROOT = os.geteuid() == 0


def _sweep(rpm: float) -> dict:
    """A sweep of one point of a small model (2 + 2 modes, 0.05 s): seconds to run."""
    case = short_case(0.05)
    case["simulation"].update(axial_modes=2, lateral_modes=2)
    return {"case": case, "grid": {"rotary_speed_rpm": [rpm]}}


@contextlib.contextmanager
def _read_only(directory: Path) -> Iterator[None]:
    directory.mkdir(parents=True, exist_ok=True)
    if ROOT:
        if subprocess.run(["chattr", "+i", str(directory)], capture_output=True).returncode:
            pytest.skip("chattr +i is not supported here (file system or capability)")
    else:
        directory.chmod(0o555)
    try:
        yield
    finally:
        if ROOT:
            subprocess.run(["chattr", "-i", str(directory)], check=True)
        else:
            directory.chmod(0o755)


def _health(client) -> tuple[str, int]:
    health = client.get("/healthz").json()
    return health["spool"], health["spooled_outcomes"]


def _job(client, job_id: str) -> dict:
    return client.get(f"/v1/jobs/{job_id}").json()


def _until(done, timeout_s: float = 120.0) -> None:
    deadline = time.monotonic() + timeout_s
    while not done():
        assert time.monotonic() < deadline, "not done in time"
        time.sleep(0.1)


def test_an_outcome_neither_store_nor_spool_takes_is_logged_and_its_job_runs_again(
    tmp_path, caplog
):
    directory = tmp_path / "spool"
    settings = Settings(
        database_url=f"sqlite:///{tmp_path}/jobs.db",
        spool_dir=str(directory),
        poll_interval_s=0.1,
        store_retry_s=0.3,
        job_niceness=0,
    )
    engine = store.connect(settings.database_url)
    request = documents.canonical_json(SweepRequest.model_validate(_sweep(50.0)))
    store.create(engine, request, documents.request_sha256(request), kind="sweep")
    job = store.claim_next(engine)
    _impatient(engine)
    try:
        with _read_only(directory), caplog.at_level(logging.ERROR, logger="bha.worker"):
            locker = _lock(tmp_path)  # for the whole run: the outcome cannot be written
            try:
                outcome = run_job(engine, job, settings, bool)
            finally:
                locker.execute("COMMIT")
                locker.close()
        assert (
            outcome
            == f"succeeded (None) (lost: the job store and the spool {directory} refused it)"
        )
        (line,) = [
            r.getMessage() for r in caplog.records if "the outcome is lost" in r.getMessage()
        ]
        assert f"job {job.id}: job store unavailable and the spool {directory} cannot" in line
        assert store.get(engine, job.id).status == "running"  # till its heartbeat is stale
        store.requeue_running(engine, settings.max_attempts, 0.0)
        again = store.get(engine, job.id)
        assert again.status == "queued" and again.attempts == 1 and again.result is None
    finally:
        engine.dispose()


def test_a_worker_runs_on_past_a_read_only_spool_and_healthz_says_so(make_client, tmp_path):
    directory = tmp_path / "spool"
    submitter = make_client(spool_dir=str(directory))  # no workers
    assert _health(submitter) == ("ok", 0)
    kept = submitter.post("/v1/sweeps", json=_sweep(50.0)).json()
    job = store.claim_next(submitter.app.state.engine)
    spool.keep(directory, job, "failed", None, "kept while the spool could be written")
    with _read_only(directory):
        assert _health(submitter) == ("not_writable", 1)
        worker = make_client(
            spool_dir=str(directory), workers=1, poll_interval_s=0.1, heartbeat_timeout_s=600
        )
        queued = worker.post("/v1/sweeps", json=_sweep(60.0)).json()
        _until(lambda: _job(worker, queued["id"])["status"] in store.FINISHED)
        assert _job(worker, queued["id"])["status"] == "succeeded"  # the worker ran on
        assert _job(worker, kept["id"])["status"] == "running"  # its outcome waits
        assert _health(worker) == ("not_writable", 1)
    _until(lambda: _job(worker, kept["id"])["status"] == "failed", 30.0)
    assert _job(worker, kept["id"])["error"] == "kept while the spool could be written"
    assert _health(worker) == ("ok", 0)


def test_a_spool_that_is_no_directory_is_reported_once(make_client, tmp_path, caplog):
    blocker = tmp_path / "data"
    blocker.write_text("a file where the spool's folder should be")
    directory = blocker / "spool"
    assert _health(make_client(spool_dir=str(directory))) == ("not_writable", 0)
    with caplog.at_level(logging.INFO, logger="bha.worker"):
        why = _check_spool(directory, None)
        assert _check_spool(directory, why) == why  # logged when it changes only
        blocker.unlink()
        assert _check_spool(directory, why) is None
    assert [r.getMessage() for r in caplog.records] == [
        f"spool {directory}: {blocker} is not a directory: outcomes the job store refuses "
        "cannot wait there (they are lost, and their jobs run again); set BHA_SPOOL_DIR to "
        "a writable directory",
        f"spool {directory}: writable again",
    ]
