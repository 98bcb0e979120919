"""Job worker processes: claim a queued job, run it in a child process, record the outcome.

Each job runs in its own child (multiprocessing, spawn), so a cancellation terminates it
and a crash of the optimizer never takes the worker down. The worker polls the child,
the job's cancel flag, its stop event and its parent every ``poll_interval_s``, and
writes the job's heartbeat; a job whose heartbeat is older than ``heartbeat_timeout_s``
(its worker died, in this or another service process) is re-queued by any worker.
The pool restarts a worker process that died.
"""

from __future__ import annotations

import json
import logging
import os
import signal
import threading
import time
from multiprocessing.connection import Connection
from typing import Any

from sqlalchemy.exc import SQLAlchemyError

from model.cache import CacheLimits
from service import store
from service.processes import SPAWN, exit_when_orphaned, one_blas_thread_per_child, stop
from service.settings import Settings

log = logging.getLogger("bha.worker")

ACCEPTED_STATUSES = ("optimal", "max_evaluations", "infeasible")


class WorkerPool:
    """``settings.workers`` worker processes on the job queue, started and stopped together;
    a supervising thread restarts any that dies."""

    def __init__(self, settings: Settings) -> None:
        self.settings = settings
        self.stop_event = SPAWN.Event()
        self.processes: list[Any] = []
        self.restarts = 0
        self.supervisor = threading.Thread(target=self._supervise, daemon=True)

    def _spawn(self, n: int) -> Any:
        process = SPAWN.Process(
            target=run_worker,
            args=(self.settings, self.stop_event, os.getpid()),
            name=f"bha-worker-{n}",
        )
        process.start()
        return process

    def start(self) -> None:
        one_blas_thread_per_child()
        self.processes = [self._spawn(n) for n in range(self.settings.workers)]
        if self.processes:
            self.supervisor.start()

    def _supervise(self) -> None:
        while not self.stop_event.wait(self.settings.poll_interval_s):
            for n, process in enumerate(self.processes):
                if process.exitcode is not None and not self.stop_event.is_set():
                    log.error("worker %d died (exit code %s); restarting", n, process.exitcode)
                    self.processes[n] = self._spawn(n)
                    self.restarts += 1

    def stop(self, timeout_s: float = 10.0) -> None:
        """Ask every worker to stop (a running job goes back to the queue) and wait."""
        self.stop_event.set()
        if self.supervisor.is_alive():
            self.supervisor.join()
        deadline = time.monotonic() + timeout_s
        for process in self.processes:
            process.join(max(0.1, deadline - time.monotonic()))
            if process.is_alive():
                stop(process)
        self.processes.clear()


def run_worker(settings: Settings, stop_event: Any, parent_pid: int) -> None:
    """The worker loop (its own process): claim, run, record, until stopped or orphaned."""
    signal.signal(signal.SIGINT, signal.SIG_IGN)  # the service stops us through stop_event
    logging.basicConfig(level=logging.INFO, format="%(asctime)s %(levelname)s %(name)s %(message)s")
    engine = store.connect(settings.database_url)

    def stopping() -> bool:
        return stop_event.is_set() or os.getppid() != parent_pid

    last_recovery = 0.0
    try:
        while not stopping():
            try:
                if time.monotonic() - last_recovery > settings.heartbeat_timeout_s / 2:
                    _recover(engine, settings)
                    last_recovery = time.monotonic()
                busy = _next_job(engine, settings, stopping)
            except SQLAlchemyError:  # e.g. the database busy for too long: try again later
                log.exception("job store error; retrying")
                busy = False
            if not busy:
                stop_event.wait(settings.poll_interval_s)
    finally:
        engine.dispose()


def _recover(engine: Any, settings: Settings) -> None:
    counts = store.requeue_running(engine, settings.max_attempts, settings.heartbeat_timeout_s)
    if any(counts.values()):
        log.warning("jobs whose worker went silent: %s", counts)


def _next_job(engine: Any, settings: Settings, stopping: Any) -> bool:
    """Claim and run the oldest queued job; False when the queue is empty."""
    job = store.claim_next(engine)
    if job is None:
        return False
    cached = store.find_succeeded(engine, job.request_sha256, job.kind)
    if cached is not None:  # an identical request succeeded since this one was queued
        store.finish_cached(engine, job, cached)
        log.info("job %s: succeeded (result of job %s)", job.id, cached.id)
        return True
    log.info("job %s: running (attempt %d)", job.id, job.attempts)
    outcome = run_job(
        engine,
        job,
        settings.poll_interval_s,
        stopping,
        settings.job_niceness,
        settings.cache_limits(),
    )
    log.info("job %s: %s", job.id, outcome)
    return True


def run_job(
    engine: Any,
    job: store.Job,
    poll_s: float,
    stopping: Any,
    niceness: int = 0,
    cache_limits: CacheLimits | None = None,
) -> str:
    """Run one claimed job in a child process and record the outcome; returns it in words.

    The child and its simulation pool run `niceness` below the service (os.nice), so a
    queue of optimizations and sweeps leaves the cores to the simulate and modes requests
    a user waits for; the child keeps its built models within `cache_limits` (the model's
    defaults if None)."""
    receiver, sender = SPAWN.Pipe(duplex=False)
    limits = CacheLimits() if cache_limits is None else cache_limits
    child = SPAWN.Process(
        target=_execute,
        args=(job.kind, json.dumps(job.request), sender, os.getpid(), niceness, limits),
        name=f"bha-job-{job.id}",
    )
    child.start()
    sender.close()  # the child holds the only sending end: EOF when it exits
    try:
        while True:
            store.heartbeat(engine, job)
            if receiver.poll(poll_s):
                try:
                    kind, payload = receiver.recv()
                except EOFError:
                    child.join(5.0)
                    reason = f"the job process ended without a result (exit code {child.exitcode})"
                    store.fail(engine, job, reason)
                    return f"failed: {reason}"
                if kind == "progress":
                    done, detail = payload
                    store.set_progress(engine, job, done, detail)
                    continue
                child.join(5.0)
                return _record(engine, job, kind, payload)
            if store.cancel_requested(engine, job.id):
                stop(child)
                store.mark_cancelled(engine, job)
                return "cancelled"
            if stopping():
                stop(child)
                store.release(engine, job)  # the next start of the service runs it again
                return "released to the queue (worker stopping)"
    finally:
        receiver.close()
        if child.is_alive():
            stop(child)


def _record(engine: Any, job: store.Job, kind: str, payload: Any) -> str:
    if kind == "error":
        store.fail(engine, job, payload)
        return f"failed: {payload}"
    result = json.loads(payload)
    status = result.get("status")
    if job.kind == "sweep" or status in ACCEPTED_STATUSES:  # a sweep's points carry theirs
        store.finish(engine, job, result)
        return f"succeeded ({status})"
    reason = f"optimization {status}: {result.get('message', '')}".strip()
    store.fail(engine, job, reason, result)
    return f"failed: {reason}"


def _execute(
    kind: str,
    request_json: str,
    sender: Connection,
    worker_pid: int,
    niceness: int,
    cache_limits: CacheLimits,
) -> None:
    """The job process: validate the request, run it (optimize or sweep), send
    ('progress', steps done) as it goes, then ('ok', JSON) or ('error', why)."""
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    os.nice(niceness)  # inherited by the simulation pool it starts
    exit_when_orphaned(worker_pid)
    from model.build import limit_caches
    from model.schema import CaseError

    limit_caches(cache_limits)

    def progress(done: int, *_total: int) -> None:
        sender.send(("progress", (done, None)))

    def optimizer_progress(detail: dict) -> None:
        sender.send(("progress", (detail["evaluations"], detail)))

    try:
        if kind == "sweep":
            from sweeps.request import SweepRequest
            from sweeps.run import run_sweep

            request = SweepRequest.model_validate_json(request_json)
            result = run_sweep(request, progress=progress).to_dict()
        else:
            from optimizer.request import OptimizeRequest
            from optimizer.solve import optimize

            request = OptimizeRequest.model_validate_json(request_json)
            result = optimize(request, optimizer_progress).to_dict()
        message: tuple[str, str] = ("ok", json.dumps(result, allow_nan=False))
    except CaseError as exc:
        message = ("error", str(exc))
    except ValueError as exc:  # e.g. a result that is not finite JSON
        message = ("error", f"{type(exc).__name__}: {exc}")
    except Exception as exc:  # any crash is the failure of this job
        message = ("error", f"internal error: {type(exc).__name__}: {exc}")
    sender.send(message)
    sender.close()
