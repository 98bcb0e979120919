from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar

from attrs import define as _attrs_define

T = TypeVar("T", bound="StabilizerBounds")


@_attrs_define
class StabilizerBounds:
    """
    Attributes:
        max_ (float): Highest centre height above the bit, m.
        min_ (float): Lowest centre height above the bit, m.
        stabilizer (int): Stabilizer index, counted from the bit (0-based).
    """

    max_: float
    min_: float
    stabilizer: int

    def to_dict(self) -> dict[str, Any]:
        max_ = self.max_

        min_ = self.min_

        stabilizer = self.stabilizer

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "max": max_,
                "min": min_,
                "stabilizer": stabilizer,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        max_ = d.pop("max")

        min_ = d.pop("min")

        stabilizer = d.pop("stabilizer")

        stabilizer_bounds = cls(
            max_=max_,
            min_=min_,
            stabilizer=stabilizer,
        )

        return stabilizer_bounds
