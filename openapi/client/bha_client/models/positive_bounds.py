from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar, cast

from attrs import define as _attrs_define

if TYPE_CHECKING:
    from ..models.quantity import Quantity


T = TypeVar("T", bound="PositiveBounds")


@_attrs_define
class PositiveBounds:
    """
    Attributes:
        max_ (float | Quantity | str): Upper bound, in the variable's unit.
        min_ (float | Quantity | str): Lower bound, in the variable's unit (> 0).
    """

    max_: float | Quantity | str
    min_: float | Quantity | str

    def to_dict(self) -> dict[str, Any]:
        from ..models.quantity import Quantity  # noqa: PLC0415

        max_: dict[str, Any] | float | str
        if isinstance(self.max_, Quantity):
            max_ = self.max_.to_dict()
        else:
            max_ = self.max_

        min_: dict[str, Any] | float | str
        if isinstance(self.min_, Quantity):
            min_ = self.min_.to_dict()
        else:
            min_ = self.min_

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "max": max_,
                "min": min_,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.quantity import Quantity  # noqa: PLC0415

        d = dict(src_dict)

        def _parse_max_(data: object) -> float | Quantity | str:
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                max_type_1 = Quantity.from_dict(data)

                return max_type_1
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(float | Quantity | str, data)

        max_ = _parse_max_(d.pop("max"))

        def _parse_min_(data: object) -> float | Quantity | str:
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                min_type_1 = Quantity.from_dict(data)

                return min_type_1
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(float | Quantity | str, data)

        min_ = _parse_min_(d.pop("min"))

        positive_bounds = cls(
            max_=max_,
            min_=min_,
        )

        return positive_bounds
