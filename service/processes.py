"""Child processes of the service: spawned clean, stopped firmly, gone when orphaned."""

from __future__ import annotations

import multiprocessing
import os
import threading
import time
from typing import Any

SPAWN = multiprocessing.get_context("spawn")
BLAS_THREAD_VARIABLES = ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS")


def one_blas_thread_per_child() -> None:
    """Children spawned from now on use one BLAS thread each (unless the environment says
    otherwise): the service runs one request per process, and BLAS threads of several
    processes competing for the cores made the model's eigensolves 5-50x slower."""
    for name in BLAS_THREAD_VARIABLES:
        os.environ.setdefault(name, "1")


def stop(child: Any) -> None:
    """Terminate a child process, kill it if it does not end within 5 s."""
    child.terminate()
    child.join(5.0)
    if child.is_alive():
        child.kill()
        child.join(5.0)


def exit_when_orphaned(parent_pid: int) -> None:
    """In a child: end this process as soon as its parent is gone (checked every second)."""

    def watch() -> None:
        while os.getppid() == parent_pid:
            time.sleep(1.0)
        os._exit(1)

    threading.Thread(target=watch, daemon=True).start()
