from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar, cast

from attrs import define as _attrs_define

from ..types import UNSET, Unset

if TYPE_CHECKING:
    from ..models.quantity import Quantity


T = TypeVar("T", bound="Grid")


@_attrs_define
class Grid:
    """Values of each swept input; the full product is evaluated.

    Attributes:
        inclination_deg (list[float | Quantity | str] | None | Unset): Hole inclinations from vertical, degrees (0 to
            90): a map of vibration against inclination and rpm is what a planner reads before a build section.
        rotary_speed_rpm (list[float | Quantity | str] | None | Unset): Rotary speeds, rpm.
        shock_sub_stiffness_n_m (list[float | Quantity | str] | None | Unset): Shock-sub axial stiffnesses, N/m.
        vard_force_amplitude_n (list[float | Quantity | str] | None | Unset): VARD force amplitudes, N.
        vard_frequency_hz (list[float | Quantity | str] | None | Unset): VARD frequencies, Hz.
        weight_on_bit_n (list[float | Quantity | str] | None | Unset): Weights on bit, N.
    """

    inclination_deg: list[float | Quantity | str] | None | Unset = UNSET
    rotary_speed_rpm: list[float | Quantity | str] | None | Unset = UNSET
    shock_sub_stiffness_n_m: list[float | Quantity | str] | None | Unset = UNSET
    vard_force_amplitude_n: list[float | Quantity | str] | None | Unset = UNSET
    vard_frequency_hz: list[float | Quantity | str] | None | Unset = UNSET
    weight_on_bit_n: list[float | Quantity | str] | None | Unset = UNSET

    def to_dict(self) -> dict[str, Any]:
        from ..models.quantity import Quantity  # noqa: PLC0415

        inclination_deg: list[dict[str, Any] | float | str] | None | Unset
        if isinstance(self.inclination_deg, Unset):
            inclination_deg = UNSET
        elif isinstance(self.inclination_deg, list):
            inclination_deg = []
            for inclination_deg_type_0_item_data in self.inclination_deg:
                inclination_deg_type_0_item: dict[str, Any] | float | str
                if isinstance(inclination_deg_type_0_item_data, Quantity):
                    inclination_deg_type_0_item = inclination_deg_type_0_item_data.to_dict()
                else:
                    inclination_deg_type_0_item = inclination_deg_type_0_item_data
                inclination_deg.append(inclination_deg_type_0_item)

        else:
            inclination_deg = self.inclination_deg

        rotary_speed_rpm: list[dict[str, Any] | float | str] | None | Unset
        if isinstance(self.rotary_speed_rpm, Unset):
            rotary_speed_rpm = UNSET
        elif isinstance(self.rotary_speed_rpm, list):
            rotary_speed_rpm = []
            for rotary_speed_rpm_type_0_item_data in self.rotary_speed_rpm:
                rotary_speed_rpm_type_0_item: dict[str, Any] | float | str
                if isinstance(rotary_speed_rpm_type_0_item_data, Quantity):
                    rotary_speed_rpm_type_0_item = rotary_speed_rpm_type_0_item_data.to_dict()
                else:
                    rotary_speed_rpm_type_0_item = rotary_speed_rpm_type_0_item_data
                rotary_speed_rpm.append(rotary_speed_rpm_type_0_item)

        else:
            rotary_speed_rpm = self.rotary_speed_rpm

        shock_sub_stiffness_n_m: list[dict[str, Any] | float | str] | None | Unset
        if isinstance(self.shock_sub_stiffness_n_m, Unset):
            shock_sub_stiffness_n_m = UNSET
        elif isinstance(self.shock_sub_stiffness_n_m, list):
            shock_sub_stiffness_n_m = []
            for shock_sub_stiffness_n_m_type_0_item_data in self.shock_sub_stiffness_n_m:
                shock_sub_stiffness_n_m_type_0_item: dict[str, Any] | float | str
                if isinstance(shock_sub_stiffness_n_m_type_0_item_data, Quantity):
                    shock_sub_stiffness_n_m_type_0_item = shock_sub_stiffness_n_m_type_0_item_data.to_dict()
                else:
                    shock_sub_stiffness_n_m_type_0_item = shock_sub_stiffness_n_m_type_0_item_data
                shock_sub_stiffness_n_m.append(shock_sub_stiffness_n_m_type_0_item)

        else:
            shock_sub_stiffness_n_m = self.shock_sub_stiffness_n_m

        vard_force_amplitude_n: list[dict[str, Any] | float | str] | None | Unset
        if isinstance(self.vard_force_amplitude_n, Unset):
            vard_force_amplitude_n = UNSET
        elif isinstance(self.vard_force_amplitude_n, list):
            vard_force_amplitude_n = []
            for vard_force_amplitude_n_type_0_item_data in self.vard_force_amplitude_n:
                vard_force_amplitude_n_type_0_item: dict[str, Any] | float | str
                if isinstance(vard_force_amplitude_n_type_0_item_data, Quantity):
                    vard_force_amplitude_n_type_0_item = vard_force_amplitude_n_type_0_item_data.to_dict()
                else:
                    vard_force_amplitude_n_type_0_item = vard_force_amplitude_n_type_0_item_data
                vard_force_amplitude_n.append(vard_force_amplitude_n_type_0_item)

        else:
            vard_force_amplitude_n = self.vard_force_amplitude_n

        vard_frequency_hz: list[dict[str, Any] | float | str] | None | Unset
        if isinstance(self.vard_frequency_hz, Unset):
            vard_frequency_hz = UNSET
        elif isinstance(self.vard_frequency_hz, list):
            vard_frequency_hz = []
            for vard_frequency_hz_type_0_item_data in self.vard_frequency_hz:
                vard_frequency_hz_type_0_item: dict[str, Any] | float | str
                if isinstance(vard_frequency_hz_type_0_item_data, Quantity):
                    vard_frequency_hz_type_0_item = vard_frequency_hz_type_0_item_data.to_dict()
                else:
                    vard_frequency_hz_type_0_item = vard_frequency_hz_type_0_item_data
                vard_frequency_hz.append(vard_frequency_hz_type_0_item)

        else:
            vard_frequency_hz = self.vard_frequency_hz

        weight_on_bit_n: list[dict[str, Any] | float | str] | None | Unset
        if isinstance(self.weight_on_bit_n, Unset):
            weight_on_bit_n = UNSET
        elif isinstance(self.weight_on_bit_n, list):
            weight_on_bit_n = []
            for weight_on_bit_n_type_0_item_data in self.weight_on_bit_n:
                weight_on_bit_n_type_0_item: dict[str, Any] | float | str
                if isinstance(weight_on_bit_n_type_0_item_data, Quantity):
                    weight_on_bit_n_type_0_item = weight_on_bit_n_type_0_item_data.to_dict()
                else:
                    weight_on_bit_n_type_0_item = weight_on_bit_n_type_0_item_data
                weight_on_bit_n.append(weight_on_bit_n_type_0_item)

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
        from ..models.quantity import Quantity  # noqa: PLC0415

        d = dict(src_dict)

        def _parse_inclination_deg(data: object) -> list[float | Quantity | str] | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, list):
                    raise TypeError()
                inclination_deg_type_0 = []
                _inclination_deg_type_0 = data
                for inclination_deg_type_0_item_data in _inclination_deg_type_0:

                    def _parse_inclination_deg_type_0_item(data: object) -> float | Quantity | str:
                        try:
                            if not isinstance(data, dict):
                                raise TypeError()
                            inclination_deg_type_0_item_type_1 = Quantity.from_dict(data)

                            return inclination_deg_type_0_item_type_1
                        except (TypeError, ValueError, AttributeError, KeyError):
                            pass
                        return cast(float | Quantity | str, data)

                    inclination_deg_type_0_item = _parse_inclination_deg_type_0_item(inclination_deg_type_0_item_data)

                    inclination_deg_type_0.append(inclination_deg_type_0_item)

                return inclination_deg_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(list[float | Quantity | str] | None | Unset, data)

        inclination_deg = _parse_inclination_deg(d.pop("inclination_deg", UNSET))

        def _parse_rotary_speed_rpm(data: object) -> list[float | Quantity | str] | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, list):
                    raise TypeError()
                rotary_speed_rpm_type_0 = []
                _rotary_speed_rpm_type_0 = data
                for rotary_speed_rpm_type_0_item_data in _rotary_speed_rpm_type_0:

                    def _parse_rotary_speed_rpm_type_0_item(data: object) -> float | Quantity | str:
                        try:
                            if not isinstance(data, dict):
                                raise TypeError()
                            rotary_speed_rpm_type_0_item_type_1 = Quantity.from_dict(data)

                            return rotary_speed_rpm_type_0_item_type_1
                        except (TypeError, ValueError, AttributeError, KeyError):
                            pass
                        return cast(float | Quantity | str, data)

                    rotary_speed_rpm_type_0_item = _parse_rotary_speed_rpm_type_0_item(
                        rotary_speed_rpm_type_0_item_data
                    )

                    rotary_speed_rpm_type_0.append(rotary_speed_rpm_type_0_item)

                return rotary_speed_rpm_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(list[float | Quantity | str] | None | Unset, data)

        rotary_speed_rpm = _parse_rotary_speed_rpm(d.pop("rotary_speed_rpm", UNSET))

        def _parse_shock_sub_stiffness_n_m(data: object) -> list[float | Quantity | str] | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, list):
                    raise TypeError()
                shock_sub_stiffness_n_m_type_0 = []
                _shock_sub_stiffness_n_m_type_0 = data
                for shock_sub_stiffness_n_m_type_0_item_data in _shock_sub_stiffness_n_m_type_0:

                    def _parse_shock_sub_stiffness_n_m_type_0_item(data: object) -> float | Quantity | str:
                        try:
                            if not isinstance(data, dict):
                                raise TypeError()
                            shock_sub_stiffness_n_m_type_0_item_type_1 = Quantity.from_dict(data)

                            return shock_sub_stiffness_n_m_type_0_item_type_1
                        except (TypeError, ValueError, AttributeError, KeyError):
                            pass
                        return cast(float | Quantity | str, data)

                    shock_sub_stiffness_n_m_type_0_item = _parse_shock_sub_stiffness_n_m_type_0_item(
                        shock_sub_stiffness_n_m_type_0_item_data
                    )

                    shock_sub_stiffness_n_m_type_0.append(shock_sub_stiffness_n_m_type_0_item)

                return shock_sub_stiffness_n_m_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(list[float | Quantity | str] | None | Unset, data)

        shock_sub_stiffness_n_m = _parse_shock_sub_stiffness_n_m(d.pop("shock_sub_stiffness_n_m", UNSET))

        def _parse_vard_force_amplitude_n(data: object) -> list[float | Quantity | str] | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, list):
                    raise TypeError()
                vard_force_amplitude_n_type_0 = []
                _vard_force_amplitude_n_type_0 = data
                for vard_force_amplitude_n_type_0_item_data in _vard_force_amplitude_n_type_0:

                    def _parse_vard_force_amplitude_n_type_0_item(data: object) -> float | Quantity | str:
                        try:
                            if not isinstance(data, dict):
                                raise TypeError()
                            vard_force_amplitude_n_type_0_item_type_1 = Quantity.from_dict(data)

                            return vard_force_amplitude_n_type_0_item_type_1
                        except (TypeError, ValueError, AttributeError, KeyError):
                            pass
                        return cast(float | Quantity | str, data)

                    vard_force_amplitude_n_type_0_item = _parse_vard_force_amplitude_n_type_0_item(
                        vard_force_amplitude_n_type_0_item_data
                    )

                    vard_force_amplitude_n_type_0.append(vard_force_amplitude_n_type_0_item)

                return vard_force_amplitude_n_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(list[float | Quantity | str] | None | Unset, data)

        vard_force_amplitude_n = _parse_vard_force_amplitude_n(d.pop("vard_force_amplitude_n", UNSET))

        def _parse_vard_frequency_hz(data: object) -> list[float | Quantity | str] | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, list):
                    raise TypeError()
                vard_frequency_hz_type_0 = []
                _vard_frequency_hz_type_0 = data
                for vard_frequency_hz_type_0_item_data in _vard_frequency_hz_type_0:

                    def _parse_vard_frequency_hz_type_0_item(data: object) -> float | Quantity | str:
                        try:
                            if not isinstance(data, dict):
                                raise TypeError()
                            vard_frequency_hz_type_0_item_type_1 = Quantity.from_dict(data)

                            return vard_frequency_hz_type_0_item_type_1
                        except (TypeError, ValueError, AttributeError, KeyError):
                            pass
                        return cast(float | Quantity | str, data)

                    vard_frequency_hz_type_0_item = _parse_vard_frequency_hz_type_0_item(
                        vard_frequency_hz_type_0_item_data
                    )

                    vard_frequency_hz_type_0.append(vard_frequency_hz_type_0_item)

                return vard_frequency_hz_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(list[float | Quantity | str] | None | Unset, data)

        vard_frequency_hz = _parse_vard_frequency_hz(d.pop("vard_frequency_hz", UNSET))

        def _parse_weight_on_bit_n(data: object) -> list[float | Quantity | str] | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, list):
                    raise TypeError()
                weight_on_bit_n_type_0 = []
                _weight_on_bit_n_type_0 = data
                for weight_on_bit_n_type_0_item_data in _weight_on_bit_n_type_0:

                    def _parse_weight_on_bit_n_type_0_item(data: object) -> float | Quantity | str:
                        try:
                            if not isinstance(data, dict):
                                raise TypeError()
                            weight_on_bit_n_type_0_item_type_1 = Quantity.from_dict(data)

                            return weight_on_bit_n_type_0_item_type_1
                        except (TypeError, ValueError, AttributeError, KeyError):
                            pass
                        return cast(float | Quantity | str, data)

                    weight_on_bit_n_type_0_item = _parse_weight_on_bit_n_type_0_item(weight_on_bit_n_type_0_item_data)

                    weight_on_bit_n_type_0.append(weight_on_bit_n_type_0_item)

                return weight_on_bit_n_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(list[float | Quantity | str] | None | Unset, data)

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
