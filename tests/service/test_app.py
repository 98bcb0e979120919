"""The HTTP service in process (TestClient): validation, limits, auth, the job endpoints."""

from __future__ import annotations

import copy
import json

import pytest

from model.examples import short_case
from optimizer.examples import optimize_request
from tests.documents.test_quantities import FIELD_CASE, by_hand

JSON = {"Content-Type": "application/json"}


def _locs(response) -> list[list]:
    return [item["loc"] for item in response.json()["detail"]]


def test_healthz_and_openapi(client):
    health = client.get("/healthz").json()
    assert health["status"] == "ok" and health["database_bytes"] > 0
    doc = client.get("/openapi.json").json()
    assert {"/v1/simulate", "/v1/modes", "/v1/optimize", "/v1/jobs", "/v1/jobs/{job_id}"} <= set(
        doc["paths"]
    )
    schemas = doc["components"]["schemas"]
    assert {"Case", "OptimizeRequest", "JobDetail", "ErrorBody"} <= set(schemas)
    for name in ("JobSummary", "JobDetail", "JobPage", "Progress", "ErrorItem"):
        for field, spec in schemas[name]["properties"].items():
            assert spec.get("description"), f"{name}.{field} has no description"


def test_simulate_returns_the_result_document(client):
    response = client.post("/v1/simulate", json=short_case(1.0))
    assert response.status_code == 200, response.text
    doc = response.json()
    assert doc["success"] and isinstance(doc["contact_severity_n"], float)
    assert {"natural_frequencies_hz", "contact", "bit_force", "resonance", "series"} <= set(doc)
    kept = client.get(response.headers["content-location"]).json()  # the result is kept
    assert kept["kind"] == "simulate" and kept["status"] == "succeeded"
    assert kept["result"] == doc
    assert response.headers["link"] == f'</v1/jobs/{kept["id"]}/report>; rel="report"'
    page = client.get("/v1/jobs?kind=simulate").json()
    assert page["total"] == 1 and page["items"][0]["id"] == kept["id"]
    assert client.get("/v1/jobs?kind=optimize").json()["total"] == 0

    report = client.get(f"/v1/jobs/{kept['id']}/report")
    assert report.status_code == 200 and report.headers["content-type"].startswith("text/html")
    assert doc["case"] in report.text and "<svg" in report.text
    for pdf in (
        client.get(f"/v1/jobs/{kept['id']}/report?format=pdf"),
        client.get(f"/v1/jobs/{kept['id']}/report", headers={"Accept": "application/pdf"}),
    ):
        assert pdf.headers["content-type"] == "application/pdf"
        assert pdf.content.startswith(b"%PDF")


def test_a_case_in_field_units_gets_the_si_answer(client):
    """The planner's field-unit example and its SI twin (converted by hand) over HTTP."""
    field = json.loads(FIELD_CASE.read_text())
    answers = [client.post("/v1/modes", json=doc) for doc in (field, by_hand(field))]
    assert [a.status_code for a in answers] == [200, 200], answers[0].text
    mine, theirs = (a.json()["natural_frequencies_hz"] for a in answers)
    assert mine["axial"] == pytest.approx(theirs["axial"], rel=1e-10)
    assert mine["lateral"] == pytest.approx(theirs["lateral"], rel=1e-10)


def _edited(edit) -> dict:
    doc = copy.deepcopy(short_case(1.0))
    edit(doc)
    return doc


@pytest.mark.parametrize(
    ("body", "loc", "words"),
    [
        (
            _edited(lambda d: d["wellbore"].update(hole_diameter_m=-0.3)),
            ["body", "wellbore", "hole_diameter_m"],
            "greater than 0",
        ),
        (
            _edited(lambda d: d["operation"].update(weight_on_bit=1.0)),
            ["body", "operation", "weight_on_bit"],
            "unknown field",
        ),
        (
            _edited(lambda d: d["simulation"].update(duration_s=120.0)),
            ["body", "simulation", "duration_s"],
            "BHA_MAX_DURATION_S",
        ),
        (
            _edited(lambda d: d["simulation"].update(axial_modes=20, lateral_modes=40)),
            ["body", "simulation", "lateral_modes"],
            "BHA_MAX_MODES",
        ),
        (
            _edited(lambda d: d["operation"].update(weight_on_bit_n=5e6)),
            ["body", "operation", "weight_on_bit_n"],
            "buckles",
        ),
        (
            _edited(lambda d: d["operation"].update(weight_on_bit_n={"value": 22, "unit": "ft"})),
            ["body", "operation", "weight_on_bit_n"],
            "22 ft is a length, the field is a force (N)",
        ),
        (
            _edited(lambda d: d["simulation"].update(duration_s="2 min")),
            ["body", "simulation", "duration_s"],
            "BHA_MAX_DURATION_S",
        ),
    ],
)
def test_bad_case_is_a_422_naming_the_field(client, body, loc, words):
    response = client.post("/v1/simulate", json=body)
    assert response.status_code == 422, response.text
    assert loc in _locs(response)
    assert words in json.dumps(response.json())


def test_malformed_json_names_the_body(client):
    for raw in (b'{"name": ', b"", b'{"a": 1, "a": 2}', b"\xff\xfe"):
        response = client.post("/v1/modes", content=raw, headers=JSON)
        assert response.status_code == 422, (raw, response.text)
        assert _locs(response) == [["body"]]
        assert response.json()["detail"][0]["msg"]


def test_bad_optimize_request_names_the_nested_field(client):
    doc = optimize_request()
    doc["case"]["simulation"]["duration_s"] = 61.0
    response = client.post("/v1/optimize", json=doc)
    assert response.status_code == 422
    assert _locs(response) == [["body", "case", "simulation", "duration_s"]]
    doc = optimize_request()
    doc["variables"]["vard_frequency_hz"] = {"min": 30.0, "max": 20.0}
    response = client.post("/v1/optimize", json=doc)
    assert response.status_code == 422
    assert ["body", "variables", "vard_frequency_hz"] in _locs(response)


def test_a_lognormal_stabilizer_placement_is_a_422_at_its_field(client):
    doc = optimize_request()
    doc["variables"] = {"stabilizer_positions_m": [{"stabilizer": 1, "min": 16.5, "max": 19.0}]}
    placement = {"kind": "lognormal", "mean": 0.1, "std": 0.05}
    doc["uncertainty"] = {"stabilizer_placement_m": placement}
    response = client.post("/v1/optimize", json=doc)
    assert response.status_code == 422, response.text
    assert _locs(response) == [["body", "uncertainty", "stabilizer_placement_m", "kind"]]


def test_big_body_is_a_413(make_client):
    client = make_client(max_body_bytes=1000)
    response = client.post("/v1/simulate", json=short_case(1.0))
    assert response.status_code == 413
    assert _locs(response) == [["body"]] and "BHA_MAX_BODY_BYTES" in response.text
    chunks = (b" " * 600 for _ in range(3))  # no Content-Length: counted while read
    assert client.post("/v1/simulate", content=chunks, headers=JSON).status_code == 413


def test_tokens_guard_v1_but_not_healthz(make_client):
    client = make_client(api_tokens=("s3cret", "other"))
    response = client.get("/v1/jobs")
    assert response.status_code == 401
    assert response.headers["www-authenticate"] == "Bearer"
    assert _locs(response) == [["header", "Authorization"]]
    wrong = client.get("/v1/jobs", headers={"Authorization": "Bearer nope"})
    assert wrong.status_code == 401
    right = client.get("/v1/jobs", headers={"Authorization": "Bearer other"})
    assert right.status_code == 200
    assert client.get("/healthz").status_code == 200


def test_no_cors_unless_origins_are_set(make_client):
    preflight = {"Origin": "https://example.org", "Access-Control-Request-Method": "POST"}
    closed = make_client().options("/v1/jobs", headers=preflight)
    assert "access-control-allow-origin" not in closed.headers
    opened = make_client(cors_origins=("https://example.org",))
    response = opened.options("/v1/jobs", headers=preflight)
    assert response.headers["access-control-allow-origin"] == "https://example.org"


def test_jobs_are_listed_newest_first_in_pages(client):
    ids = []
    for seed in range(3):
        response = client.post("/v1/optimize", json=optimize_request(seed=seed))
        assert response.status_code == 202, response.text
        job = response.json()
        assert response.headers["location"] == f"/v1/jobs/{job['id']}"
        assert job["status"] == "queued" and job["created_at"].endswith("Z")
        ids.append(job["id"])
    page = client.get("/v1/jobs", params={"limit": 2, "offset": 0}).json()
    assert page["total"] == 3 and [j["id"] for j in page["items"]] == ids[::-1][:2]
    rest = client.get("/v1/jobs", params={"limit": 2, "offset": 2}).json()
    assert [j["id"] for j in rest["items"]] == ids[:1]
    assert client.get("/v1/jobs", params={"status": "running"}).json()["total"] == 0
    bad = client.get("/v1/jobs", params={"limit": 0})
    assert bad.status_code == 422 and _locs(bad) == [["query", "limit"]]


def test_queue_limit_is_a_422_naming_the_queue(make_client):
    client = make_client(max_queued_jobs=1)
    assert client.post("/v1/optimize", json=optimize_request(seed=1)).status_code == 202
    response = client.post("/v1/optimize", json=optimize_request(seed=2))
    assert response.status_code == 422
    assert _locs(response) == [["queue"]] and "BHA_MAX_QUEUED_JOBS" in response.text


def test_delete_cancels_a_queued_job_then_deletes_it(client):
    job = client.post("/v1/optimize", json=optimize_request()).json()
    response = client.delete(f"/v1/jobs/{job['id']}")
    assert response.status_code == 200 and response.json()["status"] == "cancelled"
    assert client.get(f"/v1/jobs/{job['id']}").json()["finished_at"]
    deleted = client.delete(f"/v1/jobs/{job['id']}")  # finished: deleted, its summary back
    assert deleted.status_code == 200 and deleted.json()["id"] == job["id"]
    assert "result" not in deleted.json() and deleted.json()["status"] == "cancelled"
    assert client.get(f"/v1/jobs/{job['id']}").status_code == 404
    assert client.delete(f"/v1/jobs/{job['id']}").status_code == 404


def test_report_of_a_job_without_result_is_a_409(client):
    job = client.post("/v1/optimize", json=optimize_request()).json()  # stays queued
    response = client.get(f"/v1/jobs/{job['id']}/report")
    assert response.status_code == 409 and _locs(response) == [["path", "job_id"]]
    assert "queued and has no result" in response.json()["detail"][0]["msg"]


def test_unknown_job_is_a_404(client):
    unknown = "0123456789abcdef" * 2
    for response in (client.get(f"/v1/jobs/{unknown}"), client.delete(f"/v1/jobs/{unknown}")):
        assert response.status_code == 404 and _locs(response) == [["path", "job_id"]]
    malformed = client.get("/v1/jobs/0123abc")
    assert malformed.status_code == 422 and _locs(malformed) == [["path", "job_id"]]


def test_optimize_request_with_a_buckling_baseline_is_refused_at_submission(client):
    doc = optimize_request()
    doc["case"]["operation"]["weight_on_bit_n"] = 5e6
    response = client.post("/v1/optimize", json=doc)
    assert response.status_code == 422, response.text
    assert _locs(response) == [["body", "case", "operation", "weight_on_bit_n"]]
    assert "buckles the BHA" in response.json()["detail"][0]["msg"]
    assert client.get("/v1/jobs").json()["total"] == 0  # no job was made of it


def test_simulate_over_the_time_limit_is_a_422_and_the_next_one_runs(make_client):
    """A case in contact from its first step (a 50 mm seed) integrates about 0.4 s per
    simulated second here: 10 s of it is several times the 0.5 s limit on any machine."""
    client = make_client(simulate_time_limit_s=0.5, analysis_processes=1)
    case = short_case(10.0)
    case["simulation"]["initial_lateral_displacement_m"] = 0.05
    response = client.post("/v1/simulate", json=case)
    assert response.status_code == 422, response.text
    assert _locs(response) == [["body", "simulation", "duration_s"]]
    assert "longer than 0.5 s (BHA_SIMULATE_TIME_LIMIT_S)" in response.json()["detail"][0]["msg"]
    client.app.state.analysis.time_limit_s = 120.0  # the slot has a fresh process
    assert client.post("/v1/simulate", json=short_case(1.0)).json()["success"]


def test_a_case_buckling_in_the_model_is_a_422_from_the_analysis_process(client):
    doc = short_case(1.0)
    doc["operation"]["weight_on_bit_n"] = 5e6
    response = client.post("/v1/modes", json=doc)
    assert response.status_code == 422, response.text
    assert _locs(response) == [["body", "operation", "weight_on_bit_n"]]


def test_sweep_is_queued_with_points_as_progress_and_its_limits_name_the_field(make_client):
    client = make_client(max_sweep_points=10)
    grid = {"rotary_speed_rpm": [40.0, 50.0, 60.0], "weight_on_bit_n": [5e4, 1e5]}
    response = client.post("/v1/sweeps", json={"case": short_case(1.0), "grid": grid})
    assert response.status_code == 202, response.text
    job = client.get(response.headers["location"]).json()
    assert job["kind"] == "sweep" and job["status"] == "queued"
    assert job["progress"] == {"unit": "points", "done": 0, "total": 6, "fraction": 0.0} | {
        "phase": None,
        "round": None,
        "best_severity_n": None,
        "elapsed_s": None,
    }
    big = {**grid, "weight_on_bit_n": [5e4, 1e5, 1.5e5, 2e5]}
    response = client.post("/v1/sweeps", json={"case": short_case(1.0), "grid": big})
    assert response.status_code == 422 and _locs(response) == [["body", "grid"]]
    assert "at most 10 on this service (BHA_MAX_SWEEP_POINTS)" in response.text
    response = client.post(
        "/v1/sweeps", json={"case": short_case(1.0), "grid": {"rotary_speed_rpm": []}}
    )
    assert response.status_code == 422
    assert _locs(response) == [["body", "grid", "rotary_speed_rpm"]]


def test_an_optimization_of_more_simulations_than_the_service_runs_is_refused(make_client):
    client = make_client(max_sweep_points=50)
    doc = optimize_request()
    doc["options"]["max_evaluations"] = 10
    doc["uncertainty"] = {
        "count": 8,
        "distributions": {"mud_density_kg_m3": {"kind": "normal", "mean": 1200, "std": 50}},
    }
    response = client.post("/v1/optimize", json=doc)
    assert response.status_code == 422, response.text
    assert _locs(response) == [["body", "options", "max_evaluations"]]
    assert "up to 90 simulations" in response.text and "BHA_MAX_SWEEP_POINTS" in response.text


def test_a_bug_is_a_json_500_with_an_id_and_no_internal_text(tmp_path, monkeypatch, caplog):
    """Any exception a handler did not expect: the client gets an error id, the log the rest."""
    from fastapi.testclient import TestClient

    from service import store
    from service.app import create_app
    from service.settings import Settings

    def broken(*_args, **_kwargs):
        raise RuntimeError("secret internal detail")

    monkeypatch.setattr(store, "list_jobs", broken)
    app = create_app(Settings(database_url=f"sqlite:///{tmp_path}/jobs.db", workers=0))
    with TestClient(
        app, base_url="http://127.0.0.1", client=("127.0.0.1", 50000), raise_server_exceptions=False
    ) as client:
        response = client.get("/v1/jobs")
    assert response.status_code == 500
    (item,) = response.json()["detail"]
    assert item["loc"] == ["server"] and item["type"] == "internal_error"
    assert "secret" not in response.text
    error_id = item["msg"].split()[2].rstrip(":")
    assert any(error_id in r.getMessage() for r in caplog.records)
