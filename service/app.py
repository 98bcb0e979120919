"""The HTTP service (FastAPI): simulate and modes at once, optimizations as queued jobs.

`uvicorn service.app:app` or `bha serve`. This module wires the app: its routes
(service/routes/, with service/deps.py and service/responses.py), error bodies
(service/errors.py), middleware, the lifespan that starts the pools, and the OpenAPI
document. Settings come from `BHA_*` variables (service/settings.py); simulate and modes
run in analysis processes under a time limit (service/analysis.py); jobs live in the
database and run in worker processes (service/worker.py), started and stopped with the
app. Who may call, and whose jobs it sees: service/auth.py.
"""

from __future__ import annotations

import asyncio
import sys
from collections.abc import AsyncIterator
from contextlib import asynccontextmanager
from typing import Any

from fastapi import Depends, FastAPI
from fastapi.middleware.cors import CORSMiddleware
from fastapi.openapi.utils import get_openapi
from pydantic.json_schema import models_json_schema

from documents.case import Case
from documents.requests.optimize import OptimizeRequest
from documents.requests.sweep import SweepRequest
from service import auth, errors, store
from service.analysis import AnalysisPool
from service.reports import ReportPool
from service.routes import analysis, health, jobs
from service.schemas import TubularImport
from service.settings import Settings, SettingsError, get_settings
from service.worker import WorkerPool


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
    app.include_router(health.router)
    for routes in (analysis, jobs):
        app.include_router(routes.router, prefix="/v1", dependencies=[Depends(auth.authenticate)])
    app.openapi = lambda: _openapi(app)  # type: ignore[method-assign]
    return app


def __getattr__(name: str) -> FastAPI:
    """``app``, built from the environment when first asked for (`uvicorn service.app:app`):
    importing this module builds nothing, and a bad `BHA_*` variable stops the process
    with one line naming it (exit 2), as `bha serve` does."""
    if name != "app":
        raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
    try:
        return create_app()
    except SettingsError as exc:
        sys.stderr.write(f"bha: {exc}\n")
        raise SystemExit(2) from None
