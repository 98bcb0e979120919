"""The service as deployed: a real uvicorn process on loopback, worker processes, and
its job store, each test on SQLite and on PostgreSQL.

Jobs survive a restart: the server is stopped with jobs queued and running, started again
on the same database, and every job still ends succeeded.
"""

from __future__ import annotations

import time

import pytest

from model.examples import short_case
from optimizer.examples import optimize_request
from service.local import JOB_TIMEOUT_S


@pytest.fixture
def store_url(new_store_url) -> str:
    """Every test of this module on both stores."""
    return new_store_url()


NO_DETAIL = {"phase": None, "round": None, "best_severity_n": None, "elapsed_s": None}


def test_simulate_cancel_optimize_across_a_restart(server_factory):
    server = server_factory()
    status, _, result = server.call("POST", "/v1/simulate", short_case(1.0))
    assert status == 200 and "contact_severity_n" in result

    # A running job is cancelled: the worker terminates its process.
    _, _, doomed = server.call("POST", "/v1/optimize", optimize_request(seed=9))
    server.wait(doomed["id"], {"running"})
    status, _, _ = server.call("DELETE", f"/v1/jobs/{doomed['id']}")
    assert status == 202
    assert server.wait(doomed["id"], {"cancelled"}, timeout_s=20)["status"] == "cancelled"

    # Stop the server with one job running and one queued; both succeed after the restart
    # (the second, an identical request, from the first one's result once it succeeded).
    jobs = []
    for _ in range(2):
        status, headers, job = server.call("POST", "/v1/optimize", optimize_request(1, 1))
        assert status == 202 and headers["location"] == f"/v1/jobs/{job['id']}"
        jobs.append(job)
    server.wait(jobs[0]["id"], {"running"})
    assert server.job(jobs[1]["id"])["status"] == "queued"
    server.stop()
    server = server_factory()
    first, second = (server.wait(j["id"], {"succeeded", "failed", "cancelled"}) for j in jobs)
    assert first["status"] == "succeeded", first
    assert first["result"]["status"] in ("optimal", "converged", "max_evaluations", "infeasible")
    assert first["progress"]["fraction"] == 1.0 and first["finished_at"] >= first["started_at"]
    # what the optimization last said of itself: its phase, designs and best severity
    assert first["progress"]["unit"] == "evaluations"
    assert first["progress"]["phase"] == "confirming" and first["progress"]["elapsed_s"] > 0
    assert first["attempts"] == 1 and first["cached_from"] is None  # handed back at the stop
    assert second["status"] == "succeeded" and second["cached_from"] == first["id"]
    assert second["result"] == first["result"]
    _, _, page = server.call("GET", "/v1/jobs?limit=10&kind=optimize")
    assert page["total"] == 3  # nothing dropped

    # The identical request is now answered at once; a finished job is deleted, and the
    # jobs answered from it keep its result.
    status, _, hit = server.call("POST", "/v1/optimize", optimize_request(1, 1))
    assert status == 202 and hit["status"] == "succeeded" and hit["cached_from"] == first["id"]
    status, _, body = server.call("DELETE", f"/v1/jobs/{first['id']}")
    assert status == 200 and body["id"] == first["id"] and body["status"] == "succeeded"
    assert server.call("GET", f"/v1/jobs/{first['id']}")[0] == 404
    assert server.job(second["id"])["result"] == server.job(hit["id"])["result"] == first["result"]


def test_a_job_survives_the_service_being_killed(server_factory):
    # SIGKILL to the server and its workers (the job's process group then ends itself):
    # nothing hands the running job back; the next service re-queues it once its heartbeat
    # is 2 s old.
    server = server_factory(BHA_HEARTBEAT_TIMEOUT_S="2")
    _, _, job = server.call("POST", "/v1/optimize", optimize_request(1, 2))
    server.wait(job["id"], {"running"})
    server.kill_all()
    server.stop()
    server = server_factory(BHA_HEARTBEAT_TIMEOUT_S="2")
    done = server.wait(job["id"], {"succeeded", "failed", "cancelled"})
    assert done["status"] == "succeeded" and done["attempts"] == 2, done


def test_a_sweep_job_runs_to_completion_with_its_points(server_factory):
    server = server_factory()
    sweep = {"case": short_case(0.5), "grid": {"rotary_speed_rpm": [45.0, 55.0]}}
    status, _, job = server.call("POST", "/v1/sweeps", sweep)
    assert status == 202, job
    done = server.wait(job["id"], {"succeeded", "failed", "cancelled"})
    assert done["status"] == "succeeded", done
    assert (
        done["progress"] == {"unit": "points", "done": 2, "total": 2, "fraction": 1.0} | NO_DETAIL
    )
    assert [p["inputs"] for p in done["result"]["points"]] == [
        {"rotary_speed_rpm": 45.0},
        {"rotary_speed_rpm": 55.0},
    ]


def test_two_services_on_one_store_share_the_queue_without_double_claims(server_factory):
    # Two API processes, one worker each, on one store (two hosts of a team). The second
    # starts while the first runs a job, and leaves it alone (its heartbeat is fresh);
    # jobs posted to either run on both, at once, each exactly once.
    first = server_factory()
    jobs = []
    for rpm in (41.0, 43.0, 47.0, 53.0):
        sweep = {"case": short_case(0.5), "grid": {"rotary_speed_rpm": [rpm]}}
        status, _, job = first.call("POST", "/v1/sweeps", sweep)
        assert status == 202, job
        jobs.append(job["id"])
    first.wait(jobs[0], {"running"})
    second = server_factory()
    most_running, deadline = 0, time.monotonic() + JOB_TIMEOUT_S
    while time.monotonic() < deadline:
        _, _, page = second.call("GET", "/v1/jobs?limit=10&kind=sweep")
        statuses = [item["status"] for item in page["items"]]
        most_running = max(most_running, statuses.count("running"))
        if all(status in ("succeeded", "failed", "cancelled") for status in statuses):
            break
        time.sleep(0.05)
    assert most_running == 2  # both services' workers ran jobs, one each at a time
    for job_id in jobs:
        done = second.job(job_id)
        assert done["status"] == "succeeded" and done["attempts"] == 1, done
