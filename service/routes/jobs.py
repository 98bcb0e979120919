"""The jobs: optimizations and sweeps queued for the workers, listed, read, reported and
cancelled or deleted, each client seeing its own (an admin everyone's)."""

from __future__ import annotations

import asyncio
from collections.abc import Callable
from typing import Annotated, Any, Literal

from fastapi import APIRouter, Query, Request, Response
from sqlalchemy import Engine

from documents.loading import CaseError
from documents.results.units import UNITS_DESCRIPTION, Units
from reports import ReportError
from service import auth, documents, errors, store
from service.deps import (
    AnalysisDep,
    BodyDep,
    CacheQuery,
    ClientDep,
    EngineDep,
    JobId,
    ReportsDep,
    SettingsDep,
    json_post,
)
from service.reports import ReportFailed, ReportTimeLimit
from service.responses import (
    ANALYSIS_ERRORS,
    BODY_ERRORS,
    JOB_ERRORS,
    LIST_ERRORS,
    QUEUE_ERRORS,
)
from service.routes.analysis import analyse
from service.schemas import (
    JobDetail,
    JobKind,
    JobPage,
    JobStatus,
    JobSummary,
    detail,
    summary,
)
from service.settings import Settings
from service.version import result_version
from sweeps.points import points

router = APIRouter()


def _job_route(path: str, operation_id: str, body: str, responses: dict) -> Callable:
    """POST ``path``: a request document (schema ``body``) queued as a job, answered 202
    with the job's summary."""
    return json_post(
        router,
        path,
        body,
        operation_id=operation_id,
        status_code=202,
        response_model=JobSummary,
        responses=responses,
        tags=["jobs"],
    )


@_job_route("/optimize", "optimize", "OptimizeRequest", {**ANALYSIS_ERRORS, **QUEUE_ERRORS})
async def submit_optimize(
    raw: BodyDep,
    settings: SettingsDep,
    engine: EngineDep,
    pool: AnalysisDep,
    client: ClientDep,
    response: Response,
    cache: CacheQuery = True,
) -> JobSummary:
    """Queue an optimization; 202 with the job's summary and its Location (/v1/jobs/{id}),
    where its result is read once it has one.

    Unless ``cache=false``, a request identical to one of this client's already succeeded
    under the same result version is answered from it at once: a job born succeeded,
    ``cached_from`` naming that job, whose Location serves its result (the same, not a
    copy).
    """
    optimize_request = documents.read_optimize_request(raw, settings)
    try:  # refused here, not as a failed job: the baseline must be simulable
        await analyse(pool, "buckling", optimize_request.case, settings)
    except CaseError as exc:
        raise errors.ErrorResponse(422, errors.case_error_items(exc, ["body", "case"])) from None
    return await asyncio.to_thread(
        _queue,
        engine,
        settings,
        response,
        client,
        "optimize",
        optimize_request,
        optimize_request.options.max_evaluations,
        cache,
    )


def _queue(
    engine: Engine,
    settings: Settings,
    response: Response,
    client: auth.Client,
    kind: str,
    request,
    steps: int,
    use_cache: bool = True,
) -> JobSummary:
    """The summary of a queued job of ``kind`` and ``client`` (or of one answered from an
    identical succeeded request of the same client, or any client's with BHA_SHARE_CACHE,
    and result version: a reference to its result, not the result)."""
    document = documents.canonical_json(request)
    digest = documents.request_sha256(document)
    version = result_version(settings)
    cached = None
    if use_cache:
        owner = settings.cache_owner(client.name)
        cached = store.find_succeeded(engine, digest, kind, owner, version)
    try:
        job = store.create(
            engine,
            document,
            digest,
            kind=kind,
            starts_total=steps,
            max_queued=settings.max_queued_jobs,
            max_queued_per_owner=settings.max_queued_jobs_per_owner,
            cached=cached,
            owner=client.name,
            version=version,
            fresh=not use_cache,
        )
    except store.QueueFull as exc:
        raise _queue_full(exc, settings) from None
    response.headers["Location"] = f"/v1/jobs/{job.id}"
    return JobSummary(**summary(job))


def _queue_full(exc: store.QueueFull, settings: Settings) -> errors.ApiError:
    """The error of a full queue: 429 with Retry-After for the client's own, 422 for all."""
    if exc.per_owner:
        return errors.ApiError(
            429,
            ["queue"],
            f"this client has {exc.queued} jobs queued (BHA_MAX_QUEUED_JOBS_PER_OWNER = "
            f"{exc.limit}); try again in {settings.queue_retry_after_s} s, when some have run",
            "owner_queue_full",
            {"Retry-After": str(settings.queue_retry_after_s)},
        )
    return errors.ApiError(
        422,
        ["queue"],
        f"the job queue is full ({exc.queued} jobs queued, BHA_MAX_QUEUED_JOBS = "
        f"{exc.limit}); try again when some have run",
        "queue_full",
    )


@_job_route("/sweeps", "sweep", "SweepRequest", {**BODY_ERRORS, **QUEUE_ERRORS})
def submit_sweep(
    raw: BodyDep,
    settings: SettingsDep,
    engine: EngineDep,
    client: ClientDep,
    response: Response,
    cache: CacheQuery = True,
) -> JobSummary:
    """Queue a sweep (a vibration map over a grid and/or a Monte Carlo sample); 202 with
    the job's summary and its Location, where its result is read. Progress counts points;
    an identical sweep of the same client is answered from its result, as for /optimize."""
    sweep_request = documents.read_sweep_request(raw, settings)
    steps = len(points(sweep_request))
    return _queue(engine, settings, response, client, "sweep", sweep_request, steps, cache)


@router.get(
    "/jobs", operation_id="list_jobs", response_model=JobPage, responses=LIST_ERRORS, tags=["jobs"]
)
def list_jobs(
    engine: EngineDep,
    client: ClientDep,
    limit: Annotated[int, Query(ge=1, le=500, description="Page size (count).")] = 50,
    offset: Annotated[int, Query(ge=0, le=2**63 - 1, description="Jobs to skip (count).")] = 0,
    status: Annotated[JobStatus | None, Query(description="Only jobs of this status.")] = None,
    kind: Annotated[JobKind | None, Query(description="Only jobs of this kind.")] = None,
    owner: Annotated[
        str | None,
        Query(
            max_length=64,
            description="Only jobs of this client (text): an admin's filter; a client may "
            "name only itself (403 otherwise).",
        ),
    ] = None,
) -> JobPage:
    """The client's jobs (an admin's: everyone's, or ``owner``'s) newest first, one page at
    a time, with the total count."""
    if owner is not None and not client.admin and owner != client.name:
        raise errors.ApiError(
            403, ["query", "owner"], "only an admin lists another client's jobs", "forbidden"
        )
    items, total = store.list_jobs(engine, limit, offset, status, kind, owner or client.sees)
    return JobPage(items=[summary(j) for j in items], total=total, limit=limit, offset=offset)


def _found(job: store.Job | None, job_id: str) -> store.Job:
    if job is None:
        raise errors.ApiError(404, ["path", "job_id"], f"no job {job_id!r}", "not_found")
    return job


@router.get(
    "/jobs/{job_id}",
    operation_id="get_job",
    response_model=JobDetail,
    responses=JOB_ERRORS,
    tags=["jobs"],
)
def get_job(
    job_id: JobId,
    engine: EngineDep,
    client: ClientDep,
    units: Annotated[
        Units | None,
        Query(
            description="The result's units; default: the request's (si for a simulate). "
            + UNITS_DESCRIPTION
        ),
    ] = None,
) -> JobDetail:
    """Status, progress, timestamps and, once finished, the result of a job of the client."""
    job = _found(store.get(engine, job_id, client.sees), job_id)
    return detail(job, units or job.request.get("units") or "si")


_REPORT_TYPES = {"html": "text/html; charset=utf-8", "pdf": "application/pdf"}


@router.get(
    "/jobs/{job_id}/report",
    operation_id="get_job_report",
    response_class=Response,
    responses={
        200: {
            "description": "The design report: one self-contained HTML file or its PDF.",
            "content": {
                "text/html": {"schema": {"type": "string"}},
                "application/pdf": {"schema": {"type": "string", "format": "binary"}},
            },
        },
        **JOB_ERRORS,
        409: {
            "model": errors.ErrorBody,
            "description": "The job has no result (yet), or none a report can draw.",
        },
        500: {"model": errors.ErrorBody, "description": "The report process failed (a bug)."},
        504: {
            "model": errors.ErrorBody,
            "description": "The render ran longer than BHA_REPORT_TIME_LIMIT_S and was stopped.",
        },
    },
    tags=["jobs"],
)
async def get_job_report(
    job_id: JobId,
    engine: EngineDep,
    client: ClientDep,
    reports: ReportsDep,
    request: Request,
    format: Annotated[
        Literal["html", "pdf"] | None,
        Query(description="html or pdf; without it, the Accept header decides (html default)."),
    ] = None,
    units: Annotated[
        Units | None,
        Query(
            description="The tables' units: si, or field (the field unit first, SI after "
            "it: '8.000 in (203.2 mm)'); default: the request's (si for a simulate)."
        ),
    ] = None,
) -> Response:
    """The design report of a finished simulation, optimization or sweep (figures and
    tables), rendered in a report process (BHA_REPORT_PROCESSES) within
    BHA_REPORT_TIME_LIMIT_S, once per job, format and units (then from a cache)."""
    job = _found(await asyncio.to_thread(store.get, engine, job_id, client.sees), job_id)
    if job.result is None:
        raise errors.ApiError(
            409,
            ["path", "job_id"],
            f"job {job_id} is {job.status} and has no result to report",
            "no_result",
        )
    if format is None:
        format = "pdf" if "application/pdf" in request.headers.get("accept", "") else "html"
    units = units or job.request.get("units") or "si"
    try:
        content = await reports.report(job, format, units)
    except ReportError as exc:  # e.g. an optimization that simulated no design
        raise errors.ApiError(409, ["path", "job_id"], str(exc), "no_report") from None
    except ReportFailed as exc:
        raise errors.ApiError(500, ["server"], str(exc), "report_failed") from None
    except ReportTimeLimit as exc:
        raise errors.ApiError(504, ["server"], str(exc), "report_time_limit") from None
    return Response(content, media_type=_REPORT_TYPES[format])


@router.delete(
    "/jobs/{job_id}",
    operation_id="cancel_job",
    response_model=JobSummary,
    responses={
        200: {
            "model": JobSummary,
            "description": "Queued: cancelled. Finished: deleted (its summary as it was).",
        },
        202: {"model": JobSummary, "description": "Running: it stops within a poll."},
        **JOB_ERRORS,
        409: {
            "model": errors.ErrorBody,
            "description": "The job finished while it was being cancelled; DELETE again "
            "deletes it.",
        },
    },
    tags=["jobs"],
)
def cancel_job(
    job_id: JobId, engine: EngineDep, client: ClientDep, response: Response
) -> dict[str, Any]:
    """Cancel a queued job of the client at once (200) or a running one within a poll
    (202); delete a finished one (200, with its summary). A deleted job's result stays
    with the jobs answered from it (cached_from)."""
    before = _found(store.get_summary(engine, job_id, client.sees), job_id)
    if before.status in store.FINISHED:
        return summary(_found(store.delete(engine, job_id, client.sees), job_id))
    job = _found(store.cancel(engine, job_id, client.sees), job_id)
    if job.status == "running":
        response.status_code = 202
    elif job.status != "cancelled":  # it finished between the two reads
        raise errors.ApiError(
            409,
            ["path", "job_id"],
            f"job {job_id} {job.status} while it was being cancelled; DELETE again deletes it",
            "job_finished",
        )
    return summary(job)
