from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar

from attrs import define as _attrs_define
from attrs import field as _attrs_field

T = TypeVar("T", bound="OptimizationWork")


@_attrs_define
class OptimizationWork:
    """
    Attributes:
        designs (int): Designs simulated in full (count).
        ipopt_iterations (int): IPOPT iterations, all runs (count).
        ipopt_runs (int): IPOPT runs on the surrogate (count).
        simulations (int): Full simulations, sample members included (count).
    """

    designs: int
    ipopt_iterations: int
    ipopt_runs: int
    simulations: int
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        designs = self.designs

        ipopt_iterations = self.ipopt_iterations

        ipopt_runs = self.ipopt_runs

        simulations = self.simulations

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "designs": designs,
                "ipopt_iterations": ipopt_iterations,
                "ipopt_runs": ipopt_runs,
                "simulations": simulations,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        designs = d.pop("designs")

        ipopt_iterations = d.pop("ipopt_iterations")

        ipopt_runs = d.pop("ipopt_runs")

        simulations = d.pop("simulations")

        optimization_work = cls(
            designs=designs,
            ipopt_iterations=ipopt_iterations,
            ipopt_runs=ipopt_runs,
            simulations=simulations,
        )

        optimization_work.additional_properties = d
        return optimization_work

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
