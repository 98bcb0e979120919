"""A job's processes end with it: a sweep job and its local pool form one process group,
ended whole on cancel and on a stop of the service; pool and job processes whose parent
died end themselves. Real processes throughout, read from /proc."""

from __future__ import annotations

import os
import signal
import time
from pathlib import Path

import pytest

from documents.requests.sweep import SweepRequest
from model.examples import short_case
from service import documents, store
from service.processes import group_members
from service.settings import Settings
from service.worker import WorkerPool

# 1000 points of a 1 s simulation: minutes of work, so the job is mid-run when it is ended
LONG_SWEEP = {
    "case": short_case(1.0),
    "grid": {
        "rotary_speed_rpm": [40.0 + i for i in range(50)],
        "weight_on_bit_n": [50e3 + 1e3 * i for i in range(20)],
    },
}


def _stat(pid: int) -> tuple[str, int, int] | None:
    """(state, parent pid, process group) of a process, None when it is gone."""
    try:
        text = Path(f"/proc/{pid}/stat").read_text()
    except OSError:
        return None
    state, ppid, pgrp = text.rpartition(")")[2].split()[:3]
    return state, int(ppid), int(pgrp)


def _alive(pid: int) -> bool:
    stat = _stat(pid)
    return stat is not None and stat[0] not in "ZX"  # a zombie has ended


def _pool_workers(pgid: int) -> list[int]:
    """The spawned pool processes of the job leading group ``pgid`` (not its resource
    tracker, the other child multiprocessing starts)."""
    found = []
    for pid in group_members(pgid):
        stat = _stat(pid)
        cmdline = Path(f"/proc/{pid}/cmdline").read_bytes() if stat else b""
        if stat and stat[1] == pgid and b"spawn_main" in cmdline:
            found.append(pid)
    return found


def _job_group(worker_pid: int, pool_size: int = 2, timeout_s: float = 60.0) -> int:
    """The process group of the job a worker runs, once its pool has ``pool_size`` processes."""
    deadline = time.monotonic() + timeout_s
    while time.monotonic() < deadline:
        for entry in Path("/proc").iterdir():
            stat = _stat(int(entry.name)) if entry.name.isdigit() else None
            if stat and stat[1] == worker_pid and stat[2] == int(entry.name):  # leads a group
                if len(_pool_workers(stat[2])) >= pool_size:
                    return stat[2]
        time.sleep(0.1)
    raise AssertionError(f"no job of worker {worker_pid} with a pool of {pool_size} processes")


def _worker_of(server_pid: int) -> int:
    """The pid of the (one) worker process of a live server: its spawned child other than
    the resource tracker."""
    deadline = time.monotonic() + 30.0
    while time.monotonic() < deadline:
        for entry in Path("/proc").iterdir():
            stat = _stat(int(entry.name)) if entry.name.isdigit() else None
            if stat and stat[1] == server_pid and stat[0] not in "ZX":
                cmdline = (entry / "cmdline").read_bytes()
                if b"spawn_main" in cmdline and b"resource_tracker" not in cmdline:
                    return int(entry.name)
        time.sleep(0.1)
    raise AssertionError("the server started no worker")


def _gone_within(pids: list[int], pgid: int, timeout_s: float) -> bool:
    deadline = time.monotonic() + timeout_s
    while time.monotonic() < deadline:
        if not group_members(pgid) and not any(_alive(pid) for pid in pids):
            return True
        time.sleep(0.05)
    return False


def _running_sweep(server) -> tuple[str, int, list[int]]:
    """A long sweep submitted over HTTP, once it runs points: its id, process group, pool."""
    status, _, job = server.call("POST", "/v1/sweeps", LONG_SWEEP)
    assert status == 202, job
    pgid = _job_group(_worker_of(server.process.pid))
    deadline = time.monotonic() + 60.0
    while server.job(job["id"])["progress"]["done"] == 0 and time.monotonic() < deadline:
        time.sleep(0.1)
    pool = _pool_workers(pgid)
    assert len(pool) >= 2 and all(_alive(pid) for pid in [pgid, *pool])
    return job["id"], pgid, pool


def test_cancelling_a_sweep_ends_its_whole_process_group(server_factory):
    server = server_factory()
    job_id, pgid, pool = _running_sweep(server)
    status, _, _ = server.call("DELETE", f"/v1/jobs/{job_id}")
    assert status == 202
    assert server.wait(job_id, {"cancelled"}, timeout_s=10)["status"] == "cancelled"
    assert _gone_within([pgid, *pool], pgid, 5.0), group_members(pgid)


def test_stopping_the_service_ends_a_running_sweep_and_requeues_it(server_factory, tmp_path):
    server = server_factory()
    job_id, pgid, pool = _running_sweep(server)
    server.stop()  # SIGTERM: the lifespan stops the workers, each its running job
    assert _gone_within([pgid, *pool], pgid, 5.0), group_members(pgid)
    engine = store.connect(f"sqlite:///{tmp_path}/bha.db")
    assert store.get(engine, job_id).status == "queued"  # handed back for the next start
    engine.dispose()


@pytest.mark.parametrize("victim", ["worker", "job process"])
def test_processes_whose_parent_died_end_themselves(tmp_path, victim):
    """SIGKILL leaves no time to clean up: the job process ends its group when its worker
    is gone, and the pool processes exit when the job process is gone."""
    settings = Settings(database_url=f"sqlite:///{tmp_path}/jobs.db", poll_interval_s=0.1)
    engine = store.connect(settings.database_url)
    request = documents.canonical_json(SweepRequest.model_validate(LONG_SWEEP))
    store.create(engine, request, documents.request_sha256(request), kind="sweep")
    pool = WorkerPool(settings)
    pool.start()
    try:
        worker = pool.processes[0].pid
        pgid = _job_group(worker)
        members = [pgid, *_pool_workers(pgid)]
        os.kill(worker if victim == "worker" else pgid, signal.SIGKILL)
        assert _gone_within(members, pgid, 4.0), group_members(pgid)
    finally:
        pool.stop()
        engine.dispose()


def test_a_sweep_past_its_time_limit_ends_timed_out_with_its_finished_points(server_factory):
    """The job process returns its finished points at the deadline (the rest not_run), and
    the pool still running points is ended with its group."""
    sweep = {
        "case": short_case(0.2),
        "grid": {"rotary_speed_rpm": [40.0 + 0.1 * i for i in range(1000)]},
        "options": {"time_limit_s": 10.0},  # the pool's start and first points, not all
    }
    server = server_factory()
    status, _, job = server.call("POST", "/v1/sweeps", sweep)
    assert status == 202, job
    pgid = _job_group(_worker_of(server.process.pid))
    members = [pgid, *_pool_workers(pgid)]
    done = server.wait(job["id"], {"timed_out", "succeeded", "failed"}, timeout_s=30)
    assert done["status"] == "timed_out", done["error"]
    assert done["error"].startswith("time limit of 10 s reached")
    points, work = done["result"]["points"], done["result"]["work"]
    statuses = [p["status"] for p in points]
    assert len(points) == 1000 and work["not_run"] == statuses.count("not_run") > 0
    assert statuses.count("ok") == 1000 - work["not_run"] > 0, statuses
    assert _gone_within(members, pgid, 5.0), group_members(pgid)
    status, _, deleted = server.call("DELETE", f"/v1/jobs/{job['id']}")
    assert status == 200 and deleted["status"] == "timed_out"  # finished: deleted
    assert server.call("GET", f"/v1/jobs/{job['id']}")[0] == 404


def test_a_job_that_does_not_return_by_its_deadline_is_stopped(server_factory):
    """Past the time limit and its grace, the worker ends the job's process group; the job
    is timed_out without a result (here the optimizer is still building its model)."""
    from optimizer.examples import optimize_request

    server = server_factory(BHA_OPTIMIZE_TIME_LIMIT_S="1", BHA_DEADLINE_GRACE_S="0.5")
    status, _, job = server.call("POST", "/v1/optimize", optimize_request())
    assert status == 202, job
    pgid = _job_group(_worker_of(server.process.pid), pool_size=0)
    done = server.wait(job["id"], {"timed_out", "succeeded", "failed"}, timeout_s=30)
    assert done["status"] == "timed_out" and done["result"] is None
    assert "did not return its partial result within BHA_DEADLINE_GRACE_S" in done["error"]
    assert _gone_within([pgid], pgid, 5.0), group_members(pgid)
