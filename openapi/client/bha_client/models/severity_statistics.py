from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, cast

from attrs import define as _attrs_define
from attrs import field as _attrs_field

T = TypeVar("T", bound="SeverityStatistics")


@_attrs_define
class SeverityStatistics:
    """Of the points of a sample that simulated (numpy's linear percentile rule).

    Attributes:
        count (int): Points that simulated (count).
        failed (int): Points that did not (count).
        mean_n (float | None): Mean severity, N; null: none simulated.
        p50_n (float | None): Median severity, N.
        p90_n (float | None): 90th percentile of the severity, N.
        worst_n (float | None): Largest severity, N.
    """

    count: int
    failed: int
    mean_n: float | None
    p50_n: float | None
    p90_n: float | None
    worst_n: float | None
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        count = self.count

        failed = self.failed

        mean_n: float | None
        mean_n = self.mean_n

        p50_n: float | None
        p50_n = self.p50_n

        p90_n: float | None
        p90_n = self.p90_n

        worst_n: float | None
        worst_n = self.worst_n

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "count": count,
                "failed": failed,
                "mean_n": mean_n,
                "p50_n": p50_n,
                "p90_n": p90_n,
                "worst_n": worst_n,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        count = d.pop("count")

        failed = d.pop("failed")

        def _parse_mean_n(data: object) -> float | None:
            if data is None:
                return data
            return cast(float | None, data)

        mean_n = _parse_mean_n(d.pop("mean_n"))

        def _parse_p50_n(data: object) -> float | None:
            if data is None:
                return data
            return cast(float | None, data)

        p50_n = _parse_p50_n(d.pop("p50_n"))

        def _parse_p90_n(data: object) -> float | None:
            if data is None:
                return data
            return cast(float | None, data)

        p90_n = _parse_p90_n(d.pop("p90_n"))

        def _parse_worst_n(data: object) -> float | None:
            if data is None:
                return data
            return cast(float | None, data)

        worst_n = _parse_worst_n(d.pop("worst_n"))

        severity_statistics = cls(
            count=count,
            failed=failed,
            mean_n=mean_n,
            p50_n=p50_n,
            p90_n=p90_n,
            worst_n=worst_n,
        )

        severity_statistics.additional_properties = d
        return severity_statistics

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
