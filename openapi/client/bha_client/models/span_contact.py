from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, cast

from attrs import define as _attrs_define
from attrs import field as _attrs_field

T = TypeVar("T", bound="SpanContact")


@_attrs_define
class SpanContact:
    """Wellbore contact of one span over the analysis window.

    Attributes:
        bottom_m (float): Height of the span's lower support above the bit, m.
        clearance_m (float | None): Smallest radial clearance of its stations, m; null: no station.
        contact_time_fraction (float): Share of the window in contact (ratio, 0-1).
        impact_count (int): Contacts that start in the window (count).
        impulse_n_s (float): Time integral of the contact force in the window, N s.
        max_radial_displacement_m (float | None): Largest radial displacement in the window, m; null: no station.
        mean_force_n (float): Window mean of the span's contact force, N.
        peak_force_n (float): Largest total contact force of the span, N.
        span (int): Span index from the bit (0-based).
        static_force_n (float): Summed static (resting) Hertz force of its stations, N.
        top_m (float): Height of the span's upper support above the bit, m.
        vibration_severity_n (float): Window mean of the summed |F(t) - F_static| over its stations, N.
    """

    bottom_m: float
    clearance_m: float | None
    contact_time_fraction: float
    impact_count: int
    impulse_n_s: float
    max_radial_displacement_m: float | None
    mean_force_n: float
    peak_force_n: float
    span: int
    static_force_n: float
    top_m: float
    vibration_severity_n: float
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        bottom_m = self.bottom_m

        clearance_m: float | None
        clearance_m = self.clearance_m

        contact_time_fraction = self.contact_time_fraction

        impact_count = self.impact_count

        impulse_n_s = self.impulse_n_s

        max_radial_displacement_m: float | None
        max_radial_displacement_m = self.max_radial_displacement_m

        mean_force_n = self.mean_force_n

        peak_force_n = self.peak_force_n

        span = self.span

        static_force_n = self.static_force_n

        top_m = self.top_m

        vibration_severity_n = self.vibration_severity_n

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "bottom_m": bottom_m,
                "clearance_m": clearance_m,
                "contact_time_fraction": contact_time_fraction,
                "impact_count": impact_count,
                "impulse_n_s": impulse_n_s,
                "max_radial_displacement_m": max_radial_displacement_m,
                "mean_force_n": mean_force_n,
                "peak_force_n": peak_force_n,
                "span": span,
                "static_force_n": static_force_n,
                "top_m": top_m,
                "vibration_severity_n": vibration_severity_n,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        bottom_m = d.pop("bottom_m")

        def _parse_clearance_m(data: object) -> float | None:
            if data is None:
                return data
            return cast(float | None, data)

        clearance_m = _parse_clearance_m(d.pop("clearance_m"))

        contact_time_fraction = d.pop("contact_time_fraction")

        impact_count = d.pop("impact_count")

        impulse_n_s = d.pop("impulse_n_s")

        def _parse_max_radial_displacement_m(data: object) -> float | None:
            if data is None:
                return data
            return cast(float | None, data)

        max_radial_displacement_m = _parse_max_radial_displacement_m(d.pop("max_radial_displacement_m"))

        mean_force_n = d.pop("mean_force_n")

        peak_force_n = d.pop("peak_force_n")

        span = d.pop("span")

        static_force_n = d.pop("static_force_n")

        top_m = d.pop("top_m")

        vibration_severity_n = d.pop("vibration_severity_n")

        span_contact = cls(
            bottom_m=bottom_m,
            clearance_m=clearance_m,
            contact_time_fraction=contact_time_fraction,
            impact_count=impact_count,
            impulse_n_s=impulse_n_s,
            max_radial_displacement_m=max_radial_displacement_m,
            mean_force_n=mean_force_n,
            peak_force_n=peak_force_n,
            span=span,
            static_force_n=static_force_n,
            top_m=top_m,
            vibration_severity_n=vibration_severity_n,
        )

        span_contact.additional_properties = d
        return span_contact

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
