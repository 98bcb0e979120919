"""Child processes that do not outlive their parent: sweep pool workers, service children."""

from __future__ import annotations

import os
import signal
import threading
import time


def exit_when_orphaned(parent_pid: int) -> None:
    """In a child: end this process as soon as its parent is gone (checked every second).

    A process that leads its own process group (a job, service/worker.py) ends the whole
    group with it, so the pool it started goes too."""

    def watch() -> None:
        while os.getppid() == parent_pid:
            time.sleep(1.0)
        if os.getpgrp() == os.getpid():
            os.killpg(0, signal.SIGTERM)  # the group's resource tracker exits after the rest
        os._exit(1)

    threading.Thread(target=watch, daemon=True).start()
