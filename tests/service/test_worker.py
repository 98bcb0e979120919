"""The worker pool restarts a worker process that died."""

from __future__ import annotations

import os
import signal
import time

from service.settings import Settings
from service.worker import WorkerPool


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
