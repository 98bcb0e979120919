from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, cast

from attrs import define as _attrs_define
from attrs import field as _attrs_field

T = TypeVar("T", bound="CheckedFrequencies")


@_attrs_define
class CheckedFrequencies:
    """The natural frequencies the resonance check covers (its `modes` of each family).

    Attributes:
        axial (list[float]): Axial, ascending, Hz.
        lateral (list[float]): Lateral, one per mode, ascending, Hz.
    """

    axial: list[float]
    lateral: list[float]
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        axial = self.axial

        lateral = self.lateral

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "axial": axial,
                "lateral": lateral,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        axial = cast(list[float], d.pop("axial"))

        lateral = cast(list[float], d.pop("lateral"))

        checked_frequencies = cls(
            axial=axial,
            lateral=lateral,
        )

        checked_frequencies.additional_properties = d
        return checked_frequencies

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
