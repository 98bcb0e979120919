"""The base of every result document: a frozen pydantic model, finite numbers only.

A result is built by the code that computes it and validated once by whoever reads it
back (the service's job store, `reports/`, the generated client). Fields added after a
document kind was first published have defaults, so a stored older document still reads.
"""

from __future__ import annotations

from typing import Annotated, Any, Literal

from pydantic import BaseModel, ConfigDict, Field

KIND = "The result's kind (text)."


def described(text: str, **kwargs: Any) -> Any:
    """A field with its OpenAPI description (which says its unit)."""
    return Field(description=text, **kwargs)


SiUnits = Annotated[
    Literal["si"], described("The figures are in SI, the unit their field names say (text).")
]


class Document(BaseModel):
    """A result document or a part of one."""

    model_config = ConfigDict(frozen=True, extra="ignore", allow_inf_nan=False)

    def to_dict(self) -> dict:
        """The JSON-ready document (numbers, lists, dicts)."""
        return self.model_dump(mode="json")
