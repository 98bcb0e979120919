"""Service settings: a pydantic-settings class read from the `BHA_*` environment variables."""

from __future__ import annotations

import difflib
import os
from collections.abc import Iterable
from functools import lru_cache
from pathlib import Path
from typing import Annotated, Literal

from pydantic import Field, ValidationError, ValidationInfo, field_validator
from pydantic_core import PydanticCustomError
from pydantic_settings import BaseSettings, NoDecode, SettingsConfigDict
from sqlalchemy.engine import make_url
from sqlalchemy.exc import ArgumentError

from model.cache import CacheLimits
from model.compile_options import CompileOptions
from service.tokens import ApiToken, TokenError, parse_entries

_LIMITS = CacheLimits()  # the model's defaults

DEFAULT_DATABASE_URL = "sqlite:///data/bha.db"
STORE_URLS = "a SQLite (sqlite:///path) or PostgreSQL (postgresql://user@host/database) URL"

CommaList = Annotated[tuple[str, ...], NoDecode]
TokenList = Annotated[tuple[ApiToken, ...], NoDecode]

_SECRET = ("api_tokens",)  # never echoed in an error


class SettingsError(ValueError):
    """A `BHA_*` environment variable that cannot be read; str names the variable."""


class Settings(BaseSettings):
    """Limits, storage and processes of the HTTP service (units in the field names)."""

    model_config = SettingsConfigDict(
        env_prefix="BHA_", frozen=True, extra="ignore", hide_input_in_errors=True
    )

    database_url: str = Field(
        DEFAULT_DATABASE_URL, description="SQLAlchemy URL of the job store (SQLite or PostgreSQL)"
    )
    workers: int = Field(1, ge=0, description="job worker processes (count; 0: jobs stay queued)")
    analysis_processes: int = Field(
        default_factory=lambda: os.cpu_count() or 1,
        ge=1,
        description="processes running simulate and modes requests side by side (count; "
        "default: one per core)",
    )
    simulate_time_limit_s: float = Field(
        30.0, gt=0, description="wall time one simulate or modes request may take, s"
    )
    max_duration_s: float = Field(60.0, gt=0, description="case.simulation.duration_s limit, s")
    max_modes: int = Field(48, gt=0, description="axial_modes + lateral_modes limit (count)")
    max_body_bytes: int = Field(2 * 1024 * 1024, gt=0, description="request body limit, bytes")
    max_queued_jobs: int = Field(100, ge=0, description="queued jobs limit (count)")
    max_queued_jobs_per_owner: int = Field(
        20,
        ge=0,
        description="queued jobs limit of one client (count); one more, or a cached request "
        "then, is answered 429 with Retry-After",
    )
    share_cache: bool = Field(
        False,
        description="answer a request from any client's identical succeeded job (a team "
        "that shares its designs; cached_from may then name another client's job); off: "
        "each client's own only",
    )
    queue_retry_after_s: int = Field(
        30, ge=1, description="Retry-After of a 429 when a client's queue is full, s"
    )
    job_retention_days: float = Field(
        30.0, gt=0, description="a finished optimize or sweep job is deleted this long after, days"
    )
    simulation_retention_days: float = Field(
        1.0, gt=0, description="a kept simulate job is deleted this long after, days"
    )
    purge_interval_s: float = Field(
        60.0, gt=0, description="each worker deletes expired jobs this often, s"
    )
    purge_batch: int = Field(
        100, gt=0, description="expired jobs one worker deletes at most per purge (count)"
    )
    max_sweep_points: int = Field(
        10_000, gt=0, description="simulations of one sweep or optimization limit (count)"
    )
    min_tolerance: float = Field(
        1e-12,
        gt=0,
        description="case.simulation.absolute_tolerance and relative_tolerance lower limit",
    )
    max_steps_per_sample: int = Field(
        1_000_000, gt=0, description="case.simulation.max_steps_per_sample limit (count)"
    )
    max_optimizer_iterations: int = Field(
        10_000,
        gt=0,
        description="options.starts x options.max_iterations limit of an optimize request "
        "(IPOPT iterations, count)",
    )
    optimize_time_limit_s: float = Field(
        7200.0, gt=0, description="wall time one optimize job may take, s"
    )
    sweep_time_limit_s: float = Field(
        7200.0, gt=0, description="wall time one sweep job may take, s"
    )
    deadline_grace_s: float = Field(
        30.0,
        ge=0,
        description="a job past its time limit that has not returned its partial result "
        "this much later is stopped with its process group, s",
    )
    max_waiting_analyses: int = Field(
        16,
        ge=0,
        description="simulate, modes and optimize requests waiting for an analysis process "
        "(count); more are answered 503 with Retry-After",
    )
    busy_retry_after_s: int = Field(
        5, ge=1, description="Retry-After of a 503 when the analysis queue is full, s"
    )
    report_processes: int = Field(
        1, ge=1, description="processes rendering job reports, apart from the analyses (count)"
    )
    report_time_limit_s: float = Field(
        120.0,
        gt=0,
        description="wall time one report render may take, s; its process is then ended "
        "and the request answered 504",
    )
    max_cached_reports: int = Field(
        32, ge=0, description="rendered job reports the API process keeps (count)"
    )
    max_cached_report_bytes: int = Field(
        64 * 1024 * 1024, ge=0, description="rendered job reports the API process keeps, bytes"
    )
    max_connections: int = Field(
        256,
        ge=1,
        description="connections and requests uvicorn serves at once in bha serve (count); "
        "more are answered 503",
    )
    keep_alive_timeout_s: int = Field(
        5, ge=1, description="an idle keep-alive connection is closed after this long, s"
    )
    max_header_bytes: int = Field(
        16 * 1024, ge=1024, description="request line and headers limit in bha serve, bytes"
    )
    shutdown_timeout_s: int = Field(
        30,
        ge=1,
        description="requests bha serve still runs this long after it is told to stop are "
        "cancelled, s (a client that never sends its whole body cannot hold a stop)",
    )
    job_niceness: int = Field(
        10,
        ge=0,
        le=19,
        description="CPU priority of job processes (optimize, sweep) and their pools below "
        "simulate and modes requests: a nice increment, 0 for equal priority",
    )
    max_attempts: int = Field(3, ge=1, description="runs of one job before it is failed (count)")
    api_tokens: TokenList = Field(
        (),
        description="bearer tokens, comma-separated `name:token[:role]` or plain `token` "
        "entries (service/tokens.py); kept as SHA-256 hashes",
    )
    api_tokens_file: TokenList = Field(
        (),
        description="path of a file of more tokens, one `name:token[:role]` a line (`#` "
        "comment lines), read at start; kept as SHA-256 hashes",
    )
    allow_anonymous: bool = Field(
        False,
        description="without tokens, serve peers beyond loopback under any Host name too "
        "(anyone who reaches the service may use it)",
    )
    allowed_hosts: CommaList = Field(
        (),
        description="host names (without port) the service answers to, comma-separated; a "
        "request whose Host names another is refused (421); empty: any with tokens, "
        "loopback names without",
    )
    cors_origins: CommaList = Field(
        (), description="CORS origins allowed, comma-separated (empty: closed to every origin)"
    )
    poll_interval_s: float = Field(0.5, gt=0, description="worker queue and cancel poll, s")
    heartbeat_timeout_s: float = Field(
        30.0, gt=0, description="a running job whose worker is silent this long is re-queued, s"
    )
    store_retry_s: float = Field(
        20.0,
        ge=0,
        description="a job store write that fails (database locked or away) is retried this "
        "long, s; then a heartbeat is skipped and a job's outcome is spooled to spool_dir",
    )
    spool_dir: str = Field(
        "",
        description="directory of job outcomes waiting for the database (default: `spool` "
        "beside a SQLite database file, else data/spool)",
    )

    max_built_models: int = Field(
        _LIMITS.models, gt=0, description="built models an analysis or job process keeps (count)"
    )
    max_built_model_bytes: int = Field(
        _LIMITS.model_bytes,
        gt=0,
        description="built models an analysis or job process keeps, estimated bytes",
    )
    max_integrators_per_model: int = Field(
        _LIMITS.integrators,
        gt=0,
        description="IDAS integrators (one per output grid and tolerances) kept per built "
        "model (count)",
    )
    max_integrator_bytes_per_model: int = Field(
        _LIMITS.integrator_bytes,
        gt=0,
        description="IDAS integrators kept per built model, estimated bytes",
    )

    compile: Literal["background", "wait", "off"] = Field(
        "background",
        description="compiled model per structure (model/compiled.py): compile in the "
        "background while the first requests run interpreted, wait for it, or off",
    )
    cache_dir: str = Field(
        "",
        description="compiled-model cache directory (default: `$XDG_CACHE_HOME/bha-design`, "
        "else `~/.cache/bha-design`)",
    )
    dask_scheduler: str = Field(
        "",
        description="Dask scheduler address (e.g. tcp://10.0.0.5:8786) whose workers run the "
        "simulations of optimize and sweep jobs; empty: a process pool of all cores per job",
    )

    def cache_limits(self) -> CacheLimits:
        """The bounds of the model caches of analysis and job processes (model/build.py)."""
        return CacheLimits(
            models=self.max_built_models,
            model_bytes=self.max_built_model_bytes,
            integrators=self.max_integrators_per_model,
            integrator_bytes=self.max_integrator_bytes_per_model,
        )

    def compile_options(self) -> CompileOptions:
        """How analysis and job processes compile their models (model/compiled.py)."""
        directory = self.cache_dir.strip()
        return CompileOptions(self.compile, Path(directory) if directory else None)

    def tokens(self) -> tuple[ApiToken, ...]:
        """The tokens of BHA_API_TOKENS and BHA_API_TOKENS_FILE (none: anonymous mode)."""
        return self.api_tokens + self.api_tokens_file

    def cache_owner(self, owner: str) -> str | None:
        """Whose succeeded jobs answer ``owner``'s requests: its own, or (share_cache)
        anyone's (None)."""
        return None if self.share_cache else owner

    def time_limit_s(self, kind: str) -> float:
        """The wall-clock limit of a job of ``kind`` (optimize or sweep), s."""
        return self.sweep_time_limit_s if kind == "sweep" else self.optimize_time_limit_s

    @field_validator("database_url")
    @classmethod
    def _store_url(cls, value: str) -> str:
        try:
            url = make_url(value)
        except ArgumentError:
            raise PydanticCustomError("store_url", STORE_URLS) from None
        if url.drivername == "postgresql":
            url = url.set(drivername="postgresql+psycopg")
        if url.drivername not in ("sqlite", "sqlite+pysqlite", "postgresql+psycopg"):
            raise PydanticCustomError(
                "store_url", STORE_URLS + ", not {name}", {"name": url.drivername}
            )
        return url.render_as_string(hide_password=False)

    @field_validator("cors_origins", "allowed_hosts", mode="before")
    @classmethod
    def _split_commas(cls, value: object) -> object:
        if isinstance(value, str):
            return tuple(part.strip() for part in value.split(",") if part.strip())
        return value

    @field_validator("api_tokens", mode="before")
    @classmethod
    def _read_tokens(cls, value: object) -> object:
        if isinstance(value, str):
            value = value.split(",")
        if not isinstance(value, list | tuple) or not all(isinstance(v, str) for v in value):
            return value
        if value and not any(v.strip() for v in value):
            raise PydanticCustomError(
                "no_tokens", "no token, only blank entries; unset it to run without tokens"
            )
        return _tokens((f"entry {n}", v) for n, v in enumerate(value, 1) if v.strip())

    @field_validator("api_tokens_file", mode="before")
    @classmethod
    def _read_token_file(cls, value: object, info: ValidationInfo) -> object:
        if not isinstance(value, str | Path):
            return value
        try:
            lines = Path(value).read_text().splitlines() if str(value).strip() else []
        except (OSError, UnicodeDecodeError) as exc:
            reason = getattr(exc, "strerror", None) or str(exc)
            raise PydanticCustomError(
                "token_file", "cannot read it: {reason}", {"reason": reason}
            ) from None
        entries = [
            (f"line {n}", line)
            for n, line in enumerate(lines, 1)
            if line.strip() and not line.lstrip().startswith("#")
        ]
        if not entries:
            raise PydanticCustomError("no_tokens", "no token in the file (name:token[:role] lines)")
        return _tokens(entries, info.data.get("api_tokens", ()))

    def spool_path(self) -> Path:
        """The directory of spooled job outcomes: spool_dir, or its default."""
        if self.spool_dir:
            return Path(self.spool_dir)
        url = make_url(self.database_url)
        if url.get_backend_name() == "sqlite" and url.database not in (None, "", ":memory:"):
            return Path(url.database).parent / "spool"
        return Path("data/spool")


def _tokens(
    entries: Iterable[tuple[str, str]], known: tuple[ApiToken, ...] = ()
) -> tuple[ApiToken, ...]:
    try:
        return parse_entries(entries, known)
    except TokenError as exc:
        raise PydanticCustomError("bad_token", str(exc)) from None


def check_names(names: Iterable[str]) -> None:
    """SettingsError for a `BHA_*` name that is no setting, with the closest one that is."""
    known = [f"BHA_{field.upper()}" for field in Settings.model_fields]
    for name in sorted(names):
        if name.upper().startswith("BHA_") and name.upper() not in known:
            close = difflib.get_close_matches(name.upper(), known, n=1)
            hint = f"; did you mean {close[0]}?" if close else ""
            raise SettingsError(f"{name}: not a setting of this service{hint}")


def load_settings(**overrides: object) -> Settings:
    """Settings from the environment, ``overrides`` (command-line options) taking
    precedence; SettingsError names the first bad or unknown variable."""
    check_names(os.environ)
    try:
        return Settings(**overrides)
    except ValidationError as exc:
        error = exc.errors()[0]
        field = str(error["loc"][0])
        reason = error["msg"][:1].lower() + error["msg"][1:]
        got = "" if field in _SECRET else f" (got {error['input']!r})"
        raise SettingsError(f"BHA_{field.upper()}: {reason}{got}") from None


@lru_cache
def get_settings() -> Settings:
    """The process's settings, read once from the environment."""
    return load_settings()
