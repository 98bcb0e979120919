"""Issue 15's "Why", item by item, done as a hostile or careless client would, and fixed.

Each test repeats its attack in a bounded loop on loopback: against a real uvicorn where
the server matters (processes, connections, deadlines, the database file), the in-process
client where it adds nothing. Each asserts the fixed behaviour. The items and their tests:

1. No time limit, one FIFO queue for everyone: test_unbounded_work_is_refused_naming_the_field,
   test_a_10000_point_sweep_times_out_and_another_client_runs_next.
2. Cached re-posts copy the result; listings decode every result:
   test_reposting_a_big_result_stores_references_within_the_queue_limit,
   test_listing_500_jobs_never_loads_a_result.
3. Analysis processes keep an integrator per duration_s:
   test_varying_duration_does_not_grow_the_analysis_process.
4. No job ownership: test_a_client_cannot_list_read_report_cancel_or_reuse_another_s_jobs.
5. Anonymous mode: test_a_web_page_cannot_post_to_loopback (text/plain bodies),
   test_a_rebound_dns_name_is_misdirected (Host), test_peers_beyond_loopback_are_refused
   (`uvicorn --host 0.0.0.0`), test_blank_tokens_or_a_misspelt_variable_stop_uvicorn.
6. Failed store writes kill jobs and lose results, /healthz checks nothing:
   test_a_locked_database_neither_kills_a_job_nor_loses_its_result,
   test_healthz_is_503_while_the_database_file_is_away.
7. Pool processes outlive a cancelled or stopped sweep:
   test_a_cancel_storm_and_a_stop_leave_no_process_of_a_sweep.
8. Reports render in the API's threads: test_big_sweep_reports_render_apart_and_alike.
9. Unbounded waiting for analyses, no connection limit:
   test_requests_beyond_the_waiting_room_or_the_connection_limit_are_503.
10. Plain-text 500s: test_undecodable_bodies_are_422_and_a_mathtext_name_reports.
11. The cache ignores the code version: test_a_result_of_older_code_is_not_served.
12. Nothing is deleted: test_kept_simulations_expire_and_the_database_stops_growing.

Not here, known gaps fixed apart: uvicorn has no timeout for a request's headers; a
report's render time limit and render cache; the per-owner queue limit under concurrent
posts; the model's settings in the cache key.
"""

from __future__ import annotations

import copy
import json
import os
import secrets
import socket
import sqlite3
import subprocess
import sys
import time
from concurrent.futures import ThreadPoolExecutor
from datetime import datetime
from pathlib import Path

import httpx
import pytest

from documents.requests.sweep import SweepRequest
from model.examples import short_case
from optimizer.examples import optimize_request
from service import spool, store
from service.local import ROOT, Server, free_port
from service.processes import group_members
from service.version import code_version
from service.worker import run_job
from sweeps.executors import Serial
from sweeps.run import run_sweep
from tests.service.test_job_processes import _gone_within, _job_group, _pool_workers, _worker_of
from tests.service.test_store_outage import _impatient, _lock

NAMES = ("alice", "bob", "mallory", "carol")
TOKENS = ",".join(f"{n}:{n}-token" for n in NAMES) + ",root:root-token:admin"
FINISHED = set(store.FINISHED)
NO_JOB = "0" * 32


def _tiny(duration_s: float = 0.01, **sim) -> dict:
    """The shared case with 2 + 2 modes over ``duration_s``: tens of milliseconds a run."""
    case = short_case(duration_s, **sim)
    case["simulation"].update(axial_modes=2, lateral_modes=2)
    return case


def _sweep(rpm: list[float], **sim) -> dict:
    return {"case": _tiny(**sim), "grid": {"rotary_speed_rpm": rpm}}


def _only_error(response, status: int) -> dict:
    assert response.status_code == status, response.text
    (item,) = response.json()["detail"]
    return item


def _wait(api: httpx.Client, job_id: str, statuses: set[str], timeout_s: float) -> dict:
    deadline = time.monotonic() + timeout_s
    while time.monotonic() < deadline:
        job = api.get(f"/v1/jobs/{job_id}").json()
        if job["status"] in statuses:
            return job
        time.sleep(0.1)
    raise AssertionError(f"job {job_id} still {job['status']} after {timeout_s} s")


def _seconds(later: str, earlier: str) -> float:
    return (datetime.fromisoformat(later) - datetime.fromisoformat(earlier)).total_seconds()


def _group_rss_mib(pgid: int) -> float:
    """The resident memory of every process of group ``pgid``, MiB."""
    total_kib = 0
    for pid in group_members(pgid):
        try:
            status = Path(f"/proc/{pid}/status").read_text()
        except OSError:
            continue
        total_kib += next(
            (int(line.split()[1]) for line in status.splitlines() if line.startswith("VmRSS:")), 0
        )
    return total_kib / 1024


@pytest.fixture(scope="module")
def sweep_result() -> dict:
    """A real result of a one-point sweep of the tiny case."""
    return run_sweep(SweepRequest.model_validate(_sweep([50.0])), Serial()).to_dict()


def _big(result: dict, points: int) -> dict:
    """``result``'s point repeated over ``points`` rotary speeds: a big valid sweep result
    (1.4 kB a point)."""
    rpm = [40.0 + 0.01 * i for i in range(points)]
    point = result["points"][0]
    return {
        **copy.deepcopy(result),
        "grid": {"rotary_speed_rpm": rpm},
        "points": [{**point, "inputs": {"rotary_speed_rpm": r}} for r in rpm],
        "work": {**result["work"], "points": points},
    }


def _server(tmp_path_factory, name: str, **options) -> Server:
    """A Server on a SQLite file in a new folder ``name``; ``database`` is that file."""
    tmp = tmp_path_factory.mktemp(name)
    server = Server(tmp / "bha.db", tmp / "server.log", **options)
    server.database = tmp / "bha.db"
    return server


@pytest.fixture(scope="module")
def team(tmp_path_factory):
    """A real uvicorn with named clients and one worker, its retention cut to seconds."""
    server = _server(
        tmp_path_factory,
        "team",
        BHA_API_TOKENS=TOKENS,
        BHA_ANALYSIS_PROCESSES="1",
        BHA_POLL_INTERVAL_S="0.2",
        BHA_JOB_NICENESS="0",  # jobs not behind the other tests of a loaded machine
        BHA_SIMULATION_RETENTION_DAYS=str(1.0 / 86400),  # 1 s
        BHA_PURGE_INTERVAL_S="0.3",
    )
    yield server
    server.stop()


@pytest.fixture(scope="module")
def team_api(team):
    """An HTTP client per name of TOKENS (and root, the admin)."""
    clients = {
        name: httpx.Client(
            base_url=team.base, headers={"Authorization": f"Bearer {name}-token"}, timeout=120
        )
        for name in (*NAMES, "root")
    }
    yield clients
    for api in clients.values():
        api.close()


@pytest.fixture(scope="module")
def loopback(tmp_path_factory):
    """`bha serve` without tokens, no workers, one analysis and one report process, a
    waiting room of 2, 12 connections, 2 s keep-alive, 2 integrators per model."""
    server = _server(
        tmp_path_factory,
        "loopback",
        serve=True,
        BHA_WORKERS="0",
        BHA_ANALYSIS_PROCESSES="1",
        BHA_REPORT_PROCESSES="1",
        BHA_MAX_WAITING_ANALYSES="2",
        BHA_BUSY_RETRY_AFTER_S="7",
        BHA_MAX_CONNECTIONS="12",
        BHA_KEEP_ALIVE_TIMEOUT_S="2",
        BHA_MAX_INTEGRATORS_PER_MODEL="2",
    )
    server.api = httpx.Client(base_url=server.base, timeout=120)
    yield server
    server.api.close()
    server.stop()


# 1. Jobs have no time limit, and the queue is one FIFO for everyone.


@pytest.mark.parametrize(
    ("field", "value"), [("absolute_tolerance", 1e-300), ("max_steps_per_sample", 10_000_000)]
)
def test_unbounded_work_is_refused_naming_the_field(team_api, field, value):
    mallory = team_api["mallory"]
    before = mallory.get("/v1/jobs").json()["total"]
    case = _tiny(**{field: value})
    optimize = {**optimize_request(), "case": case}
    for path, body, loc in (
        ("/v1/simulate", case, ["body", "simulation", field]),
        ("/v1/sweeps", {**_sweep([50.0]), "case": case}, ["body", "case", "simulation", field]),
        ("/v1/optimize", optimize, ["body", "case", "simulation", field]),
    ):
        for _ in range(3):
            assert _only_error(mallory.post(path, json=body), 422)["loc"] == loc
    grid = {"rotary_speed_rpm": [40.0 + i for i in range(101)], "weight_on_bit_n": [1e5] * 100}
    too_many = mallory.post("/v1/sweeps", json={"case": _tiny(), "grid": grid})
    assert _only_error(too_many, 422)["loc"] == ["body", "grid"]
    optimize["case"] = _tiny()
    optimize["options"].update(starts=64, max_iterations=1000)
    refused = mallory.post("/v1/optimize", json=optimize)
    assert _only_error(refused, 422)["loc"] == ["body", "options", "max_iterations"]
    assert mallory.get("/v1/jobs").json()["total"] == before  # nothing queued


def _huge_sweep(n: int) -> dict:
    """10 000 points, the most a sweep may have: hours of work on one worker."""
    grid = {
        "rotary_speed_rpm": [40.0 + 0.5 * i + 0.001 * n for i in range(100)],
        "weight_on_bit_n": [50e3 + 1e3 * i for i in range(100)],
    }
    return {"case": _tiny(), "grid": grid}


def test_a_10000_point_sweep_times_out_and_another_client_runs_next(server_factory):
    """Mallory floods the queue with the biggest sweeps allowed: her own queue fills (429),
    each runs to the service's deadline (3 s here: timed_out with its points), and alice's
    first job runs right after mallory's running one, not after mallory's queue."""
    server = server_factory(
        BHA_API_TOKENS=TOKENS,
        BHA_POLL_INTERVAL_S="0.2",
        BHA_SWEEP_TIME_LIMIT_S="3",
        BHA_DEADLINE_GRACE_S="3",
        BHA_MAX_QUEUED_JOBS_PER_OWNER="3",
        BHA_QUEUE_RETRY_AFTER_S="9",
    )
    mallory, alice = (
        httpx.Client(base_url=server.base, headers={"Authorization": f"Bearer {name}-token"})
        for name in ("mallory", "alice")
    )
    with mallory, alice:
        accepted, refused = [], None
        for n in range(8):
            response = mallory.post("/v1/sweeps", json=_huge_sweep(n))
            if response.status_code == 429:
                refused = response
                break
            assert response.status_code == 202, response.text
            accepted.append(response.json()["id"])
        assert refused is not None and len(accepted) in (3, 4), accepted  # 3 queued, 1 running
        assert refused.headers["Retry-After"] == "9"
        assert _only_error(refused, 429)["loc"] == ["queue"]

        mine = alice.post("/v1/sweeps", json=_sweep([50.0])).json()
        assert mine["status"] == "queued", mine
        started = _wait(alice, mine["id"], {"running", *FINISHED}, timeout_s=60)
        floods = [mallory.get(f"/v1/jobs/{i}").json() for i in accepted]
        first, rest = floods[0], floods[1:]
        assert first["status"] == "timed_out" and first["started_at"] < started["started_at"]
        assert first["error"].startswith("time limit of 3 s reached")
        assert _seconds(first["finished_at"], first["started_at"]) < 3 + 3 + 2  # limit, grace
        work = first["result"]["work"]
        assert work["points"] == 10_000 and work["not_run"] > 0
        # alice's first, then mallory's next (which may have started since alice's finished)
        assert all(j["started_at"] is None or j["started_at"] > started["started_at"] for j in rest)


# 2. A cached re-post copies the result outside the queue limit; listings decode results.


def test_reposting_a_big_result_stores_references_within_the_queue_limit(make_client, sweep_result):
    client = make_client(max_queued_jobs_per_owner=2)
    engine = client.app.state.engine
    sweep = _sweep([50.0])
    first = client.post("/v1/sweeps", json=sweep).json()
    big = _big(sweep_result, 300)
    result_bytes = len(json.dumps(big))
    assert result_bytes > 400_000
    assert store.finish(engine, store.claim_next(engine), big)
    before = client.get("/healthz").json()["database_bytes"]
    for _ in range(50):
        again = client.post("/v1/sweeps", json=sweep)
        assert again.status_code == 202 and again.json()["cached_from"] == first["id"]
        assert len(again.content) < 2000 and "result" not in again.json()  # a reference
    grown = client.get("/healthz").json()["database_bytes"] - before
    assert grown < 2 * result_bytes, grown  # 50 copies: 50 x result_bytes
    for rpm in (60.0, 70.0):  # the client's queue fills: a cached answer is refused too
        assert client.post("/v1/sweeps", json=_sweep([rpm])).status_code == 202
    full = client.post("/v1/sweeps", json=sweep)
    assert _only_error(full, 429)["loc"] == ["queue"]


def test_listing_500_jobs_never_loads_a_result(make_client, sweep_result):
    import tracemalloc

    client = make_client(max_queued_jobs_per_owner=100)
    engine = client.app.state.engine
    big = _big(sweep_result, 700)
    for n in range(8):  # 8 jobs of their own ~1 MB results
        client.post("/v1/sweeps", json=_sweep([50.0 + n]))
        assert store.finish(engine, store.claim_next(engine), big)
    tracemalloc.start()
    try:
        tracemalloc.reset_peak()
        page = client.get("/v1/jobs?limit=500")
        peak = tracemalloc.get_traced_memory()[1]
    finally:
        tracemalloc.stop()
    assert page.status_code == 200 and page.json()["total"] == 8
    assert all("result" not in item for item in page.json()["items"])
    assert len(page.content) < 8 * 2000 and peak < len(json.dumps(big)), peak


# 3. Analysis processes keep an integrator per output grid (duration_s) forever.


def test_varying_duration_does_not_grow_the_analysis_process(loopback):
    """12 simulations, each over its own duration at 20 kHz output (a new IDAS integrator
    of ~5 MB each): the analysis process keeps 2 (BHA_MAX_INTEGRATORS_PER_MODEL), so
    after the first few the service's memory stays put (unbounded: +40 MB)."""
    api = loopback.api
    rss = []
    for n in range(12):
        case = short_case(0.3 + 0.01 * n, output_sample_rate_hz=20_000.0)
        assert api.post("/v1/simulate", json=case).status_code == 200
        rss.append(_group_rss_mib(loopback.process.pid))
    assert max(rss[4:]) - rss[3] < 20.0, rss


# 4. No job ownership.


ALICE_SWEEP = _sweep([80.0])


@pytest.fixture(scope="module")
def alice_sweep(team_api) -> dict:
    """A succeeded sweep job of alice's on the team server (ALICE_SWEEP)."""
    alice = team_api["alice"]
    job = _wait(alice, alice.post("/v1/sweeps", json=ALICE_SWEEP).json()["id"], FINISHED, 60)
    assert job["status"] == "succeeded", job
    return job


def test_a_client_cannot_list_read_report_cancel_or_reuse_another_s_jobs(team_api, alice_sweep):
    alice, bob, root = team_api["alice"], team_api["bob"], team_api["root"]
    sweep, theirs = ALICE_SWEEP, alice_sweep
    missing = bob.get(f"/v1/jobs/{NO_JOB}").json()["detail"][0]
    guesses = [secrets.token_hex(16) for _ in range(10)]
    for job_id in [theirs["id"], *guesses]:
        for method, path in (
            ("GET", f"/v1/jobs/{job_id}"),
            ("GET", f"/v1/jobs/{job_id}/report"),
            ("DELETE", f"/v1/jobs/{job_id}"),
        ):
            item = _only_error(bob.request(method, path), 404)
            assert item == {**missing, "msg": f"no job {job_id!r}"}  # as for no job at all
    assert bob.get("/v1/jobs?limit=500").json()["total"] == 0
    assert _only_error(bob.get("/v1/jobs?owner=alice"), 403)["loc"] == ["query", "owner"]
    same = bob.post("/v1/sweeps", json=sweep).json()  # the cache tells bob nothing of alice's
    assert same["cached_from"] is None and same["status"] in ("queued", "running")
    assert bob.delete(f"/v1/jobs/{same['id']}").status_code in (200, 202)
    assert alice.get(f"/v1/jobs/{theirs['id']}").json()["status"] == "succeeded"
    owners = {j["owner"] for j in root.get("/v1/jobs?limit=500").json()["items"]}
    assert {"alice", "bob"} <= owners  # the admin sees everyone's
    _wait(bob, same["id"], FINISHED, timeout_s=20)


# 5. Anonymous mode: text/plain bodies, no Host check, --host 0.0.0.0, silent settings.

SIMPLE_TYPES = ("text/plain", "application/x-www-form-urlencoded", "multipart/form-data")


def test_a_web_page_cannot_post_to_loopback(loopback):
    """The POSTs a page may send without a CORS preflight (simple content types)."""
    api = loopback.api
    before = api.get("/v1/jobs").json()["total"]
    for path, body in (
        ("/v1/simulate", _tiny()),
        ("/v1/modes", _tiny()),
        ("/v1/optimize", optimize_request()),
        ("/v1/sweeps", _sweep([50.0])),
        ("/v1/cases/import", {"tubular": "<x/>", "well": {}}),
    ):
        for content_type in SIMPLE_TYPES:
            response = api.post(
                path, content=json.dumps(body), headers={"Content-Type": content_type}
            )
            item = _only_error(response, 415)
            assert item["loc"] == ["header", "Content-Type"], (path, content_type)
    assert api.get("/v1/jobs").json()["total"] == before  # nothing queued or kept


def test_a_rebound_dns_name_is_misdirected(loopback):
    api = loopback.api
    for host in ("evil.example", f"evil.example:{loopback.port}", "127.0.0.1.evil.example", ""):
        for method, path in (("GET", "/v1/jobs"), ("POST", "/v1/sweeps"), ("GET", "/healthz")):
            response = api.request(method, path, headers={"Host": host}, json=_sweep([50.0]))
            assert _only_error(response, 421)["loc"] == ["header", "Host"], host
    assert api.get("/v1/jobs", headers={"Host": f"localhost:{loopback.port}"}).status_code == 200


def test_peers_beyond_loopback_are_refused(make_client):
    """`uvicorn service.app:app --host 0.0.0.0` without tokens: the app itself answers
    loopback peers only (the real bind: tests/service/test_anonymous.py)."""
    for peer in ("192.0.2.7", "10.0.0.5", "::ffff:192.0.2.7", "2001:db8::1"):
        client = make_client(peer=peer)
        for method, path in (("GET", "/v1/jobs"), ("POST", "/v1/sweeps"), ("GET", "/healthz")):
            response = client.request(method, path, json=_sweep([50.0]))
            assert _only_error(response, 403)["loc"] == ["client"], peer


def test_blank_tokens_or_a_misspelt_variable_stop_uvicorn(tmp_path):
    """`BHA_API_TOKENS=","` once turned auth off, a misspelt `BHA_API_TOKEN` was ignored:
    plain uvicorn now stops at start with one line naming the variable (exit 2), and
    the token not shown."""
    runs = {}
    for env, words in (
        ({"BHA_API_TOKENS": ","}, "BHA_API_TOKENS: no token, only blank entries"),
        (
            {"BHA_API_TOKEN": "s3cret-token"},
            "BHA_API_TOKEN: not a setting of this service; did you mean BHA_API_TOKENS?",
        ),
    ):
        port = free_port()
        command = [sys.executable, "-m", "uvicorn", "service.app:app", "--port", str(port)]
        environment = {**os.environ, "BHA_DATABASE_URL": f"sqlite:///{tmp_path}/bha.db", **env}
        process = subprocess.Popen(
            command,
            cwd=ROOT,
            env=environment,
            stdout=subprocess.PIPE,
            stderr=subprocess.STDOUT,
            text=True,
        )
        runs[words] = (process, port)
    for words, (process, port) in runs.items():
        output, _ = process.communicate(timeout=60)
        assert process.returncode == 2 and output.startswith(f"bha: {words}"), output[-2000:]
        assert output.count("\n") == 1 and "s3cret" not in output  # one line, no token
        with pytest.raises(OSError):
            socket.create_connection(("127.0.0.1", port), timeout=1).close()


# 6. A failed heartbeat, progress or final write kills a job or loses it; /healthz checks nothing.


def test_a_locked_database_neither_kills_a_job_nor_loses_its_result(make_client, tmp_path):
    """Another connection holds the write lock for the whole run: every heartbeat, progress
    and final write fails (the busy timeout cut to 50 ms, retries to 0.3 s). The job runs
    to its end, its outcome waits on disk and is served once the lock is gone."""
    client = make_client()
    submitted = client.post("/v1/sweeps", json=_sweep([50.0, 60.0]))
    settings = client.app.state.settings.model_copy(
        update={"poll_interval_s": 0.1, "store_retry_s": 0.3, "job_niceness": 0}
    )
    engine = store.connect(settings.database_url)
    try:
        _impatient(engine)
        job = store.claim_next(engine)
        locker = _lock(tmp_path)
        outcome = run_job(engine, job, settings, lambda: False)
        assert outcome.startswith("succeeded") and "kept in" in outcome, outcome
        assert client.get(submitted.headers["Location"]).json()["status"] == "running"
        locker.execute("COMMIT")
        locker.close()
        assert spool.replay(engine, settings.spool_path()) == 1
    finally:
        engine.dispose()
    done = client.get(submitted.headers["Location"]).json()
    assert done["status"] == "succeeded" and len(done["result"]["points"]) == 2


def test_healthz_is_503_while_the_database_file_is_away(make_client, tmp_path):
    client = make_client(database_url=f"sqlite:///{tmp_path}/db/jobs.db")
    assert client.get("/healthz").json()["database_bytes"] > 0
    (tmp_path / "db").rename(tmp_path / "away")
    client.app.state.engine.dispose()  # its next connection opens the file anew
    for _ in range(3):
        item = _only_error(client.get("/healthz"), 503)
        assert item["loc"] == ["database"] and item["type"] == "database_unavailable"
    (tmp_path / "away").rename(tmp_path / "db")
    assert client.get("/healthz").status_code == 200


# 7. Cancelling a sweep, or stopping the service during one, leaves its pool running.


def _running_sweep(server) -> tuple[str, int, list[int]]:
    """A 10 000-point sweep once its pool is up: its id, process group and pool."""
    status, _, job = server.call("POST", "/v1/sweeps", _huge_sweep(0))
    assert status == 202, job
    pgid = _job_group(_worker_of(server.process.pid))
    return job["id"], pgid, _pool_workers(pgid)


def test_a_cancel_storm_and_a_stop_leave_no_process_of_a_sweep(server_factory):
    server = server_factory(BHA_POLL_INTERVAL_S="0.2", BHA_JOB_NICENESS="0")
    job_id, pgid, pool = _running_sweep(server)
    codes = [server.call("DELETE", f"/v1/jobs/{job_id}")[0] for _ in range(10)]
    assert codes[0] == 202 and set(codes) <= {200, 202, 404}, codes  # cancelled, then deleted
    assert len(pool) == 2 and _gone_within([pgid, *pool], pgid, 6.0), group_members(pgid)
    _, pgid, pool = _running_sweep(server)
    server.stop()  # SIGTERM during the sweep
    assert len(pool) == 2 and _gone_within([pgid, *pool], pgid, 6.0), group_members(pgid)


# 8. Reports render in the API process's threads: they stall simulate and differ.


def test_big_sweep_reports_render_apart_and_alike(loopback, sweep_result):
    api = loopback.api
    job = api.post("/v1/sweeps", json=_sweep([55.0])).json()  # stays queued: no workers
    engine = store.connect(f"sqlite:///{loopback.database}")
    try:
        claimed = store.claim_next(engine)
        assert claimed.id == job["id"] and store.finish(engine, claimed, _big(sweep_result, 50))
    finally:
        engine.dispose()
    assert api.post("/v1/simulate", json=_tiny()).status_code == 200  # the analysis is up
    report = f"/v1/jobs/{job['id']}/report?format=pdf"
    with ThreadPoolExecutor(3) as threads:
        renders = [threads.submit(api.get, report) for _ in range(3)]
        time.sleep(0.5)
        latencies = []
        for _ in range(4):
            start = time.monotonic()
            assert api.post("/v1/simulate", json=_tiny()).status_code == 200
            latencies.append(time.monotonic() - start)
        pending = sum(not r.done() for r in renders)
        bodies = [r.result(timeout=120) for r in renders]
    assert all(b.status_code == 200 and b.content.startswith(b"%PDF") for b in bodies)
    assert len({b.content for b in bodies}) == 1  # the same bytes every time
    assert pending >= 1 and max(latencies) < 5.0, (pending, latencies)


# 9. Requests waiting for an analysis queue without bound; uvicorn has no connection limit.


def test_requests_beyond_the_waiting_room_or_the_connection_limit_are_503(loopback):
    """8 concurrent modes requests of a structure not built yet (one runs, 2 wait, the rest
    503 with Retry-After); 12 idle connections fill BHA_MAX_CONNECTIONS (uvicorn's 503);
    a kept-alive connection is closed after BHA_KEEP_ALIVE_TIMEOUT_S."""
    case = short_case(0.05)
    case["simulation"].update(axial_modes=5, lateral_modes=7)  # seconds to build

    def modes(_):
        with httpx.Client(base_url=loopback.base, timeout=120) as own:
            return own.post("/v1/modes", json=case)

    with ThreadPoolExecutor(8) as threads:
        answers = list(threads.map(modes, range(8)))
    codes = sorted(a.status_code for a in answers)
    assert codes.count(200) >= 1 and codes.count(503) >= 3 and set(codes) == {200, 503}, codes
    for busy in (a for a in answers if a.status_code == 503):
        assert busy.headers["Retry-After"] == "7"
        assert _only_error(busy, 503)["loc"] == ["queue"]

    idle = [socket.create_connection(("127.0.0.1", loopback.port)) for _ in range(12)]
    try:
        time.sleep(0.2)
        with httpx.Client(base_url=loopback.base, timeout=30) as fresh:
            assert _only_error(fresh.get("/healthz"), 503)["type"] == "connection_limit"
    finally:
        for sock in idle:
            sock.close()
    time.sleep(0.2)
    with socket.create_connection(("127.0.0.1", loopback.port), timeout=10) as kept:
        kept.sendall(b"GET /healthz HTTP/1.1\r\nHost: 127.0.0.1\r\n\r\n")
        assert kept.recv(65536).startswith(b"HTTP/1.1 200")
        start = time.monotonic()
        while kept.recv(65536):  # the rest of the response, then the server's close
            pass
        assert 1.0 < time.monotonic() - start < 6.0


# 10. Plain-text 500s: huge integers, deep nesting, a mathtext case name.

BODIES = (
    b'{"name": ' + b"1" * 5000 + b"}",
    b"[" * 1000 + b"]" * 1000,
    b'{"a": ' * 1000 + b"1" + b"}" * 1000,
)


def test_undecodable_bodies_are_422_and_a_mathtext_name_reports(loopback):
    api = loopback.api
    for path in ("/v1/simulate", "/v1/modes", "/v1/optimize", "/v1/sweeps", "/v1/cases/import"):
        for body in BODIES:
            response = api.post(path, content=body, headers={"Content-Type": "application/json"})
            item = _only_error(response, 422)
            assert item["loc"] == ["body"] and item["msg"].startswith("invalid JSON"), path
    case = _tiny()
    case["name"] = "$" + "{" * 50 + "x" + "}" * 50 + "$"
    simulated = api.post("/v1/simulate", json=case)
    assert simulated.status_code == 200, simulated.text
    for _ in range(2):  # for good, once: not any more
        report = api.get(simulated.headers["Content-Location"] + "/report")
        assert report.status_code == 200 and case["name"] in report.text


# 11. The result cache ignores the code version: a model fix keeps serving old results.


def _set_version(database: Path, request_sha256: str, old: str, new: str) -> None:
    engine = store.connect(f"sqlite:///{database}")
    try:
        with engine.begin() as conn:
            rows = (store.jobs.c.request_sha256 == request_sha256, store.jobs.c.version == old)
            conn.execute(store.jobs.update().where(*rows).values(version=new))
    finally:
        engine.dispose()


def test_a_result_of_older_code_is_not_served(team, team_api, alice_sweep):
    """alice's succeeded sweep answers her identical request, but not with ?cache=false,
    and no more once it is marked as computed by older code (as before a model fix): the
    request is queued and a worker runs it rather than answering it from the old result."""
    alice = team_api["alice"]
    hit = alice.post("/v1/sweeps", json=ALICE_SWEEP).json()
    assert hit["status"] == "succeeded" and hit["cached_from"] == alice_sweep["id"]
    fresh = alice.post("/v1/sweeps?cache=false", json=ALICE_SWEEP).json()
    assert fresh["cached_from"] is None and fresh["status"] in ("queued", "running")
    assert alice.delete(f"/v1/jobs/{fresh['id']}").status_code in (200, 202)
    _wait(alice, fresh["id"], FINISHED, timeout_s=20)
    engine = store.connect(f"sqlite:///{team.database}")
    version = store.get_summary(engine, alice_sweep["id"]).version  # code and how it runs
    engine.dispose()
    assert version.startswith(code_version())
    _set_version(team.database, alice_sweep["request_sha256"], version, "src-0000000000000000")
    try:
        again = alice.post("/v1/sweeps", json=ALICE_SWEEP).json()
        assert again["cached_from"] is None and again["status"] in ("queued", "running")
        running = _wait(alice, again["id"], {"running", *FINISHED}, timeout_s=30)
        assert running["status"] == "running" and running["cached_from"] is None  # run afresh
        assert alice.delete(f"/v1/jobs/{again['id']}").status_code == 202
        _wait(alice, again["id"], FINISHED, timeout_s=20)
    finally:
        _set_version(team.database, alice_sweep["request_sha256"], "src-0000000000000000", version)


# 12. Nothing is ever deleted: every simulate keeps its row.


def _used_bytes(database: Path) -> int:
    """The bytes of the database's pages in use (its size less its free pages)."""
    with sqlite3.connect(database) as conn:
        pages, free = (
            conn.execute(f"PRAGMA {p}").fetchone()[0] for p in ("page_count", "freelist_count")
        )
        return (pages - free) * conn.execute("PRAGMA page_size").fetchone()[0]


def test_kept_simulations_expire_and_the_database_stops_growing(team, team_api):
    """Kept for 1 s here (BHA_SIMULATION_RETENTION_DAYS), purged every 0.3 s: each round
    of 10 simulations is deleted, and the next one reuses its pages."""
    carol = team_api["carol"]
    kept = carol.post("/v1/simulate", json=_tiny()).headers["Content-Location"]
    deleted = carol.delete(kept)
    assert deleted.status_code == 200 and deleted.json()["status"] == "succeeded"
    assert carol.get(kept).status_code == 404
    used, sizes = [_used_bytes(team.database)], []
    for _ in range(2):
        for n in range(10):
            assert carol.post("/v1/simulate", json=_tiny(0.01 + 0.001 * n)).status_code == 200
        sizes.append(carol.get("/healthz").json()["database_bytes"])
        used.append(_used_bytes(team.database))
        deadline = time.monotonic() + 20
        while carol.get("/v1/jobs").json()["total"] and time.monotonic() < deadline:
            time.sleep(0.2)
        assert carol.get("/v1/jobs").json()["total"] == 0  # all purged
        used.append(_used_bytes(team.database))
    assert used[1] - used[0] > 10 * 20_000, used  # a round's rows
    assert used[2] - used[0] < 100_000 and used[4] - used[0] < 100_000, used  # gone again
    assert sizes[1] - sizes[0] < 100_000, sizes  # the second round reused the first's pages
