"""Child processes of the service: spawned clean, stopped firmly, gone when orphaned."""

from __future__ import annotations

import multiprocessing
import os
import threading
import time
from typing import Any

SPAWN = multiprocessing.get_context("spawn")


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
