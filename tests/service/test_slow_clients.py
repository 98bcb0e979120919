"""Slow clients against a real `bha serve` (uvicorn, h11) on loopback: what its settings
bound and what they do not.

Bounded: a keep-alive connection idle after a response is closed after
BHA_KEEP_ALIVE_TIMEOUT_S; headers trickled past BHA_MAX_HEADER_BYTES are a 400; requests
still running BHA_SHUTDOWN_TIMEOUT_S after a stop signal (a body that never ends) are
cancelled and answered 503, so the service stops. Not bounded: uvicorn has no timeout for
a request's headers, nor for a connection that sends nothing, and such connections count
against BHA_MAX_CONNECTIONS (limit_concurrency): once the limit less one are held open,
every other request is answered 503 until they go (slowloris); docs/service.md says so and
what to put in front. Each of these answers is in the service's JSON error shape
(service/protocol.py)."""

from __future__ import annotations

import contextlib
import json
import os
import signal
import socket
import subprocess
import time
import urllib.error
import urllib.request
from collections.abc import Iterator
from pathlib import Path

from service.local import Server

LIMIT = 4  # BHA_MAX_CONNECTIONS
HALF_OPEN = b"GET /healthz HTTP/1.1\r\nHost: 127.0.0.1\r\n"  # no blank line: never ends


class Serve(Server):
    """`bha serve` on a free loopback port with no job workers, on a database in
    ``directory``, with the ``BHA_*`` variables given."""

    def __init__(self, directory: Path, **env: str) -> None:
        env = {"BHA_WORKERS": "0", **env}
        super().__init__(directory / "jobs.db", directory / "serve.log", serve=True, **env)

    def healthz(self) -> int | None:
        """The status of GET /healthz on a connection of its own; None: no connection."""
        url = f"http://127.0.0.1:{self.port}/healthz"
        try:
            with urllib.request.urlopen(url, timeout=10) as response:
                return response.status
        except urllib.error.HTTPError as exc:
            return exc.code
        except OSError:
            return None

    def connect(self, data: bytes = b"") -> socket.socket:
        sock = socket.create_connection(("127.0.0.1", self.port), timeout=10)
        sock.sendall(data)
        return sock

    def stop(self) -> float:
        """SIGTERM and the seconds until the process is gone (SIGKILL after 30)."""
        start = time.monotonic()
        if self.process.poll() is None:
            self.process.send_signal(signal.SIGTERM)
            try:
                self.process.wait(30)
            except subprocess.TimeoutExpired:
                os.killpg(self.process.pid, signal.SIGKILL)
                self.process.wait(10)
        self.log.close()
        return time.monotonic() - start


@contextlib.contextmanager
def _serving(directory: Path, **env: str) -> Iterator[Serve]:
    server = Serve(directory, **env)
    try:
        yield server
    finally:
        server.stop()


def _closed_within(sock: socket.socket, timeout_s: float) -> bool:
    """Whether the server closes ``sock`` within ``timeout_s`` (all it sends is read)."""
    sock.settimeout(timeout_s)
    try:
        while sock.recv(65536):
            pass
    except TimeoutError:
        return False
    return True


def _answer(sock: socket.socket) -> tuple[int, dict]:
    """The status and the error item of the one answer on ``sock``, read to the close."""
    data = b""
    with contextlib.suppress(ConnectionResetError):
        while chunk := sock.recv(65536):
            data += chunk
    head, _, body = data.partition(b"\r\n\r\n")
    assert b"content-type: application/json" in head.lower(), head
    (item,) = json.loads(body)["detail"]
    return int(head.split()[1]), item


def _refused(server: Serve) -> tuple[int, dict]:
    """The status and error item of GET /healthz on a connection of its own."""
    with server.connect(b"GET /healthz HTTP/1.1\r\nHost: 127.0.0.1\r\n\r\n") as sock:
        return _answer(sock)


def _answered_again(server: Serve) -> None:
    """Wait until the server has seen the test's earlier connections go."""
    deadline = time.monotonic() + 10
    while server.healthz() != 200:
        assert time.monotonic() < deadline
        time.sleep(0.1)


def test_what_bha_serve_bounds_for_slow_clients_and_what_it_does_not(tmp_path):
    env = {"BHA_MAX_CONNECTIONS": str(LIMIT), "BHA_KEEP_ALIVE_TIMEOUT_S": "1"}
    with _serving(tmp_path, BHA_MAX_HEADER_BYTES="2048", **env) as server:
        # An idle keep-alive connection is closed after the keep-alive timeout.
        idle = server.connect(HALF_OPEN + b"\r\n")
        start = time.monotonic()
        assert idle.recv(12) == b"HTTP/1.1 200"
        assert _closed_within(idle, 5.0) and 0.8 < time.monotonic() - start < 4.0
        idle.close()

        # Headers trickled past BHA_MAX_HEADER_BYTES: a 400, and the connection closed.
        big = server.connect(HALF_OPEN)
        with contextlib.suppress(BrokenPipeError, ConnectionResetError):
            for n in range(30):  # 30 lines of 100 bytes
                big.sendall(b"X-Drip-%02d: " % n + b"a" * 88 + b"\r\n")
                time.sleep(0.01)
        status, item = _answer(big)
        assert status == 400 and item["loc"] == ["request"] and item["type"] == "bad_request"
        assert item["msg"] == "request line and headers over 2048 bytes (BHA_MAX_HEADER_BYTES)"
        big.close()
        with server.connect(b"GET /healthz HTTP/1.1\r\nHost 127.0.0.1\r\n\r\n") as bad:
            status, item = _answer(bad)  # a header line without its colon
        assert status == 400 and item["msg"].startswith("not a valid HTTP/1.1 request: ")

        # Slow headers: held open with no timeout, and at the limit less one (the
        # request's own connection counts too) every other request is a 503.
        slow = [server.connect(HALF_OPEN) for _ in range(LIMIT - 2)]
        time.sleep(0.3)
        assert server.healthz() == 200
        slow.append(server.connect(HALF_OPEN))
        slow.append(server.connect())  # one that sends nothing at all
        time.sleep(0.3)
        status, item = _refused(server)
        assert status == 503 and item["loc"] == ["server"] and item["type"] == "connection_limit"
        assert f"serves {LIMIT} connections and requests at once" in item["msg"]
        time.sleep(2.5)  # past twice the keep-alive timeout
        for sock in slow[:-1]:
            sock.sendall(b"X-Still-There: yes\r\n")  # a slowloris goes on trickling
        assert not any(_closed_within(sock, 0.2) for sock in slow)
        assert server.healthz() == 503
        for sock in slow:
            sock.close()
        _answered_again(server)


def test_a_body_that_never_ends_does_not_hold_a_stop(tmp_path):
    with _serving(tmp_path, BHA_SHUTDOWN_TIMEOUT_S="2") as server:
        stuck = server.connect(
            b"POST /v1/simulate HTTP/1.1\r\nHost: 127.0.0.1\r\n"
            b"Content-Type: application/json\r\nContent-Length: 1000\r\n\r\n" + b'{"name'
        )
        time.sleep(0.5)  # the request runs, waiting for the rest of its body
        stop_s = server.stop()
        status, item = _answer(stuck)
        stuck.close()
    assert server.process.returncode is not None and 1.5 < stop_s < 15.0, stop_s
    assert status == 503 and item["loc"] == ["server"] and item["type"] == "shutting_down"
