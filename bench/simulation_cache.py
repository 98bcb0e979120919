"""A disk cache of design simulations: one JSON-lines file per request, one line per design.

A record holds what judges a design (contact severity, N; the bit force's VARD-harmonic
amplitude, N; success and message) and the wall seconds of its simulation. It is found by
the SHA-256 of the design's case document (canonical JSON) and is valid only for the model
version it was simulated with: the SHA-256 of the sources that turn a design into its
simulation (model/, documents/ but for the optimizer's request and result, optimizer/evaluate.py,
optimizer/design.py), so a change of the search leaves the cache valid and a change of the
physics empties it.
"""

from __future__ import annotations

import hashlib
import json
import time
from functools import cache
from pathlib import Path

from optimizer.evaluate import simulate_design

ROOT = Path(__file__).resolve().parent.parent
MODEL_SOURCES = ("model", "documents", "optimizer/evaluate.py", "optimizer/design.py")
# what a search reads and writes (its request, its result), not how a design simulates
SEARCH_DOCUMENTS = ("documents/requests", "documents/results/optimization.py")


def case_key(case: dict) -> str:
    """SHA-256 of a case document's canonical JSON (sorted keys, no spaces)."""
    text = json.dumps(case, sort_keys=True, separators=(",", ":"))
    return hashlib.sha256(text.encode()).hexdigest()


@cache
def model_version() -> str:
    """The source digest of this tree, computed once per process."""
    return source_digest(ROOT)


def source_digest(root: Path) -> str:
    """SHA-256 over the paths and contents of the Python sources of MODEL_SOURCES, but
    those of SEARCH_DOCUMENTS."""
    digest = hashlib.sha256()
    skipped = [root / name for name in SEARCH_DOCUMENTS]
    for name in MODEL_SOURCES:
        path = root / name
        for source in sorted(path.rglob("*.py")) if path.is_dir() else [path]:
            if any(source == s or s in source.parents for s in skipped):
                continue
            digest.update(source.relative_to(root).as_posix().encode() + b"\0")
            digest.update(source.read_bytes() + b"\0")
    return digest.hexdigest()


def simulate_record(case: dict) -> dict:
    """The record of a design case's full simulation (`simulate_design`), timed."""
    start = time.perf_counter()
    run = simulate_design(case)
    wall_s = time.perf_counter() - start
    failed = isinstance(run, str)
    return {
        "key": case_key(case),
        "model_version": model_version(),
        "contact_severity_n": None if failed else run.contact_severity_n,
        "bit_dynamic_amplitude_n": None
        if failed or run.bit_force is None
        else run.bit_force.dynamic_amplitude_n,
        "success": not failed and run.success,
        "message": run if failed else run.message,
        "wall_s": wall_s,
    }


def load(path: Path) -> dict[str, dict]:
    """The records of a cache file valid for this model version, by key (the last wins)."""
    if not path.exists():
        return {}
    version = model_version()
    records = (json.loads(line) for line in path.read_text().splitlines() if line.strip())
    return {r["key"]: r for r in records if r["model_version"] == version}


def append(path: Path, record: dict) -> None:
    """Add one record to a cache file (made with its folder if missing)."""
    path.parent.mkdir(parents=True, exist_ok=True)
    with path.open("a") as out:
        out.write(json.dumps(record) + "\n")
