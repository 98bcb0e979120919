from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar, cast

from attrs import define as _attrs_define
from attrs import field as _attrs_field

if TYPE_CHECKING:
    from ..models.span_series import SpanSeries


T = TypeVar("T", bound="Series")


@_attrs_define
class Series:
    """What a report draws (model/series.py): the analysis window at sample_rate_hz.

    Attributes:
        bit_force_n (list[float]): Bit-formation force k_rock u(0, t), N.
        bit_force_spectrum_n (list[float]): Amplitude spectrum of the bit force, N.
        sample_rate_hz (float): Samples per second of the histories, Hz.
        spans (list[SpanSeries]): Per span, bit first.
        spectrum_frequency_hz (list[float]): Frequencies of the spectra, Hz.
        time_s (list[float]): Sample times, s.
    """

    bit_force_n: list[float]
    bit_force_spectrum_n: list[float]
    sample_rate_hz: float
    spans: list[SpanSeries]
    spectrum_frequency_hz: list[float]
    time_s: list[float]
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        bit_force_n = self.bit_force_n

        bit_force_spectrum_n = self.bit_force_spectrum_n

        sample_rate_hz = self.sample_rate_hz

        spans = []
        for spans_item_data in self.spans:
            spans_item = spans_item_data.to_dict()
            spans.append(spans_item)

        spectrum_frequency_hz = self.spectrum_frequency_hz

        time_s = self.time_s

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "bit_force_n": bit_force_n,
                "bit_force_spectrum_n": bit_force_spectrum_n,
                "sample_rate_hz": sample_rate_hz,
                "spans": spans,
                "spectrum_frequency_hz": spectrum_frequency_hz,
                "time_s": time_s,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.span_series import SpanSeries  # noqa: PLC0415

        d = dict(src_dict)
        bit_force_n = cast(list[float], d.pop("bit_force_n"))

        bit_force_spectrum_n = cast(list[float], d.pop("bit_force_spectrum_n"))

        sample_rate_hz = d.pop("sample_rate_hz")

        spans = []
        _spans = d.pop("spans")
        for spans_item_data in _spans:
            spans_item = SpanSeries.from_dict(spans_item_data)

            spans.append(spans_item)

        spectrum_frequency_hz = cast(list[float], d.pop("spectrum_frequency_hz"))

        time_s = cast(list[float], d.pop("time_s"))

        series = cls(
            bit_force_n=bit_force_n,
            bit_force_spectrum_n=bit_force_spectrum_n,
            sample_rate_hz=sample_rate_hz,
            spans=spans,
            spectrum_frequency_hz=spectrum_frequency_hz,
            time_s=time_s,
        )

        series.additional_properties = d
        return series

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
