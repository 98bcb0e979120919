"""uvicorn's HTTP/1.1 protocol (h11) with its own answers in the service's error shape,
{"detail": [{"loc": [...], "msg": "...", "type": "..."}]} (service/errors.py), where
uvicorn answers plain text:

- a request h11 cannot read (request line and headers over BHA_MAX_HEADER_BYTES, a bad
  request line or header, a bad Content-Length): 400 at ``request``;
- a request past BHA_MAX_CONNECTIONS (uvicorn's limit_concurrency, the same rule: as many
  connections open, or as many requests running): 503 at ``server``, connection_limit;
- a request still running when BHA_SHUTDOWN_TIMEOUT_S ends a stop (uvicorn cancels it and
  answered 500): 503 at ``server``, shutting_down, when it had not begun its answer.

`bha serve` runs it; `uvicorn service.app:app --http service.protocol:JsonErrorsProtocol`
does too. Left as uvicorn has them: plain `uvicorn service.app:app` (or `--http httptools`)
answers its own plain text; a connection closed idle (keep-alive timeout, stop) or one
whose request never completes gets no answer; a request h11 cannot read after the app
began its answer, or one a stop cancels then, ends with the connection closed.
"""

from __future__ import annotations

import asyncio
import json
import sys
from typing import Any

import h11
from uvicorn.protocols.http.h11_impl import DEFAULT_MAX_INCOMPLETE_EVENT_SIZE, H11Protocol

MAX_REASON = 200  # characters of h11's reason quoted (it may quote the request's bytes)


def error_body(loc: list[str], msg: str, kind: str) -> bytes:
    """The service's error body of one located message, as JSON bytes."""
    return json.dumps({"detail": [{"loc": loc, "msg": msg, "type": kind}]}).encode()


def _headers(body: bytes) -> list[tuple[bytes, bytes]]:
    return [
        (b"content-type", b"application/json"),
        (b"content-length", str(len(body)).encode()),
        (b"connection", b"close"),
    ]


async def _answer(send: Any, status: int, body: bytes) -> None:
    await send({"type": "http.response.start", "status": status, "headers": _headers(body)})
    await send({"type": "http.response.body", "body": body, "more_body": False})


class JsonErrorsProtocol(H11Protocol):
    """H11Protocol whose 400, connection-limit 503 and shutdown answers are JSON."""

    def __init__(self, *args: Any, **kwargs: Any) -> None:
        super().__init__(*args, **kwargs)
        # uvicorn's own check answers in plain text: this one, the same rule, in JSON.
        self.connection_limit = self.limit_concurrency
        self.limit_concurrency = None
        self.served = self.app
        self.app = self.guarded

    async def guarded(self, scope: Any, receive: Any, send: Any) -> None:
        """The app, unless the connection limit is reached; a request cancelled by a stop
        before its answer began is answered 503."""
        limit = self.connection_limit
        # the request's own task is among the tasks already (uvicorn counts before it)
        if limit is not None and (len(self.connections) >= limit or len(self.tasks) > limit):
            self.logger.warning("Exceeded concurrency limit.")
            msg = (
                f"the service serves {limit} connections and requests at once "
                "(BHA_MAX_CONNECTIONS) and has them; try again later"
            )
            await _answer(send, 503, error_body(["server"], msg, "connection_limit"))
            return
        started = False

        async def tracked(message: Any) -> None:
            nonlocal started
            started = started or message["type"] == "http.response.start"
            await send(message)

        try:
            await self.served(scope, receive, tracked)
        except asyncio.CancelledError:
            if not started:
                msg = (
                    "the service stopped before this request finished "
                    "(BHA_SHUTDOWN_TIMEOUT_S); send it again"
                )
                await _answer(send, 503, error_body(["server"], msg, "shutting_down"))
            raise

    def send_400_response(self, msg: str) -> None:
        """Answer a request h11 cannot read, and close. uvicorn calls this within its
        ``except h11.RemoteProtocolError``, which says why."""
        error = sys.exception()
        if getattr(error, "error_status_hint", None) == 431:  # h11's receive buffer is full
            size = self.config.h11_max_incomplete_event_size or DEFAULT_MAX_INCOMPLETE_EVENT_SIZE
            why = f"request line and headers over {size} bytes (BHA_MAX_HEADER_BYTES)"
        else:
            why = f"not a valid HTTP/1.1 request: {str(error or msg)[:MAX_REASON]}"
        body = error_body(["request"], why, "bad_request")
        events = (
            h11.Response(status_code=400, headers=_headers(body), reason=b"Bad Request"),
            h11.Data(data=body),
            h11.EndOfMessage(),
        )
        for event in events:
            self.transport.write(self.conn.send(event))
        self.transport.close()
