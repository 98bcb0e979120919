"""Property-based fuzzing of the HTTP service from its own OpenAPI document (schemathesis).

Every operation of the document is called in process (ASGI, the app's lifespan run, a
temporary SQLite file, no workers, a bearer token set, tiny simulation limits) with generated
requests, schema-valid and not: schemathesis' coverage phase (boundary values and every
field broken in turn) and fuzzing phase, in positive and negative generation modes. That
covers the bodies of /v1/simulate, /v1/modes and /v1/optimize, the path and query
parameters of /v1/jobs and /v1/jobs/{job_id}, and a missing token. A few valid requests
(a tiny case, an optimize job read back and cancelled) reach the model and the job store.

Checked on every response: no 5xx; status code, content type, headers and body as
documented; a schema-invalid request refused; every 4xx body is
{"detail": [{"loc": [...], "msg": "...", "type": "..."}]} with a non-empty loc and msg.
"""

from __future__ import annotations

from collections.abc import Iterator

import pytest
import schemathesis
from hypothesis import HealthCheck, settings
from schemathesis.checks import not_a_server_error
from schemathesis.python import asgi
from schemathesis.specs.openapi.checks import (
    content_type_conformance,
    negative_data_rejection,
    response_headers_conformance,
    response_schema_conformance,
    status_code_conformance,
)

from documents.requests.sweep import SweepRequest
from model.examples import short_case
from optimizer.examples import optimize_request
from service import store
from service.app import create_app
from service.settings import Settings
from sweeps.executors import Serial
from sweeps.run import run_sweep
from tests.documents.results.documents import legacy_document

TOKEN = "fuzz-token"
LIMITS = {
    "workers": 0,  # jobs stay queued: no optimization ever runs
    "analysis_processes": 1,
    "simulate_time_limit_s": 30.0,
    "max_duration_s": 0.01,
    "max_modes": 4,
    "max_queued_jobs": 20,
    "api_tokens": (f"fuzz:{TOKEN}",),  # the documented contract: bearer auth on /v1
}
AUTH = {"Authorization": f"Bearer {TOKEN}"}

CONFIG = schemathesis.Config.from_dict(
    {
        "request-timeout": 60,  # over simulate_time_limit_s: a slow case is the app's 422
        "generation": {"mode": "all"},  # positive and negative
        "phases": {
            "examples": {"enabled": True},
            "coverage": {"enabled": True},
            "fuzzing": {"enabled": True},
            "stateful": {"enabled": False},
        },
    }
)
# The app's own document, as it serves it at /openapi.json (checked in the fixture).
SCHEMA = schemathesis.openapi.from_dict(
    create_app(Settings(database_url="sqlite://", **LIMITS)).openapi(), config=CONFIG
)
SCHEMA.config.update(headers=AUTH)  # the token, except where a case leaves it out on purpose
CHECKS = [
    not_a_server_error,
    status_code_conformance,
    content_type_conformance,
    response_headers_conformance,
    response_schema_conformance,
    negative_data_rejection,
]


def error_body_names_the_field(ctx, response, case) -> None:
    """A 4xx body is {"detail": [{"loc": [non-empty], "msg": non-empty, "type": str}, ...]}."""
    if not 400 <= response.status_code < 500:
        return None
    try:
        body = response.json()
    except ValueError:  # JSONDecodeError and UnicodeDecodeError
        raise AssertionError(f"a {response.status_code} body that is not JSON") from None
    assert isinstance(body, dict) and set(body) == {"detail"}, f"not an error body: {body!r}"
    items = body["detail"]
    assert isinstance(items, list) and items, f"no error items: {body!r}"
    for item in items:
        assert isinstance(item, dict) and set(item) == {"loc", "msg", "type"}, item
        loc = item["loc"]
        assert isinstance(loc, list) and loc, f"no field location: {item!r}"
        assert all(isinstance(part, str | int) for part in loc), item
        assert isinstance(item["msg"], str) and item["msg"].strip(), f"no message: {item!r}"
        assert isinstance(item["type"], str), item
    return None


def _validate(case, session) -> schemathesis.Response:
    return case.call_and_validate(
        session=session,
        app=session.app,
        checks=CHECKS,
        additional_checks=[error_body_names_the_field],
    )


@pytest.fixture(scope="module")
def client(tmp_path_factory) -> Iterator[asgi.ASGIClient]:
    """The app on a fresh SQLite file, its lifespan entered (engine made) for the module."""
    database = tmp_path_factory.mktemp("fuzz") / "jobs.db"
    app = create_app(Settings(database_url=f"sqlite:///{database}", **LIMITS))
    with asgi.get_client(app) as session:  # starts the app's lifespan, kept until shut down
        try:
            assert app.state.engine is not None
            assert session.get("/openapi.json").json() == SCHEMA.raw_schema
            yield session
        finally:
            asgi.shutdown_lifespans()  # the app's shutdown: workers stopped, engine disposed


@SCHEMA.parametrize()
@settings(  # fuzzing-phase requests per operation: the Hypothesis profile's (tests/conftest.py)
    derandomize=True,
    deadline=None,
    database=None,
    suppress_health_check=[HealthCheck.too_slow, HealthCheck.filter_too_much],
)
def test_api(case, client):
    _validate(case, client)


def _tiny_case() -> dict:
    doc = short_case(LIMITS["max_duration_s"])
    doc["simulation"].update(axial_modes=2, lateral_modes=2)
    return doc


def test_valid_requests_conform(client):
    """The success responses too: a tiny case simulated, an optimize job read, cancelled
    and deleted."""
    for path in ("/v1/simulate", "/v1/modes"):
        response = _validate(SCHEMA[path]["POST"].Case(body=_tiny_case(), headers=AUTH), client)
        assert response.status_code == 200, response.text
    body = optimize_request()
    body["case"] = _tiny_case()
    response = _validate(SCHEMA["/v1/optimize"]["POST"].Case(body=body, headers=AUTH), client)
    assert response.status_code == 202, response.text
    job = {"job_id": response.json()["id"]}
    job_calls = ((("GET", 200), ("DELETE", 200), ("GET", 200)), (("DELETE", 200), ("GET", 404)))
    cancelled = []  # the count of cancelled jobs after each group of calls
    for calls in job_calls:  # cancelled; then deleted
        for method, status in calls:
            case = SCHEMA["/v1/jobs/{job_id}"][method].Case(path_parameters=job, headers=AUTH)
            assert _validate(case, client).status_code == status
        case = SCHEMA["/v1/jobs"]["GET"].Case(query={"status": "cancelled"}, headers=AUTH)
        cancelled.append(_validate(case, client).json()["total"])
    assert cancelled[0] >= 1 and cancelled[1] == cancelled[0] - 1


def test_finished_jobs_conform(client):
    """A job's typed result as the document states it, for each kind: a sweep just run, an
    optimization stored by an earlier version (no kind, margins as labels: upgraded when
    read), a simulation kept by /v1/simulate; their reports too."""
    engine = client.app.state.engine
    sweep = SweepRequest.model_validate({"case": _tiny_case(), "grid": {"rotary_speed_rpm": [50]}})
    stored = {
        "sweep": run_sweep(sweep, Serial()).to_dict(),
        "optimize": legacy_document("67b7cac-optimization"),
    }
    ids = {
        kind: store.record(engine, kind, {}, kind * 8, doc, owner="fuzz")
        for kind, doc in stored.items()
    }
    simulated = _validate(
        SCHEMA["/v1/simulate"]["POST"].Case(body=_tiny_case(), headers=AUTH), client
    )
    ids["simulate"] = simulated.headers["content-location"][0].rsplit("/", 1)[1]
    for kind, job_id in ids.items():
        case = SCHEMA["/v1/jobs/{job_id}"]["GET"].Case(
            path_parameters={"job_id": job_id}, headers=AUTH
        )
        result = _validate(case, client).json()["result"]
        assert result["kind"] == {"simulate": "simulation", "optimize": "optimization"}.get(
            kind, kind
        )
        report = SCHEMA["/v1/jobs/{job_id}/report"]["GET"].Case(
            path_parameters={"job_id": job_id}, headers=AUTH
        )
        assert _validate(report, client).status_code == 200
