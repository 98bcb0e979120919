from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar

from attrs import define as _attrs_define

from ..types import UNSET, Unset

if TYPE_CHECKING:
    from ..models.distributions import Distributions


T = TypeVar("T", bound="Samples")


@_attrs_define
class Samples:
    """
    Attributes:
        count (int): Monte Carlo samples (count).
        distributions (Distributions): The uncertain inputs (SI units of the case fields of the same name).
        seed (int | Unset): Seed of the sample (>= 0). Default: 0.
    """

    count: int
    distributions: Distributions
    seed: int | Unset = 0

    def to_dict(self) -> dict[str, Any]:
        count = self.count

        distributions = self.distributions.to_dict()

        seed = self.seed

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "count": count,
                "distributions": distributions,
            }
        )
        if seed is not UNSET:
            field_dict["seed"] = seed

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.distributions import Distributions  # noqa: PLC0415

        d = dict(src_dict)
        count = d.pop("count")

        distributions = Distributions.from_dict(d.pop("distributions"))

        seed = d.pop("seed", UNSET)

        samples = cls(
            count=count,
            distributions=distributions,
            seed=seed,
        )

        return samples
