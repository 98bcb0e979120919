"""Example cases shipped with the project (examples/cases), for tests, docs and benchmarks."""

from __future__ import annotations

from pathlib import Path

from model.schema import Case, load_case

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
