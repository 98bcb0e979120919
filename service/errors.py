"""Error bodies of the service: {"detail": [{"loc": [...], "msg": "...", "type": "..."}]}.

Every 4xx names the part of the request that is wrong in ``loc`` (``body`` and the field
path, ``path``, ``query`` or ``header`` and the parameter, ``queue``, or ``client``: the peer);
the job database not answering is a 503 at ``database``; a bug is a 500 at ``server``
with an error id, logged with it. A field path is data from where the problem is found
(pydantic's loc, documents.errors.Issue.loc) to the body, never text read back. uvicorn's own
answers take this shape in service/protocol.py.
"""

from __future__ import annotations

import logging
import uuid
from collections.abc import Iterable
from typing import Any

from fastapi import FastAPI, Request
from fastapi.exceptions import RequestValidationError
from fastapi.responses import JSONResponse
from pydantic import BaseModel, Field, ValidationError
from sqlalchemy.exc import OperationalError
from starlette.exceptions import HTTPException as StarletteHTTPException

from documents.errors import Issue, validation_issues
from documents.loading import CaseError

Loc = list[str | int]
log = logging.getLogger("bha.service")


class ErrorItem(BaseModel):
    loc: Loc = Field(
        description="Where the problem is: 'body' then the field path (list indices as "
        "integers, keys as sent), or 'path', 'query', 'header' and the parameter name, "
        "'queue', 'client' (the peer), 'request' (not HTTP the server can read), 'server' "
        "or 'database'."
    )
    msg: str = Field(description="What is wrong, in words (units as in the field name).")
    type: str = Field(description="Error type (pydantic's, or the service's own).")


class ErrorBody(BaseModel):
    detail: list[ErrorItem] = Field(description="Every problem found in the request.")


class ErrorResponse(Exception):
    """An error response: status code, located items ({loc, msg, type}), optional headers."""

    def __init__(
        self, status_code: int, items: list[dict[str, Any]], headers: dict[str, str] | None = None
    ) -> None:
        super().__init__(items)
        self.status_code = status_code
        self.items = items
        self.headers = headers


class ApiError(ErrorResponse):
    """An error response of one located message."""

    def __init__(
        self,
        status_code: int,
        loc: Loc,
        msg: str,
        kind: str,
        headers: dict[str, str] | None = None,
    ) -> None:
        super().__init__(status_code, [{"loc": list(loc), "msg": msg, "type": kind}], headers)


def issue_items(issues: Iterable[Issue], prefix: Loc) -> list[dict[str, Any]]:
    """Located issues as error items, each at its field path under ``prefix``."""
    return [{"loc": [*prefix, *i.loc], "msg": i.message, "type": i.type} for i in issues]


def validation_items(error: ValidationError, prefix: Loc) -> list[dict[str, Any]]:
    """A pydantic ValidationError of a document as error items, in the schema's own words."""
    return issue_items(validation_issues(error), prefix)


def case_error_items(error: CaseError, prefix: Loc) -> list[dict[str, Any]]:
    """A CaseError as items: its issues at their fields, or (a JSON error of the whole
    document) one item at ``prefix``."""
    if error.issues:
        return issue_items(error.issues, prefix)
    return [{"loc": list(prefix), "msg": str(error), "type": "value_error"}]


def _body(items: list[dict[str, Any]]) -> dict[str, Any]:
    return {"detail": items}


async def _api_error(_request: Request, exc: ErrorResponse) -> JSONResponse:
    return JSONResponse(_body(exc.items), status_code=exc.status_code, headers=exc.headers)


async def _request_validation(_request: Request, exc: RequestValidationError) -> JSONResponse:
    items = [
        {"loc": list(e.get("loc", [])), "msg": e.get("msg", ""), "type": e.get("type", "")}
        for e in exc.errors()
    ]
    return JSONResponse(_body(items), status_code=422)


async def _validation(_request: Request, exc: ValidationError) -> JSONResponse:
    return JSONResponse(_body(validation_items(exc, ["body"])), status_code=422)


async def _case_error(_request: Request, exc: CaseError) -> JSONResponse:
    return JSONResponse(_body(case_error_items(exc, ["body"])), status_code=422)


async def _http(_request: Request, exc: StarletteHTTPException) -> JSONResponse:
    detail = exc.detail
    if not isinstance(detail, list):
        detail = [{"loc": ["path"], "msg": str(detail), "type": "http_error"}]
    return JSONResponse(_body(detail), status_code=exc.status_code, headers=exc.headers)


async def _database_away(request: Request, exc: OperationalError) -> JSONResponse:
    """The job database does not answer (away, restarting, locked past the wait): 503 and
    a retry, not a bug."""
    log.warning("job database error in %s %s: %s", request.method, request.url.path, exc.orig)
    retry_s = request.app.state.settings.busy_retry_after_s
    item = {
        "loc": ["database"],
        "msg": f"the job database does not answer ({type(exc.orig).__name__}); try again "
        f"in {retry_s} s",
        "type": "database_unavailable",
    }
    return JSONResponse(_body([item]), status_code=503, headers={"Retry-After": str(retry_s)})


async def _bug(request: Request, exc: Exception) -> JSONResponse:
    """Any other exception: a bug. Logged with an error id; the client gets the id only,
    never the internal text."""
    error_id = uuid.uuid4().hex[:12]
    log.error(
        "internal error %s in %s %s", error_id, request.method, request.url.path, exc_info=exc
    )
    item = {
        "loc": ["server"],
        "msg": f"internal error {error_id}: logged on the service; report this id",
        "type": "internal_error",
    }
    return JSONResponse(_body([item]), status_code=500)


def install(app: FastAPI) -> None:
    """Register the handlers that give every error this body shape."""
    app.add_exception_handler(ErrorResponse, _api_error)
    app.add_exception_handler(RequestValidationError, _request_validation)
    app.add_exception_handler(ValidationError, _validation)
    app.add_exception_handler(CaseError, _case_error)
    app.add_exception_handler(OperationalError, _database_away)
    app.add_exception_handler(Exception, _bug)
    app.add_exception_handler(StarletteHTTPException, _http)
