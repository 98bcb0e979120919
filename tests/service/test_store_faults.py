"""A finished job outlasts its SQLite database turning read-only, or its files going away:
the outcome the store refuses is spooled, and once the database is back a worker records
it and `GET /v1/jobs/{id}` serves the result.

The faults are real, and hold as root (whom file modes do not stop, as tests may run):
- read-only: `chattr +i` (immutable, which root obeys too) on the database file and its
  -wal: an open connection's writes fail ("disk I/O error"), a new one opens read-only
  ("attempt to write a readonly database"). Not on the -shm: SQLite maps it into memory
  and an immutable map's write kills the process (SIGBUS). Without root, modes 0444 do it
  for connections opened after (an open descriptor keeps its write access).
- removed: the database file, -wal and -shm moved away and then back. A connection
  already open goes on writing to the file it opened (its inode lives on, renamed or
  unlinked); one opened meanwhile finds no jobs table ("no such table", in the empty file
  SQLite makes at the path).
So the job's engine drops its pooled connections as each fault begins (as a worker started,
or a pool recycled, during the outage would) and again as it ends (a connection opened
read-only stays so)."""

from __future__ import annotations

import contextlib
import os
import shutil
import subprocess
import time
from collections.abc import Iterator
from pathlib import Path

import pytest

from model.examples import short_case
from service import store
from service.settings import Settings
from service.worker import run_job


def _sweep() -> dict:
    """A sweep of one point of a small model (2 + 2 modes, 0.05 s): seconds to run."""
    case = short_case(0.05)
    case["simulation"].update(axial_modes=2, lateral_modes=2)
    return {"case": case, "grid": {"rotary_speed_rpm": [50.0]}}


ROOT = os.geteuid() == 0


@contextlib.contextmanager
def _read_only(engine, database: Path) -> Iterator[None]:
    files = [database, database.with_name(database.name + "-wal")]
    assert all(f.exists() for f in files)  # WAL mode with open connections: both there
    if ROOT:
        if subprocess.run(["chattr", "+i", *map(str, files)], capture_output=True).returncode:
            pytest.skip("chattr +i is not supported here (file system or capability)")
    else:
        for f in files:
            f.chmod(0o444)
    engine.dispose()
    try:
        yield
    finally:
        if ROOT:
            subprocess.run(["chattr", "-i", *map(str, files)], check=True)
        else:
            for f in files:
                f.chmod(0o644)
        engine.dispose()


@contextlib.contextmanager
def _removed(engine, database: Path) -> Iterator[None]:
    aside = database.parent / "aside"
    aside.mkdir()
    names = [database.name + suffix for suffix in ("", "-wal", "-shm")]
    for name in names:
        (database.parent / name).rename(aside / name)
    engine.dispose()
    try:
        yield
    finally:
        for name in names:  # over the empty files SQLite made meanwhile
            (aside / name).replace(database.parent / name)
        shutil.rmtree(aside)
        engine.dispose()


@pytest.mark.parametrize("fault", [_read_only, _removed], ids=["read-only", "removed"])
def test_a_finished_job_outlasts_its_database_going_away(make_client, tmp_path, fault):
    client = make_client()
    queued = client.post("/v1/sweeps", json=_sweep())
    assert queued.status_code == 202, queued.text
    job_id = queued.json()["id"]
    database = tmp_path / "jobs.db"
    settings = Settings(database_url=f"sqlite:///{database}", store_retry_s=0.3, job_niceness=0)
    engine = store.connect(settings.database_url)  # the worker's
    try:
        job = store.claim_next(engine)
        assert job.id == job_id
        with fault(engine, database):  # from the job's start to past its end
            outcome = run_job(engine, job, settings, bool)
            assert outcome.startswith("succeeded (None) (kept in "), outcome
            (kept,) = settings.spool_path().glob("*.json")
            if fault is _read_only:  # reads go on
                assert client.get(f"/v1/jobs/{job_id}").json()["status"] == "running"
    finally:
        engine.dispose()

    recorder = make_client(workers=1, poll_interval_s=0.1)  # its worker loop records it
    deadline = time.monotonic() + 15.0
    while (job := recorder.get(f"/v1/jobs/{job_id}").json())["status"] == "running":
        assert time.monotonic() < deadline, "the spooled outcome was not recorded"
        time.sleep(0.1)
    assert job["status"] == "succeeded" and len(job["result"]["points"]) == 1
    assert client.get(f"/v1/jobs/{job_id}").json() == job
    assert not kept.exists()
