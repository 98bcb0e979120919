from __future__ import annotations

from collections.abc import Mapping
from typing import Any, Literal, TypeVar, cast

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..models.field_units_result_kind import FieldUnitsResultKind, check_field_units_result_kind

T = TypeVar("T", bound="FieldUnitsResult")


@_attrs_define
class FieldUnitsResult:
    """A result of any kind in field units: the typed result's fields, each dimensional
    figure a {"value": v, "unit": u} quantity (results/units.py).

        Attributes:
            kind (FieldUnitsResultKind): The result's kind (text).
            units (Literal['field']): The figures are in field units (text).
    """

    kind: FieldUnitsResultKind
    units: Literal["field"]
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        kind: str = self.kind

        units = self.units

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "kind": kind,
                "units": units,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        kind = check_field_units_result_kind(d.pop("kind"))

        units = cast(Literal["field"], d.pop("units"))
        if units != "field":
            raise ValueError(f"units must match const 'field', got '{units}'")

        field_units_result = cls(
            kind=kind,
            units=units,
        )

        field_units_result.additional_properties = d
        return field_units_result

    @property
    def additional_keys(self) -> list[str]:
        return list(self.additional_properties.keys())

    def __getitem__(self, key: str) -> Any:
        return self.additional_properties[key]

    def __setitem__(self, key: str, value: Any) -> None:
        self.additional_properties[key] = value

    def __delitem__(self, key: str) -> None:
        del self.additional_properties[key]

    def __contains__(self, key: str) -> bool:
        return key in self.additional_properties
