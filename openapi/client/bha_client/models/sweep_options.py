from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar, cast

from attrs import define as _attrs_define

from ..types import UNSET, Unset

if TYPE_CHECKING:
    from ..models.quantity import Quantity


T = TypeVar("T", bound="SweepOptions")


@_attrs_define
class SweepOptions:
    """
    Attributes:
        time_limit_s (float | None | Quantity | str | Unset): Wall time the sweep may take, s: past it the points not
            yet finished are not run (status not_run) and the finished ones are the result; null: none (the service's own
            limit still holds).
    """

    time_limit_s: float | None | Quantity | str | Unset = UNSET

    def to_dict(self) -> dict[str, Any]:
        from ..models.quantity import Quantity  # noqa: PLC0415

        time_limit_s: dict[str, Any] | float | None | str | Unset
        if isinstance(self.time_limit_s, Unset):
            time_limit_s = UNSET
        elif isinstance(self.time_limit_s, Quantity):
            time_limit_s = self.time_limit_s.to_dict()
        else:
            time_limit_s = self.time_limit_s

        field_dict: dict[str, Any] = {}

        field_dict.update({})
        if time_limit_s is not UNSET:
            field_dict["time_limit_s"] = time_limit_s

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.quantity import Quantity  # noqa: PLC0415

        d = dict(src_dict)

        def _parse_time_limit_s(data: object) -> float | None | Quantity | str | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                time_limit_s_type_1 = Quantity.from_dict(data)

                return time_limit_s_type_1
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(float | None | Quantity | str | Unset, data)

        time_limit_s = _parse_time_limit_s(d.pop("time_limit_s", UNSET))

        sweep_options = cls(
            time_limit_s=time_limit_s,
        )

        return sweep_options
