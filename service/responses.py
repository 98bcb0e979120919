"""The error responses the routes publish in the OpenAPI document (status: model and
description), shared by the routes of service/routes/."""

from __future__ import annotations

from typing import Any

from service import errors

ERRORS: dict[int | str, dict[str, Any]] = {
    code: {"model": errors.ErrorBody, "description": text}
    for code, text in (
        (401, "Missing or wrong bearer token (only when tokens are set)."),
        (403, "Without tokens: a peer beyond loopback (unless BHA_ALLOW_ANONYMOUS)."),
        (421, "Without tokens: a Host not naming loopback (127.0.0.1, localhost, [::1])."),
        (422, "Invalid input, or a limit of the service exceeded; loc names the field."),
    )
}
RETRY_AFTER = {
    "Retry-After": {
        "description": "Seconds to wait before trying again (BHA_BUSY_RETRY_AFTER_S).",
        "schema": {"type": "integer"},
    }
}
ERRORS[503] = {
    "model": errors.ErrorBody,
    "description": "The job database does not answer (database_unavailable); try again "
    "after Retry-After.",
    "headers": RETRY_AFTER,
}
JOB_ERRORS = {
    **ERRORS,
    404: {"model": errors.ErrorBody, "description": "No such job of this client."},
}
BODY_ERRORS = {
    **ERRORS,
    413: {"model": errors.ErrorBody, "description": "Body over BHA_MAX_BODY_BYTES."},
    415: {"model": errors.ErrorBody, "description": "Not a JSON body (its Content-Type)."},
}
ANALYSIS_ERRORS = {
    **BODY_ERRORS,
    500: {"model": errors.ErrorBody, "description": "The model failed on this case (a bug)."},
    503: {
        "model": errors.ErrorBody,
        "description": "Every analysis process is busy and BHA_MAX_WAITING_ANALYSES "
        "requests wait already (busy), or the job database does not answer "
        "(database_unavailable); try again after Retry-After.",
        "headers": RETRY_AFTER,
    },
}
QUEUE_ERRORS = {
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

LIST_ERRORS = {
    **ERRORS,
    403: {
        "model": errors.ErrorBody,
        "description": "Without tokens: a peer beyond loopback; with them: a client that is "
        "not an admin naming another client's jobs (owner).",
    },
}


def body_schema(name: str) -> dict[str, Any]:
    """The OpenAPI request body of a route that reads its JSON itself: schema ``name``."""
    schema = {"$ref": f"#/components/schemas/{name}"}
    return {"requestBody": {"required": True, "content": {"application/json": {"schema": schema}}}}
