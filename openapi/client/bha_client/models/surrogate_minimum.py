from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar

from attrs import define as _attrs_define
from attrs import field as _attrs_field

if TYPE_CHECKING:
    from ..models.design import Design


T = TypeVar("T", bound="SurrogateMinimum")


@_attrs_define
class SurrogateMinimum:
    """
    Attributes:
        design (Design): Values of the request's design variables (absent ones null or empty).
        surrogate_n (float): The surrogate's objective there, N.
    """

    design: Design
    surrogate_n: float
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        design = self.design.to_dict()

        surrogate_n = self.surrogate_n

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "design": design,
                "surrogate_n": surrogate_n,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.design import Design  # noqa: PLC0415

        d = dict(src_dict)
        design = Design.from_dict(d.pop("design"))

        surrogate_n = d.pop("surrogate_n")

        surrogate_minimum = cls(
            design=design,
            surrogate_n=surrogate_n,
        )

        surrogate_minimum.additional_properties = d
        return surrogate_minimum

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
