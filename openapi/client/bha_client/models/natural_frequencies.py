from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, cast

from attrs import define as _attrs_define
from attrs import field as _attrs_field

T = TypeVar("T", bound="NaturalFrequencies")


@_attrs_define
class NaturalFrequencies:
    """Of the linearized reduced model about the static state, ascending (Hz).

    `lateral` lists both planes together: each frequency appears once per plane.

        Attributes:
            axial (list[float]): Axial natural frequencies, ascending, Hz.
            lateral (list[float]): Lateral natural frequencies, ascending, each once per plane, Hz.
            lateral_per_mode (list[float]): One lateral frequency per mode, ascending, Hz: about the hole's axis the two
                planes' twins count once; about a state resting on the wall the planes differ and each is a mode of its own (the
                modes the resonance margins number).
    """

    axial: list[float]
    lateral: list[float]
    lateral_per_mode: list[float]
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        axial = self.axial

        lateral = self.lateral

        lateral_per_mode = self.lateral_per_mode

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "axial": axial,
                "lateral": lateral,
                "lateral_per_mode": lateral_per_mode,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        axial = cast(list[float], d.pop("axial"))

        lateral = cast(list[float], d.pop("lateral"))

        lateral_per_mode = cast(list[float], d.pop("lateral_per_mode"))

        natural_frequencies = cls(
            axial=axial,
            lateral=lateral,
            lateral_per_mode=lateral_per_mode,
        )

        natural_frequencies.additional_properties = d
        return natural_frequencies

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
