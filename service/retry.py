"""Job store calls that outlast a transient database error (locked, read-only, away)."""

from __future__ import annotations

import logging
import time
from collections.abc import Callable
from typing import TypeVar

from sqlalchemy.exc import OperationalError

log = logging.getLogger("bha.store")

T = TypeVar("T")


def retried(
    call: Callable[[], T], within_s: float, first_delay_s: float = 0.1, max_delay_s: float = 2.0
) -> T:
    """``call()``, called again after doubling delays (s) while it raises OperationalError,
    for up to ``within_s``; the last error is raised after that."""
    deadline = time.monotonic() + within_s
    delay = first_delay_s
    while True:
        try:
            return call()
        except OperationalError as exc:
            if time.monotonic() + delay > deadline:
                raise
            log.warning("job store error, retrying in %.1f s: %s", delay, exc.orig)
            time.sleep(delay)
            delay = min(2.0 * delay, max_delay_s)
