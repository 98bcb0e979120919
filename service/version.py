"""The code version a result is computed by, part of the result cache's key."""

from __future__ import annotations

import hashlib
from functools import cache
from pathlib import Path

import model
import optimizer
import results
import sweeps

PACKAGES = (model, optimizer, sweeps, results)  # the code that computes a job's result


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
