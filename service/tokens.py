"""Bearer tokens of named clients, kept only as SHA-256 hashes.

An entry is `name:token[:role]` (role `client`, the default, or `admin`) or a plain
`token`, whose client is named `token-` and the first 12 hex digits of the token's SHA-256
(stable across restarts and reorderings, and telling nothing of the token). Names are
letters, digits, `.`, `_` and `-` (up to 64; `anonymous` is the owner of jobs without a
token); tokens hold no `:`, `,` or white space.
"""

from __future__ import annotations

import hashlib
import hmac
import re
from collections.abc import Iterable
from dataclasses import dataclass
from typing import Literal

from service.store import ANONYMOUS

Role = Literal["client", "admin"]
ROLES: tuple[Role, ...] = ("client", "admin")

_NAME = re.compile(r"[A-Za-z0-9][A-Za-z0-9._-]{0,63}")
_TOKEN = re.compile(r"[^\s:,]+")


class TokenError(ValueError):
    """An entry that is no token; the text never holds the token itself."""


@dataclass(frozen=True)
class ApiToken:
    """A client's token: its name (the owner of its jobs), role and the token's SHA-256."""

    name: str
    role: Role
    sha256: str  # hex digest


def token_hash(token: str) -> str:
    """SHA-256 of the token's UTF-8 bytes, hex."""
    return hashlib.sha256(token.encode()).hexdigest()


def parse_entry(entry: str) -> ApiToken:
    """One `name:token[:role]` or plain `token` entry (surrounding blanks removed)."""
    parts = entry.strip().split(":")
    if len(parts) > 3:
        raise TokenError("more than name:token:role (a token holds no ':')")
    token = parts[1] if len(parts) > 1 else parts[0]
    if not _TOKEN.fullmatch(token):
        raise TokenError("an empty token, or one with white space")
    digest = token_hash(token)
    name = parts[0] if len(parts) > 1 else f"token-{digest[:12]}"
    if not _NAME.fullmatch(name) or name == ANONYMOUS:
        raise TokenError(
            f"client name {name!r}: letters, digits, '.', '_', '-' (up to 64), not {ANONYMOUS!r}"
        )
    role = parts[2] if len(parts) > 2 else "client"
    if role not in ROLES:
        raise TokenError(f"role {role!r}: client or admin")
    return ApiToken(name=name, role=role, sha256=digest)


def parse_entries(
    entries: Iterable[tuple[str, str]], known: Iterable[ApiToken] = ()
) -> tuple[ApiToken, ...]:
    """ApiTokens of (where, entry) pairs, ``where`` naming the entry in errors; a token
    given twice (here or in ``known``) is a TokenError."""
    tokens: list[ApiToken] = []
    seen = {t.sha256: t.name for t in known}
    for where, entry in entries:
        try:
            token = parse_entry(entry)
        except TokenError as exc:
            raise TokenError(f"{where}: {exc}") from None
        if token.sha256 in seen:
            raise TokenError(f"{where}: the token of {seen[token.sha256]!r} again")
        seen[token.sha256] = token.name
        tokens.append(token)
    return tuple(tokens)


def find(tokens: Iterable[ApiToken], presented: str) -> ApiToken | None:
    """The token whose hash is the presented token's (every hash compared in constant time)."""
    digest = token_hash(presented).encode()
    match = None
    for token in tokens:
        if hmac.compare_digest(digest, token.sha256.encode()) and match is None:
            match = token
    return match
