"""The HTTP service (FastAPI): simulate and modes at once, optimizations as queued jobs.

`uvicorn service.app:app` or `bha serve`. Settings come from `BHA_*` variables
(service/settings.py); simulate and modes run in analysis processes under a time limit
(service/analysis.py); jobs live in the database and run in worker processes
(service/worker.py), started and stopped with the app. Who may call, and whose jobs it
sees: service/auth.py.
"""

from __future__ import annotations

import asyncio
from collections.abc import AsyncIterator
from contextlib import asynccontextmanager
from typing import Annotated, Any, Literal

from fastapi import APIRouter, Depends, FastAPI, Path, Query, Request, Response
from fastapi.middleware.cors import CORSMiddleware
from fastapi.openapi.utils import get_openapi
from pydantic.json_schema import models_json_schema
from sqlalchemy import Engine
from sqlalchemy.exc import SQLAlchemyError

from model.schema import Case, CaseError
from optimizer.request import OptimizeRequest
from reports import ReportError
from results.simulation import ModesResult, SimulationResult
from results.units import UNITS_DESCRIPTION, FieldUnitsResult, Units, in_units
from service import auth, documents, errors, store
from service.analysis import AnalysisFailed, AnalysisPool, PoolBusy, TimeLimitExceeded
from service.reports import ReportFailed, ReportPool, ReportTimeLimit
from service.schemas import (
    Health,
    ImportedCase,
    JobDetail,
    JobKind,
    JobPage,
    JobStatus,
    JobSummary,
    TubularImport,
    detail,
    summary,
)
from service.settings import Settings, get_settings
from service.version import result_version
from service.witsml import WitsmlError, import_tubular
from service.worker import WorkerPool
from sweeps.points import points
from sweeps.request import SweepRequest

CacheQuery = Annotated[
    bool,
    Query(
        description="false: run the request afresh, not answered from an identical "
        "succeeded one (the cache), by this service or its workers."
    ),
]
UnitsQuery = Annotated[Units, Query(description="The result's units: " + UNITS_DESCRIPTION)]
_ERRORS: dict[int | str, dict[str, Any]] = {
    code: {"model": errors.ErrorBody, "description": text}
    for code, text in (
        (401, "Missing or wrong bearer token (only when tokens are set)."),
        (403, "Without tokens: a peer beyond loopback (unless BHA_ALLOW_ANONYMOUS)."),
        (421, "Without tokens: a Host not naming loopback (127.0.0.1, localhost, [::1])."),
        (422, "Invalid input, or a limit of the service exceeded; loc names the field."),
    )
}
_RETRY_AFTER = {
    "Retry-After": {
        "description": "Seconds to wait before trying again (BHA_BUSY_RETRY_AFTER_S).",
        "schema": {"type": "integer"},
    }
}
_ERRORS[503] = {
    "model": errors.ErrorBody,
    "description": "The job database does not answer (database_unavailable); try again "
    "after Retry-After.",
    "headers": _RETRY_AFTER,
}
_JOB_ERRORS = {
    **_ERRORS,
    404: {"model": errors.ErrorBody, "description": "No such job of this client."},
}
_BODY_ERRORS = {
    **_ERRORS,
    413: {"model": errors.ErrorBody, "description": "Body over BHA_MAX_BODY_BYTES."},
    415: {"model": errors.ErrorBody, "description": "Without tokens: not a JSON body."},
}
_JSON_BODY = [Depends(auth.media_types("application/json"))]
_ANALYSIS_ERRORS = {
    **_BODY_ERRORS,
    500: {"model": errors.ErrorBody, "description": "The model failed on this case (a bug)."},
    503: {
        "model": errors.ErrorBody,
        "description": "Every analysis process is busy and BHA_MAX_WAITING_ANALYSES "
        "requests wait already (busy), or the job database does not answer "
        "(database_unavailable); try again after Retry-After.",
        "headers": _RETRY_AFTER,
    },
}
_QUEUE_ERRORS = {
    429: {
        "model": errors.ErrorBody,
        "description": "This client has BHA_MAX_QUEUED_JOBS_PER_OWNER jobs queued already "
        "(a cached request too); try again after Retry-After.",
        "headers": {
            "Retry-After": {
                "description": "Seconds to wait before trying again (BHA_QUEUE_RETRY_AFTER_S).",
                "schema": {"type": "integer"},
            }
        },
    }
}


def _settings(request: Request) -> Settings:
    return request.app.state.settings


def _engine(request: Request) -> Engine:
    return request.app.state.engine


def _analysis(request: Request) -> AnalysisPool:
    return request.app.state.analysis


def _reports(request: Request) -> ReportPool:
    return request.app.state.reports


SettingsDep = Annotated[Settings, Depends(_settings)]
EngineDep = Annotated[Engine, Depends(_engine)]
AnalysisDep = Annotated[AnalysisPool, Depends(_analysis)]
ClientDep = Annotated[auth.Client, Depends(auth.authenticate)]
ReportsDep = Annotated[ReportPool, Depends(_reports)]
BodyDep = Annotated[bytes, Depends(documents.read_body)]
JobId = Annotated[str, Path(pattern="^[0-9a-f]{32}$", description="Job id (32 hex digits).")]


def _body_schema(name: str) -> dict[str, Any]:
    schema = {"$ref": f"#/components/schemas/{name}"}
    return {"requestBody": {"required": True, "content": {"application/json": {"schema": schema}}}}


health = APIRouter()
v1 = APIRouter(prefix="/v1", dependencies=[Depends(auth.authenticate)])


@health.get(
    "/healthz",
    operation_id="healthz",
    response_model=Health,
    responses={
        503: {"model": errors.ErrorBody, "description": "The job database does not answer."}
    },
    tags=["service"],
)
def healthz(engine: EngineDep) -> Health:
    """The service and its job database answer, and the database's size (no
    authentication)."""
    try:
        size = store.size_bytes(engine)
    except SQLAlchemyError as exc:
        msg = f"the job database does not answer: {type(exc).__name__}"
        raise errors.ApiError(503, ["database"], msg, "database_unavailable") from None
    return Health(status="ok", database_bytes=size)


async def _analyse(pool: AnalysisPool, kind: str, case: Case, settings: Settings) -> dict:
    """Run ``kind`` in the analysis pool; the time limit, a full queue and model failures
    as API errors."""
    try:
        return await pool.run(kind, case)
    except PoolBusy as exc:
        raise errors.ApiError(
            503,
            ["queue"],
            f"every analysis process is busy and {exc.args[0]} requests wait already "
            f"(BHA_MAX_WAITING_ANALYSES = {settings.max_waiting_analyses}); try again in "
            f"{settings.busy_retry_after_s} s",
            "busy",
            {"Retry-After": str(settings.busy_retry_after_s)},
        ) from None
    except TimeLimitExceeded:
        raise errors.ApiError(
            422,
            ["body", "simulation", "duration_s"],
            f"the {kind} request ran longer than {settings.simulate_time_limit_s:g} s "
            "(BHA_SIMULATE_TIME_LIMIT_S) and was stopped; shorten duration_s, use fewer modes "
            "or looser tolerances",
            "time_limit_exceeded",
        ) from None
    except AnalysisFailed as exc:
        raise errors.ApiError(500, ["server"], str(exc), "analysis_failed") from None


@v1.post(
    "/simulate",
    operation_id="simulate",
    response_model=SimulationResult | FieldUnitsResult,
    responses=_ANALYSIS_ERRORS,
    openapi_extra=_body_schema("Case"),
    dependencies=_JSON_BODY,
    tags=["analysis"],
)
async def simulate(
    raw: BodyDep,
    settings: SettingsDep,
    pool: AnalysisDep,
    engine: EngineDep,
    client: ClientDep,
    response: Response,
    units: UnitsQuery = "si",
) -> dict[str, Any]:
    """Simulate a case document: the result document of MODEL.md (contact, bit force, ...).

    The result is kept as a job of kind simulate: its id is in Content-Location
    (/v1/jobs/{id}) and its report's address in Link (rel="report").
    """
    case = documents.read_case(raw, settings)
    result = await _analyse(pool, "simulate", case, settings)
    document = case.model_dump(mode="json")
    digest = documents.request_sha256(document)
    job_id = await asyncio.to_thread(
        store.record,
        engine,
        "simulate",
        document,
        digest,
        result,
        client.name,
        result_version(settings),
    )
    response.headers["Content-Location"] = f"/v1/jobs/{job_id}"
    response.headers["Link"] = f'</v1/jobs/{job_id}/report>; rel="report"'
    return in_units(result, units)


@v1.post(
    "/modes",
    operation_id="modes",
    response_model=ModesResult | FieldUnitsResult,
    responses=_ANALYSIS_ERRORS,
    openapi_extra=_body_schema("Case"),
    dependencies=_JSON_BODY,
    tags=["analysis"],
)
async def modes(
    raw: BodyDep, settings: SettingsDep, pool: AnalysisDep, units: UnitsQuery = "si"
) -> dict[str, Any]:
    """Natural frequencies (Hz), critical WOB (N), resonance margins and mode shapes."""
    case = documents.read_case(raw, settings)
    return in_units(await _analyse(pool, "modes", case, settings), units)


_IMPORT_BODY = {
    "requestBody": {
        "required": True,
        "content": {
            "application/xml": {"schema": {"type": "string", "format": "binary"}},
            "application/json": {"schema": {"$ref": "#/components/schemas/TubularImport"}},
        },
    }
}


@v1.post(
    "/cases/import",
    operation_id="import_case",
    response_model=ImportedCase,
    responses={
        **_BODY_ERRORS,
        415: {"model": errors.ErrorBody, "description": "Without tokens: not XML or JSON."},
    },
    openapi_extra=_IMPORT_BODY,
    dependencies=[Depends(auth.media_types("application/xml", "text/xml", "application/json"))],
    tags=["analysis"],
)
async def import_case(raw: BodyDep, request: Request) -> ImportedCase:
    """A case from a WITSML Tubular (2.0 or 1.4.1.1): the XML itself, which must then carry
    the wellbore and operation (as this service's export does), or JSON {tubular, well}
    with the well data a planning system's tubular lacks. DTDs and entities are refused."""
    xml, well = documents.read_tubular_import(raw, request.headers.get("content-type", ""))
    try:
        case, notes = await asyncio.to_thread(import_tubular, xml, well)
    except WitsmlError as exc:
        raise errors.ApiError(422, ["body"], str(exc), "bad_tubular") from None
    return ImportedCase(case=case, import_notes=notes)


@v1.post(
    "/optimize",
    operation_id="optimize",
    status_code=202,
    response_model=JobDetail,
    responses={**_ANALYSIS_ERRORS, **_QUEUE_ERRORS},
    openapi_extra=_body_schema("OptimizeRequest"),
    dependencies=_JSON_BODY,
    tags=["jobs"],
)
async def submit_optimize(
    raw: BodyDep,
    settings: SettingsDep,
    engine: EngineDep,
    pool: AnalysisDep,
    client: ClientDep,
    response: Response,
    cache: CacheQuery = True,
) -> JobDetail:
    """Queue an optimization; 202 with the job and its Location (/v1/jobs/{id}).

    A request identical to one of this client's already succeeded under the same code
    version is answered from it at once (status succeeded, ``cached_from`` its job id),
    unless ``cache=false``.
    """
    optimize_request = documents.read_optimize_request(raw, settings)
    try:  # refused here, not as a failed job: the baseline must be simulable
        await _analyse(pool, "buckling", optimize_request.case, settings)
    except CaseError as exc:
        field, reason = str(exc).split(": ", 1)
        loc = ["body", "case", *field.split(".")]
        raise errors.ApiError(422, loc, reason, "buckling") from None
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
) -> JobDetail:
    """A queued job of ``kind`` and ``client`` (or one answered from an identical
    succeeded request of the same client, or any client's with BHA_SHARE_CACHE, and code
    version)."""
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
    return detail(job)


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


@v1.post(
    "/sweeps",
    operation_id="sweep",
    status_code=202,
    response_model=JobDetail,
    responses={**_BODY_ERRORS, **_QUEUE_ERRORS},
    openapi_extra=_body_schema("SweepRequest"),
    dependencies=_JSON_BODY,
    tags=["jobs"],
)
def submit_sweep(
    raw: BodyDep,
    settings: SettingsDep,
    engine: EngineDep,
    client: ClientDep,
    response: Response,
    cache: CacheQuery = True,
) -> JobDetail:
    """Queue a sweep (a vibration map over a grid and/or a Monte Carlo sample); 202 with
    the job and its Location. Progress counts points; an identical sweep of the same client
    shares a result."""
    sweep_request = documents.read_sweep_request(raw, settings)
    steps = len(points(sweep_request))
    return _queue(engine, settings, response, client, "sweep", sweep_request, steps, cache)


_LIST_ERRORS = {
    **_ERRORS,
    403: {
        "model": errors.ErrorBody,
        "description": "Without tokens: a peer beyond loopback; with them: a client that is "
        "not an admin naming another client's jobs (owner).",
    },
}


@v1.get(
    "/jobs", operation_id="list_jobs", response_model=JobPage, responses=_LIST_ERRORS, tags=["jobs"]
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


@v1.get(
    "/jobs/{job_id}",
    operation_id="get_job",
    response_model=JobDetail,
    responses=_JOB_ERRORS,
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


@v1.get(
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
        **_JOB_ERRORS,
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


@v1.delete(
    "/jobs/{job_id}",
    operation_id="cancel_job",
    response_model=JobSummary,
    responses={
        200: {
            "model": JobSummary,
            "description": "Queued: cancelled. Finished: deleted (its summary as it was).",
        },
        202: {"model": JobSummary, "description": "Running: it stops within a poll."},
        **_JOB_ERRORS,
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


@asynccontextmanager
async def _lifespan(app: FastAPI) -> AsyncIterator[None]:
    settings: Settings = app.state.settings
    engine = store.connect(settings.database_url)  # jobs left running: the workers recover them
    pool = WorkerPool(settings)
    pool.start()
    app.state.engine = engine
    app.state.analysis = AnalysisPool(
        settings.analysis_processes,
        settings.simulate_time_limit_s,
        settings.cache_limits(),
        settings.max_waiting_analyses,
        settings.compile_options(),
    )
    app.state.reports = ReportPool(
        settings.report_processes,
        settings.report_time_limit_s,
        settings.max_cached_reports,
        settings.max_cached_report_bytes,
    )
    try:
        yield
    finally:
        await asyncio.to_thread(app.state.analysis.stop)
        await asyncio.to_thread(app.state.reports.stop)
        await asyncio.to_thread(pool.stop)
        engine.dispose()


def _without_defaults(schema: Any) -> Any:
    """A JSON schema less its `default`s: FastAPI leaves a null default out of a response
    model's schema (Case in ImportedCase), which is no other model of the same name."""
    if isinstance(schema, dict):
        return {k: _without_defaults(v) for k, v in schema.items() if k != "default"}
    if isinstance(schema, list):
        return [_without_defaults(v) for v in schema]
    return schema


def _openapi(app: FastAPI) -> dict[str, Any]:
    """The generated document, with the Case, OptimizeRequest, SweepRequest and TubularImport
    body schemas; the bearer token is optional in it when this service runs without
    tokens."""
    if app.openapi_schema is None:
        schema = get_openapi(
            title=app.title, version=app.version, description=app.description, routes=app.routes
        )
        _, defs = models_json_schema(
            [
                (model, "validation")
                for model in (Case, OptimizeRequest, SweepRequest, TubularImport)
            ],
            ref_template="#/components/schemas/{model}",
        )
        schemas = schema.setdefault("components", {}).setdefault("schemas", {})
        clash = sorted(
            n
            for n, d in defs["$defs"].items()
            if _without_defaults(schemas.get(n, d)) != _without_defaults(d)
        )
        if clash:  # one name for two models would describe one of them wrongly
            raise RuntimeError(f"two models share the schema names {clash}")
        schemas.update(defs["$defs"])
        if not app.state.settings.tokens():
            for operations in schema["paths"].values():
                for operation in operations.values():
                    if "security" in operation:
                        operation["security"].append({})
        app.openapi_schema = schema
    return app.openapi_schema


def create_app(settings: Settings | None = None) -> FastAPI:
    """The service app; ``settings`` default to the `BHA_*` environment (get_settings)."""
    settings = get_settings() if settings is None else settings
    app = FastAPI(
        title="BHA vibration service",
        version="1",
        description="Drillstring BHA vibration model and design optimizer (SI units).",
        lifespan=_lifespan,
    )
    app.state.settings = settings
    errors.install(app)
    if settings.cors_origins:
        app.add_middleware(
            CORSMiddleware,
            allow_origins=list(settings.cors_origins),
            allow_methods=["GET", "POST", "DELETE"],
            allow_headers=["Authorization", "Content-Type"],
            expose_headers=["Location"],
        )
    if settings.allowed_hosts:
        app.add_middleware(auth.AllowedHosts, hosts=settings.allowed_hosts)
    if not (settings.tokens() or settings.allow_anonymous):  # outermost: before CORS too
        app.add_middleware(auth.LoopbackOnly, hosts=settings.allowed_hosts)
    app.include_router(health)
    app.include_router(v1)
    app.openapi = lambda: _openapi(app)  # type: ignore[method-assign]
    return app


app = create_app()
