"""The worker pool restarts a worker process that died, later after each quick death;
jobs run at a lower priority."""

from __future__ import annotations

import contextlib
import multiprocessing
import os
import signal
import threading
import time

from optimizer.examples import optimize_request
from service import documents, store
from service.settings import Settings
from service.worker import WorkerPool, restart_delay_s, run_job


def test_a_killed_worker_is_restarted(tmp_path):
    pool = WorkerPool(
        Settings(database_url=f"sqlite:///{tmp_path}/jobs.db", workers=1, poll_interval_s=0.1)
    )
    pool.start()
    try:
        first = pool.processes[0]
        os.kill(first.pid, signal.SIGKILL)
        deadline = time.monotonic() + 20.0
        while pool.restarts == 0 and time.monotonic() < deadline:
            time.sleep(0.1)
        assert pool.restarts == 1
        assert pool.processes[0] is not first and pool.processes[0].is_alive()
    finally:
        pool.stop()
    assert not pool.processes


def test_a_job_runs_below_the_service_priority(tmp_path):
    """The job process (and the pool it starts) runs `job_niceness` below its worker."""
    engine = store.connect(f"sqlite:///{tmp_path}/jobs.db")
    request = optimize_request()
    store.create(engine, request, documents.request_sha256(request))
    job = store.claim_next(engine)
    base = os.getpriority(os.PRIO_PROCESS, 0)
    seen: list[int] = []  # the job process's priority, read until it changes (at its start)

    def watch() -> None:
        deadline = time.monotonic() + 60.0
        while time.monotonic() < deadline and not (seen and seen[-1] != base):
            for child in multiprocessing.active_children():
                if child.name.startswith("bha-job-") and child.pid is not None:
                    with contextlib.suppress(ProcessLookupError):
                        seen.append(os.getpriority(os.PRIO_PROCESS, child.pid))
            time.sleep(0.02)
        store.cancel(engine, job.id)  # seen: no need to run it out

    watcher = threading.Thread(target=watch, daemon=True)
    watcher.start()
    settings = Settings(poll_interval_s=0.1, job_niceness=7)
    outcome = run_job(engine, job, settings, lambda: False)
    watcher.join(5.0)
    assert outcome == "cancelled"
    assert seen and seen[-1] == base + 7


def test_a_worker_that_keeps_dying_is_restarted_later_each_time(tmp_path):
    """A worker that dies at its start (here: a database folder it cannot create) is
    restarted at once, then after 1 s, 2 s, ...: not in a tight loop."""
    assert [restart_delay_s(k) for k in range(1, 10)] == [0, 1, 2, 4, 8, 16, 32, 60, 60]
    pool = WorkerPool(
        Settings(database_url="sqlite:////proc/no-such-folder/jobs.db", poll_interval_s=0.1)
    )
    pool.start()
    try:
        time.sleep(4.0)
        assert 1 <= pool.restarts <= 3
    finally:
        pool.stop()
