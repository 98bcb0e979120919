from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar

from attrs import define as _attrs_define
from attrs import field as _attrs_field

T = TypeVar("T", bound="SupportForce")


@_attrs_define
class SupportForce:
    """The static side force at one lateral support (the bit or a stabilizer).

    Attributes:
        height_m (float): Height of the support above the bit, m.
        side_force_n (float): Side force the string exerts on the wall there, N, positive toward the high side (at the
            bit: positive builds angle, negative drops it).
    """

    height_m: float
    side_force_n: float
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        height_m = self.height_m

        side_force_n = self.side_force_n

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "height_m": height_m,
                "side_force_n": side_force_n,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        height_m = d.pop("height_m")

        side_force_n = d.pop("side_force_n")

        support_force = cls(
            height_m=height_m,
            side_force_n=side_force_n,
        )

        support_force.additional_properties = d
        return support_force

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
