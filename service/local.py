"""The service as a child process on loopback: `python -m uvicorn service.app:app` on a
free port, called over HTTP with the standard library (benchmarks and tests)."""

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

ROOT = Path(__file__).resolve().parents[1]  # the project: the server's working folder
JOB_TIMEOUT_S = 240.0


def free_port() -> int:
    """A TCP port free on 127.0.0.1 now."""
    with socket.socket() as sock:
        sock.bind(("127.0.0.1", 0))
        return sock.getsockname()[1]


def end_process(process: subprocess.Popen, signal_number: int) -> None:
    """Send ``signal_number`` and wait up to 30 s for the process to end; SIGKILL it if it
    hangs."""
    process.send_signal(signal_number)
    try:
        process.wait(30)
    except subprocess.TimeoutExpired:
        process.kill()
        process.wait(10)


class Server:
    """`python -m uvicorn service.app:app` (with ``serve``: `bha serve`, uvicorn with the
    service's connection limits and timeouts) on a free port, on the given database (a
    SQLite file, or a store's URL), listening on ``host`` (loopback by default; it is
    always called on 127.0.0.1). Outcomes waiting for the database spool beside the log."""

    def __init__(
        self,
        database: Path | str,
        log: Path,
        host: str = "127.0.0.1",
        serve: bool = False,
        **env: str,
    ) -> None:
        self.port = free_port()
        self.base = f"http://127.0.0.1:{self.port}"
        env = {
            **os.environ,
            "BHA_DATABASE_URL": database if isinstance(database, str) else f"sqlite:///{database}",
            "BHA_WORKERS": "1",
            "BHA_SPOOL_DIR": str(log.parent / "spool"),
            **env,
        }
        self.log = log.open("ab")
        program = ["service.cli", "serve"] if serve else ["uvicorn", "service.app:app"]
        self.process = subprocess.Popen(
            [sys.executable, "-m", *program, "--host", host, "--port", str(self.port)],
            cwd=ROOT,
            env=env,
            stdout=self.log,
            stderr=subprocess.STDOUT,
            start_new_session=True,  # its own process group: kill_all reaches every child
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

    def kill_all(self) -> None:
        """SIGKILL the server and its workers (a crash of the whole machine); a running job's
        process group ends itself within a second of its worker (service/worker.py)."""
        os.killpg(self.process.pid, signal.SIGKILL)
        self.process.wait(10)

    def stop(self) -> int:
        """SIGTERM (graceful: running jobs go back to the queue), SIGKILL if it hangs."""
        if self.process.poll() is None:
            end_process(self.process, signal.SIGTERM)
        self.log.close()
        return self.process.returncode
