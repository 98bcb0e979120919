"""GET /healthz: the service and its job database answer (no authentication)."""

from __future__ import annotations

from fastapi import APIRouter
from sqlalchemy.exc import SQLAlchemyError

from service import errors, spool, store
from service.deps import EngineDep, SettingsDep
from service.schemas import (
    Health,
)

router = APIRouter()


@router.get(
    "/healthz",
    operation_id="healthz",
    response_model=Health,
    responses={
        503: {"model": errors.ErrorBody, "description": "The job database does not answer."}
    },
    tags=["service"],
)
def healthz(engine: EngineDep, settings: SettingsDep) -> Health:
    """The service and its job database answer, the database's size, and whether job
    outcomes can wait in the spool while the database is away (no authentication)."""
    try:
        size = store.size_bytes(engine)
    except SQLAlchemyError as exc:
        msg = f"the job database does not answer: {type(exc).__name__}"
        raise errors.ApiError(503, ["database"], msg, "database_unavailable") from None
    directory = settings.spool_path()
    return Health(
        status="ok",
        database_bytes=size,
        spool="ok" if spool.problem(directory) is None else "not_writable",
        spooled_outcomes=spool.waiting(directory),
    )
