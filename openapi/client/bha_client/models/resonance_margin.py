from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..models.resonance_margin_family import ResonanceMarginFamily, check_resonance_margin_family

if TYPE_CHECKING:
    from ..models.excitation import Excitation


T = TypeVar("T", bound="ResonanceMargin")


@_attrs_define
class ResonanceMargin:
    """Relative distance of a natural frequency from an excitation (model/margins.py).

    Attributes:
        excitation (Excitation): What a natural frequency is held away from.
        excitation_frequency_hz (float): The excitation frequency, Hz.
        family (ResonanceMarginFamily): The mode's family (text).
        margin (float): |f_n - f_e| / f_n (ratio); for vard_parametric, the principal parametric resonance, |2 f_n -
            f_V| / (2 f_n).
        mode (int): The mode's number within its family, from 1 (count).
        natural_frequency_hz (float): Its natural frequency, Hz.
        required (float): The margin required (ratio).
        satisfied (bool): margin >= required.
    """

    excitation: Excitation
    excitation_frequency_hz: float
    family: ResonanceMarginFamily
    margin: float
    mode: int
    natural_frequency_hz: float
    required: float
    satisfied: bool
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        excitation = self.excitation.to_dict()

        excitation_frequency_hz = self.excitation_frequency_hz

        family: str = self.family

        margin = self.margin

        mode = self.mode

        natural_frequency_hz = self.natural_frequency_hz

        required = self.required

        satisfied = self.satisfied

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "excitation": excitation,
                "excitation_frequency_hz": excitation_frequency_hz,
                "family": family,
                "margin": margin,
                "mode": mode,
                "natural_frequency_hz": natural_frequency_hz,
                "required": required,
                "satisfied": satisfied,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.excitation import Excitation  # noqa: PLC0415

        d = dict(src_dict)
        excitation = Excitation.from_dict(d.pop("excitation"))

        excitation_frequency_hz = d.pop("excitation_frequency_hz")

        family = check_resonance_margin_family(d.pop("family"))

        margin = d.pop("margin")

        mode = d.pop("mode")

        natural_frequency_hz = d.pop("natural_frequency_hz")

        required = d.pop("required")

        satisfied = d.pop("satisfied")

        resonance_margin = cls(
            excitation=excitation,
            excitation_frequency_hz=excitation_frequency_hz,
            family=family,
            margin=margin,
            mode=mode,
            natural_frequency_hz=natural_frequency_hz,
            required=required,
            satisfied=satisfied,
        )

        resonance_margin.additional_properties = d
        return resonance_margin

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
