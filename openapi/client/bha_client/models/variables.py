from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar, cast

from attrs import define as _attrs_define

from ..types import UNSET, Unset

if TYPE_CHECKING:
    from ..models.positive_bounds import PositiveBounds
    from ..models.stabilizer_bounds import StabilizerBounds


T = TypeVar("T", bound="Variables")


@_attrs_define
class Variables:
    """
    Attributes:
        shock_sub_stiffness_n_m (None | PositiveBounds | Unset): Shock-sub axial stiffness bounds, N/m.
        stabilizer_positions_m (list[StabilizerBounds] | Unset): Stabilizer centre heights above the bit (m); the
            collars beside it lengthen and shorten so the string length is unchanged.
        vard_frequency_hz (None | PositiveBounds | Unset): VARD force frequency bounds, Hz.
    """

    shock_sub_stiffness_n_m: None | PositiveBounds | Unset = UNSET
    stabilizer_positions_m: list[StabilizerBounds] | Unset = UNSET
    vard_frequency_hz: None | PositiveBounds | Unset = UNSET

    def to_dict(self) -> dict[str, Any]:
        from ..models.positive_bounds import PositiveBounds  # noqa: PLC0415

        shock_sub_stiffness_n_m: dict[str, Any] | None | Unset
        if isinstance(self.shock_sub_stiffness_n_m, Unset):
            shock_sub_stiffness_n_m = UNSET
        elif isinstance(self.shock_sub_stiffness_n_m, PositiveBounds):
            shock_sub_stiffness_n_m = self.shock_sub_stiffness_n_m.to_dict()
        else:
            shock_sub_stiffness_n_m = self.shock_sub_stiffness_n_m

        stabilizer_positions_m: list[dict[str, Any]] | Unset = UNSET
        if not isinstance(self.stabilizer_positions_m, Unset):
            stabilizer_positions_m = []
            for stabilizer_positions_m_item_data in self.stabilizer_positions_m:
                stabilizer_positions_m_item = stabilizer_positions_m_item_data.to_dict()
                stabilizer_positions_m.append(stabilizer_positions_m_item)

        vard_frequency_hz: dict[str, Any] | None | Unset
        if isinstance(self.vard_frequency_hz, Unset):
            vard_frequency_hz = UNSET
        elif isinstance(self.vard_frequency_hz, PositiveBounds):
            vard_frequency_hz = self.vard_frequency_hz.to_dict()
        else:
            vard_frequency_hz = self.vard_frequency_hz

        field_dict: dict[str, Any] = {}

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
        from ..models.positive_bounds import PositiveBounds  # noqa: PLC0415
        from ..models.stabilizer_bounds import StabilizerBounds  # noqa: PLC0415

        d = dict(src_dict)

        def _parse_shock_sub_stiffness_n_m(data: object) -> None | PositiveBounds | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                shock_sub_stiffness_n_m_type_0 = PositiveBounds.from_dict(data)

                return shock_sub_stiffness_n_m_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(None | PositiveBounds | Unset, data)

        shock_sub_stiffness_n_m = _parse_shock_sub_stiffness_n_m(d.pop("shock_sub_stiffness_n_m", UNSET))

        _stabilizer_positions_m = d.pop("stabilizer_positions_m", UNSET)
        stabilizer_positions_m: list[StabilizerBounds] | Unset = UNSET
        if _stabilizer_positions_m is not UNSET:
            stabilizer_positions_m = []
            for stabilizer_positions_m_item_data in _stabilizer_positions_m:
                stabilizer_positions_m_item = StabilizerBounds.from_dict(stabilizer_positions_m_item_data)

                stabilizer_positions_m.append(stabilizer_positions_m_item)

        def _parse_vard_frequency_hz(data: object) -> None | PositiveBounds | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                vard_frequency_hz_type_0 = PositiveBounds.from_dict(data)

                return vard_frequency_hz_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(None | PositiveBounds | Unset, data)

        vard_frequency_hz = _parse_vard_frequency_hz(d.pop("vard_frequency_hz", UNSET))

        variables = cls(
            shock_sub_stiffness_n_m=shock_sub_stiffness_n_m,
            stabilizer_positions_m=stabilizer_positions_m,
            vard_frequency_hz=vard_frequency_hz,
        )

        return variables
