from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar, cast

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

if TYPE_CHECKING:
    from ..models.span_static import SpanStatic
    from ..models.support_force import SupportForce


T = TypeVar("T", bound="StaticState")


@_attrs_define
class StaticState:
    """The equilibrium under gravity in the inclined hole (MODEL.md, 'Directional wells').

    Attributes:
        bit_tilt_rad (float): Slope v_s at the bit, rad, positive toward the high side.
        hook_load_n (float): Axial force at the top of the string: its weight along the hole less WOB, N.
        inclination_deg (float): Inclination of the hole from vertical, degrees.
        newton_iterations (int): Newton iterations of the static solve (count).
        resting_wall_force_n (float): Sum of the spans' resting wall force, N.
        spans (list[SpanStatic]): Sag and resting wall force of each span.
        supports (list[SupportForce]): Bit first, then every stabilizer upward.
        shape_heights_m (list[float] | Unset): Heights of the supports and contact stations above the bit, m (empty in
            documents written before the shape was kept).
        shape_high_side_m (list[float] | Unset): Static displacement v there, m, positive toward the high side (sag
            negative).
    """

    bit_tilt_rad: float
    hook_load_n: float
    inclination_deg: float
    newton_iterations: int
    resting_wall_force_n: float
    spans: list[SpanStatic]
    supports: list[SupportForce]
    shape_heights_m: list[float] | Unset = UNSET
    shape_high_side_m: list[float] | Unset = UNSET
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        bit_tilt_rad = self.bit_tilt_rad

        hook_load_n = self.hook_load_n

        inclination_deg = self.inclination_deg

        newton_iterations = self.newton_iterations

        resting_wall_force_n = self.resting_wall_force_n

        spans = []
        for spans_item_data in self.spans:
            spans_item = spans_item_data.to_dict()
            spans.append(spans_item)

        supports = []
        for supports_item_data in self.supports:
            supports_item = supports_item_data.to_dict()
            supports.append(supports_item)

        shape_heights_m: list[float] | Unset = UNSET
        if not isinstance(self.shape_heights_m, Unset):
            shape_heights_m = self.shape_heights_m

        shape_high_side_m: list[float] | Unset = UNSET
        if not isinstance(self.shape_high_side_m, Unset):
            shape_high_side_m = self.shape_high_side_m

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "bit_tilt_rad": bit_tilt_rad,
                "hook_load_n": hook_load_n,
                "inclination_deg": inclination_deg,
                "newton_iterations": newton_iterations,
                "resting_wall_force_n": resting_wall_force_n,
                "spans": spans,
                "supports": supports,
            }
        )
        if shape_heights_m is not UNSET:
            field_dict["shape_heights_m"] = shape_heights_m
        if shape_high_side_m is not UNSET:
            field_dict["shape_high_side_m"] = shape_high_side_m

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.span_static import SpanStatic  # noqa: PLC0415
        from ..models.support_force import SupportForce  # noqa: PLC0415

        d = dict(src_dict)
        bit_tilt_rad = d.pop("bit_tilt_rad")

        hook_load_n = d.pop("hook_load_n")

        inclination_deg = d.pop("inclination_deg")

        newton_iterations = d.pop("newton_iterations")

        resting_wall_force_n = d.pop("resting_wall_force_n")

        spans = []
        _spans = d.pop("spans")
        for spans_item_data in _spans:
            spans_item = SpanStatic.from_dict(spans_item_data)

            spans.append(spans_item)

        supports = []
        _supports = d.pop("supports")
        for supports_item_data in _supports:
            supports_item = SupportForce.from_dict(supports_item_data)

            supports.append(supports_item)

        shape_heights_m = cast(list[float], d.pop("shape_heights_m", UNSET))

        shape_high_side_m = cast(list[float], d.pop("shape_high_side_m", UNSET))

        static_state = cls(
            bit_tilt_rad=bit_tilt_rad,
            hook_load_n=hook_load_n,
            inclination_deg=inclination_deg,
            newton_iterations=newton_iterations,
            resting_wall_force_n=resting_wall_force_n,
            spans=spans,
            supports=supports,
            shape_heights_m=shape_heights_m,
            shape_high_side_m=shape_high_side_m,
        )

        static_state.additional_properties = d
        return static_state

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
