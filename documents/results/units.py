"""Results in the unit system a request asks for: SI (as computed), or field units.

`units: "field"` turns every figure whose SI unit field units change into a quantity
{"value": v, "unit": u} in its field unit (documents/quantities.py: lengths in ft, diameters
and displacements in in, forces in lbf, torque in ft*lbf, density in ppg, stiffness in
lbf/in; Hz, rpm, s and degrees stay numbers) and marks the document `"units": "field"`;
`to_si` undoes it, so such a document reads back as the typed SI result.
"""

from __future__ import annotations

from typing import Annotated, Literal

from pydantic import BaseModel, ConfigDict

from documents.quantities import from_field_units, registry, to_field_units
from documents.results.base import KIND
from documents.results.base import described as _

Units = Literal["si", "field"]
UNITS_DESCRIPTION = (
    "si (default): figures in the SI unit their field names; field: every figure field "
    "units change as a {value, unit} quantity in its field unit (lengths ft, diameters and "
    "displacements in, forces lbf, torque ft*lbf, density ppg, stiffness lbf/in; Hz, rpm, "
    "s and degrees stay numbers) (text)."
)


class FieldUnitsResult(BaseModel):
    """A result of any kind in field units: the typed result's fields, each dimensional
    figure a {"value": v, "unit": u} quantity (results/units.py)."""

    model_config = ConfigDict(extra="allow", frozen=True)

    kind: Annotated[Literal["simulation", "modes", "optimization", "sweep"], _(KIND)]
    units: Annotated[Literal["field"], _("The figures are in field units (text).")]


def factor(si: str, field: str) -> float:
    """The factor from a value in unit `si` to unit `field` (pint's names, e.g. N, klbf)."""
    return float(registry().Quantity(1.0, si).to(field).magnitude)


def in_units(document: dict, units: Units) -> dict:
    """A result document (SI) in `units`."""
    if units == "si":
        return document
    return {**to_field_units(document), "units": "field"}


def to_si(document: dict) -> dict:
    """The SI document of a result in either unit system."""
    if document.get("units") != "field":
        return document
    return {**from_field_units(document), "units": "si"}
