"""How a process compiles its models (model/compiled.py), without importing CasADi: the
service's settings carry these into every process it starts."""

from __future__ import annotations

import os
import shutil
from collections.abc import Mapping
from dataclasses import dataclass
from pathlib import Path

MODES = ("background", "wait", "off")


class CompileSettingError(ValueError):
    """A bad BHA_COMPILE value; str names the variable."""


@dataclass(frozen=True)
class CompileOptions:
    """How a process compiles its models: ``mode`` (background, wait or off) and the cache
    directory (None: ``$XDG_CACHE_HOME/bha-design``, else ``~/.cache/bha-design``)."""

    mode: str = "background"
    cache_dir: Path | None = None

    def __post_init__(self) -> None:
        if self.mode not in MODES:
            raise CompileSettingError(
                f"BHA_COMPILE: {self.mode!r} is not one of {', '.join(MODES)}"
            )

    def runs(self) -> str:
        """The mode models actually run: ``mode``, or off when there is no C compiler."""
        return self.mode if compiler() is not None else "off"

    def directory(self) -> Path:
        """Where compiled models are kept."""
        if self.cache_dir is not None:
            return self.cache_dir
        base = os.environ.get("XDG_CACHE_HOME", "").strip() or Path.home() / ".cache"
        return Path(base) / "bha-design"


def options_from_environ(environ: Mapping[str, str] = os.environ) -> CompileOptions:
    """BHA_COMPILE (default background) and BHA_CACHE_DIR of the environment: the options
    of a process no one configured; CompileSettingError names a bad BHA_COMPILE."""
    mode = environ.get("BHA_COMPILE", "").strip() or "background"
    directory = environ.get("BHA_CACHE_DIR", "").strip()
    return CompileOptions(mode, Path(directory) if directory else None)


def compiler() -> str | None:
    """The C compiler (CC, else cc), or None when there is none."""
    return shutil.which(os.environ.get("CC", "cc"))
