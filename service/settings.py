"""Service settings: one frozen dataclass read from the `BHA_*` environment variables."""

from __future__ import annotations

import dataclasses
import os
from collections.abc import Mapping
from dataclasses import dataclass

DEFAULT_DATABASE_URL = "sqlite:///data/bha.db"


class SettingsError(ValueError):
    """A `BHA_*` environment variable that cannot be read; str names the variable."""


@dataclass(frozen=True)
class Settings:
    """Limits, storage and workers of the HTTP service (units in the field names)."""

    database_url: str = DEFAULT_DATABASE_URL  # BHA_DATABASE_URL (SQLAlchemy URL)
    workers: int = 1  # BHA_WORKERS: job worker processes (0: jobs stay queued)
    max_duration_s: float = 60.0  # BHA_MAX_DURATION_S: case.simulation.duration_s, s
    max_modes: int = 48  # BHA_MAX_MODES: axial_modes + lateral_modes (count)
    max_body_bytes: int = 2 * 1024 * 1024  # BHA_MAX_BODY_BYTES: request body, bytes
    max_queued_jobs: int = 100  # BHA_MAX_QUEUED_JOBS: queued jobs (count)
    max_attempts: int = 3  # BHA_MAX_ATTEMPTS: runs of one job before it is failed (count)
    api_tokens: tuple[str, ...] = ()  # BHA_API_TOKENS: comma-separated bearer tokens
    cors_origins: tuple[str, ...] = ()  # BHA_CORS_ORIGINS: comma-separated origins
    poll_interval_s: float = 0.5  # BHA_POLL_INTERVAL_S: worker queue and cancel poll, s

    @classmethod
    def from_env(cls, env: Mapping[str, str] | None = None) -> Settings:
        """Settings from `BHA_*` variables of ``env`` (default os.environ); others default."""
        env = os.environ if env is None else env
        values: dict = {}
        for field in dataclasses.fields(cls):
            name = f"BHA_{field.name.upper()}"
            raw = env.get(name, "").strip()
            if raw:
                values[field.name] = _convert(name, raw, field.default)
        return cls(**values)

    def __post_init__(self) -> None:
        if self.workers < 0:
            raise SettingsError("BHA_WORKERS: must be 0 or more")
        if self.max_attempts < 1:
            raise SettingsError("BHA_MAX_ATTEMPTS: must be at least 1")
        for name in ("max_duration_s", "max_modes", "max_body_bytes", "poll_interval_s"):
            if getattr(self, name) <= 0:
                raise SettingsError(f"BHA_{name.upper()}: must be greater than 0")
        if self.max_queued_jobs < 0:
            raise SettingsError("BHA_MAX_QUEUED_JOBS: must be 0 or more")


def _convert(name: str, raw: str, default: object) -> object:
    if isinstance(default, tuple):
        return tuple(part.strip() for part in raw.split(",") if part.strip())
    try:
        if isinstance(default, int):
            return int(raw)
        if isinstance(default, float):
            return float(raw)
    except ValueError:
        kind = "an integer" if isinstance(default, int) else "a number"
        raise SettingsError(f"{name}: must be {kind} (got {raw!r})") from None
    return raw
