from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar

from attrs import define as _attrs_define
from attrs import field as _attrs_field

T = TypeVar("T", bound="PointContact")


@_attrs_define
class PointContact:
    """
    Attributes:
        contact_time_fraction (float): Share of the window in contact (ratio, 0-1).
        mean_force_n (float): Window mean of the span's contact force, N.
        peak_force_n (float): Largest total contact force of the span, N.
        span (int): Span index from the bit (0-based).
        static_force_n (float): Summed static (resting) Hertz force, N.
        vibration_severity_n (float): Window mean of the summed |F - F_static|, N.
    """

    contact_time_fraction: float
    mean_force_n: float
    peak_force_n: float
    span: int
    static_force_n: float
    vibration_severity_n: float
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        contact_time_fraction = self.contact_time_fraction

        mean_force_n = self.mean_force_n

        peak_force_n = self.peak_force_n

        span = self.span

        static_force_n = self.static_force_n

        vibration_severity_n = self.vibration_severity_n

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "contact_time_fraction": contact_time_fraction,
                "mean_force_n": mean_force_n,
                "peak_force_n": peak_force_n,
                "span": span,
                "static_force_n": static_force_n,
                "vibration_severity_n": vibration_severity_n,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        contact_time_fraction = d.pop("contact_time_fraction")

        mean_force_n = d.pop("mean_force_n")

        peak_force_n = d.pop("peak_force_n")

        span = d.pop("span")

        static_force_n = d.pop("static_force_n")

        vibration_severity_n = d.pop("vibration_severity_n")

        point_contact = cls(
            contact_time_fraction=contact_time_fraction,
            mean_force_n=mean_force_n,
            peak_force_n=peak_force_n,
            span=span,
            static_force_n=static_force_n,
            vibration_severity_n=vibration_severity_n,
        )

        point_contact.additional_properties = d
        return point_contact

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
