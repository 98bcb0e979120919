"""Service settings: a pydantic-settings class read from the `BHA_*` environment variables."""

from __future__ import annotations

import os
from functools import lru_cache
from pathlib import Path
from typing import Annotated, Literal

from pydantic import Field, ValidationError, field_validator
from pydantic_settings import BaseSettings, NoDecode, SettingsConfigDict
from sqlalchemy.engine import make_url

from model.cache import CacheLimits

_LIMITS = CacheLimits()  # the model's defaults

DEFAULT_DATABASE_URL = "sqlite:///data/bha.db"

CommaList = Annotated[tuple[str, ...], NoDecode]


class SettingsError(ValueError):
    """A `BHA_*` environment variable that cannot be read; str names the variable."""


class Settings(BaseSettings):
    """Limits, storage and processes of the HTTP service (units in the field names)."""

    model_config = SettingsConfigDict(env_prefix="BHA_", frozen=True, extra="ignore")

    database_url: str = Field(DEFAULT_DATABASE_URL, description="SQLAlchemy URL of the job store")
    workers: int = Field(1, ge=0, description="job worker processes (0: jobs stay queued)")
    analysis_processes: int = Field(
        default_factory=lambda: os.cpu_count() or 1,
        ge=1,
        description="processes running simulate and modes requests side by side (count)",
    )
    simulate_time_limit_s: float = Field(
        30.0, gt=0, description="wall time one simulate or modes request may take, s"
    )
    max_duration_s: float = Field(60.0, gt=0, description="case.simulation.duration_s limit, s")
    max_modes: int = Field(48, gt=0, description="axial_modes + lateral_modes limit (count)")
    max_body_bytes: int = Field(2 * 1024 * 1024, gt=0, description="request body limit, bytes")
    max_queued_jobs: int = Field(100, ge=0, description="queued jobs limit (count)")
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
    job_niceness: int = Field(
        10,
        ge=0,
        le=19,
        description="CPU priority of job processes (optimize, sweep) and their pools below "
        "simulate and modes requests: a nice increment, 0 for equal priority",
    )
    max_attempts: int = Field(3, ge=1, description="runs of one job before it is failed (count)")
    api_tokens: CommaList = Field((), description="bearer tokens, comma-separated")
    cors_origins: CommaList = Field((), description="CORS origins, comma-separated")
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
        "", description="compiled-model cache directory (default: the user's cache directory)"
    )

    def cache_limits(self) -> CacheLimits:
        """The bounds of the model caches of analysis and job processes (model/build.py)."""
        return CacheLimits(
            models=self.max_built_models,
            model_bytes=self.max_built_model_bytes,
            integrators=self.max_integrators_per_model,
            integrator_bytes=self.max_integrator_bytes_per_model,
        )

    def time_limit_s(self, kind: str) -> float:
        """The wall-clock limit of a job of ``kind`` (optimize or sweep), s."""
        return self.sweep_time_limit_s if kind == "sweep" else self.optimize_time_limit_s

    @field_validator("api_tokens", "cors_origins", mode="before")
    @classmethod
    def _split_commas(cls, value: object) -> object:
        if isinstance(value, str):
            return tuple(part.strip() for part in value.split(",") if part.strip())
        return value

    def spool_path(self) -> Path:
        """The directory of spooled job outcomes: spool_dir, or its default."""
        if self.spool_dir:
            return Path(self.spool_dir)
        url = make_url(self.database_url)
        if url.get_backend_name() == "sqlite" and url.database not in (None, "", ":memory:"):
            return Path(url.database).parent / "spool"
        return Path("data/spool")


def load_settings() -> Settings:
    """Settings from the environment; SettingsError names the first bad variable."""
    try:
        return Settings()
    except ValidationError as exc:
        error = exc.errors()[0]
        name = f"BHA_{str(error['loc'][0]).upper()}"
        reason = error["msg"][:1].lower() + error["msg"][1:]
        raise SettingsError(f"{name}: {reason} (got {error['input']!r})") from None


@lru_cache
def get_settings() -> Settings:
    """The process's settings, read once from the environment."""
    return load_settings()
