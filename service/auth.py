"""Who calls the /v1 routes, and the rules of anonymous mode (no BHA_API_TOKENS).

With tokens, a call needs `Authorization: Bearer <token>` of a named client
(service/tokens.py): a client sees its own jobs, an admin everyone's. Without tokens every
caller is the anonymous admin, and the app answers only loopback peers (403) naming the
service by a loopback Host (421: DNS rebinding), unless BHA_ALLOW_ANONYMOUS. A body must be
of its route's media type (415), with tokens or without: without them, that is what keeps a
web page from posting (it cannot send JSON without a preflight).
"""

from __future__ import annotations

import ipaddress
import re
from collections.abc import Callable
from dataclasses import dataclass
from typing import Annotated, Any

from fastapi import Depends, Request
from fastapi.responses import JSONResponse
from fastapi.security import HTTPAuthorizationCredentials, HTTPBearer

from service import tokens
from service.errors import ApiError
from service.store import ANONYMOUS

_bearer = HTTPBearer(
    auto_error=False, description="A token of BHA_API_TOKENS or BHA_API_TOKENS_FILE, when set."
)
_HOST = re.compile(r"(?:\[(?P<v6>[0-9A-Fa-f:.]+)\]|(?P<name>[^:\[\]]+))(?::\d{1,5})?")


@dataclass(frozen=True)
class Client:
    """The caller: the owner of the jobs it submits; an admin sees and cancels all jobs."""

    name: str
    admin: bool

    @property
    def sees(self) -> str | None:
        """The owner of the jobs it may read and cancel (None: everyone's)."""
        return None if self.admin else self.name


def authenticate(
    request: Request,
    credentials: Annotated[HTTPAuthorizationCredentials | None, Depends(_bearer)],
) -> Client:
    """The client of the bearer token (401 without a known one); without tokens, anonymous."""
    known = request.app.state.settings.tokens()
    if not known:
        return Client(ANONYMOUS, admin=True)
    presented = credentials.credentials if credentials is not None else ""
    token = tokens.find(known, presented) if presented else None
    if token is None:
        msg = "wrong bearer token" if presented else "missing 'Authorization: Bearer <token>'"
        raise ApiError(
            401, ["header", "Authorization"], msg, "unauthorized", {"WWW-Authenticate": "Bearer"}
        )
    return Client(token.name, admin=token.role == "admin")


def media_types(*allowed: str) -> Callable[[Request], None]:
    """A dependency: a body's Content-Type must be one of ``allowed`` (415)."""

    def check(request: Request) -> None:
        given = request.headers.get("content-type", "").split(";")[0].strip().lower()
        if given not in allowed:
            raise ApiError(
                415,
                ["header", "Content-Type"],
                f"Content-Type {given or 'missing'}: {' or '.join(allowed)} expected",
                "unsupported_media_type",
            )

    return check


def loopback_name(host: str) -> bool:
    """A loopback address (127.0.0.0/8, ::1, IPv4-mapped too) or `localhost`."""
    if host.lower() == "localhost":
        return True
    try:
        address = ipaddress.ip_address(host)
    except ValueError:
        return False
    mapped = getattr(address, "ipv4_mapped", None)
    return address.is_loopback or (mapped is not None and mapped.is_loopback)


def _host_name(header: str) -> str:
    """The host name of a Host header, its port left out ('' when it is not one)."""
    match = _HOST.fullmatch(header.strip())
    return "" if match is None else (match["v6"] or match["name"]).lower()


def _loopback_host(header: str) -> bool:
    return loopback_name(_host_name(header))


def _refusal(status: int, loc: list[str], msg: str, kind: str) -> JSONResponse:
    return JSONResponse({"detail": [{"loc": loc, "msg": msg, "type": kind}]}, status_code=status)


class AllowedHosts:
    """ASGI middleware of BHA_ALLOWED_HOSTS: a Host naming neither loopback nor one of
    `hosts` is refused (421), so a DNS name rebound to this service's address is not
    answered."""

    def __init__(self, app: Any, hosts: tuple[str, ...]) -> None:
        self.app, self.hosts = app, {h.lower() for h in hosts}

    async def __call__(self, scope: dict, receive: Callable, send: Callable) -> None:
        if scope["type"] == "http":
            host = dict(scope["headers"]).get(b"host", b"").decode("latin-1")
            if not (_loopback_host(host) or _host_name(host) in self.hosts):
                refusal = _refusal(
                    421,
                    ["header", "Host"],
                    f"Host {host or 'missing'} is not one of BHA_ALLOWED_HOSTS",
                    "misdirected_host",
                )
                return await refusal(scope, receive, send)
        return await self.app(scope, receive, send)


class LoopbackOnly:
    """ASGI middleware of anonymous mode: loopback peers (403) under a loopback Host, or one
    of BHA_ALLOWED_HOSTS `hosts` (421)."""

    def __init__(self, app: Any, hosts: tuple[str, ...] = ()) -> None:
        self.app, self.hosts = app, {h.lower() for h in hosts}

    async def __call__(self, scope: dict, receive: Callable, send: Callable) -> None:
        if scope["type"] == "http":
            refusal = _refuse(scope, self.hosts)
            if refusal is not None:
                return await refusal(scope, receive, send)
        return await self.app(scope, receive, send)


def _refuse(scope: dict, hosts: set[str]) -> JSONResponse | None:
    peer = scope.get("client")  # None on a Unix socket: local
    if peer is not None and not loopback_name(peer[0]):
        return _refusal(
            403,
            ["client"],
            f"peer {peer[0]} is not on loopback: without BHA_API_TOKENS this service answers "
            "loopback peers only (set tokens, or BHA_ALLOW_ANONYMOUS)",
            "not_loopback",
        )
    host = dict(scope["headers"]).get(b"host", b"").decode("latin-1")
    if not (_loopback_host(host) or _host_name(host) in hosts):
        return _refusal(
            421,
            ["header", "Host"],
            f"Host {host or 'missing'}: without BHA_API_TOKENS this service answers to "
            "loopback names only (127.0.0.1, localhost, [::1], with a port)",
            "misdirected_host",
        )
    return None
