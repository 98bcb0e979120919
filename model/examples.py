"""Example cases shipped with the project (examples/cases), for tests, docs and benchmarks."""

from __future__ import annotations

import json
from pathlib import Path

from documents.case import Case
from documents.loading import load_case

CASES_DIR = Path(__file__).resolve().parent.parent / "examples" / "cases"
REFERENCE_CASE = "vertical-12in-vard"


def example_case(name: str = REFERENCE_CASE) -> Case:
    """A validated example case by name (the shared reference case by default)."""
    return load_case(CASES_DIR / f"{name}.json")


def example_names() -> list[str]:
    return sorted(p.stem for p in CASES_DIR.glob("*.json"))


def with_simulation(case: Case, **changes) -> Case:
    """A copy of a case with some simulation settings changed."""
    return case.model_copy(update={"simulation": case.simulation.model_copy(update=changes)})


def short_case(duration_s: float = 2.0, eccentricity_m: float | None = None, **sim) -> dict:
    """The shared reference case as a document, its simulation shortened to ``duration_s``
    (s) with 6 axial and 6 lateral modes (seconds to run), other simulation settings as
    keywords, and the collars' mass eccentricity (m) when given."""
    doc = json.loads((CASES_DIR / f"{REFERENCE_CASE}.json").read_text())
    doc["simulation"].update(duration_s=duration_s, axial_modes=6, lateral_modes=6, **sim)
    if eccentricity_m is not None:
        for comp in doc["string"]:
            if comp["kind"] == "collar":
                comp["mass_eccentricity_m"] = eccentricity_m
    return doc
