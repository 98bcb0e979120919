from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar

from attrs import define as _attrs_define

T = TypeVar("T", bound="Quantity")


@_attrs_define
class Quantity:
    """A number with its unit, e.g. {"value": 8, "unit": "in"}.

    Attributes:
        unit (str): A unit pint reads: in, ft, lbf, ppg.
        value (float): The number, in `unit`.
    """

    unit: str
    value: float

    def to_dict(self) -> dict[str, Any]:
        unit = self.unit

        value = self.value

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "unit": unit,
                "value": value,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        unit = d.pop("unit")

        value = d.pop("value")

        quantity = cls(
            unit=unit,
            value=value,
        )

        return quantity
