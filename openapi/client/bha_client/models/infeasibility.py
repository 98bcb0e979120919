from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar, cast

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..models.infeasibility_constraint import InfeasibilityConstraint, check_infeasibility_constraint
from ..models.infeasibility_family_type_0 import InfeasibilityFamilyType0, check_infeasibility_family_type_0
from ..types import UNSET, Unset

if TYPE_CHECKING:
    from ..models.excitation import Excitation
    from ..models.side_force_bounds import SideForceBounds


T = TypeVar("T", bound="Infeasibility")


@_attrs_define
class Infeasibility:
    """The binding constraint when no design meets them all, in the request's terms.

    Attributes:
        constraint (InfeasibilityConstraint): The request's constraint that binds (text).
        moved_by (list[str]): The design variables that move it (text).
        required (float | SideForceBounds): What it requires: the margin (ratio), spacing (m), amplitude (N) or window.
        bit_dynamic_amplitude_n (float | None | Unset): min_bit_dynamic_amplitude_n: the amplitude, N.
        bit_side_force_n (float | None | Unset): bit_side_force_n: the force, N.
        excitation (Excitation | None | Unset): resonance_margin: held away from.
        family (InfeasibilityFamilyType0 | None | Unset): resonance_margin: the family.
        margin (float | None | Unset): resonance_margin: the margin reached (ratio).
        mode (int | None | Unset): resonance_margin: the mode number (count).
        natural_frequency_hz (float | None | Unset): resonance_margin: its f_n, Hz.
        spacing_m (float | None | Unset): min_stabilizer_spacing_m: least spacing, m.
    """

    constraint: InfeasibilityConstraint
    moved_by: list[str]
    required: float | SideForceBounds
    bit_dynamic_amplitude_n: float | None | Unset = UNSET
    bit_side_force_n: float | None | Unset = UNSET
    excitation: Excitation | None | Unset = UNSET
    family: InfeasibilityFamilyType0 | None | Unset = UNSET
    margin: float | None | Unset = UNSET
    mode: int | None | Unset = UNSET
    natural_frequency_hz: float | None | Unset = UNSET
    spacing_m: float | None | Unset = UNSET
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        from ..models.excitation import Excitation  # noqa: PLC0415
        from ..models.side_force_bounds import SideForceBounds  # noqa: PLC0415

        constraint: str = self.constraint

        moved_by = self.moved_by

        required: dict[str, Any] | float
        if isinstance(self.required, SideForceBounds):
            required = self.required.to_dict()
        else:
            required = self.required

        bit_dynamic_amplitude_n: float | None | Unset
        if isinstance(self.bit_dynamic_amplitude_n, Unset):
            bit_dynamic_amplitude_n = UNSET
        else:
            bit_dynamic_amplitude_n = self.bit_dynamic_amplitude_n

        bit_side_force_n: float | None | Unset
        if isinstance(self.bit_side_force_n, Unset):
            bit_side_force_n = UNSET
        else:
            bit_side_force_n = self.bit_side_force_n

        excitation: dict[str, Any] | None | Unset
        if isinstance(self.excitation, Unset):
            excitation = UNSET
        elif isinstance(self.excitation, Excitation):
            excitation = self.excitation.to_dict()
        else:
            excitation = self.excitation

        family: None | str | Unset
        if isinstance(self.family, Unset):
            family = UNSET
        elif isinstance(self.family, str):
            family = self.family
        else:
            family = self.family

        margin: float | None | Unset
        if isinstance(self.margin, Unset):
            margin = UNSET
        else:
            margin = self.margin

        mode: int | None | Unset
        if isinstance(self.mode, Unset):
            mode = UNSET
        else:
            mode = self.mode

        natural_frequency_hz: float | None | Unset
        if isinstance(self.natural_frequency_hz, Unset):
            natural_frequency_hz = UNSET
        else:
            natural_frequency_hz = self.natural_frequency_hz

        spacing_m: float | None | Unset
        if isinstance(self.spacing_m, Unset):
            spacing_m = UNSET
        else:
            spacing_m = self.spacing_m

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "constraint": constraint,
                "moved_by": moved_by,
                "required": required,
            }
        )
        if bit_dynamic_amplitude_n is not UNSET:
            field_dict["bit_dynamic_amplitude_n"] = bit_dynamic_amplitude_n
        if bit_side_force_n is not UNSET:
            field_dict["bit_side_force_n"] = bit_side_force_n
        if excitation is not UNSET:
            field_dict["excitation"] = excitation
        if family is not UNSET:
            field_dict["family"] = family
        if margin is not UNSET:
            field_dict["margin"] = margin
        if mode is not UNSET:
            field_dict["mode"] = mode
        if natural_frequency_hz is not UNSET:
            field_dict["natural_frequency_hz"] = natural_frequency_hz
        if spacing_m is not UNSET:
            field_dict["spacing_m"] = spacing_m

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.excitation import Excitation  # noqa: PLC0415
        from ..models.side_force_bounds import SideForceBounds  # noqa: PLC0415

        d = dict(src_dict)
        constraint = check_infeasibility_constraint(d.pop("constraint"))

        moved_by = cast(list[str], d.pop("moved_by"))

        def _parse_required(data: object) -> float | SideForceBounds:
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                required_type_1 = SideForceBounds.from_dict(data)

                return required_type_1
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(float | SideForceBounds, data)

        required = _parse_required(d.pop("required"))

        def _parse_bit_dynamic_amplitude_n(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        bit_dynamic_amplitude_n = _parse_bit_dynamic_amplitude_n(d.pop("bit_dynamic_amplitude_n", UNSET))

        def _parse_bit_side_force_n(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        bit_side_force_n = _parse_bit_side_force_n(d.pop("bit_side_force_n", UNSET))

        def _parse_excitation(data: object) -> Excitation | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                excitation_type_0 = Excitation.from_dict(data)

                return excitation_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(Excitation | None | Unset, data)

        excitation = _parse_excitation(d.pop("excitation", UNSET))

        def _parse_family(data: object) -> InfeasibilityFamilyType0 | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, str):
                    raise TypeError()
                family_type_0 = check_infeasibility_family_type_0(data)

                return family_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(InfeasibilityFamilyType0 | None | Unset, data)

        family = _parse_family(d.pop("family", UNSET))

        def _parse_margin(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        margin = _parse_margin(d.pop("margin", UNSET))

        def _parse_mode(data: object) -> int | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(int | None | Unset, data)

        mode = _parse_mode(d.pop("mode", UNSET))

        def _parse_natural_frequency_hz(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        natural_frequency_hz = _parse_natural_frequency_hz(d.pop("natural_frequency_hz", UNSET))

        def _parse_spacing_m(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        spacing_m = _parse_spacing_m(d.pop("spacing_m", UNSET))

        infeasibility = cls(
            constraint=constraint,
            moved_by=moved_by,
            required=required,
            bit_dynamic_amplitude_n=bit_dynamic_amplitude_n,
            bit_side_force_n=bit_side_force_n,
            excitation=excitation,
            family=family,
            margin=margin,
            mode=mode,
            natural_frequency_hz=natural_frequency_hz,
            spacing_m=spacing_m,
        )

        infeasibility.additional_properties = d
        return infeasibility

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
