from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

T = TypeVar("T", bound="SweepWork")


@_attrs_define
class SweepWork:
    """
    Attributes:
        executor (str): Where the points ran: serial, process pool or dask (text).
        invalid_or_failed (int): Points without a result, not_run included (count).
        points (int): Points evaluated (count).
        wall_time_s (float): Wall time of the sweep, s.
        workers (int): Workers of the executor (count).
        not_run (int | Unset): Points not run: the sweep's time limit came first (count). Default: 0.
    """

    executor: str
    invalid_or_failed: int
    points: int
    wall_time_s: float
    workers: int
    not_run: int | Unset = 0
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        executor = self.executor

        invalid_or_failed = self.invalid_or_failed

        points = self.points

        wall_time_s = self.wall_time_s

        workers = self.workers

        not_run = self.not_run

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "executor": executor,
                "invalid_or_failed": invalid_or_failed,
                "points": points,
                "wall_time_s": wall_time_s,
                "workers": workers,
            }
        )
        if not_run is not UNSET:
            field_dict["not_run"] = not_run

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        executor = d.pop("executor")

        invalid_or_failed = d.pop("invalid_or_failed")

        points = d.pop("points")

        wall_time_s = d.pop("wall_time_s")

        workers = d.pop("workers")

        not_run = d.pop("not_run", UNSET)

        sweep_work = cls(
            executor=executor,
            invalid_or_failed=invalid_or_failed,
            points=points,
            wall_time_s=wall_time_s,
            workers=workers,
            not_run=not_run,
        )

        sweep_work.additional_properties = d
        return sweep_work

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
