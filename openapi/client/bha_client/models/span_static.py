from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar

from attrs import define as _attrs_define
from attrs import field as _attrs_field

T = TypeVar("T", bound="SpanStatic")


@_attrs_define
class SpanStatic:
    """The static state of one span.

    Attributes:
        max_sag_m (float): Largest low-side displacement of its stations, m.
        resting_wall_force_n (float): Summed static Hertz force of its stations, N.
        span (int): Span index from the bit (0-based).
    """

    max_sag_m: float
    resting_wall_force_n: float
    span: int
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        max_sag_m = self.max_sag_m

        resting_wall_force_n = self.resting_wall_force_n

        span = self.span

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "max_sag_m": max_sag_m,
                "resting_wall_force_n": resting_wall_force_n,
                "span": span,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        max_sag_m = d.pop("max_sag_m")

        resting_wall_force_n = d.pop("resting_wall_force_n")

        span = d.pop("span")

        span_static = cls(
            max_sag_m=max_sag_m,
            resting_wall_force_n=resting_wall_force_n,
            span=span,
        )

        span_static.additional_properties = d
        return span_static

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
