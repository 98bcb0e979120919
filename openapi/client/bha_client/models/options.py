from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar, cast

from attrs import define as _attrs_define

from ..types import UNSET, Unset

if TYPE_CHECKING:
    from ..models.quantity import Quantity


T = TypeVar("T", bound="Options")


@_attrs_define
class Options:
    """
    Attributes:
        max_evaluations (int | Unset): Most full simulations of the search, the baseline's included (count). Default:
            40.
        max_iterations (int | Unset): IPOPT iterations per run on the surrogate. Default: 100.
        seed (int | Unset): Seed of the start points after the first (>= 0). Default: 0.
        starts (int | Unset): Screened designs that meet the constraints, simulated in full before the surrogate's first
            fit, besides the baseline (count; fewer when fewer meet them). Default: 8.
        time_limit_s (float | None | Quantity | str | Unset): Wall time the optimization may take, s: past it the search
            stops between simulations and the best design so far is the result (status time_limit); null: none (the
            service's own limit still holds).
    """

    max_evaluations: int | Unset = 40
    max_iterations: int | Unset = 100
    seed: int | Unset = 0
    starts: int | Unset = 8
    time_limit_s: float | None | Quantity | str | Unset = UNSET

    def to_dict(self) -> dict[str, Any]:
        from ..models.quantity import Quantity  # noqa: PLC0415

        max_evaluations = self.max_evaluations

        max_iterations = self.max_iterations

        seed = self.seed

        starts = self.starts

        time_limit_s: dict[str, Any] | float | None | str | Unset
        if isinstance(self.time_limit_s, Unset):
            time_limit_s = UNSET
        elif isinstance(self.time_limit_s, Quantity):
            time_limit_s = self.time_limit_s.to_dict()
        else:
            time_limit_s = self.time_limit_s

        field_dict: dict[str, Any] = {}

        field_dict.update({})
        if max_evaluations is not UNSET:
            field_dict["max_evaluations"] = max_evaluations
        if max_iterations is not UNSET:
            field_dict["max_iterations"] = max_iterations
        if seed is not UNSET:
            field_dict["seed"] = seed
        if starts is not UNSET:
            field_dict["starts"] = starts
        if time_limit_s is not UNSET:
            field_dict["time_limit_s"] = time_limit_s

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.quantity import Quantity  # noqa: PLC0415

        d = dict(src_dict)
        max_evaluations = d.pop("max_evaluations", UNSET)

        max_iterations = d.pop("max_iterations", UNSET)

        seed = d.pop("seed", UNSET)

        starts = d.pop("starts", UNSET)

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

        options = cls(
            max_evaluations=max_evaluations,
            max_iterations=max_iterations,
            seed=seed,
            starts=starts,
            time_limit_s=time_limit_s,
        )

        return options
