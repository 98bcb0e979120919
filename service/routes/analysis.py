"""The analyses answered at once: simulate and modes (in the analysis processes), and a
case imported from WITSML."""

from __future__ import annotations

import asyncio
from collections.abc import Callable
from typing import Any

from fastapi import APIRouter, Depends, Request, Response

from documents.case import Case
from documents.results.simulation import ModesResult, SimulationResult
from documents.results.units import FieldUnitsResult, in_units
from service import auth, documents, errors, store
from service.analysis import AnalysisFailed, AnalysisPool, PoolBusy, TimeLimitExceeded
from service.deps import (
    AnalysisDep,
    BodyDep,
    ClientDep,
    EngineDep,
    SettingsDep,
    UnitsQuery,
    json_post,
)
from service.responses import ANALYSIS_ERRORS, BODY_ERRORS
from service.schemas import (
    ImportedCase,
)
from service.settings import Settings
from service.version import result_version

router = APIRouter()


async def analyse(pool: AnalysisPool, kind: str, case: Case, settings: Settings) -> dict:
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


def _analysis_route(name: str, result: type) -> Callable:
    """POST /``name``: a case document in, ``result`` (or its field-units form) out."""
    return json_post(
        router,
        f"/{name}",
        "Case",
        operation_id=name,
        response_model=result | FieldUnitsResult,
        responses=ANALYSIS_ERRORS,
        tags=["analysis"],
    )


@_analysis_route("simulate", SimulationResult)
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
    result = await analyse(pool, "simulate", case, settings)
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


@_analysis_route("modes", ModesResult)
async def modes(
    raw: BodyDep, settings: SettingsDep, pool: AnalysisDep, units: UnitsQuery = "si"
) -> dict[str, Any]:
    """Natural frequencies (Hz), critical WOB (N), resonance margins and mode shapes."""
    case = documents.read_case(raw, settings)
    return in_units(await analyse(pool, "modes", case, settings), units)


_IMPORT_BODY = {
    "requestBody": {
        "required": True,
        "content": {
            "application/xml": {"schema": {"type": "string", "format": "binary"}},
            "application/json": {"schema": {"$ref": "#/components/schemas/TubularImport"}},
        },
    }
}


@router.post(
    "/cases/import",
    operation_id="import_case",
    response_model=ImportedCase,
    responses={
        **BODY_ERRORS,
        415: {"model": errors.ErrorBody, "description": "Not XML or JSON (its Content-Type)."},
    },
    openapi_extra=_IMPORT_BODY,
    dependencies=[Depends(auth.media_types("application/xml", "text/xml", "application/json"))],
    tags=["analysis"],
)
async def import_case(raw: BodyDep, request: Request) -> ImportedCase:
    """A case from a WITSML Tubular (2.0 or 1.4.1.1): the XML itself, which must then carry
    the wellbore and operation (as this service's export does), or JSON {tubular, well}
    with the well data a planning system's tubular lacks. DTDs and entities are refused."""
    from service.witsml import WitsmlError, import_tubular  # energyml: 2 s, for this route

    xml, well = documents.read_tubular_import(raw, request.headers.get("content-type", ""))
    try:
        case, notes = await asyncio.to_thread(import_tubular, xml, well)
    except WitsmlError as exc:
        raise errors.ApiError(422, ["body"], str(exc), "bad_tubular") from None
    return ImportedCase(case=case, import_notes=notes)
