from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, cast

from attrs import define as _attrs_define

from ..types import UNSET, Unset

T = TypeVar("T", bound="Constraints")


@_attrs_define
class Constraints:
    """
    Attributes:
        min_bit_dynamic_amplitude_n (float | None | Unset): Smallest VARD harmonic amplitude of the bit force, N.
        min_stabilizer_spacing_m (float | Unset): Smallest distance between neighbouring supports, m. Default: 3.0.
        resonance_margin (float | Unset): Relative distance from every excitation (ratio). Default: 0.1.
        resonance_modes (int | Unset): Axial and lateral modes held clear (count). Default: 4.
        rotary_harmonics (list[int] | Unset): Multiples k of the rotary speed that excite (1 to 50, count).
    """

    min_bit_dynamic_amplitude_n: float | None | Unset = UNSET
    min_stabilizer_spacing_m: float | Unset = 3.0
    resonance_margin: float | Unset = 0.1
    resonance_modes: int | Unset = 4
    rotary_harmonics: list[int] | Unset = UNSET

    def to_dict(self) -> dict[str, Any]:
        min_bit_dynamic_amplitude_n: float | None | Unset
        if isinstance(self.min_bit_dynamic_amplitude_n, Unset):
            min_bit_dynamic_amplitude_n = UNSET
        else:
            min_bit_dynamic_amplitude_n = self.min_bit_dynamic_amplitude_n

        min_stabilizer_spacing_m = self.min_stabilizer_spacing_m

        resonance_margin = self.resonance_margin

        resonance_modes = self.resonance_modes

        rotary_harmonics: list[int] | Unset = UNSET
        if not isinstance(self.rotary_harmonics, Unset):
            rotary_harmonics = self.rotary_harmonics

        field_dict: dict[str, Any] = {}

        field_dict.update({})
        if min_bit_dynamic_amplitude_n is not UNSET:
            field_dict["min_bit_dynamic_amplitude_n"] = min_bit_dynamic_amplitude_n
        if min_stabilizer_spacing_m is not UNSET:
            field_dict["min_stabilizer_spacing_m"] = min_stabilizer_spacing_m
        if resonance_margin is not UNSET:
            field_dict["resonance_margin"] = resonance_margin
        if resonance_modes is not UNSET:
            field_dict["resonance_modes"] = resonance_modes
        if rotary_harmonics is not UNSET:
            field_dict["rotary_harmonics"] = rotary_harmonics

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)

        def _parse_min_bit_dynamic_amplitude_n(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        min_bit_dynamic_amplitude_n = _parse_min_bit_dynamic_amplitude_n(d.pop("min_bit_dynamic_amplitude_n", UNSET))

        min_stabilizer_spacing_m = d.pop("min_stabilizer_spacing_m", UNSET)

        resonance_margin = d.pop("resonance_margin", UNSET)

        resonance_modes = d.pop("resonance_modes", UNSET)

        rotary_harmonics = cast(list[int], d.pop("rotary_harmonics", UNSET))

        constraints = cls(
            min_bit_dynamic_amplitude_n=min_bit_dynamic_amplitude_n,
            min_stabilizer_spacing_m=min_stabilizer_spacing_m,
            resonance_margin=resonance_margin,
            resonance_modes=resonance_modes,
            rotary_harmonics=rotary_harmonics,
        )

        return constraints
