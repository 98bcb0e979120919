"""Every result document as one discriminated union on `kind`, and reading one back."""

from __future__ import annotations

from typing import Annotated

from pydantic import Field, ValidationError

from documents.errors import format_validation_error
from documents.results.legacy import upgrade
from documents.results.optimization import OptimizationResult
from documents.results.simulation import ModesResult, SimulationResult
from documents.results.sweep import SweepResult
from documents.results.units import to_si

Result = Annotated[
    SimulationResult | ModesResult | OptimizationResult | SweepResult,
    Field(discriminator="kind"),
]
MODELS = {
    "simulation": SimulationResult,
    "modes": ModesResult,
    "optimization": OptimizationResult,
    "sweep": SweepResult,
}


class ResultError(ValueError):
    """A document that is no result; str is one line naming the field and the reason."""


def read_result(doc, job_kind: str | None = None) -> Result:
    """The typed result of a JSON document, SI (a field-units one converted back, older
    documents upgraded: results.legacy); ResultError naming the first bad field."""
    if not isinstance(doc, dict):
        raise ResultError(f"a result document is a JSON object, not {type(doc).__name__}")
    doc = upgrade(to_si(doc), job_kind)
    kind = doc.get("kind")
    if kind not in MODELS:
        raise ResultError(
            "not a simulation, optimization, sweep or modes result: "
            + (
                f"kind {kind!r} is none of {', '.join(MODELS)}"
                if "kind" in doc
                else "no kind, and not the fields of bha simulate, optimize or modes"
            )
        )
    try:
        return MODELS[kind].model_validate(doc)
    except ValidationError as exc:
        raise ResultError(f"{kind} result: {format_validation_error(exc, 1)}") from None
