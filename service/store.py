"""The job store: one SQLAlchemy Core table and the status transitions of a job.

Statuses: queued -> running -> succeeded | failed | cancelled | timed_out (queued ->
cancelled too).
Every transition is one UPDATE guarded by the status it leaves, so API and worker
processes sharing the database never both move a job. Every job has an owner (the client
that submitted it); reads take an ``owner`` (None: any owner's job, as for an admin).
Owners take turns in the queue (claim_next). A job answered from the cache holds no copy
of the result: ``result_of`` names the job that holds it, and a deleted job hands its
result on to the jobs that refer to it (delete, purge). Listings read summaries only.
"""

from __future__ import annotations

import json
import uuid
from dataclasses import dataclass
from datetime import UTC, datetime, timedelta
from pathlib import Path
from typing import Any

from sqlalchemy import (
    Boolean,
    Column,
    Connection,
    Engine,
    Integer,
    MetaData,
    String,
    Table,
    Text,
    create_engine,
    event,
    func,
    inspect,
    or_,
    select,
    text,
)
from sqlalchemy.engine import make_url
from sqlalchemy.schema import CreateColumn

FINISHED = ("succeeded", "failed", "cancelled", "timed_out")
ANONYMOUS = "anonymous"  # the owner without tokens, and of the jobs of stores before owners

metadata = MetaData()

jobs = Table(
    "jobs",
    metadata,
    Column("seq", Integer, primary_key=True, autoincrement=True),  # queue order
    Column("id", String(32), nullable=False, unique=True),
    Column("kind", String(16), nullable=False),
    Column("status", String(16), nullable=False, index=True),
    Column("request", Text, nullable=False),  # canonical JSON of the validated request
    Column("request_sha256", String(64), nullable=False, index=True),
    Column("result", Text),  # JSON, when finished with a result
    Column("error", Text),  # reason of a failure
    Column("cached_from", String(32)),  # id of the succeeded job whose result this is
    Column("attempts", Integer, nullable=False, default=0),
    Column("cancel_requested", Boolean, nullable=False, default=False),
    Column("starts_total", Integer, nullable=False, default=1),
    Column("starts_done", Integer, nullable=False, default=0),
    Column("created_at", String(32), nullable=False),
    Column("started_at", String(32)),
    Column("finished_at", String(32)),
    Column("heartbeat_at", String(32)),  # last sign of life of the worker running it
    Column("progress_detail", Text),  # JSON: what the running job last said of itself
    Column("owner", String(64), nullable=False, server_default=ANONYMOUS, index=True),
    Column("result_of", String(32), index=True),  # id of the job holding this one's result
    Column("version", String(64)),  # code version that answered the request (service/version.py)
    Column("fresh", Boolean),  # the request asked for a run of its own (?cache=false)
)
ADMISSION_LOCK = 0x6268615F6A6F6273  # PostgreSQL advisory lock key of job submissions ("bha_jobs")
QUEUED_KINDS = ("optimize", "sweep")  # the kinds that wait in the queue (simulate runs at once)
SUMMARY = [c for c in jobs.columns if c.name not in ("seq", "request", "result")]


class QueueFull(Exception):
    """The queued jobs reached a limit: ``queued`` of ``limit``, of one owner (``per_owner``)
    or of everyone."""

    def __init__(self, queued: int, limit: int, per_owner: bool) -> None:
        super().__init__(queued, limit, per_owner)
        self.queued, self.limit, self.per_owner = queued, limit, per_owner


@dataclass(frozen=True)
class Job:
    """One row of the job table, with the JSON columns decoded; a summary leaves out the
    request and the result."""

    id: str
    kind: str
    status: str
    request_sha256: str
    error: str | None
    cached_from: str | None
    attempts: int
    cancel_requested: bool
    starts_total: int
    starts_done: int
    created_at: str
    started_at: str | None
    finished_at: str | None
    heartbeat_at: str | None
    owner: str
    progress_detail: dict | None = None
    result_of: str | None = None
    version: str | None = None
    fresh: bool | None = None  # True: never answered from the cache
    request: dict | None = None  # None in a summary (list_jobs, find_succeeded)
    result: dict | None = None


def now(offset_s: float = 0.0) -> str:
    """The current time (+ offset_s), ISO 8601 UTC with milliseconds ('2025-01-02T03:04:05.678Z');
    such stamps sort as text in time order."""
    stamp = datetime.now(UTC) + timedelta(seconds=offset_s)
    return stamp.isoformat(timespec="milliseconds").replace("+00:00", "Z")


def connect(url: str) -> Engine:
    """An engine on ``url`` (SQLite or PostgreSQL) with the table created; a SQLite file's
    folder is created too."""
    parsed = make_url(url)
    sqlite = parsed.get_backend_name() == "sqlite"
    if sqlite and parsed.database not in (None, "", ":memory:"):
        Path(parsed.database).parent.mkdir(parents=True, exist_ok=True)
    # A server's connections do not outlive its restart: each is tested as it is taken.
    engine = create_engine(url, pool_pre_ping=not sqlite)
    if sqlite:
        event.listen(engine, "connect", _sqlite_pragmas)
    metadata.create_all(engine)
    _add_missing_columns(engine)
    return engine


def _add_missing_columns(engine: Engine) -> None:
    # A store made by an earlier version keeps its jobs: new columns (nullable, or with a
    # default its rows take, as owner's anonymous) and their indexes are added.
    present = {c["name"] for c in inspect(engine).get_columns("jobs")}
    with engine.begin() as conn:
        for column in jobs.columns:
            if column.name not in present and (column.nullable or column.server_default):
                spec = CreateColumn(column).compile(dialect=engine.dialect)
                conn.execute(text(f"ALTER TABLE jobs ADD COLUMN {spec}"))
    for index in jobs.indexes:
        index.create(engine, checkfirst=True)


def _sqlite_pragmas(dbapi_connection: Any, _record: Any) -> None:
    # Readers never block the writer (WAL); a writer waits for another instead of failing.
    cursor = dbapi_connection.cursor()
    cursor.execute("PRAGMA journal_mode=WAL")
    cursor.execute("PRAGMA busy_timeout=10000")
    cursor.close()


def _job(row: Any) -> Job:
    data = dict(row._mapping)
    data.pop("seq", None)
    for name in ("request", "result"):
        data[name] = None if data.get(name) is None else json.loads(data[name])
    detail = data.get("progress_detail")
    data["progress_detail"] = None if detail is None else json.loads(detail)
    data["cancel_requested"] = bool(data["cancel_requested"])
    data["fresh"] = bool(data.get("fresh"))
    return Job(**data)


def create(
    engine: Engine,
    request: dict,
    request_sha256: str,
    *,
    kind: str = "optimize",
    starts_total: int = 1,
    max_queued: int | None = None,
    max_queued_per_owner: int | None = None,
    cached: Job | None = None,
    owner: str = ANONYMOUS,
    version: str | None = None,
    fresh: bool = False,
) -> Job:
    """Insert a queued job of ``owner``, or with ``cached`` (a job of the same owner) a job
    already succeeded that refers to its result (no copy); a ``fresh`` one is never
    answered from the cache, even by a worker. Returns its summary (no request, no result).

    Raises QueueFull when ``max_queued`` jobs are queued already, or ``max_queued_per_owner``
    of ``owner``'s, for a cached job too (it is refused as a queued one would be).
    """
    stamp = now()
    values: dict[str, Any] = {
        "id": uuid.uuid4().hex,
        "kind": kind,
        "status": "queued",
        "request": json.dumps(request, sort_keys=True, allow_nan=False),
        "request_sha256": request_sha256,
        "attempts": 0,
        "cancel_requested": False,
        "starts_total": starts_total,
        "starts_done": 0,
        "created_at": stamp,
        "owner": owner,
        "version": version,
        "fresh": fresh,
    }
    if cached is not None:
        values.update(
            status="succeeded",
            result_of=cached.result_of or cached.id,
            cached_from=cached.cached_from or cached.id,
            starts_done=starts_total,
            started_at=stamp,
            finished_at=stamp,
        )
    with engine.begin() as conn:
        _admit_one_at_a_time(conn)
        conn.execute(jobs.insert().values(**values))
        _check_queue(conn, owner, max_queued, max_queued_per_owner, values["id"])
    return get_summary(engine, values["id"])


def _admit_one_at_a_time(conn: Connection) -> None:
    # Submissions are counted against the queue limits one at a time, so two at once
    # cannot both take the last place. PostgreSQL: a transaction-scoped advisory lock;
    # SQLite: the INSERT that follows takes the database's write lock until the commit.
    if conn.dialect.name == "postgresql":
        conn.execute(select(func.pg_advisory_xact_lock(ADMISSION_LOCK)))


def _check_queue(
    conn: Connection, owner: str, limit: int | None, per_owner: int | None, new_id: str
) -> None:
    # Raises QueueFull (rolling the new job back) when the jobs queued before it fill a limit.
    earlier = (jobs.c.status == "queued", jobs.c.id != new_id)
    scopes = ((earlier, limit, False), ((*earlier, jobs.c.owner == owner), per_owner, True))
    for where, bound, mine in scopes:
        if bound is not None:
            count = conn.execute(select(func.count()).select_from(jobs).where(*where)).scalar_one()
            if count >= bound:
                raise QueueFull(count, bound, mine)


def record(
    engine: Engine,
    kind: str,
    request: dict,
    request_sha256: str,
    result: dict,
    owner: str = ANONYMOUS,
    version: str | None = None,
) -> str:
    """Insert a job of ``owner`` that ran in the request itself (a simulation), succeeded
    with ``result``; returns its id."""
    stamp = now()
    values = {
        "id": uuid.uuid4().hex,
        "kind": kind,
        "status": "succeeded",
        "request": json.dumps(request, sort_keys=True, allow_nan=False),
        "request_sha256": request_sha256,
        "result": json.dumps(result, allow_nan=False),
        "attempts": 1,
        "cancel_requested": False,
        "starts_total": 1,
        "starts_done": 1,
        "created_at": stamp,
        "started_at": stamp,
        "finished_at": stamp,
        "owner": owner,
        "version": version,
    }
    with engine.begin() as conn:
        conn.execute(jobs.insert().values(**values))
    return values["id"]


def _owned(job_id: str, owner: str | None) -> list:
    return [jobs.c.id == job_id] + ([] if owner is None else [jobs.c.owner == owner])


def _with_result() -> Any:
    # A job's own columns, its result read from the job it refers to when it holds none.
    source = jobs.alias("source")
    own = [c for c in jobs.columns if c.name != "result"]
    result = func.coalesce(jobs.c.result, source.c.result).label("result")
    joined = jobs.outerjoin(source, source.c.id == jobs.c.result_of)
    return select(*own, result).select_from(joined)


def get(engine: Engine, job_id: str, owner: str | None = None) -> Job | None:
    """The job ``job_id`` if it is ``owner``'s (None: anyone's), with its result (its
    source's, for a cached job)."""
    with engine.connect() as conn:
        row = conn.execute(_with_result().where(*_owned(job_id, owner))).first()
    return None if row is None else _job(row)


def get_summary(engine: Engine, job_id: str, owner: str | None = None) -> Job | None:
    """The job ``job_id`` of ``owner`` (None: anyone's) without its request and result."""
    with engine.connect() as conn:
        row = conn.execute(select(*SUMMARY).where(*_owned(job_id, owner))).first()
    return None if row is None else _job(row)


def list_jobs(
    engine: Engine,
    limit: int,
    offset: int,
    status: str | None = None,
    kind: str | None = None,
    owner: str | None = None,
) -> tuple[list[Job], int]:
    """Summaries (no request, no result) of the jobs of ``owner`` (None: everyone's) newest
    first, one page of ``limit`` from ``offset``, and the total count."""
    where = [] if status is None else [jobs.c.status == status]
    where += [] if kind is None else [jobs.c.kind == kind]
    where += [] if owner is None else [jobs.c.owner == owner]
    with engine.connect() as conn:
        total = conn.execute(select(func.count()).select_from(jobs).where(*where)).scalar_one()
        rows = conn.execute(
            select(*SUMMARY).where(*where).order_by(jobs.c.seq.desc()).limit(limit).offset(offset)
        ).all()
    return [_job(row) for row in rows], total


def find_succeeded(
    engine: Engine, request_sha256: str, kind: str, owner: str | None, version: str | None = None
) -> Job | None:
    """A summary of the oldest succeeded job of ``owner`` (None: of any owner, a shared
    cache) of this kind, request hash and code ``version`` (its result is the cache: never
    a result of other code)."""
    with engine.connect() as conn:
        row = conn.execute(
            select(*SUMMARY)
            .where(
                jobs.c.request_sha256 == request_sha256,
                jobs.c.status == "succeeded",
                jobs.c.kind == kind,
                *([] if owner is None else [jobs.c.owner == owner]),
                jobs.c.version == version if version is not None else jobs.c.version.is_(None),
            )
            .order_by(jobs.c.seq)
            .limit(1)
        ).first()
    return None if row is None else _job(row)


def claim_next(engine: Engine, version: str | None = None) -> Job | None:
    """Move the next queued job to running (one atomic UPDATE); None when none is queued.
    A claiming worker's code ``version`` replaces the submitting service's: the result is
    that code's (services of two versions on one store never file one's result under the
    other's version).

    Fair across owners: the next job is the oldest queued one of the owner whose last
    start of a queued kind is the oldest (an owner never started first), so owners take
    turns, and one owner's 100 queued jobs hold another's first for one run at most.
    Claims at once from several processes take different jobs: on PostgreSQL a job another
    claim has locked is skipped (SKIP LOCKED), on SQLite claims take turns at the write lock."""
    queued, started, waiting = jobs.alias("queued"), jobs.alias("started"), jobs.alias("waiting")
    owners = select(waiting.c.owner).where(waiting.c.status == "queued")
    last_start = (
        select(started.c.owner, func.max(started.c.started_at).label("at"))
        .where(
            started.c.owner.in_(owners),
            started.c.kind.in_(QUEUED_KINDS),
            started.c.result_of.is_(None),
        )
        .group_by(started.c.owner)
        .subquery("last_start")
    )
    turn = func.coalesce(last_start.c.at, "")
    following = (
        select(queued.c.seq)
        .select_from(queued.outerjoin(last_start, last_start.c.owner == queued.c.owner))
        .where(queued.c.status == "queued")
        .order_by(turn, queued.c.seq)
        .limit(1)
        .with_for_update(of=queued, skip_locked=True)  # PostgreSQL: past jobs being claimed
        .scalar_subquery()
    )
    statement = (
        jobs.update()
        .where(jobs.c.seq == following, jobs.c.status == "queued")
        .values(
            status="running",
            attempts=jobs.c.attempts + 1,
            started_at=now(),
            heartbeat_at=now(),
            **({} if version is None else {"version": version}),
        )
        .returning(*jobs.c)
    )
    with engine.begin() as conn:
        row = conn.execute(statement).first()
    return None if row is None else _job(row)


def _running(job: Job):
    # Writes of a worker count only for its own attempt: a job re-queued meanwhile is not its.
    return (jobs.c.id == job.id, jobs.c.status == "running", jobs.c.attempts == job.attempts)


def _update(engine: Engine, where: tuple, **values: Any) -> bool:
    with engine.begin() as conn:
        return conn.execute(jobs.update().where(*where).values(**values)).rowcount == 1


def finish(engine: Engine, job: Job, result: dict) -> bool:
    """Mark the claimed ``job`` succeeded with ``result``; False if it is no longer ours."""
    text = json.dumps(result, allow_nan=False)
    return _update(
        engine,
        _running(job),
        status="succeeded",
        result=text,
        starts_done=jobs.c.starts_total,
        finished_at=now(),
    )


def conclude(
    engine: Engine,
    job_id: str,
    status: str,
    result: dict | None,
    error: str | None,
    finished_at: str,
) -> bool:
    """Record an outcome kept while the database was away (service/spool.py): ``status``
    (succeeded, failed or timed_out) with its result or reason, unless the job finished
    meanwhile.

    Any run of the same request gives the same outcome, so it also settles a job that was
    re-queued, or claimed again, since. False if the job finished (or is unknown)."""
    values: dict[str, Any] = {
        "status": status,
        "result": None if result is None else json.dumps(result, allow_nan=False),
        "error": error,
        "finished_at": finished_at,
    }
    if status == "succeeded":
        values["starts_done"] = jobs.c.starts_total
    unfinished = (jobs.c.id == job_id, jobs.c.status.in_(("queued", "running")))
    return _update(engine, unfinished, **values)


def finish_cached(engine: Engine, job: Job, source: Job) -> bool:
    """Mark the claimed ``job`` succeeded with a reference to the result of ``source`` (a
    summary of a job of the same request hash)."""
    return _update(
        engine,
        _running(job),
        status="succeeded",
        result_of=source.result_of or source.id,
        cached_from=source.cached_from or source.id,
        starts_done=jobs.c.starts_total,
        finished_at=now(),
    )


def set_progress(engine: Engine, job: Job, starts_done: int, detail: dict | None = None) -> bool:
    """Record how many steps the claimed ``job`` has finished, and what it says of itself."""
    fields: dict = {"starts_done": starts_done, "heartbeat_at": now()}
    if detail is not None:
        fields["progress_detail"] = json.dumps(detail, allow_nan=False)
    return _update(engine, _running(job), **fields)


def heartbeat(engine: Engine, job: Job) -> bool:
    """The worker running ``job`` is alive; False if the job is no longer its own."""
    return _update(engine, _running(job), heartbeat_at=now())


def fail(engine: Engine, job: Job, reason: str, result: dict | None = None) -> bool:
    """Mark the claimed ``job`` failed with ``reason`` (and a result, when there is one)."""
    text = None if result is None else json.dumps(result, allow_nan=False)
    return _update(
        engine, _running(job), status="failed", error=reason, result=text, finished_at=now()
    )


def time_out(engine: Engine, job: Job, reason: str, result: dict | None = None) -> bool:
    """Mark the claimed ``job`` timed_out: past its time limit, with ``reason`` and the
    partial result it returned (None when it was stopped before it could)."""
    text = None if result is None else json.dumps(result, allow_nan=False)
    return _update(
        engine, _running(job), status="timed_out", error=reason, result=text, finished_at=now()
    )


def mark_cancelled(engine: Engine, job: Job) -> bool:
    """Mark the claimed ``job`` cancelled (its run was stopped on request)."""
    return _update(engine, _running(job), status="cancelled", finished_at=now())


def release(engine: Engine, job: Job) -> bool:
    """Give the claimed ``job`` back to the queue (worker shutdown); the attempt is not counted."""
    return _update(
        engine,
        _running(job),
        status="queued",
        attempts=jobs.c.attempts - 1,
        started_at=None,
    )


def cancel_requested(engine: Engine, job_id: str) -> bool:
    with engine.connect() as conn:
        value = conn.execute(
            select(jobs.c.cancel_requested).where(jobs.c.id == job_id)
        ).scalar_one_or_none()
    return bool(value)


def cancel(engine: Engine, job_id: str, owner: str | None = None) -> Job | None:
    """Cancel a job of ``owner`` (None: anyone's): a queued one at once, a running one on
    the worker's next poll.

    Returns the job's summary after the request (None if unknown); a finished job is
    unchanged.
    """
    stamp = now()
    job = _owned(job_id, owner)
    with engine.begin() as conn:
        conn.execute(
            jobs.update()
            .where(*job, jobs.c.status == "queued")
            .values(status="cancelled", cancel_requested=True, finished_at=stamp)
        )
        conn.execute(
            jobs.update().where(*job, jobs.c.status == "running").values(cancel_requested=True)
        )
    return get_summary(engine, job_id, owner)


def requeue_running(engine: Engine, max_attempts: int, silent_for_s: float = 0.0) -> dict[str, int]:
    """Jobs running without a heartbeat for ``silent_for_s`` (their worker died or the
    service stopped) go back to the queue, or fail after ``max_attempts`` runs.

    A running job whose cancellation was requested becomes cancelled. Returns the counts.
    """
    stamp = now()
    silent = or_(jobs.c.heartbeat_at.is_(None), jobs.c.heartbeat_at <= now(-silent_for_s))
    running = (jobs.c.status == "running", silent)
    with engine.begin() as conn:
        cancelled = conn.execute(
            jobs.update()
            .where(*running, jobs.c.cancel_requested.is_(True))
            .values(status="cancelled", finished_at=stamp)
        ).rowcount
        failed = conn.execute(
            jobs.update()
            .where(*running, jobs.c.attempts >= max_attempts)
            .values(
                status="failed",
                finished_at=stamp,
                error=f"interrupted {max_attempts} times (its worker or the service stopped "
                "while it ran); not retried",
            )
        ).rowcount
        requeued = conn.execute(
            jobs.update().where(*running).values(status="queued", started_at=None)
        ).rowcount
    return {"requeued": requeued, "failed": failed, "cancelled": cancelled}


def delete(engine: Engine, job_id: str, owner: str | None = None) -> Job | None:
    """Delete the finished job ``job_id`` of ``owner`` (None: anyone's); its summary, or
    None if there is no such finished job.

    A job whose result others refer to (cached jobs) hands it on first: the oldest of them
    takes the result over and the others refer to that one, so no reference is left
    dangling (their cached_from still names the deleted job)."""
    with engine.begin() as conn:
        where = (*_owned(job_id, owner), jobs.c.status.in_(FINISHED))
        row = conn.execute(select(*SUMMARY).where(*where)).first()
        if row is None:
            return None
        _hand_on_result(conn, job_id)
        conn.execute(jobs.delete().where(*where))
    return _job(row)


def _hand_on_result(conn: Connection, job_id: str) -> None:
    heir = conn.execute(
        select(jobs.c.id).where(jobs.c.result_of == job_id).order_by(jobs.c.seq).limit(1)
    ).scalar_one_or_none()
    if heir is None:
        return
    source = jobs.alias("source")
    result = select(source.c.result).where(source.c.id == job_id).scalar_subquery()
    conn.execute(jobs.update().where(jobs.c.id == heir).values(result=result, result_of=None))
    conn.execute(jobs.update().where(jobs.c.result_of == job_id).values(result_of=heir))


def purge(engine: Engine, jobs_before: str, simulations_before: str, limit: int) -> int:
    """Delete up to ``limit`` finished jobs: optimize and sweep jobs finished before
    ``jobs_before``, simulate jobs before ``simulations_before`` (ISO stamps, see now());
    returns how many. Results referred to are handed on as in delete()."""
    expired = or_(
        (jobs.c.kind != "simulate") & (jobs.c.finished_at < jobs_before),
        (jobs.c.kind == "simulate") & (jobs.c.finished_at < simulations_before),
    )
    with engine.connect() as conn:
        ids = conn.execute(
            select(jobs.c.id)
            .where(jobs.c.status.in_(FINISHED), expired)
            .order_by(jobs.c.seq)
            .limit(limit)
        ).scalars()
        ids = list(ids)
    return sum(delete(engine, job_id) is not None for job_id in ids)


def size_bytes(engine: Engine) -> int | None:
    """The database's size, bytes (SQLite: page_count x page_size, the main file without
    its WAL; PostgreSQL: pg_database_size; None for another database); raises
    SQLAlchemyError when it does not answer."""
    with engine.connect() as conn:
        if engine.dialect.name == "sqlite":
            pages = conn.execute(text("PRAGMA page_count")).scalar_one()
            return pages * conn.execute(text("PRAGMA page_size")).scalar_one()
        if engine.dialect.name == "postgresql":
            return conn.execute(text("SELECT pg_database_size(current_database())")).scalar_one()
        conn.execute(text("SELECT 1"))
        return None
