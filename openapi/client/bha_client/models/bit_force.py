from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, cast

from attrs import define as _attrs_define
from attrs import field as _attrs_field

T = TypeVar("T", bound="BitForce")


@_attrs_define
class BitForce:
    """Static weight on bit and the dynamic bit-formation force k_rock u(0, t) (N).

    Attributes:
        amplitude_frequency_hz (float | None): Frequency of that harmonic (the VARD frequency), Hz; null: none.
        dynamic_amplitude_n (float): Amplitude of the VARD-frequency harmonic of the bit force (half range without
            VARD), N.
        dynamic_peak_n (float): Largest |k_rock u(0, t)| in the window, N.
        weight_on_bit_n (float): Static weight on bit, N.
    """

    amplitude_frequency_hz: float | None
    dynamic_amplitude_n: float
    dynamic_peak_n: float
    weight_on_bit_n: float
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        amplitude_frequency_hz: float | None
        amplitude_frequency_hz = self.amplitude_frequency_hz

        dynamic_amplitude_n = self.dynamic_amplitude_n

        dynamic_peak_n = self.dynamic_peak_n

        weight_on_bit_n = self.weight_on_bit_n

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "amplitude_frequency_hz": amplitude_frequency_hz,
                "dynamic_amplitude_n": dynamic_amplitude_n,
                "dynamic_peak_n": dynamic_peak_n,
                "weight_on_bit_n": weight_on_bit_n,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)

        def _parse_amplitude_frequency_hz(data: object) -> float | None:
            if data is None:
                return data
            return cast(float | None, data)

        amplitude_frequency_hz = _parse_amplitude_frequency_hz(d.pop("amplitude_frequency_hz"))

        dynamic_amplitude_n = d.pop("dynamic_amplitude_n")

        dynamic_peak_n = d.pop("dynamic_peak_n")

        weight_on_bit_n = d.pop("weight_on_bit_n")

        bit_force = cls(
            amplitude_frequency_hz=amplitude_frequency_hz,
            dynamic_amplitude_n=dynamic_amplitude_n,
            dynamic_peak_n=dynamic_peak_n,
            weight_on_bit_n=weight_on_bit_n,
        )

        bit_force.additional_properties = d
        return bit_force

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
