from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar, cast

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..models.objective_quantity import ObjectiveQuantity, check_objective_quantity
from ..models.objective_statistic import ObjectiveStatistic, check_objective_statistic

if TYPE_CHECKING:
    from ..models.surrogate_minimum import SurrogateMinimum


T = TypeVar("T", bound="Objective")


@_attrs_define
class Objective:
    """What was minimised, and its values at the design.

    Attributes:
        full_simulation_n (float | None): The full simulation's objective at the design, N.
        minimised (str): What was minimised, in words (text).
        quantity (ObjectiveQuantity): The severity minimised.
        statistic (ObjectiveStatistic): Of the nominal case or over the sample (text).
        surrogate_minimum (None | SurrogateMinimum): Where the surrogate's minimum lies when not yet confirmed.
        surrogate_n (float | None): The surrogate's objective at the design, N.
    """

    full_simulation_n: float | None
    minimised: str
    quantity: ObjectiveQuantity
    statistic: ObjectiveStatistic
    surrogate_minimum: None | SurrogateMinimum
    surrogate_n: float | None
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        from ..models.surrogate_minimum import SurrogateMinimum  # noqa: PLC0415

        full_simulation_n: float | None
        full_simulation_n = self.full_simulation_n

        minimised = self.minimised

        quantity: str = self.quantity

        statistic: str = self.statistic

        surrogate_minimum: dict[str, Any] | None
        if isinstance(self.surrogate_minimum, SurrogateMinimum):
            surrogate_minimum = self.surrogate_minimum.to_dict()
        else:
            surrogate_minimum = self.surrogate_minimum

        surrogate_n: float | None
        surrogate_n = self.surrogate_n

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "full_simulation_n": full_simulation_n,
                "minimised": minimised,
                "quantity": quantity,
                "statistic": statistic,
                "surrogate_minimum": surrogate_minimum,
                "surrogate_n": surrogate_n,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.surrogate_minimum import SurrogateMinimum  # noqa: PLC0415

        d = dict(src_dict)

        def _parse_full_simulation_n(data: object) -> float | None:
            if data is None:
                return data
            return cast(float | None, data)

        full_simulation_n = _parse_full_simulation_n(d.pop("full_simulation_n"))

        minimised = d.pop("minimised")

        quantity = check_objective_quantity(d.pop("quantity"))

        statistic = check_objective_statistic(d.pop("statistic"))

        def _parse_surrogate_minimum(data: object) -> None | SurrogateMinimum:
            if data is None:
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                surrogate_minimum_type_0 = SurrogateMinimum.from_dict(data)

                return surrogate_minimum_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(None | SurrogateMinimum, data)

        surrogate_minimum = _parse_surrogate_minimum(d.pop("surrogate_minimum"))

        def _parse_surrogate_n(data: object) -> float | None:
            if data is None:
                return data
            return cast(float | None, data)

        surrogate_n = _parse_surrogate_n(d.pop("surrogate_n"))

        objective = cls(
            full_simulation_n=full_simulation_n,
            minimised=minimised,
            quantity=quantity,
            statistic=statistic,
            surrogate_minimum=surrogate_minimum,
            surrogate_n=surrogate_n,
        )

        objective.additional_properties = d
        return objective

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
