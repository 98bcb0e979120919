from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar, cast

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

if TYPE_CHECKING:
    from ..models.stabilizer_position import StabilizerPosition


T = TypeVar("T", bound="Design")


@_attrs_define
class Design:
    """Values of the request's design variables (absent ones null or empty).

    Attributes:
        shock_sub_stiffness_n_m (float | None | Unset): Shock-sub axial stiffness, N/m.
        stabilizer_positions_m (list[StabilizerPosition] | Unset): Centre heights of the moved stabilizers.
        vard_frequency_hz (float | None | Unset): VARD force frequency, Hz.
    """

    shock_sub_stiffness_n_m: float | None | Unset = UNSET
    stabilizer_positions_m: list[StabilizerPosition] | Unset = UNSET
    vard_frequency_hz: float | None | Unset = UNSET
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        shock_sub_stiffness_n_m: float | None | Unset
        if isinstance(self.shock_sub_stiffness_n_m, Unset):
            shock_sub_stiffness_n_m = UNSET
        else:
            shock_sub_stiffness_n_m = self.shock_sub_stiffness_n_m

        stabilizer_positions_m: list[dict[str, Any]] | Unset = UNSET
        if not isinstance(self.stabilizer_positions_m, Unset):
            stabilizer_positions_m = []
            for stabilizer_positions_m_item_data in self.stabilizer_positions_m:
                stabilizer_positions_m_item = stabilizer_positions_m_item_data.to_dict()
                stabilizer_positions_m.append(stabilizer_positions_m_item)

        vard_frequency_hz: float | None | Unset
        if isinstance(self.vard_frequency_hz, Unset):
            vard_frequency_hz = UNSET
        else:
            vard_frequency_hz = self.vard_frequency_hz

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update({})
        if shock_sub_stiffness_n_m is not UNSET:
            field_dict["shock_sub_stiffness_n_m"] = shock_sub_stiffness_n_m
        if stabilizer_positions_m is not UNSET:
            field_dict["stabilizer_positions_m"] = stabilizer_positions_m
        if vard_frequency_hz is not UNSET:
            field_dict["vard_frequency_hz"] = vard_frequency_hz

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.stabilizer_position import StabilizerPosition  # noqa: PLC0415

        d = dict(src_dict)

        def _parse_shock_sub_stiffness_n_m(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        shock_sub_stiffness_n_m = _parse_shock_sub_stiffness_n_m(d.pop("shock_sub_stiffness_n_m", UNSET))

        _stabilizer_positions_m = d.pop("stabilizer_positions_m", UNSET)
        stabilizer_positions_m: list[StabilizerPosition] | Unset = UNSET
        if _stabilizer_positions_m is not UNSET:
            stabilizer_positions_m = []
            for stabilizer_positions_m_item_data in _stabilizer_positions_m:
                stabilizer_positions_m_item = StabilizerPosition.from_dict(stabilizer_positions_m_item_data)

                stabilizer_positions_m.append(stabilizer_positions_m_item)

        def _parse_vard_frequency_hz(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        vard_frequency_hz = _parse_vard_frequency_hz(d.pop("vard_frequency_hz", UNSET))

        design = cls(
            shock_sub_stiffness_n_m=shock_sub_stiffness_n_m,
            stabilizer_positions_m=stabilizer_positions_m,
            vard_frequency_hz=vard_frequency_hz,
        )

        design.additional_properties = d
        return design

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
