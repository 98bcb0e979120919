from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, cast

from attrs import define as _attrs_define
from attrs import field as _attrs_field

T = TypeVar("T", bound="ModeShapes")


@_attrs_define
class ModeShapes:
    """Mode shapes normalised to a largest |value| of 1, sampled at heights (m).

    Attributes:
        axial (list[list[float]]): Per axial mode, its shape at those heights (normalised, 1).
        axial_heights_m (list[float]): Heights of the axial samples above the bit, m.
        lateral (list[list[float]]): Per lateral mode, its shape at those heights (normalised, 1).
        lateral_heights_m (list[float]): Heights of the lateral samples above the bit, m.
    """

    axial: list[list[float]]
    axial_heights_m: list[float]
    lateral: list[list[float]]
    lateral_heights_m: list[float]
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        axial = []
        for axial_item_data in self.axial:
            axial_item = axial_item_data

            axial.append(axial_item)

        axial_heights_m = self.axial_heights_m

        lateral = []
        for lateral_item_data in self.lateral:
            lateral_item = lateral_item_data

            lateral.append(lateral_item)

        lateral_heights_m = self.lateral_heights_m

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "axial": axial,
                "axial_heights_m": axial_heights_m,
                "lateral": lateral,
                "lateral_heights_m": lateral_heights_m,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        axial = []
        _axial = d.pop("axial")
        for axial_item_data in _axial:
            axial_item = cast(list[float], axial_item_data)

            axial.append(axial_item)

        axial_heights_m = cast(list[float], d.pop("axial_heights_m"))

        lateral = []
        _lateral = d.pop("lateral")
        for lateral_item_data in _lateral:
            lateral_item = cast(list[float], lateral_item_data)

            lateral.append(lateral_item)

        lateral_heights_m = cast(list[float], d.pop("lateral_heights_m"))

        mode_shapes = cls(
            axial=axial,
            axial_heights_m=axial_heights_m,
            lateral=lateral,
            lateral_heights_m=lateral_heights_m,
        )

        mode_shapes.additional_properties = d
        return mode_shapes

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
