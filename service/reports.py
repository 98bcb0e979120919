"""Job reports rendered in their own processes, apart from the analyses and the event loop.

matplotlib keeps global state (rcParams, which every figure's rc_context changes) that
renders in threads of one process change under one another, so the same report's bytes
differed; and a render holds the API process's GIL and threads for seconds. Here each of
``size`` spawned processes renders one report at a time: the same result gives the same
bytes, and simulate and modes requests never wait behind a report.
"""

from __future__ import annotations

import asyncio
import os
import signal
from concurrent.futures import ProcessPoolExecutor
from concurrent.futures.process import BrokenProcessPool
from typing import Literal

from service.processes import SPAWN, name_process, one_blas_thread_per_child
from sweeps.orphans import exit_when_orphaned

Format = Literal["html", "pdf"]


class ReportFailed(Exception):
    """The report process ended without a report; str says why."""


def _start(parent_pid: int) -> None:
    """A report process: the service stops it (not Ctrl-C), and it ends with its parent."""
    name_process("bha-report")
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    exit_when_orphaned(parent_pid)


def render(result: dict, kind: str, format: Format, units: str = "si") -> bytes:
    """The report of a job's result document as HTML (UTF-8) or PDF bytes, its tables in
    `units` (si or field)."""
    from reports import render_html, render_pdf

    if format == "pdf":
        return render_pdf(result, kind, units)
    return render_html(result, kind, units).encode()


class ReportPool:
    """``size`` report processes, started on the first render; ReportError of a result the
    report cannot draw is raised as it is."""

    def __init__(self, size: int) -> None:
        self.size = size
        self._executor: ProcessPoolExecutor | None = None

    def _pool(self) -> ProcessPoolExecutor:
        if self._executor is None:
            one_blas_thread_per_child()
            self._executor = ProcessPoolExecutor(
                self.size,
                mp_context=SPAWN,
                initializer=_start,
                initargs=(os.getpid(),),
            )
        return self._executor

    async def render(self, result: dict, kind: str, format: Format, units: str = "si") -> bytes:
        """The report of ``result`` (a job of ``kind``), rendered in a report process."""
        loop = asyncio.get_running_loop()
        try:
            return await loop.run_in_executor(self._pool(), render, result, kind, format, units)
        except BrokenProcessPool:
            self._executor = None  # a render process died: the next render starts afresh
            raise ReportFailed("the report process ended without a report") from None

    def stop(self) -> None:
        if self._executor is not None:
            self._executor.shutdown(cancel_futures=True)
            self._executor = None
