from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, cast

from attrs import define as _attrs_define

from ..types import UNSET, Unset

T = TypeVar("T", bound="Grid")


@_attrs_define
class Grid:
    """Values of each swept input; the full product is evaluated.

    Attributes:
        inclination_deg (list[float] | None | Unset): Hole inclinations from vertical, degrees (0 to 90): a map of
            vibration against inclination and rpm is what a planner reads before a build section.
        rotary_speed_rpm (list[float] | None | Unset): Rotary speeds, rpm.
        shock_sub_stiffness_n_m (list[float] | None | Unset): Shock-sub axial stiffnesses, N/m.
        vard_force_amplitude_n (list[float] | None | Unset): VARD force amplitudes, N.
        vard_frequency_hz (list[float] | None | Unset): VARD frequencies, Hz.
        weight_on_bit_n (list[float] | None | Unset): Weights on bit, N.
    """

    inclination_deg: list[float] | None | Unset = UNSET
    rotary_speed_rpm: list[float] | None | Unset = UNSET
    shock_sub_stiffness_n_m: list[float] | None | Unset = UNSET
    vard_force_amplitude_n: list[float] | None | Unset = UNSET
    vard_frequency_hz: list[float] | None | Unset = UNSET
    weight_on_bit_n: list[float] | None | Unset = UNSET

    def to_dict(self) -> dict[str, Any]:
        inclination_deg: list[float] | None | Unset
        if isinstance(self.inclination_deg, Unset):
            inclination_deg = UNSET
        elif isinstance(self.inclination_deg, list):
            inclination_deg = self.inclination_deg

        else:
            inclination_deg = self.inclination_deg

        rotary_speed_rpm: list[float] | None | Unset
        if isinstance(self.rotary_speed_rpm, Unset):
            rotary_speed_rpm = UNSET
        elif isinstance(self.rotary_speed_rpm, list):
            rotary_speed_rpm = self.rotary_speed_rpm

        else:
            rotary_speed_rpm = self.rotary_speed_rpm

        shock_sub_stiffness_n_m: list[float] | None | Unset
        if isinstance(self.shock_sub_stiffness_n_m, Unset):
            shock_sub_stiffness_n_m = UNSET
        elif isinstance(self.shock_sub_stiffness_n_m, list):
            shock_sub_stiffness_n_m = self.shock_sub_stiffness_n_m

        else:
            shock_sub_stiffness_n_m = self.shock_sub_stiffness_n_m

        vard_force_amplitude_n: list[float] | None | Unset
        if isinstance(self.vard_force_amplitude_n, Unset):
            vard_force_amplitude_n = UNSET
        elif isinstance(self.vard_force_amplitude_n, list):
            vard_force_amplitude_n = self.vard_force_amplitude_n

        else:
            vard_force_amplitude_n = self.vard_force_amplitude_n

        vard_frequency_hz: list[float] | None | Unset
        if isinstance(self.vard_frequency_hz, Unset):
            vard_frequency_hz = UNSET
        elif isinstance(self.vard_frequency_hz, list):
            vard_frequency_hz = self.vard_frequency_hz

        else:
            vard_frequency_hz = self.vard_frequency_hz

        weight_on_bit_n: list[float] | None | Unset
        if isinstance(self.weight_on_bit_n, Unset):
            weight_on_bit_n = UNSET
        elif isinstance(self.weight_on_bit_n, list):
            weight_on_bit_n = self.weight_on_bit_n

        else:
            weight_on_bit_n = self.weight_on_bit_n

        field_dict: dict[str, Any] = {}

        field_dict.update({})
        if inclination_deg is not UNSET:
            field_dict["inclination_deg"] = inclination_deg
        if rotary_speed_rpm is not UNSET:
            field_dict["rotary_speed_rpm"] = rotary_speed_rpm
        if shock_sub_stiffness_n_m is not UNSET:
            field_dict["shock_sub_stiffness_n_m"] = shock_sub_stiffness_n_m
        if vard_force_amplitude_n is not UNSET:
            field_dict["vard_force_amplitude_n"] = vard_force_amplitude_n
        if vard_frequency_hz is not UNSET:
            field_dict["vard_frequency_hz"] = vard_frequency_hz
        if weight_on_bit_n is not UNSET:
            field_dict["weight_on_bit_n"] = weight_on_bit_n

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)

        def _parse_inclination_deg(data: object) -> list[float] | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, list):
                    raise TypeError()
                inclination_deg_type_0 = cast(list[float], data)

                return inclination_deg_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(list[float] | None | Unset, data)

        inclination_deg = _parse_inclination_deg(d.pop("inclination_deg", UNSET))

        def _parse_rotary_speed_rpm(data: object) -> list[float] | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, list):
                    raise TypeError()
                rotary_speed_rpm_type_0 = cast(list[float], data)

                return rotary_speed_rpm_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(list[float] | None | Unset, data)

        rotary_speed_rpm = _parse_rotary_speed_rpm(d.pop("rotary_speed_rpm", UNSET))

        def _parse_shock_sub_stiffness_n_m(data: object) -> list[float] | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, list):
                    raise TypeError()
                shock_sub_stiffness_n_m_type_0 = cast(list[float], data)

                return shock_sub_stiffness_n_m_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(list[float] | None | Unset, data)

        shock_sub_stiffness_n_m = _parse_shock_sub_stiffness_n_m(d.pop("shock_sub_stiffness_n_m", UNSET))

        def _parse_vard_force_amplitude_n(data: object) -> list[float] | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, list):
                    raise TypeError()
                vard_force_amplitude_n_type_0 = cast(list[float], data)

                return vard_force_amplitude_n_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(list[float] | None | Unset, data)

        vard_force_amplitude_n = _parse_vard_force_amplitude_n(d.pop("vard_force_amplitude_n", UNSET))

        def _parse_vard_frequency_hz(data: object) -> list[float] | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, list):
                    raise TypeError()
                vard_frequency_hz_type_0 = cast(list[float], data)

                return vard_frequency_hz_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(list[float] | None | Unset, data)

        vard_frequency_hz = _parse_vard_frequency_hz(d.pop("vard_frequency_hz", UNSET))

        def _parse_weight_on_bit_n(data: object) -> list[float] | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, list):
                    raise TypeError()
                weight_on_bit_n_type_0 = cast(list[float], data)

                return weight_on_bit_n_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(list[float] | None | Unset, data)

        weight_on_bit_n = _parse_weight_on_bit_n(d.pop("weight_on_bit_n", UNSET))

        grid = cls(
            inclination_deg=inclination_deg,
            rotary_speed_rpm=rotary_speed_rpm,
            shock_sub_stiffness_n_m=shock_sub_stiffness_n_m,
            vard_force_amplitude_n=vard_force_amplitude_n,
            vard_frequency_hz=vard_frequency_hz,
            weight_on_bit_n=weight_on_bit_n,
        )

        return grid
