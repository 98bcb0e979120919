from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar, cast

from attrs import define as _attrs_define

from ..types import UNSET, Unset

if TYPE_CHECKING:
    from ..models.quantity import Quantity


T = TypeVar("T", bound="Operation")


@_attrs_define
class Operation:
    """Operating point at the bit and the rotary table.

    Attributes:
        rotary_speed_rpm (float | Quantity | str): Rotary speed of the string, rpm.
        weight_on_bit_n (float | Quantity | str): Static weight on bit, N.
        torque_on_bit_n_m (float | Quantity | str | Unset): Driving torque on bit (couples the lateral planes), N m.
            Default: 0.0.
    """

    rotary_speed_rpm: float | Quantity | str
    weight_on_bit_n: float | Quantity | str
    torque_on_bit_n_m: float | Quantity | str | Unset = 0.0

    def to_dict(self) -> dict[str, Any]:
        from ..models.quantity import Quantity  # noqa: PLC0415

        rotary_speed_rpm: dict[str, Any] | float | str
        if isinstance(self.rotary_speed_rpm, Quantity):
            rotary_speed_rpm = self.rotary_speed_rpm.to_dict()
        else:
            rotary_speed_rpm = self.rotary_speed_rpm

        weight_on_bit_n: dict[str, Any] | float | str
        if isinstance(self.weight_on_bit_n, Quantity):
            weight_on_bit_n = self.weight_on_bit_n.to_dict()
        else:
            weight_on_bit_n = self.weight_on_bit_n

        torque_on_bit_n_m: dict[str, Any] | float | str | Unset
        if isinstance(self.torque_on_bit_n_m, Unset):
            torque_on_bit_n_m = UNSET
        elif isinstance(self.torque_on_bit_n_m, Quantity):
            torque_on_bit_n_m = self.torque_on_bit_n_m.to_dict()
        else:
            torque_on_bit_n_m = self.torque_on_bit_n_m

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "rotary_speed_rpm": rotary_speed_rpm,
                "weight_on_bit_n": weight_on_bit_n,
            }
        )
        if torque_on_bit_n_m is not UNSET:
            field_dict["torque_on_bit_n_m"] = torque_on_bit_n_m

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.quantity import Quantity  # noqa: PLC0415

        d = dict(src_dict)

        def _parse_rotary_speed_rpm(data: object) -> float | Quantity | str:
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                rotary_speed_rpm_type_1 = Quantity.from_dict(data)

                return rotary_speed_rpm_type_1
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(float | Quantity | str, data)

        rotary_speed_rpm = _parse_rotary_speed_rpm(d.pop("rotary_speed_rpm"))

        def _parse_weight_on_bit_n(data: object) -> float | Quantity | str:
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                weight_on_bit_n_type_1 = Quantity.from_dict(data)

                return weight_on_bit_n_type_1
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(float | Quantity | str, data)

        weight_on_bit_n = _parse_weight_on_bit_n(d.pop("weight_on_bit_n"))

        def _parse_torque_on_bit_n_m(data: object) -> float | Quantity | str | Unset:
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                torque_on_bit_n_m_type_1 = Quantity.from_dict(data)

                return torque_on_bit_n_m_type_1
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(float | Quantity | str | Unset, data)

        torque_on_bit_n_m = _parse_torque_on_bit_n_m(d.pop("torque_on_bit_n_m", UNSET))

        operation = cls(
            rotary_speed_rpm=rotary_speed_rpm,
            weight_on_bit_n=weight_on_bit_n,
            torque_on_bit_n_m=torque_on_bit_n_m,
        )

        return operation
