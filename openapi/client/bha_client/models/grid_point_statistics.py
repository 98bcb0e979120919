from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar, cast

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

if TYPE_CHECKING:
    from ..models.grid_point_statistics_grid_point import GridPointStatisticsGridPoint


T = TypeVar("T", bound="GridPointStatistics")


@_attrs_define
class GridPointStatistics:
    """The contact severity's statistics over one grid point's samples, and the vibration
    severity's under `vibration_` names (N).

        Attributes:
            count (int): Points that simulated (count).
            failed (int): Points that did not (count).
            grid_point (GridPointStatisticsGridPoint): The grid inputs of the point, each in its unit.
            mean_n (float | None): Mean severity, N; null: none simulated.
            p50_n (float | None): Median severity, N.
            p90_n (float | None): 90th percentile of the severity, N.
            worst_n (float | None): Largest severity, N.
            vibration_mean_n (float | None | Unset): Mean vibration severity, N.
            vibration_p50_n (float | None | Unset): Median vibration severity, N.
            vibration_p90_n (float | None | Unset): 90th percentile of it, N.
            vibration_worst_n (float | None | Unset): Largest vibration severity, N.
    """

    count: int
    failed: int
    grid_point: GridPointStatisticsGridPoint
    mean_n: float | None
    p50_n: float | None
    p90_n: float | None
    worst_n: float | None
    vibration_mean_n: float | None | Unset = UNSET
    vibration_p50_n: float | None | Unset = UNSET
    vibration_p90_n: float | None | Unset = UNSET
    vibration_worst_n: float | None | Unset = UNSET
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        count = self.count

        failed = self.failed

        grid_point = self.grid_point.to_dict()

        mean_n: float | None
        mean_n = self.mean_n

        p50_n: float | None
        p50_n = self.p50_n

        p90_n: float | None
        p90_n = self.p90_n

        worst_n: float | None
        worst_n = self.worst_n

        vibration_mean_n: float | None | Unset
        if isinstance(self.vibration_mean_n, Unset):
            vibration_mean_n = UNSET
        else:
            vibration_mean_n = self.vibration_mean_n

        vibration_p50_n: float | None | Unset
        if isinstance(self.vibration_p50_n, Unset):
            vibration_p50_n = UNSET
        else:
            vibration_p50_n = self.vibration_p50_n

        vibration_p90_n: float | None | Unset
        if isinstance(self.vibration_p90_n, Unset):
            vibration_p90_n = UNSET
        else:
            vibration_p90_n = self.vibration_p90_n

        vibration_worst_n: float | None | Unset
        if isinstance(self.vibration_worst_n, Unset):
            vibration_worst_n = UNSET
        else:
            vibration_worst_n = self.vibration_worst_n

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "count": count,
                "failed": failed,
                "grid_point": grid_point,
                "mean_n": mean_n,
                "p50_n": p50_n,
                "p90_n": p90_n,
                "worst_n": worst_n,
            }
        )
        if vibration_mean_n is not UNSET:
            field_dict["vibration_mean_n"] = vibration_mean_n
        if vibration_p50_n is not UNSET:
            field_dict["vibration_p50_n"] = vibration_p50_n
        if vibration_p90_n is not UNSET:
            field_dict["vibration_p90_n"] = vibration_p90_n
        if vibration_worst_n is not UNSET:
            field_dict["vibration_worst_n"] = vibration_worst_n

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.grid_point_statistics_grid_point import GridPointStatisticsGridPoint  # noqa: PLC0415

        d = dict(src_dict)
        count = d.pop("count")

        failed = d.pop("failed")

        grid_point = GridPointStatisticsGridPoint.from_dict(d.pop("grid_point"))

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

        def _parse_vibration_mean_n(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        vibration_mean_n = _parse_vibration_mean_n(d.pop("vibration_mean_n", UNSET))

        def _parse_vibration_p50_n(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        vibration_p50_n = _parse_vibration_p50_n(d.pop("vibration_p50_n", UNSET))

        def _parse_vibration_p90_n(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        vibration_p90_n = _parse_vibration_p90_n(d.pop("vibration_p90_n", UNSET))

        def _parse_vibration_worst_n(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        vibration_worst_n = _parse_vibration_worst_n(d.pop("vibration_worst_n", UNSET))

        grid_point_statistics = cls(
            count=count,
            failed=failed,
            grid_point=grid_point,
            mean_n=mean_n,
            p50_n=p50_n,
            p90_n=p90_n,
            worst_n=worst_n,
            vibration_mean_n=vibration_mean_n,
            vibration_p50_n=vibration_p50_n,
            vibration_p90_n=vibration_p90_n,
            vibration_worst_n=vibration_worst_n,
        )

        grid_point_statistics.additional_properties = d
        return grid_point_statistics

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
