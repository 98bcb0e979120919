from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar, cast

from attrs import define as _attrs_define

from ..types import UNSET, Unset

if TYPE_CHECKING:
    from ..models.quantity import Quantity
    from ..models.side_force_window import SideForceWindow


T = TypeVar("T", bound="Constraints")


@_attrs_define
class Constraints:
    """
    Attributes:
        bit_side_force_n (None | SideForceWindow | Unset): Window of the static side force at the bit, N, positive
            toward the high side: the BHA's tendency (positive builds angle, negative drops it; a window about 0 holds it).
        min_bit_dynamic_amplitude_n (float | None | Quantity | str | Unset): Smallest VARD harmonic amplitude of the bit
            force, N.
        min_stabilizer_spacing_m (float | Quantity | str | Unset): Smallest distance between neighbouring supports, m.
            Default: 3.0.
        resonance_margin (float | Unset): Relative distance from every excitation (ratio). Default: 0.1.
        resonance_modes (int | Unset): Axial and lateral modes held clear (count). Default: 4.
        rotary_harmonics (list[int] | Unset): Multiples k of the rotary speed that excite (1 to 50, count).
    """

    bit_side_force_n: None | SideForceWindow | Unset = UNSET
    min_bit_dynamic_amplitude_n: float | None | Quantity | str | Unset = UNSET
    min_stabilizer_spacing_m: float | Quantity | str | Unset = 3.0
    resonance_margin: float | Unset = 0.1
    resonance_modes: int | Unset = 4
    rotary_harmonics: list[int] | Unset = UNSET

    def to_dict(self) -> dict[str, Any]:
        from ..models.quantity import Quantity  # noqa: PLC0415
        from ..models.side_force_window import SideForceWindow  # noqa: PLC0415

        bit_side_force_n: dict[str, Any] | None | Unset
        if isinstance(self.bit_side_force_n, Unset):
            bit_side_force_n = UNSET
        elif isinstance(self.bit_side_force_n, SideForceWindow):
            bit_side_force_n = self.bit_side_force_n.to_dict()
        else:
            bit_side_force_n = self.bit_side_force_n

        min_bit_dynamic_amplitude_n: dict[str, Any] | float | None | str | Unset
        if isinstance(self.min_bit_dynamic_amplitude_n, Unset):
            min_bit_dynamic_amplitude_n = UNSET
        elif isinstance(self.min_bit_dynamic_amplitude_n, Quantity):
            min_bit_dynamic_amplitude_n = self.min_bit_dynamic_amplitude_n.to_dict()
        else:
            min_bit_dynamic_amplitude_n = self.min_bit_dynamic_amplitude_n

        min_stabilizer_spacing_m: dict[str, Any] | float | str | Unset
        if isinstance(self.min_stabilizer_spacing_m, Unset):
            min_stabilizer_spacing_m = UNSET
        elif isinstance(self.min_stabilizer_spacing_m, Quantity):
            min_stabilizer_spacing_m = self.min_stabilizer_spacing_m.to_dict()
        else:
            min_stabilizer_spacing_m = self.min_stabilizer_spacing_m

        resonance_margin = self.resonance_margin

        resonance_modes = self.resonance_modes

        rotary_harmonics: list[int] | Unset = UNSET
        if not isinstance(self.rotary_harmonics, Unset):
            rotary_harmonics = self.rotary_harmonics

        field_dict: dict[str, Any] = {}

        field_dict.update({})
        if bit_side_force_n is not UNSET:
            field_dict["bit_side_force_n"] = bit_side_force_n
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
        from ..models.quantity import Quantity  # noqa: PLC0415
        from ..models.side_force_window import SideForceWindow  # noqa: PLC0415

        d = dict(src_dict)

        def _parse_bit_side_force_n(data: object) -> None | SideForceWindow | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                bit_side_force_n_type_0 = SideForceWindow.from_dict(data)

                return bit_side_force_n_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(None | SideForceWindow | Unset, data)

        bit_side_force_n = _parse_bit_side_force_n(d.pop("bit_side_force_n", UNSET))

        def _parse_min_bit_dynamic_amplitude_n(data: object) -> float | None | Quantity | str | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                min_bit_dynamic_amplitude_n_type_1 = Quantity.from_dict(data)

                return min_bit_dynamic_amplitude_n_type_1
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(float | None | Quantity | str | Unset, data)

        min_bit_dynamic_amplitude_n = _parse_min_bit_dynamic_amplitude_n(d.pop("min_bit_dynamic_amplitude_n", UNSET))

        def _parse_min_stabilizer_spacing_m(data: object) -> float | Quantity | str | Unset:
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                min_stabilizer_spacing_m_type_1 = Quantity.from_dict(data)

                return min_stabilizer_spacing_m_type_1
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(float | Quantity | str | Unset, data)

        min_stabilizer_spacing_m = _parse_min_stabilizer_spacing_m(d.pop("min_stabilizer_spacing_m", UNSET))

        resonance_margin = d.pop("resonance_margin", UNSET)

        resonance_modes = d.pop("resonance_modes", UNSET)

        rotary_harmonics = cast(list[int], d.pop("rotary_harmonics", UNSET))

        constraints = cls(
            bit_side_force_n=bit_side_force_n,
            min_bit_dynamic_amplitude_n=min_bit_dynamic_amplitude_n,
            min_stabilizer_spacing_m=min_stabilizer_spacing_m,
            resonance_margin=resonance_margin,
            resonance_modes=resonance_modes,
            rotary_harmonics=rotary_harmonics,
        )

        return constraints
