from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, cast

from attrs import define as _attrs_define
from attrs import field as _attrs_field

T = TypeVar("T", bound="SpanSeries")


@_attrs_define
class SpanSeries:
    """One span's histories over the analysis window and its lateral spectrum.

    Attributes:
        clearance_m (float | None): Smallest radial clearance, m; null: no station.
        contact_force_n (list[float]): Largest contact force in each interval, N.
        lateral_spectrum_m (list[float]): Amplitude spectrum of v at the worst station, m, at spectrum_frequency_hz.
        max_radial_displacement_m (list[float]): Largest radial displacement of the span in each interval, m.
        orbit_v_m (list[float]): Displacement v of the worst station, m.
        orbit_w_m (list[float]): Displacement w of the worst station, m.
        span (int): Span index from the bit (0-based).
        worst_station_height_m (float | None): Height above the bit of the station of largest radial displacement, m.
    """

    clearance_m: float | None
    contact_force_n: list[float]
    lateral_spectrum_m: list[float]
    max_radial_displacement_m: list[float]
    orbit_v_m: list[float]
    orbit_w_m: list[float]
    span: int
    worst_station_height_m: float | None
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        clearance_m: float | None
        clearance_m = self.clearance_m

        contact_force_n = self.contact_force_n

        lateral_spectrum_m = self.lateral_spectrum_m

        max_radial_displacement_m = self.max_radial_displacement_m

        orbit_v_m = self.orbit_v_m

        orbit_w_m = self.orbit_w_m

        span = self.span

        worst_station_height_m: float | None
        worst_station_height_m = self.worst_station_height_m

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "clearance_m": clearance_m,
                "contact_force_n": contact_force_n,
                "lateral_spectrum_m": lateral_spectrum_m,
                "max_radial_displacement_m": max_radial_displacement_m,
                "orbit_v_m": orbit_v_m,
                "orbit_w_m": orbit_w_m,
                "span": span,
                "worst_station_height_m": worst_station_height_m,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)

        def _parse_clearance_m(data: object) -> float | None:
            if data is None:
                return data
            return cast(float | None, data)

        clearance_m = _parse_clearance_m(d.pop("clearance_m"))

        contact_force_n = cast(list[float], d.pop("contact_force_n"))

        lateral_spectrum_m = cast(list[float], d.pop("lateral_spectrum_m"))

        max_radial_displacement_m = cast(list[float], d.pop("max_radial_displacement_m"))

        orbit_v_m = cast(list[float], d.pop("orbit_v_m"))

        orbit_w_m = cast(list[float], d.pop("orbit_w_m"))

        span = d.pop("span")

        def _parse_worst_station_height_m(data: object) -> float | None:
            if data is None:
                return data
            return cast(float | None, data)

        worst_station_height_m = _parse_worst_station_height_m(d.pop("worst_station_height_m"))

        span_series = cls(
            clearance_m=clearance_m,
            contact_force_n=contact_force_n,
            lateral_spectrum_m=lateral_spectrum_m,
            max_radial_displacement_m=max_radial_displacement_m,
            orbit_v_m=orbit_v_m,
            orbit_w_m=orbit_w_m,
            span=span,
            worst_station_height_m=worst_station_height_m,
        )

        span_series.additional_properties = d
        return span_series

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
