"""Job worker processes: claim a queued job, run it in a child process, record the outcome.

Each job runs in its own child (multiprocessing, spawn) leading its own process group, so
a cancellation or a stop ends it and the simulation pool it started, and a crash of the
optimizer never takes the worker down. The worker polls the child, the job's cancel flag,
its stop event, its parent and its deadline every ``poll_interval_s``, and writes the
job's latest progress or its heartbeat; a job whose heartbeat is older than
``heartbeat_timeout_s`` (its worker died, in this or another service process) is
re-queued by any worker. Each worker also deletes jobs past their retention (`purge`), a
bounded batch every ``purge_interval_s``. A store
write that fails is retried for ``store_retry_s``; then a heartbeat is skipped, and a
job's outcome is kept in the spool directory until a worker loop can record it (a spool
that cannot be written is logged, and such an outcome lost: its job runs again). The pool
restarts a worker process that died, waiting longer after each death that follows a
short run.

A job has a wall-clock limit: its kind's setting, or less if its request's
options.time_limit_s asks. The job process stops between simulations at that deadline and
returns what it has (the optimizer's best design, a sweep's finished points): the job ends
timed_out with that partial result. One that has not returned ``deadline_grace_s`` later
is stopped with its process group and ends timed_out without a result.
"""

from __future__ import annotations

import json
import logging
import os
import signal
import threading
import time
from functools import partial
from multiprocessing.connection import Connection
from pathlib import Path
from typing import Any

from sqlalchemy.exc import OperationalError, SQLAlchemyError

from service import spool, store
from service.processes import (
    SPAWN,
    group_members,
    name_process,
    one_blas_thread_per_child,
    stop,
    stop_group,
)
from service.retry import retried
from service.settings import Settings
from service.version import result_version
from sweeps.orphans import exit_when_orphaned

log = logging.getLogger("bha.worker")

ACCEPTED_STATUSES = ("optimal", "converged", "max_evaluations", "infeasible")
STEADY_RUN_S = 60.0  # a worker that ran this long before it died is restarted at once


def restart_delay_s(quick_deaths: int) -> float:
    """Wait before restarting a worker that died after ``quick_deaths`` short runs in a row
    (s): none after the first, then 1, 2, 4 ... up to 60."""
    return 0.0 if quick_deaths <= 1 else min(2.0 ** (quick_deaths - 2), 60.0)


class WorkerPool:
    """``settings.workers`` worker processes on the job queue, started and stopped together;
    a supervising thread restarts any that dies, later after each quick death in a row."""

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
        started = [time.monotonic() for _ in self.processes]
        quick_deaths = [0 for _ in self.processes]
        due: list[float | None] = [None for _ in self.processes]  # restart time of a dead one
        while not self.stop_event.wait(self.settings.poll_interval_s):
            now = time.monotonic()
            for n, process in enumerate(self.processes):
                if process.exitcode is None:
                    continue
                if due[n] is None:
                    steady = now - started[n] >= STEADY_RUN_S
                    quick_deaths[n] = 1 if steady else quick_deaths[n] + 1
                    delay = restart_delay_s(quick_deaths[n])
                    due[n] = now + delay
                    code = process.exitcode
                    log.error("worker %d died (exit code %s); restart in %.0f s", n, code, delay)
                if now >= due[n] and not self.stop_event.is_set():
                    self.processes[n] = self._spawn(n)
                    started[n], due[n] = now, None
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


def _exit(signum: int, _frame: Any) -> None:
    raise SystemExit(128 + signum)  # unwinds run_job, which ends the job's process group


def run_worker(settings: Settings, stop_event: Any, parent_pid: int) -> None:
    """The worker loop (its own process): record spooled outcomes, claim, run, record,
    until stopped or orphaned."""
    name_process("bha-worker")
    signal.signal(signal.SIGINT, signal.SIG_IGN)  # the service stops us through stop_event
    signal.signal(signal.SIGTERM, _exit)
    logging.basicConfig(level=logging.INFO, format="%(asctime)s %(levelname)s %(name)s %(message)s")
    engine = store.connect(settings.database_url)

    def stopping() -> bool:
        return stop_event.is_set() or os.getppid() != parent_pid

    last_recovery = last_purge = 0.0
    unwritable: str | None = None  # why the spool cannot be written, when it cannot
    try:
        while not stopping():
            unwritable = _check_spool(settings.spool_path(), unwritable)
            try:
                if unwritable is None:
                    _replay(engine, settings.spool_path())
                if time.monotonic() - last_recovery > settings.heartbeat_timeout_s / 2:
                    _recover(engine, settings)
                    last_recovery = time.monotonic()
                if time.monotonic() - last_purge > settings.purge_interval_s:
                    purge(engine, settings)
                    last_purge = time.monotonic()
                busy = _next_job(engine, settings, stopping)
            except SQLAlchemyError:  # e.g. the database busy for too long: try again later
                log.exception("job store error; retrying")
                busy = False
            if not busy:
                stop_event.wait(settings.poll_interval_s)
    finally:
        engine.dispose()


def _check_spool(directory: Path, before: str | None) -> str | None:
    """Why the spool ``directory`` cannot be written now (None: it can), logged when that
    changes: its outcomes wait there until it can, and an outcome the job store refuses
    meanwhile is lost (its job runs again)."""
    now = spool.problem(directory)
    if now is not None and now != before:
        log.error(
            "spool %s: %s: outcomes the job store refuses cannot wait there (they are lost, "
            "and their jobs run again); set BHA_SPOOL_DIR to a writable directory",
            directory,
            now,
        )
    elif now is None and before is not None:
        log.info("spool %s: writable again", directory)
    return now


def _replay(engine: Any, directory: Path) -> None:
    """Record the spooled outcomes (spool.replay); one that cannot be read or removed (the
    spool turned read-only meanwhile) is logged and left for the next loop."""
    try:
        spool.replay(engine, directory)
    except OSError as exc:
        log.error("spool %s: %s; its outcomes wait", directory, exc)


def _recover(engine: Any, settings: Settings) -> None:
    counts = store.requeue_running(engine, settings.max_attempts, settings.heartbeat_timeout_s)
    if any(counts.values()):
        log.warning("jobs whose worker went silent: %s", counts)


def purge(engine: Any, settings: Settings) -> int:
    """Delete up to ``settings.purge_batch`` jobs past their retention (optimize and sweep
    jobs ``job_retention_days``, simulate jobs ``simulation_retention_days`` after they
    finished); returns how many."""
    day_s = 86400.0
    deleted = store.purge(
        engine,
        store.now(-settings.job_retention_days * day_s),
        store.now(-settings.simulation_retention_days * day_s),
        settings.purge_batch,
    )
    if deleted:
        log.info("deleted %d jobs past their retention", deleted)
    return deleted


def _next_job(engine: Any, settings: Settings, stopping: Any) -> bool:
    """Claim and run the next queued job (store.claim_next: owners in turn); False when
    the queue is empty."""
    version = result_version(settings)
    job = store.claim_next(engine, version)
    if job is None:
        return False
    owner = settings.cache_owner(job.owner)
    cached = None
    if not job.fresh:
        cached = store.find_succeeded(engine, job.request_sha256, job.kind, owner, version)
    if cached is not None:  # an identical request succeeded since this one was queued
        store.finish_cached(engine, job, cached)
        log.info("job %s: succeeded (result of job %s)", job.id, cached.id)
        return True
    log.info("job %s: running (attempt %d)", job.id, job.attempts)
    outcome = run_job(engine, job, settings, stopping)
    log.info("job %s: %s", job.id, outcome)
    return True


def run_job(engine: Any, job: store.Job, settings: Settings, stopping: Any) -> str:
    """Run one claimed job in a child process and record the outcome; returns it in words.

    The child and its simulation pool run ``settings.job_niceness`` below the service
    (os.nice), so a queue of optimizations and sweeps leaves the cores to the simulate and
    modes requests a user waits for, keep their built models within
    ``settings.cache_limits()`` and compile them per ``settings.compile_options()``, or
    run the simulations on the workers of ``settings.dask_scheduler``. They form one
    process group, ended as a whole; the latest
    progress the child sent is written once a poll. The child returns by its deadline, or
    is stopped ``deadline_grace_s`` after it."""
    limit_s = time_limit_s(job, settings)
    deadline = time.monotonic() + limit_s
    receiver, sender = SPAWN.Pipe(duplex=False)
    child = SPAWN.Process(
        target=_execute,
        args=(
            job.kind,
            json.dumps(job.request),
            sender,
            os.getpid(),
            settings,
            deadline,
        ),
        name=f"bha-job-{job.id}",
    )
    child.start()
    sender.close()  # the child holds the only sending end: EOF when it exits
    tolerant = partial(_tolerant, settings.store_retry_s)
    progress = None  # the latest progress the child sent, written at the next poll
    next_poll = time.monotonic()
    try:
        while True:
            if time.monotonic() >= next_poll:
                verdict = _verdict(engine, job, stopping, tolerant, progress)
                if verdict is None and time.monotonic() >= deadline + settings.deadline_grace_s:
                    verdict = "overdue"
                if verdict is not None:
                    stop_group(child)
                    write, words = ENDINGS[verdict]
                    if write is not None:
                        tolerant(partial(write, engine, job))
                    return words
                progress, next_poll = None, time.monotonic() + settings.poll_interval_s
            if not receiver.poll(max(0.0, next_poll - time.monotonic())):
                continue
            try:
                kind, payload = receiver.recv()
            except EOFError:
                child.join(5.0)
                reason = f"the job process ended without a result (exit code {child.exitcode})"
                return f"failed: {reason}" + _conclude(engine, job, settings, "failed", reason)
            if kind == "progress":
                progress = payload
                continue
            if kind != "timed_out":  # a timed-out job's pool may run on: its group is ended
                child.join(5.0)
            if progress is not None:
                tolerant(partial(store.set_progress, engine, job, *progress))
            return _record(engine, job, settings, kind, payload, limit_s)
    finally:
        receiver.close()
        if child.is_alive() or group_members(child.pid):
            stop_group(child)


def time_limit_s(job: store.Job, settings: Settings) -> float:
    """The job's wall-clock limit, s: its kind's setting, or its request's
    options.time_limit_s when less."""
    asked = (job.request.get("options") or {}).get("time_limit_s")
    limit = settings.time_limit_s(job.kind)
    return limit if asked is None else min(asked, limit)


def _overdue(engine: Any, job: store.Job) -> bool:
    return store.time_out(
        engine,
        job,
        "past its time limit, the job did not return its partial result within "
        "BHA_DEADLINE_GRACE_S and was stopped without one",
    )


# What ends a running job at a poll: the store write that says so, and the outcome in words.
ENDINGS = {
    "gone": (None, "stopped: the job was re-queued or finished meanwhile"),
    "cancel": (store.mark_cancelled, "cancelled"),
    "stop": (store.release, "released to the queue (worker stopping)"),  # runs again later
    "overdue": (_overdue, "timed out: stopped without a result"),
}


def _verdict(
    engine: Any, job: store.Job, stopping: Any, tolerant: Any, progress: tuple | None
) -> str | None:
    """At a poll: write the job's progress (or heartbeat), then say whether it ends ('gone':
    re-queued or finished by another worker, 'cancel', 'stop') or runs on (None)."""
    if progress is None:
        write = partial(store.heartbeat, engine, job)
    else:
        write = partial(store.set_progress, engine, job, *progress)
    if tolerant(write) is False:
        return "gone"
    if tolerant(partial(store.cancel_requested, engine, job.id)):
        return "cancel"
    return "stop" if stopping() else None


def _tolerant(within_s: float, call: Any) -> Any:
    """``call()`` retried while the store fails (service/retry.py), None if it keeps failing:
    the job runs on, and a write it missed is made again (heartbeat, progress) or by the
    recovery of silent jobs (cancel, release)."""
    try:
        return retried(call, within_s)
    except OperationalError as exc:
        log.error("job store unavailable for %.1f s; carrying on: %s", within_s, exc.orig)
        return None


def _record(
    engine: Any, job: store.Job, settings: Settings, kind: str, payload: Any, limit_s: float
) -> str:
    if kind == "error":
        return f"failed: {payload}" + _conclude(engine, job, settings, "failed", payload)
    result = json.loads(payload)
    if kind == "timed_out":
        reason = f"time limit of {limit_s:g} s reached; the result holds what was done by then"
        return "timed out" + _conclude(engine, job, settings, "timed_out", reason, result)
    status = result.get("status")
    if job.kind == "sweep" or status in ACCEPTED_STATUSES:  # a sweep's points carry theirs
        return f"succeeded ({status})" + _conclude(engine, job, settings, "succeeded", None, result)
    reason = f"optimization {status}: {result.get('message', '')}".strip()
    return f"failed: {reason}" + _conclude(engine, job, settings, "failed", reason, result)


def _conclude(
    engine: Any,
    job: store.Job,
    settings: Settings,
    status: str,
    error: str | None,
    result: dict | None = None,
) -> str:
    """Record the outcome of this run (succeeded, failed or timed_out), retried while the
    store fails, else kept in the spool directory for a worker loop to record; '' or where
    it waits."""
    if status == "succeeded":
        write = partial(store.finish, engine, job, result)
    elif status == "timed_out":
        write = partial(store.time_out, engine, job, error, result)
    else:
        write = partial(store.fail, engine, job, error, result)
    try:
        retried(write, settings.store_retry_s)
    except OperationalError:
        directory = settings.spool_path()
        try:
            path = spool.keep(directory, job, status, result, error)
        except OSError as exc:
            log.error(
                "job %s: job store unavailable and the spool %s cannot be written (%s): the "
                "outcome is lost; the job runs again (BHA_MAX_ATTEMPTS) once its heartbeat "
                "is stale",
                job.id,
                directory,
                exc,
            )
            return f" (lost: the job store and the spool {directory} refused it)"
        log.error("job %s: job store unavailable; the outcome waits in %s", job.id, path)
        return f" (kept in {path} until the job store is back)"
    return ""


def _execute(
    kind: str,
    request_json: str,
    sender: Connection,
    worker_pid: int,
    settings: Settings,
    deadline: float,
) -> None:
    """The job process, leading its own process group: validate the request, run it
    (optimize or sweep) until ``deadline`` (time.monotonic()) as ``settings`` say, send
    ('progress', steps done) as it goes, then ('ok', JSON), ('timed_out', JSON of the
    partial result) or ('error', why)."""
    os.setsid()  # the group (and session) of the pool it starts: ended with it
    name_process("bha-job")
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    os.nice(settings.job_niceness)  # inherited by the simulation pool it starts
    exit_when_orphaned(worker_pid)
    from documents.loading import CaseError
    from model.build import compile_models, limit_caches, worker_initializer
    from sweeps.executors import executor_for

    limit_caches(settings.cache_limits())  # the pool it starts takes these two along
    compile_models(settings.compile_options())
    executor = executor_for(settings.dask_scheduler, worker_initializer())

    def progress(done: int, *_total: int) -> None:
        sender.send(("progress", (done, None)))

    def optimizer_progress(detail: dict) -> None:
        sender.send(("progress", (detail["evaluations"], detail)))

    try:
        if kind == "sweep":
            from documents.requests.sweep import SweepRequest
            from sweeps.run import run_sweep

            request = SweepRequest.model_validate_json(request_json)
            swept = run_sweep(request, executor, progress, deadline)
            partial_result, result = swept.work.not_run > 0, swept.to_dict()
        else:
            from documents.requests.optimize import OptimizeRequest
            from optimizer.solve import optimize

            request = OptimizeRequest.model_validate_json(request_json)
            optimized = optimize(request, optimizer_progress, executor, deadline)
            partial_result, result = optimized.status == "time_limit", optimized.to_dict()
        text = json.dumps(result, allow_nan=False)
        message: tuple[str, str] = ("timed_out" if partial_result else "ok", text)
    except CaseError as exc:
        message = ("error", str(exc))
    except ValueError as exc:  # e.g. a result that is not finite JSON
        message = ("error", f"{type(exc).__name__}: {exc}")
    except Exception as exc:  # any crash is the failure of this job
        message = ("error", f"internal error: {type(exc).__name__}: {exc}")
    sender.send(message)
    sender.close()
