from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, cast

from attrs import define as _attrs_define

from ..types import UNSET, Unset

T = TypeVar("T", bound="Resonance")


@_attrs_define
class Resonance:
    """Resonance-avoidance settings; every field has a default.

    Attributes:
        margin (float | Unset): Required separation relative to the natural frequency, dimensionless. Default: 0.1.
        modes (int | Unset): Number of axial and of lateral natural frequencies checked (count). Default: 4.
        rotary_harmonics (list[int] | Unset): Harmonic orders k of the rotary speed (1 to 50), excitation k * rpm / 60
            Hz.
    """

    margin: float | Unset = 0.1
    modes: int | Unset = 4
    rotary_harmonics: list[int] | Unset = UNSET

    def to_dict(self) -> dict[str, Any]:
        margin = self.margin

        modes = self.modes

        rotary_harmonics: list[int] | Unset = UNSET
        if not isinstance(self.rotary_harmonics, Unset):
            rotary_harmonics = self.rotary_harmonics

        field_dict: dict[str, Any] = {}

        field_dict.update({})
        if margin is not UNSET:
            field_dict["margin"] = margin
        if modes is not UNSET:
            field_dict["modes"] = modes
        if rotary_harmonics is not UNSET:
            field_dict["rotary_harmonics"] = rotary_harmonics

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        margin = d.pop("margin", UNSET)

        modes = d.pop("modes", UNSET)

        rotary_harmonics = cast(list[int], d.pop("rotary_harmonics", UNSET))

        resonance = cls(
            margin=margin,
            modes=modes,
            rotary_harmonics=rotary_harmonics,
        )

        return resonance
