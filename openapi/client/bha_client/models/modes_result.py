from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, Literal, TypeVar, cast

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

if TYPE_CHECKING:
    from ..models.mode_shapes import ModeShapes
    from ..models.modes_result_stats import ModesResultStats
    from ..models.natural_frequencies import NaturalFrequencies
    from ..models.resonance_check import ResonanceCheck
    from ..models.static_state import StaticState


T = TypeVar("T", bound="ModesResult")


@_attrs_define
class ModesResult:
    """
    Attributes:
        case (str): The case name (text).
        critical_weight_on_bit_n (float): Weight on bit that buckles the BHA, N.
        message (str): What happened, in words (text).
        mode_shapes (ModeShapes): Mode shapes normalised to a largest |value| of 1, sampled at heights (m).
        natural_frequencies_hz (NaturalFrequencies): Of the linearized reduced model about the static state, ascending
            (Hz).

            `lateral` lists both planes together: each frequency appears once per plane.
        resonance (ResonanceCheck):
        static (StaticState): The equilibrium under gravity in the inclined hole (MODEL.md, 'Directional wells').
        stats (ModesResultStats): Solver statistics: build, reduce and integrate times (s), steps, counts.
        status (str): ok, or why not (e.g. integration_failed) (text).
        success (bool): The analysis finished.
        kind (Literal['modes'] | Unset): The result's kind (text). Default: 'modes'.
        units (Literal['si'] | Unset): The figures are in SI, the unit their field names say (text). Default: 'si'.
    """

    case: str
    critical_weight_on_bit_n: float
    message: str
    mode_shapes: ModeShapes
    natural_frequencies_hz: NaturalFrequencies
    resonance: ResonanceCheck
    static: StaticState
    stats: ModesResultStats
    status: str
    success: bool
    kind: Literal["modes"] | Unset = "modes"
    units: Literal["si"] | Unset = "si"
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        case = self.case

        critical_weight_on_bit_n = self.critical_weight_on_bit_n

        message = self.message

        mode_shapes = self.mode_shapes.to_dict()

        natural_frequencies_hz = self.natural_frequencies_hz.to_dict()

        resonance = self.resonance.to_dict()

        static = self.static.to_dict()

        stats = self.stats.to_dict()

        status = self.status

        success = self.success

        kind = self.kind

        units = self.units

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "case": case,
                "critical_weight_on_bit_n": critical_weight_on_bit_n,
                "message": message,
                "mode_shapes": mode_shapes,
                "natural_frequencies_hz": natural_frequencies_hz,
                "resonance": resonance,
                "static": static,
                "stats": stats,
                "status": status,
                "success": success,
            }
        )
        if kind is not UNSET:
            field_dict["kind"] = kind
        if units is not UNSET:
            field_dict["units"] = units

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.mode_shapes import ModeShapes  # noqa: PLC0415
        from ..models.modes_result_stats import ModesResultStats  # noqa: PLC0415
        from ..models.natural_frequencies import NaturalFrequencies  # noqa: PLC0415
        from ..models.resonance_check import ResonanceCheck  # noqa: PLC0415
        from ..models.static_state import StaticState  # noqa: PLC0415

        d = dict(src_dict)
        case = d.pop("case")

        critical_weight_on_bit_n = d.pop("critical_weight_on_bit_n")

        message = d.pop("message")

        mode_shapes = ModeShapes.from_dict(d.pop("mode_shapes"))

        natural_frequencies_hz = NaturalFrequencies.from_dict(d.pop("natural_frequencies_hz"))

        resonance = ResonanceCheck.from_dict(d.pop("resonance"))

        static = StaticState.from_dict(d.pop("static"))

        stats = ModesResultStats.from_dict(d.pop("stats"))

        status = d.pop("status")

        success = d.pop("success")

        kind = cast(Literal["modes"] | Unset, d.pop("kind", UNSET))
        if kind != "modes" and not isinstance(kind, Unset):
            raise ValueError(f"kind must match const 'modes', got '{kind}'")

        units = cast(Literal["si"] | Unset, d.pop("units", UNSET))
        if units != "si" and not isinstance(units, Unset):
            raise ValueError(f"units must match const 'si', got '{units}'")

        modes_result = cls(
            case=case,
            critical_weight_on_bit_n=critical_weight_on_bit_n,
            message=message,
            mode_shapes=mode_shapes,
            natural_frequencies_hz=natural_frequencies_hz,
            resonance=resonance,
            static=static,
            stats=stats,
            status=status,
            success=success,
            kind=kind,
            units=units,
        )

        modes_result.additional_properties = d
        return modes_result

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
