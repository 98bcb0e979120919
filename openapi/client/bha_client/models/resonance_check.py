from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar, cast

from attrs import define as _attrs_define
from attrs import field as _attrs_field

if TYPE_CHECKING:
    from ..models.resonance_margin import ResonanceMargin


T = TypeVar("T", bound="ResonanceCheck")


@_attrs_define
class ResonanceCheck:
    """
    Attributes:
        binding (None | ResonanceMargin): The smallest margin; null: none checked.
        margins (list[ResonanceMargin]): Every mode-excitation pair checked.
        required_margin (float): Margin required of every pair (ratio).
        satisfied (bool): Every margin is met.
    """

    binding: None | ResonanceMargin
    margins: list[ResonanceMargin]
    required_margin: float
    satisfied: bool
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        from ..models.resonance_margin import ResonanceMargin  # noqa: PLC0415

        binding: dict[str, Any] | None
        if isinstance(self.binding, ResonanceMargin):
            binding = self.binding.to_dict()
        else:
            binding = self.binding

        margins = []
        for margins_item_data in self.margins:
            margins_item = margins_item_data.to_dict()
            margins.append(margins_item)

        required_margin = self.required_margin

        satisfied = self.satisfied

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "binding": binding,
                "margins": margins,
                "required_margin": required_margin,
                "satisfied": satisfied,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.resonance_margin import ResonanceMargin  # noqa: PLC0415

        d = dict(src_dict)

        def _parse_binding(data: object) -> None | ResonanceMargin:
            if data is None:
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                binding_type_0 = ResonanceMargin.from_dict(data)

                return binding_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(None | ResonanceMargin, data)

        binding = _parse_binding(d.pop("binding"))

        margins = []
        _margins = d.pop("margins")
        for margins_item_data in _margins:
            margins_item = ResonanceMargin.from_dict(margins_item_data)

            margins.append(margins_item)

        required_margin = d.pop("required_margin")

        satisfied = d.pop("satisfied")

        resonance_check = cls(
            binding=binding,
            margins=margins,
            required_margin=required_margin,
            satisfied=satisfied,
        )

        resonance_check.additional_properties = d
        return resonance_check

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
