"""The repo's copies of the reference cases match ../shared/cases where that folder exists."""

from __future__ import annotations

from pathlib import Path

import pytest

from model.examples import CASES_DIR

SHARED = Path(__file__).resolve().parent.parent.parent / "shared" / "cases"


@pytest.mark.skipif(not SHARED.is_dir(), reason="no ../shared/cases beside this clone")
@pytest.mark.parametrize("shared", sorted(SHARED.glob("*.json")) if SHARED.is_dir() else [])
def test_copy_matches_shared(shared):
    assert (CASES_DIR / shared.name).read_bytes() == shared.read_bytes()
