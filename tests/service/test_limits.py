"""The service's limits through the real app: work caps (422 naming the field), bodies
Python cannot decode (422, not a plain-text 500), a case name matplotlib would read as
mathtext (its report renders), reports in their own processes (the same bytes every time,
simulate not held up behind them), and a full analysis queue (503 with Retry-After)."""

from __future__ import annotations

import os
import time
from concurrent.futures import ThreadPoolExecutor

import pytest

from model.examples import short_case
from optimizer.examples import optimize_request

JSON = {"content-type": "application/json"}


def _refused(response, loc: list) -> str:
    assert response.status_code == 422, response.text
    (item,) = response.json()["detail"]
    assert item["loc"] == loc, item
    return item["msg"]


def _sweep(**extra) -> dict:
    return {"case": short_case(0.2), "grid": {"rotary_speed_rpm": [60.0, 80.0]}, **extra}


@pytest.mark.parametrize(
    ("field", "value", "words"),
    [
        ("absolute_tolerance", 1e-300, "at least 1e-12 on this service (BHA_MIN_TOLERANCE)"),
        ("relative_tolerance", 1e-13, "at least 1e-12 on this service (BHA_MIN_TOLERANCE)"),
        ("max_steps_per_sample", 10_000_000, "at most 1000000 on this service"),
    ],
)
def test_case_work_limits_name_the_field(client, field, value, words):
    case = short_case(0.2, **{field: value})
    assert words in _refused(client.post("/v1/simulate", json=case), ["body", "simulation", field])
    sweep = _sweep(case=case)
    loc = ["body", "case", "simulation", field]
    assert words in _refused(client.post("/v1/sweeps", json=sweep), loc)
    optimize = optimize_request()
    optimize["case"] = case
    assert words in _refused(client.post("/v1/optimize", json=optimize), loc)


def test_optimize_work_limits_name_the_field(client):
    doc = optimize_request()
    doc["options"].update(starts=64, max_iterations=1000)  # 64 000 IPOPT iterations
    msg = _refused(client.post("/v1/optimize", json=doc), ["body", "options", "max_iterations"])
    assert "64 x 1000 = 64000; at most 10000" in msg
    doc = optimize_request()
    doc["options"]["max_evaluations"] = 500
    mud = {"kind": "normal", "mean": 1200, "std": 50}
    doc["uncertainty"] = {"count": 64, "distributions": {"mud_density_kg_m3": mud}}
    msg = _refused(client.post("/v1/optimize", json=doc), ["body", "options", "max_evaluations"])
    assert "up to 32500 simulations" in msg


def test_time_limits_above_the_services_are_refused(make_client):
    client = make_client(optimize_time_limit_s=60, sweep_time_limit_s=30)
    doc = optimize_request()
    doc["options"]["time_limit_s"] = 61
    msg = _refused(client.post("/v1/optimize", json=doc), ["body", "options", "time_limit_s"])
    assert msg == "at most 60 s on this service (BHA_OPTIMIZE_TIME_LIMIT_S); got 61 s"
    sweep = _sweep(options={"time_limit_s": 31})
    msg = _refused(client.post("/v1/sweeps", json=sweep), ["body", "options", "time_limit_s"])
    assert msg == "at most 30 s on this service (BHA_SWEEP_TIME_LIMIT_S); got 31 s"
    accepted = client.post("/v1/sweeps", json=_sweep(options={"time_limit_s": 30}))
    assert accepted.status_code == 202, accepted.text
    too_many = {"rotary_speed_rpm": [60.0 + i for i in range(101)], "weight_on_bit_n": [1e5] * 100}
    msg = _refused(client.post("/v1/sweeps", json=_sweep(grid=too_many)), ["body", "grid"])
    assert "10100 points; at most 10000" in msg


@pytest.mark.parametrize(
    ("body", "words"),
    [
        (b'{"name": ' + b"1" * 5000 + b"}", "invalid JSON: a number of more than 4300 digits"),
        (b"[" * 1000 + b"]" * 1000, "invalid JSON: arrays and objects nested too deeply"),
        (b'{"a": ' * 1000 + b"1" + b"}" * 1000, "invalid JSON: arrays and objects nested too"),
    ],
)
@pytest.mark.parametrize("path", ["/v1/simulate", "/v1/optimize", "/v1/sweeps", "/v1/cases/import"])
def test_bodies_python_cannot_decode_are_422(client, path, body, words):
    response = client.post(path, content=body, headers=JSON)
    assert words in _refused(response, ["body"])


def test_a_name_matplotlib_would_parse_as_mathtext_reports(client):
    case = short_case(0.2)
    case["name"] = "$" + "{" * 50 + "x" + "}" * 50 + "$"
    case["description"] = r"costs $5 and $6, \frac{a}{b}"
    simulated = client.post("/v1/simulate", json=case)
    assert simulated.status_code == 200, simulated.text
    report = simulated.headers["Content-Location"] + "/report"
    html = client.get(report)
    assert html.status_code == 200 and case["name"] in html.text  # drawn as it is
    pdf = client.get(report, params={"format": "pdf"})
    assert pdf.status_code == 200 and pdf.content.startswith(b"%PDF")


def test_reports_render_apart_alike_and_do_not_hold_up_simulate(make_client):
    client = make_client(analysis_processes=1, report_processes=1)
    simulated = client.post("/v1/simulate", json=short_case(0.2))  # starts the analysis process
    report = simulated.headers["Content-Location"] + "/report"
    with ThreadPoolExecutor(4) as threads:
        renders = [threads.submit(client.get, report) for _ in range(4)]
        time.sleep(0.5)  # the renders are queued for the report process
        start = time.monotonic()
        assert client.post("/v1/simulate", json=short_case(0.2)).status_code == 200
        simulate_s = time.monotonic() - start
        pending = sum(not r.done() for r in renders)
        bodies = [r.result(timeout=60) for r in renders]
    assert all(b.status_code == 200 for b in bodies)
    assert len({b.content for b in bodies}) == 1  # the same bytes every time
    assert pending >= 2 and simulate_s < 5.0, (pending, simulate_s)


def test_a_full_analysis_queue_answers_503_with_retry_after(make_client):
    client = make_client(analysis_processes=1, max_waiting_analyses=1, busy_retry_after_s=7)
    with ThreadPoolExecutor(4) as threads:  # one runs, one waits, two are refused at once
        answers = list(
            threads.map(lambda _: client.post("/v1/modes", json=short_case(0.2)), range(4))
        )
    codes = sorted(a.status_code for a in answers)
    assert codes.count(503) >= 1 and codes.count(200) >= 2, codes
    busy = next(a for a in answers if a.status_code == 503)
    assert busy.headers["Retry-After"] == "7"
    (item,) = busy.json()["detail"]
    assert item["loc"] == ["queue"] and item["type"] == "busy"
    assert "BHA_MAX_WAITING_ANALYSES = 1" in item["msg"]
    assert client.post("/v1/modes", json=short_case(0.2)).status_code == 200  # served again


def test_bha_serve_runs_uvicorn_with_its_limits(monkeypatch):
    import uvicorn

    from service import cli
    from service.protocol import JsonErrorsProtocol

    for name, value in {"BHA_MAX_CONNECTIONS": "32", "BHA_KEEP_ALIVE_TIMEOUT_S": "3"}.items():
        monkeypatch.setenv(name, value)
    for name in ("BHA_WORKERS", "BHA_ALLOW_ANONYMOUS"):
        monkeypatch.delenv(name, raising=False)
    calls = []
    monkeypatch.setattr(uvicorn, "run", lambda app, **options: calls.append((app, options)))
    assert cli.main(["serve", "--port", "8123", "--workers", "3", "--allow-anonymous"]) == 0
    ((app, options),) = calls
    assert options["limit_concurrency"] == 32 and options["timeout_keep_alive"] == 3
    assert options["h11_max_incomplete_event_size"] == 16 * 1024
    assert options["timeout_graceful_shutdown"] == 30
    assert options["http"] is JsonErrorsProtocol  # uvicorn's own refusals in our error shape
    settings = app.state.settings  # the command line's options, not written to the environment
    assert settings.workers == 3 and settings.allow_anonymous and settings.max_connections == 32
    assert "BHA_WORKERS" not in os.environ and "BHA_ALLOW_ANONYMOUS" not in os.environ
