"""Job reports rendered in their own processes, under a time limit, cached per job.

matplotlib keeps global state (rcParams, which every figure's rc_context changes) that
renders in threads of one process change under one another, so the same report's bytes
differed; and a render holds the API process's GIL and threads for seconds. Here each of
``size`` spawned processes renders one report at a time: the same result gives the same
bytes, and simulate and modes requests never wait behind a report. A render longer than
``time_limit_s`` ends its process (matplotlib and WeasyPrint have no stop of their own);
the next render starts a fresh one. A job's report in a format and units is rendered
once and then served from an LRU cache of the API process, keyed by the job's
finished_at and code version too, so a changed result is never served an old report.
"""

from __future__ import annotations

import signal
from dataclasses import dataclass, field
from multiprocessing.connection import Connection
from typing import Literal

from model.cache import LruCache
from reports.source import ReportError
from service.processes import ChildEnded, ChildPool, PipeChild, name_process
from service.store import Job
from sweeps.orphans import exit_when_orphaned

Format = Literal["html", "pdf"]


class ReportFailed(Exception):
    """The report process ended without a report; str says why."""


class ReportTimeLimit(Exception):
    """A render ran longer than the time limit and its process was ended; str says so."""


def render(result: dict, kind: str, format: Format, units: str = "si") -> bytes:
    """The report of a job's result document as HTML (UTF-8) or PDF bytes, its tables in
    `units` (si or field)."""
    from reports import render_html, render_pdf

    if format == "pdf":
        return render_pdf(result, kind, units)
    return render_html(result, kind, units).encode()


def _serve(connection: Connection, parent_pid: int) -> None:
    """A report process: answer (result, kind, format, units) with ('ok', bytes),
    ('report_error', why) for a result no report can be drawn from, or ('error', why) for
    a bug, until the pipe closes. The service stops it (not Ctrl-C); it ends with its
    parent."""
    name_process("bha-report")
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    exit_when_orphaned(parent_pid)
    import weasyprint  # noqa: F401  (heavy: imported before 'ready', outside the time limit)

    connection.send(("ready", None))
    while True:
        try:
            message = connection.recv()
        except EOFError:
            return
        try:
            reply = ("ok", render(*message))
        except ReportError as exc:
            reply = ("report_error", str(exc))
        except Exception as exc:  # a bug of this report, not of the process
            reply = ("error", f"{type(exc).__name__}: {exc}")
        connection.send(reply)


@dataclass
class ReportPool:
    """``size`` report processes, started on first use, each render within
    ``time_limit_s``; the reports rendered kept in an LRU cache of ``max_cached`` reports
    and ``max_cached_bytes``. ReportError of a result the report cannot draw is raised as
    it is."""

    size: int
    time_limit_s: float = 120.0
    max_cached: int = 32
    max_cached_bytes: int = 64 * 1024 * 1024
    renders: int = field(init=False, default=0)  # reports sent to a process (count)
    cache: LruCache[bytes] = field(init=False)
    children: ChildPool = field(init=False)

    def __post_init__(self) -> None:
        self.cache = LruCache(self.max_cached, self.max_cached_bytes)
        self.children = ChildPool([PipeChild(_serve, (), "bha-report") for _ in range(self.size)])

    async def report(self, job: Job, format: Format, units: str) -> bytes:
        """The report of a finished ``job``: from the cache when this job's report in this
        format and units was rendered (and the job has not finished again since, under
        another code version), else rendered in a report process and kept."""
        key = (job.id, job.finished_at, job.version, format, units)
        content = self.cache.get(key)
        if content is None:
            content = await self.render(job.result, job.kind, format, units)
            self.cache.put(key, content, len(content))
        return content

    async def render(self, result: dict, kind: str, format: Format, units: str = "si") -> bytes:
        """The report of ``result`` (a job of ``kind``), rendered in a report process;
        ReportTimeLimit past the time limit, ReportFailed when the process died."""
        child = await self.children.take()
        self.renders += 1
        try:
            outcome, payload = await self.children.ask(
                child, (result, kind, format, units), self.time_limit_s
            )
        except TimeoutError:
            raise ReportTimeLimit(
                f"the report took longer than {self.time_limit_s:g} s "
                "(BHA_REPORT_TIME_LIMIT_S) and was stopped"
            ) from None
        except ChildEnded as exc:
            raise ReportFailed(
                f"the report process ended without a report (exit code {exc.args[0]})"
            ) from None
        if outcome == "report_error":
            raise ReportError(payload)
        if outcome == "error":
            raise RuntimeError(f"report process: {payload}")  # a bug: logged with an id
        return payload

    def stop(self) -> None:
        self.children.stop()
