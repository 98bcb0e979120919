from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, cast

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..models.excitation_kind import ExcitationKind, check_excitation_kind
from ..types import UNSET, Unset

T = TypeVar("T", bound="Excitation")


@_attrs_define
class Excitation:
    """What a natural frequency is held away from.

    Attributes:
        kind (ExcitationKind): rotary: the rotary harmonic k rpm / 60; vard: the VARD frequency; vard_parametric: the
            VARD frequency against twice the (lateral) natural frequency, the principal parametric resonance (text).
        harmonic (int | None | Unset): k of a rotary harmonic (count); null for the VARD excitations.
    """

    kind: ExcitationKind
    harmonic: int | None | Unset = UNSET
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        kind: str = self.kind

        harmonic: int | None | Unset
        if isinstance(self.harmonic, Unset):
            harmonic = UNSET
        else:
            harmonic = self.harmonic

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "kind": kind,
            }
        )
        if harmonic is not UNSET:
            field_dict["harmonic"] = harmonic

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        kind = check_excitation_kind(d.pop("kind"))

        def _parse_harmonic(data: object) -> int | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(int | None | Unset, data)

        harmonic = _parse_harmonic(d.pop("harmonic", UNSET))

        excitation = cls(
            kind=kind,
            harmonic=harmonic,
        )

        excitation.additional_properties = d
        return excitation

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
