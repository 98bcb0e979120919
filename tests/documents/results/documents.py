"""Result documents written by earlier versions of the project (tests/results/legacy/):
real `bha simulate`, `bha optimize` and `bha sweep` output of commits 67b7cac and e08eba8
(the latter from before inclined holes), of a 3 s simulation of the shared case."""

from __future__ import annotations

import gzip
import json
from pathlib import Path

LEGACY = Path(__file__).parent / "legacy"


def legacy_document(name: str) -> dict:
    """The document `name` ('67b7cac-simulation', ...) as JSON."""
    return json.loads(gzip.decompress((LEGACY / f"{name}.json.gz").read_bytes()))
