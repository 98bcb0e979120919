from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar, cast

from attrs import define as _attrs_define

from ..models.distribution_kind import DistributionKind, check_distribution_kind
from ..types import UNSET, Unset

if TYPE_CHECKING:
    from ..models.quantity import Quantity


T = TypeVar("T", bound="Distribution")


@_attrs_define
class Distribution:
    """uniform on [min, max]; normal or lognormal with the quantity's own mean and std.

    Attributes:
        kind (DistributionKind): uniform (min, max), normal or lognormal (mean, std) (text).
        max_ (float | None | Quantity | str | Unset): Upper end (uniform), input's unit.
        mean (float | None | Quantity | str | Unset): Mean (normal, lognormal), input's unit.
        min_ (float | None | Quantity | str | Unset): Lower end (uniform), input's unit.
        std (float | None | Quantity | str | Unset): Standard deviation (normal, lognormal), input's unit.
    """

    kind: DistributionKind
    max_: float | None | Quantity | str | Unset = UNSET
    mean: float | None | Quantity | str | Unset = UNSET
    min_: float | None | Quantity | str | Unset = UNSET
    std: float | None | Quantity | str | Unset = UNSET

    def to_dict(self) -> dict[str, Any]:
        from ..models.quantity import Quantity  # noqa: PLC0415

        kind: str = self.kind

        max_: dict[str, Any] | float | None | str | Unset
        if isinstance(self.max_, Unset):
            max_ = UNSET
        elif isinstance(self.max_, Quantity):
            max_ = self.max_.to_dict()
        else:
            max_ = self.max_

        mean: dict[str, Any] | float | None | str | Unset
        if isinstance(self.mean, Unset):
            mean = UNSET
        elif isinstance(self.mean, Quantity):
            mean = self.mean.to_dict()
        else:
            mean = self.mean

        min_: dict[str, Any] | float | None | str | Unset
        if isinstance(self.min_, Unset):
            min_ = UNSET
        elif isinstance(self.min_, Quantity):
            min_ = self.min_.to_dict()
        else:
            min_ = self.min_

        std: dict[str, Any] | float | None | str | Unset
        if isinstance(self.std, Unset):
            std = UNSET
        elif isinstance(self.std, Quantity):
            std = self.std.to_dict()
        else:
            std = self.std

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "kind": kind,
            }
        )
        if max_ is not UNSET:
            field_dict["max"] = max_
        if mean is not UNSET:
            field_dict["mean"] = mean
        if min_ is not UNSET:
            field_dict["min"] = min_
        if std is not UNSET:
            field_dict["std"] = std

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.quantity import Quantity  # noqa: PLC0415

        d = dict(src_dict)
        kind = check_distribution_kind(d.pop("kind"))

        def _parse_max_(data: object) -> float | None | Quantity | str | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                max_type_1 = Quantity.from_dict(data)

                return max_type_1
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(float | None | Quantity | str | Unset, data)

        max_ = _parse_max_(d.pop("max", UNSET))

        def _parse_mean(data: object) -> float | None | Quantity | str | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                mean_type_1 = Quantity.from_dict(data)

                return mean_type_1
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(float | None | Quantity | str | Unset, data)

        mean = _parse_mean(d.pop("mean", UNSET))

        def _parse_min_(data: object) -> float | None | Quantity | str | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                min_type_1 = Quantity.from_dict(data)

                return min_type_1
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(float | None | Quantity | str | Unset, data)

        min_ = _parse_min_(d.pop("min", UNSET))

        def _parse_std(data: object) -> float | None | Quantity | str | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                std_type_1 = Quantity.from_dict(data)

                return std_type_1
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(float | None | Quantity | str | Unset, data)

        std = _parse_std(d.pop("std", UNSET))

        distribution = cls(
            kind=kind,
            max_=max_,
            mean=mean,
            min_=min_,
            std=std,
        )

        return distribution
