from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..models.progress_unit import ProgressUnit, check_progress_unit

T = TypeVar("T", bound="Progress")


@_attrs_define
class Progress:
    """
    Attributes:
        done (int): Steps finished (count, in unit).
        fraction (float): done / total (ratio, 0 to 1).
        total (int): Steps the job runs (count, in unit).
        unit (ProgressUnit): What is counted: optimizer starts (optimize), sweep points (sweep) or the one run of a
            simulate (text).
    """

    done: int
    fraction: float
    total: int
    unit: ProgressUnit
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        done = self.done

        fraction = self.fraction

        total = self.total

        unit: str = self.unit

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "done": done,
                "fraction": fraction,
                "total": total,
                "unit": unit,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        done = d.pop("done")

        fraction = d.pop("fraction")

        total = d.pop("total")

        unit = check_progress_unit(d.pop("unit"))

        progress = cls(
            done=done,
            fraction=fraction,
            total=total,
            unit=unit,
        )

        progress.additional_properties = d
        return progress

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
