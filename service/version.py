"""The version a result is computed by, part of the result cache's key: the code, and the
settings that change a result's numbers."""

from __future__ import annotations

import hashlib
from functools import cache
from pathlib import Path

import documents
import model
import optimizer
import sweeps
from service.settings import Settings

PACKAGES = (model, optimizer, sweeps, documents)  # the code that computes a job's result


@cache
def code_version() -> str:
    """'src-' and the first 16 hex digits of the SHA-256 of the Python sources of the
    packages that compute results, read once a process: any change to them (a model
    fix, or only a comment) makes earlier results no cache hits."""
    digest = hashlib.sha256()
    for package in PACKAGES:
        root = Path(package.__file__).parent
        for path in sorted(root.rglob("*.py")):
            digest.update(f"{package.__name__}/{path.relative_to(root).as_posix()}\0".encode())
            digest.update(path.read_bytes())
    return "src-" + digest.hexdigest()[:16]


def result_version(settings: Settings) -> str:
    """The code version and the settings that change a result's numbers, as stored with a
    job and matched by the cache ('src-0123456789abcdef+compile-off'). Only one does: how
    the model runs, compiled C or interpreted CasADi (the same operations, but not the
    same bits: they agree to 1e-10, tests/model/test_compiled.py), `background` running
    a new structure's first simulations interpreted, and off when there is no C compiler.
    The others bound or place the work and change no number: limits, deadlines, the
    executor (the serial numbers exactly, tests/sweeps), cache bounds (a rebuilt model is
    the same function)."""
    return f"{code_version()}+compile-{settings.compile_options().runs()}"
