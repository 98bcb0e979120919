"""The service as deployed: a real uvicorn process on loopback, worker processes, SQLite.

Jobs survive a restart: the server is stopped with jobs queued and running, started again
on the same database, and every job still ends succeeded.
"""

from __future__ import annotations

import json
import os
import signal
import socket
import subprocess
import sys
import time
import urllib.error
import urllib.request
from pathlib import Path

import pytest

from tests.optimizer.requests import short_case
from tests.service.conftest import optimize_request

ROOT = Path(__file__).resolve().parents[2]
JOB_TIMEOUT_S = 240.0


def _free_port() -> int:
    with socket.socket() as sock:
        sock.bind(("127.0.0.1", 0))
        return sock.getsockname()[1]


class Server:
    """`python -m uvicorn service.app:app` on a free port, on the given database."""

    def __init__(self, database: Path, log: Path) -> None:
        self.port = _free_port()
        self.base = f"http://127.0.0.1:{self.port}"
        env = {**os.environ, "BHA_DATABASE_URL": f"sqlite:///{database}", "BHA_WORKERS": "1"}
        self.log = log.open("ab")
        self.process = subprocess.Popen(
            [sys.executable, "-m", "uvicorn", "service.app:app", "--port", str(self.port)],
            cwd=ROOT,
            env=env,
            stdout=self.log,
            stderr=subprocess.STDOUT,
        )
        deadline = time.monotonic() + 60
        while time.monotonic() < deadline:
            if self.process.poll() is not None:
                raise RuntimeError(f"server exited: {log.read_text()[-3000:]}")
            try:
                if self.call("GET", "/healthz")[0] == 200:
                    return
            except OSError:
                time.sleep(0.2)
        raise RuntimeError("server did not answer /healthz within 60 s")

    def call(self, method: str, path: str, body: dict | None = None) -> tuple[int, dict, dict]:
        data = None if body is None else json.dumps(body).encode()
        request = urllib.request.Request(self.base + path, data=data, method=method)
        request.add_header("Content-Type", "application/json")
        try:
            with urllib.request.urlopen(request, timeout=120) as response:
                return response.status, dict(response.headers), json.loads(response.read())
        except urllib.error.HTTPError as exc:
            return exc.code, dict(exc.headers), json.loads(exc.read())

    def job(self, job_id: str) -> dict:
        status, _, doc = self.call("GET", f"/v1/jobs/{job_id}")
        assert status == 200, doc
        return doc

    def wait(self, job_id: str, statuses: set[str], timeout_s: float = JOB_TIMEOUT_S) -> dict:
        deadline = time.monotonic() + timeout_s
        while time.monotonic() < deadline:
            doc = self.job(job_id)
            if doc["status"] in statuses:
                return doc
            time.sleep(0.2)
        raise AssertionError(f"job {job_id} still {doc['status']} after {timeout_s} s")

    def stop(self) -> int:
        """SIGTERM (graceful: running jobs go back to the queue), SIGKILL if it hangs."""
        if self.process.poll() is None:
            self.process.send_signal(signal.SIGTERM)
            try:
                self.process.wait(30)
            except subprocess.TimeoutExpired:
                self.process.kill()
                self.process.wait(10)
        self.log.close()
        return self.process.returncode


@pytest.fixture
def server_factory(tmp_path):
    servers: list[Server] = []

    def start() -> Server:
        servers.append(Server(tmp_path / "bha.db", tmp_path / "server.log"))
        return servers[-1]

    yield start
    for server in servers:
        server.stop()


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
    assert first["result"]["status"] in ("optimal", "max_iterations", "infeasible")
    assert first["progress"]["fraction"] == 1.0 and first["finished_at"] >= first["started_at"]
    assert first["attempts"] == 1 and first["cached_from"] is None  # handed back at the stop
    assert second["status"] == "succeeded" and second["cached_from"] == first["id"]
    assert second["result"] == first["result"]
    _, _, page = server.call("GET", "/v1/jobs?limit=10")
    assert page["total"] == 3  # nothing dropped

    # The identical request is now answered at once; a finished job cannot be cancelled.
    status, _, hit = server.call("POST", "/v1/optimize", optimize_request(1, 1))
    assert status == 202 and hit["status"] == "succeeded" and hit["cached_from"] == first["id"]
    status, _, body = server.call("DELETE", f"/v1/jobs/{first['id']}")
    assert status == 409 and body["detail"][0]["loc"] == ["path", "job_id"]
