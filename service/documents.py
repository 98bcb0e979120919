"""Request documents at the edge: the body read under its size limit, decoded, validated.

The case goes through documents.loading (the CLI's own validation and messages); the service
adds its limits on the work of one request (simulated time, modes, tolerances, steps,
points, simulations, IPOPT iterations, wall time), each a 422 naming the field.
"""

from __future__ import annotations

import hashlib
import json
from typing import Any

from fastapi import Request

from documents import loading
from documents.case import Case
from documents.loading import CaseError, parse_case
from documents.requests.optimize import OptimizeRequest
from documents.requests.sweep import SweepRequest
from service.errors import ApiError, Loc
from service.schemas import TubularImport
from service.settings import Settings
from sweeps.points import points


def _too_large(limit: int) -> ApiError:
    return ApiError(
        413,
        ["body"],
        f"request body larger than {limit} bytes (BHA_MAX_BODY_BYTES)",
        "body_too_large",
    )


def _limit_exceeded(loc: Loc, message: str) -> ApiError:
    """A 422 at ``loc``: the request asks more work than this service's limit."""
    return ApiError(422, loc, message, "limit_exceeded")


async def read_body(request: Request) -> bytes:
    """The request body, refused (413) past ``max_body_bytes`` before it is all read."""
    limit = request.app.state.settings.max_body_bytes
    declared = request.headers.get("content-length", "")
    if declared.isdigit() and int(declared) > limit:
        raise _too_large(limit)
    chunks, size = [], 0
    async for chunk in request.stream():
        size += len(chunk)
        if size > limit:
            raise _too_large(limit)
        chunks.append(chunk)
    return b"".join(chunks)


def decode_json(raw: bytes) -> Any:
    """JSON text of the body; a 422 at ['body'] saying where the JSON is broken."""
    try:
        return loading.decode_json(raw)
    except CaseError as exc:
        raise ApiError(422, ["body"], str(exc), "json_invalid") from None


def _json_object(raw: bytes, what: str) -> dict:
    data = decode_json(raw)
    if not isinstance(data, dict):
        raise ApiError(422, ["body"], f"must be a JSON object ({what})", "dict_type")
    return data


def read_case(raw: bytes, settings: Settings) -> Case:
    """The case document of a body, validated (CaseError) and within the service limits."""
    case = parse_case(_json_object(raw, "a case document"))
    check_limits(case, settings, ["body"])
    return case


def read_tubular_import(raw: bytes, content_type: str) -> tuple[bytes, dict]:
    """(tubular XML, well document) of an import body: the XML itself, or JSON
    {tubular, well} (Content-Type application/json)."""
    if content_type.split(";")[0].strip().lower() != "application/json":
        return raw, {}
    body = TubularImport.model_validate(_json_object(raw, "a tubular import"))
    return body.tubular.encode(), body.well


def read_optimize_request(raw: bytes, settings: Settings) -> OptimizeRequest:
    """The optimize request of a body, validated (ValidationError) and within the limits."""
    data = _json_object(raw, "an optimize request document")
    request = OptimizeRequest.model_validate(data)
    check_limits(request.case, settings, ["body", "case"])
    opts = request.options
    per_design = 1 + (request.uncertainty.count if request.uncertainty else 0)
    simulations = opts.max_evaluations * per_design
    if simulations > settings.max_sweep_points:
        raise _limit_exceeded(
            ["body", "options", "max_evaluations"],
            f"up to {simulations} simulations (max_evaluations x (1 + uncertainty.count)); "
            f"at most {settings.max_sweep_points} on this service (BHA_MAX_SWEEP_POINTS)",
        )
    iterations = opts.starts * opts.max_iterations
    if iterations > settings.max_optimizer_iterations:
        raise _limit_exceeded(
            ["body", "options", "max_iterations"],
            f"starts x max_iterations = {opts.starts} x {opts.max_iterations} = {iterations}; "
            f"at most {settings.max_optimizer_iterations} on this service "
            "(BHA_MAX_OPTIMIZER_ITERATIONS)",
        )
    check_time_limit(opts.time_limit_s, settings.optimize_time_limit_s, "OPTIMIZE")
    return request


def read_sweep_request(raw: bytes, settings: Settings) -> SweepRequest:
    """The sweep request of a body, validated and within the limits (points, case)."""
    request = SweepRequest.model_validate(_json_object(raw, "a sweep request document"))
    check_limits(request.case, settings, ["body", "case"])
    count = len(points(request))
    if count > settings.max_sweep_points:
        raise _limit_exceeded(
            ["body", "grid" if request.grid is not None else "samples"],
            f"{count} points; at most {settings.max_sweep_points} on this service "
            "(BHA_MAX_SWEEP_POINTS)",
        )
    check_time_limit(request.options.time_limit_s, settings.sweep_time_limit_s, "SWEEP")
    return request


def check_time_limit(asked_s: float | None, limit_s: float, kind: str) -> None:
    """Refuse (422) a request's options.time_limit_s above the service's limit of its kind."""
    if asked_s is not None and asked_s > limit_s:
        raise _limit_exceeded(
            ["body", "options", "time_limit_s"],
            f"at most {limit_s:g} s on this service (BHA_{kind}_TIME_LIMIT_S); got {asked_s:g} s",
        )


def check_limits(case: Case, settings: Settings, prefix: Loc) -> None:
    """Refuse (422) a case longer, with more modes, tighter tolerances or more steps than
    this service runs."""
    sim = case.simulation
    if sim.duration_s > settings.max_duration_s:
        raise _limit_exceeded(
            [*prefix, "simulation", "duration_s"],
            f"at most {settings.max_duration_s:g} s on this service (BHA_MAX_DURATION_S); "
            f"got {sim.duration_s:g} s",
        )
    modes = sim.axial_modes + sim.lateral_modes
    if modes > settings.max_modes:
        raise _limit_exceeded(
            [*prefix, "simulation", "lateral_modes"],
            f"axial_modes + lateral_modes must be at most {settings.max_modes} on this "
            f"service (BHA_MAX_MODES); got {sim.axial_modes} + {sim.lateral_modes} = {modes}",
        )
    for name in ("absolute_tolerance", "relative_tolerance"):
        if getattr(sim, name) < settings.min_tolerance:
            raise _limit_exceeded(
                [*prefix, "simulation", name],
                f"at least {settings.min_tolerance:g} on this service (BHA_MIN_TOLERANCE); "
                f"got {getattr(sim, name):g}",
            )
    if sim.max_steps_per_sample > settings.max_steps_per_sample:
        raise _limit_exceeded(
            [*prefix, "simulation", "max_steps_per_sample"],
            f"at most {settings.max_steps_per_sample} on this service "
            f"(BHA_MAX_STEPS_PER_SAMPLE); got {sim.max_steps_per_sample}",
        )


def canonical_json(request: OptimizeRequest | SweepRequest) -> dict:
    """The validated request as plain JSON data (defaults filled in)."""
    return request.model_dump(mode="json")


def request_sha256(document: dict) -> str:
    """SHA-256 of the canonical JSON (sorted keys, no spaces) of a request document."""
    text = json.dumps(document, sort_keys=True, separators=(",", ":"), allow_nan=False)
    return hashlib.sha256(text.encode()).hexdigest()
