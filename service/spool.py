"""Job outcomes the job store could not take (its database locked or away), kept as files
until it can: one JSON file per outcome, written whole (a temporary file, then renamed)."""

from __future__ import annotations

import json
import logging
import os
from pathlib import Path
from typing import Any

from service import store

log = logging.getLogger("bha.spool")


def keep(
    directory: Path, job: store.Job, status: str, result: dict | None, error: str | None
) -> Path:
    """Write the outcome of this run of ``job`` (succeeded or failed) to ``directory``."""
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
