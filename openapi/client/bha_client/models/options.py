from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar

from attrs import define as _attrs_define

from ..types import UNSET, Unset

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
    """

    max_evaluations: int | Unset = 40
    max_iterations: int | Unset = 100
    seed: int | Unset = 0
    starts: int | Unset = 8

    def to_dict(self) -> dict[str, Any]:
        max_evaluations = self.max_evaluations

        max_iterations = self.max_iterations

        seed = self.seed

        starts = self.starts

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

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        max_evaluations = d.pop("max_evaluations", UNSET)

        max_iterations = d.pop("max_iterations", UNSET)

        seed = d.pop("seed", UNSET)

        starts = d.pop("starts", UNSET)

        options = cls(
            max_evaluations=max_evaluations,
            max_iterations=max_iterations,
            seed=seed,
            starts=starts,
        )

        return options
