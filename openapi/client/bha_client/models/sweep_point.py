from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar, cast

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

if TYPE_CHECKING:
    from ..models.bit_force import BitForce
    from ..models.checked_frequencies import CheckedFrequencies
    from ..models.point_contact import PointContact
    from ..models.resonance_margin import ResonanceMargin
    from ..models.sweep_point_inputs import SweepPointInputs


T = TypeVar("T", bound="SweepPoint")


@_attrs_define
class SweepPoint:
    """One point: its inputs and the summary of its simulation (or why it has none).

    Attributes:
        error (None | str): Why the point has no result (text); null when it has.
        inputs (SweepPointInputs): The swept and sampled inputs, each in its unit.
        status (str): ok, invalid (the case was refused), not_run (the sweep's time limit came first) or why the run
            failed.
        success (bool): The point's case was valid and its integration finished.
        binding_margin (None | ResonanceMargin | Unset): The smallest margin.
        bit_force (BitForce | None | Unset): Static and dynamic bit force, N.
        bit_side_force_n (float | None | Unset): Static bit side force, N, positive toward the high side.
        build_s (float | None | Unset): Model build time in its worker, s.
        contact (list[PointContact] | Unset): Per span contact summary.
        contact_severity_n (float | None | Unset): Sum of the spans' mean contact force, N.
        natural_frequencies_hz (CheckedFrequencies | None | Unset): The checked natural frequencies, Hz.
        resonance_satisfied (bool | None | Unset): Every resonance margin is met.
        vibration_severity_n (float | None | Unset): Sum of the spans' vibration severity, N.
    """

    error: None | str
    inputs: SweepPointInputs
    status: str
    success: bool
    binding_margin: None | ResonanceMargin | Unset = UNSET
    bit_force: BitForce | None | Unset = UNSET
    bit_side_force_n: float | None | Unset = UNSET
    build_s: float | None | Unset = UNSET
    contact: list[PointContact] | Unset = UNSET
    contact_severity_n: float | None | Unset = UNSET
    natural_frequencies_hz: CheckedFrequencies | None | Unset = UNSET
    resonance_satisfied: bool | None | Unset = UNSET
    vibration_severity_n: float | None | Unset = UNSET
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        from ..models.bit_force import BitForce  # noqa: PLC0415
        from ..models.checked_frequencies import CheckedFrequencies  # noqa: PLC0415
        from ..models.resonance_margin import ResonanceMargin  # noqa: PLC0415

        error: None | str
        error = self.error

        inputs = self.inputs.to_dict()

        status = self.status

        success = self.success

        binding_margin: dict[str, Any] | None | Unset
        if isinstance(self.binding_margin, Unset):
            binding_margin = UNSET
        elif isinstance(self.binding_margin, ResonanceMargin):
            binding_margin = self.binding_margin.to_dict()
        else:
            binding_margin = self.binding_margin

        bit_force: dict[str, Any] | None | Unset
        if isinstance(self.bit_force, Unset):
            bit_force = UNSET
        elif isinstance(self.bit_force, BitForce):
            bit_force = self.bit_force.to_dict()
        else:
            bit_force = self.bit_force

        bit_side_force_n: float | None | Unset
        if isinstance(self.bit_side_force_n, Unset):
            bit_side_force_n = UNSET
        else:
            bit_side_force_n = self.bit_side_force_n

        build_s: float | None | Unset
        if isinstance(self.build_s, Unset):
            build_s = UNSET
        else:
            build_s = self.build_s

        contact: list[dict[str, Any]] | Unset = UNSET
        if not isinstance(self.contact, Unset):
            contact = []
            for contact_item_data in self.contact:
                contact_item = contact_item_data.to_dict()
                contact.append(contact_item)

        contact_severity_n: float | None | Unset
        if isinstance(self.contact_severity_n, Unset):
            contact_severity_n = UNSET
        else:
            contact_severity_n = self.contact_severity_n

        natural_frequencies_hz: dict[str, Any] | None | Unset
        if isinstance(self.natural_frequencies_hz, Unset):
            natural_frequencies_hz = UNSET
        elif isinstance(self.natural_frequencies_hz, CheckedFrequencies):
            natural_frequencies_hz = self.natural_frequencies_hz.to_dict()
        else:
            natural_frequencies_hz = self.natural_frequencies_hz

        resonance_satisfied: bool | None | Unset
        if isinstance(self.resonance_satisfied, Unset):
            resonance_satisfied = UNSET
        else:
            resonance_satisfied = self.resonance_satisfied

        vibration_severity_n: float | None | Unset
        if isinstance(self.vibration_severity_n, Unset):
            vibration_severity_n = UNSET
        else:
            vibration_severity_n = self.vibration_severity_n

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "error": error,
                "inputs": inputs,
                "status": status,
                "success": success,
            }
        )
        if binding_margin is not UNSET:
            field_dict["binding_margin"] = binding_margin
        if bit_force is not UNSET:
            field_dict["bit_force"] = bit_force
        if bit_side_force_n is not UNSET:
            field_dict["bit_side_force_n"] = bit_side_force_n
        if build_s is not UNSET:
            field_dict["build_s"] = build_s
        if contact is not UNSET:
            field_dict["contact"] = contact
        if contact_severity_n is not UNSET:
            field_dict["contact_severity_n"] = contact_severity_n
        if natural_frequencies_hz is not UNSET:
            field_dict["natural_frequencies_hz"] = natural_frequencies_hz
        if resonance_satisfied is not UNSET:
            field_dict["resonance_satisfied"] = resonance_satisfied
        if vibration_severity_n is not UNSET:
            field_dict["vibration_severity_n"] = vibration_severity_n

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.bit_force import BitForce  # noqa: PLC0415
        from ..models.checked_frequencies import CheckedFrequencies  # noqa: PLC0415
        from ..models.point_contact import PointContact  # noqa: PLC0415
        from ..models.resonance_margin import ResonanceMargin  # noqa: PLC0415
        from ..models.sweep_point_inputs import SweepPointInputs  # noqa: PLC0415

        d = dict(src_dict)

        def _parse_error(data: object) -> None | str:
            if data is None:
                return data
            return cast(None | str, data)

        error = _parse_error(d.pop("error"))

        inputs = SweepPointInputs.from_dict(d.pop("inputs"))

        status = d.pop("status")

        success = d.pop("success")

        def _parse_binding_margin(data: object) -> None | ResonanceMargin | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                binding_margin_type_0 = ResonanceMargin.from_dict(data)

                return binding_margin_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(None | ResonanceMargin | Unset, data)

        binding_margin = _parse_binding_margin(d.pop("binding_margin", UNSET))

        def _parse_bit_force(data: object) -> BitForce | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                bit_force_type_0 = BitForce.from_dict(data)

                return bit_force_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(BitForce | None | Unset, data)

        bit_force = _parse_bit_force(d.pop("bit_force", UNSET))

        def _parse_bit_side_force_n(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        bit_side_force_n = _parse_bit_side_force_n(d.pop("bit_side_force_n", UNSET))

        def _parse_build_s(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        build_s = _parse_build_s(d.pop("build_s", UNSET))

        _contact = d.pop("contact", UNSET)
        contact: list[PointContact] | Unset = UNSET
        if _contact is not UNSET:
            contact = []
            for contact_item_data in _contact:
                contact_item = PointContact.from_dict(contact_item_data)

                contact.append(contact_item)

        def _parse_contact_severity_n(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        contact_severity_n = _parse_contact_severity_n(d.pop("contact_severity_n", UNSET))

        def _parse_natural_frequencies_hz(data: object) -> CheckedFrequencies | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                natural_frequencies_hz_type_0 = CheckedFrequencies.from_dict(data)

                return natural_frequencies_hz_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(CheckedFrequencies | None | Unset, data)

        natural_frequencies_hz = _parse_natural_frequencies_hz(d.pop("natural_frequencies_hz", UNSET))

        def _parse_resonance_satisfied(data: object) -> bool | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(bool | None | Unset, data)

        resonance_satisfied = _parse_resonance_satisfied(d.pop("resonance_satisfied", UNSET))

        def _parse_vibration_severity_n(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        vibration_severity_n = _parse_vibration_severity_n(d.pop("vibration_severity_n", UNSET))

        sweep_point = cls(
            error=error,
            inputs=inputs,
            status=status,
            success=success,
            binding_margin=binding_margin,
            bit_force=bit_force,
            bit_side_force_n=bit_side_force_n,
            build_s=build_s,
            contact=contact,
            contact_severity_n=contact_severity_n,
            natural_frequencies_hz=natural_frequencies_hz,
            resonance_satisfied=resonance_satisfied,
            vibration_severity_n=vibration_severity_n,
        )

        sweep_point.additional_properties = d
        return sweep_point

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
