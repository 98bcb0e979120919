from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar

from attrs import define as _attrs_define

from ..types import UNSET, Unset

T = TypeVar("T", bound="Operation")


@_attrs_define
class Operation:
    """Operating point at the bit and the rotary table.

    Attributes:
        rotary_speed_rpm (float): Rotary speed of the string, rpm.
        weight_on_bit_n (float): Static weight on bit, N.
        torque_on_bit_n_m (float | Unset): Driving torque on bit (couples the lateral planes), N m. Default: 0.0.
    """

    rotary_speed_rpm: float
    weight_on_bit_n: float
    torque_on_bit_n_m: float | Unset = 0.0

    def to_dict(self) -> dict[str, Any]:
        rotary_speed_rpm = self.rotary_speed_rpm

        weight_on_bit_n = self.weight_on_bit_n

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
        d = dict(src_dict)
        rotary_speed_rpm = d.pop("rotary_speed_rpm")

        weight_on_bit_n = d.pop("weight_on_bit_n")

        torque_on_bit_n_m = d.pop("torque_on_bit_n_m", UNSET)

        operation = cls(
            rotary_speed_rpm=rotary_speed_rpm,
            weight_on_bit_n=weight_on_bit_n,
            torque_on_bit_n_m=torque_on_bit_n_m,
        )

        return operation
