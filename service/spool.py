"""Job outcomes the job store could not take (its database locked or away), kept as files
until it can: one JSON file per outcome, written whole (a temporary file, then renamed).

A directory the service cannot write (read-only, or not a directory) takes no outcome and
gives none back: `problem` says so, the workers log it and leave it alone until it can
be written again, and /healthz reports it."""

from __future__ import annotations

import json
import logging
import os
from pathlib import Path
from typing import Any

from service import store

log = logging.getLogger("bha.spool")


def problem(directory: Path) -> str | None:
    """Why outcomes cannot be kept in ``directory`` and removed from it, or None: it is a
    directory this process may write, or one it may create."""
    existing = directory
    while not existing.exists() and existing != existing.parent:
        existing = existing.parent
    if not existing.is_dir():
        return f"{existing} is not a directory"
    if not os.access(existing, os.W_OK | os.X_OK):  # EROFS and immutable ones too, as root
        return f"{existing} cannot be written"
    return None


def waiting(directory: Path) -> int:
    """The outcomes kept in ``directory`` (count)."""
    return len(list(directory.glob("*.json"))) if directory.is_dir() else 0


def keep(
    directory: Path, job: store.Job, status: str, result: dict | None, error: str | None
) -> Path:
    """Write the outcome of this run of ``job`` (succeeded or failed) to ``directory``;
    OSError when it cannot (`problem`)."""
    directory.mkdir(parents=True, exist_ok=True)
    path = directory / f"{job.id}-{job.attempts}.json"
    outcome = {
        "job_id": job.id,
        "status": status,
        "result": result,
        "error": error,
        "finished_at": store.now(),
    }
    partial = path.with_suffix(".partial")
    with partial.open("w") as file:
        json.dump(outcome, file, allow_nan=False)
        file.flush()
        os.fsync(file.fileno())
    os.replace(partial, path)
    return path


def replay(engine: Any, directory: Path) -> int:
    """Record the kept outcomes in the store, oldest first, and remove their files; a
    store error (the database still away) leaves the rest for the next call. Returns the
    number recorded."""
    if not directory.is_dir():
        return 0
    done = 0
    for path in sorted(directory.glob("*.json"), key=lambda p: p.stat().st_mtime):
        outcome = json.loads(path.read_text())
        if store.conclude(engine, **outcome):
            log.info("job %s: %s (outcome kept in %s)", outcome["job_id"], outcome["status"], path)
            done += 1
        else:
            log.info("job %s: finished meanwhile; kept outcome dropped", outcome["job_id"])
        path.unlink()
    return done
