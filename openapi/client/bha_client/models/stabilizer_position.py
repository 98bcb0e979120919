from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar

from attrs import define as _attrs_define
from attrs import field as _attrs_field

T = TypeVar("T", bound="StabilizerPosition")


@_attrs_define
class StabilizerPosition:
    """
    Attributes:
        position_m (float): Its centre height above the bit, m.
        stabilizer (int): Stabilizer index, counted from the bit (0-based).
    """

    position_m: float
    stabilizer: int
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        position_m = self.position_m

        stabilizer = self.stabilizer

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "position_m": position_m,
                "stabilizer": stabilizer,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        position_m = d.pop("position_m")

        stabilizer = d.pop("stabilizer")

        stabilizer_position = cls(
            position_m=position_m,
            stabilizer=stabilizer,
        )

        stabilizer_position.additional_properties = d
        return stabilizer_position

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
