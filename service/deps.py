"""What the routes take from the app and the request (FastAPI dependencies): settings,
the job store's engine, the analysis and report pools, the client, the body, and the
parameters several routes share."""

from __future__ import annotations

from collections.abc import Callable
from typing import Annotated, Any

from fastapi import APIRouter, Depends, Path, Query, Request
from sqlalchemy import Engine

from documents.results.units import UNITS_DESCRIPTION, Units
from service import auth, documents
from service.analysis import AnalysisPool
from service.reports import ReportPool
from service.responses import body_schema
from service.settings import Settings

CacheQuery = Annotated[
    bool,
    Query(
        description="false: run the request afresh, not answered from an identical "
        "succeeded one (the cache), by this service or its workers."
    ),
]
UnitsQuery = Annotated[Units, Query(description="The result's units: " + UNITS_DESCRIPTION)]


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


JSON_BODY = [Depends(auth.media_types("application/json"))]


def json_post(router: APIRouter, path: str, body: str, **route: Any) -> Callable:
    """The decorator of a POST ``path`` that reads its JSON body itself (BodyDep): the body
    must come as application/json, and the OpenAPI document gives it schema ``body``."""
    return router.post(path, openapi_extra=body_schema(body), dependencies=JSON_BODY, **route)
