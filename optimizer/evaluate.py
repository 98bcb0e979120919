"""One design's full simulation, in whichever worker process the executor chose."""

from __future__ import annotations

from pydantic import ValidationError

from documents.case import Case
from documents.loading import CaseError
from documents.results.simulation import SimulationResult
from model.analysis import run_simulation


def simulate_design(case: dict) -> SimulationResult | str:
    """The full simulation of a design's case document, or why it cannot be simulated
    (e.g. it buckles under the weight on bit, or a stabilizer moved so far that a collar
    beside it has no length left)."""
    try:
        result, _ = run_simulation(Case.model_validate(case))
    except ValidationError as exc:
        return invalid_reason(exc)
    except CaseError as exc:
        return str(exc)
    return result


def invalid_reason(exc: ValidationError) -> str:
    """The first error of an invalid design case, as `field: reason`."""
    first = exc.errors()[0]
    return f"{'.'.join(str(p) for p in first['loc'])}: {first['msg']}"
