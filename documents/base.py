"""The base of every case and request model, and an error located at a field.

SI units throughout; every field name carries its unit. All models are frozen, reject
unknown fields and reject NaN/inf. Every validation error, field-level or case-level, is a
pydantic ``ValidationError`` whose ``loc`` points at the offending field (`field_error` for
the cross-field checks; documents/errors.py renders it as one line).
"""

from __future__ import annotations

from typing import Any

from pydantic import BaseModel, ConfigDict
from pydantic_core import InitErrorDetails, PydanticCustomError

from documents.quantities import quantity_json_schema


def _fmt(value: float) -> str:
    """A number as an engineer would write it: 0.3112, 1200, 2.1e+11."""
    return f"{value:.6g}"


class SchemaModel(BaseModel):
    """Base of every schema model: frozen, no unknown fields, finite numbers only."""

    model_config = ConfigDict(extra="forbid", allow_inf_nan=False, frozen=True)
    __get_pydantic_json_schema__ = classmethod(quantity_json_schema)


Loc = tuple[str | int, ...]
"""A field path as data: pydantic's ``loc``, less its union tags ('string', 3, 'length_m')."""


def field_error(kind: str, message: str, loc: Loc, value: Any) -> InitErrorDetails:
    """A validation error located at a field (for cross-field checks)."""
    return InitErrorDetails(type=PydanticCustomError(kind, message), loc=loc, input=value)
