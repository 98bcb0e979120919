from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, Literal, TypeVar, cast

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

if TYPE_CHECKING:
    from ..models.bit_force import BitForce
    from ..models.case import Case
    from ..models.mode_shapes import ModeShapes
    from ..models.natural_frequencies import NaturalFrequencies
    from ..models.resonance_check import ResonanceCheck
    from ..models.series import Series
    from ..models.simulation_result_spectral_peaks_hz import SimulationResultSpectralPeaksHz
    from ..models.simulation_result_stats import SimulationResultStats
    from ..models.span_contact import SpanContact
    from ..models.static_state import StaticState


T = TypeVar("T", bound="SimulationResult")


@_attrs_define
class SimulationResult:
    """
    Attributes:
        bit_force (BitForce | None): Static and dynamic bit force, N.
        case (str): The case name (text).
        contact (list[SpanContact]): Wellbore contact of each span.
        contact_severity_n (float | None): Sum of the spans' mean contact force, N.
        critical_weight_on_bit_n (float): Weight on bit that buckles the BHA, N.
        input_ (Case): A drillstring case: wellbore, string from the bit upward, operation and settings.
        message (str): What happened, in words (text).
        mode_shapes (ModeShapes): Mode shapes normalised to a largest |value| of 1, sampled at heights (m).
        natural_frequencies_hz (NaturalFrequencies): Of the linearized reduced model about the static state, ascending
            (Hz).

            `lateral` lists both planes together: each frequency appears once per plane.
        resonance (ResonanceCheck):
        series (None | Series): What a report draws; null for a failed integration or a summary simulation.
        spectral_peaks_hz (SimulationResultSpectralPeaksHz): FFT peaks of every generalized coordinate per family, Hz;
            empty, and the next four null or empty, if the integration failed.
        stats (SimulationResultStats): Solver statistics: build, reduce and integrate times (s), steps, counts.
        status (str): ok, or why not (e.g. integration_failed) (text).
        success (bool): The analysis finished.
        vibration_severity_n (float | None): Sum of the spans' vibration severity: the wall force that changes, N
            (equals contact_severity_n in a vertical well).
        kind (Literal['simulation'] | Unset): The result's kind (text). Default: 'simulation'.
        static (None | StaticState | Unset): The static state in the hole (all zeros but the hook load if vertical);
            null in documents written before inclined holes.
        units (Literal['si'] | Unset): The figures are in SI, the unit their field names say (text). Default: 'si'.
    """

    bit_force: BitForce | None
    case: str
    contact: list[SpanContact]
    contact_severity_n: float | None
    critical_weight_on_bit_n: float
    input_: Case
    message: str
    mode_shapes: ModeShapes
    natural_frequencies_hz: NaturalFrequencies
    resonance: ResonanceCheck
    series: None | Series
    spectral_peaks_hz: SimulationResultSpectralPeaksHz
    stats: SimulationResultStats
    status: str
    success: bool
    vibration_severity_n: float | None
    kind: Literal["simulation"] | Unset = "simulation"
    static: None | StaticState | Unset = UNSET
    units: Literal["si"] | Unset = "si"
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        from ..models.bit_force import BitForce  # noqa: PLC0415
        from ..models.series import Series  # noqa: PLC0415
        from ..models.static_state import StaticState  # noqa: PLC0415

        bit_force: dict[str, Any] | None
        if isinstance(self.bit_force, BitForce):
            bit_force = self.bit_force.to_dict()
        else:
            bit_force = self.bit_force

        case = self.case

        contact = []
        for contact_item_data in self.contact:
            contact_item = contact_item_data.to_dict()
            contact.append(contact_item)

        contact_severity_n: float | None
        contact_severity_n = self.contact_severity_n

        critical_weight_on_bit_n = self.critical_weight_on_bit_n

        input_ = self.input_.to_dict()

        message = self.message

        mode_shapes = self.mode_shapes.to_dict()

        natural_frequencies_hz = self.natural_frequencies_hz.to_dict()

        resonance = self.resonance.to_dict()

        series: dict[str, Any] | None
        if isinstance(self.series, Series):
            series = self.series.to_dict()
        else:
            series = self.series

        spectral_peaks_hz = self.spectral_peaks_hz.to_dict()

        stats = self.stats.to_dict()

        status = self.status

        success = self.success

        vibration_severity_n: float | None
        vibration_severity_n = self.vibration_severity_n

        kind = self.kind

        static: dict[str, Any] | None | Unset
        if isinstance(self.static, Unset):
            static = UNSET
        elif isinstance(self.static, StaticState):
            static = self.static.to_dict()
        else:
            static = self.static

        units = self.units

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "bit_force": bit_force,
                "case": case,
                "contact": contact,
                "contact_severity_n": contact_severity_n,
                "critical_weight_on_bit_n": critical_weight_on_bit_n,
                "input": input_,
                "message": message,
                "mode_shapes": mode_shapes,
                "natural_frequencies_hz": natural_frequencies_hz,
                "resonance": resonance,
                "series": series,
                "spectral_peaks_hz": spectral_peaks_hz,
                "stats": stats,
                "status": status,
                "success": success,
                "vibration_severity_n": vibration_severity_n,
            }
        )
        if kind is not UNSET:
            field_dict["kind"] = kind
        if static is not UNSET:
            field_dict["static"] = static
        if units is not UNSET:
            field_dict["units"] = units

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.bit_force import BitForce  # noqa: PLC0415
        from ..models.case import Case  # noqa: PLC0415
        from ..models.mode_shapes import ModeShapes  # noqa: PLC0415
        from ..models.natural_frequencies import NaturalFrequencies  # noqa: PLC0415
        from ..models.resonance_check import ResonanceCheck  # noqa: PLC0415
        from ..models.series import Series  # noqa: PLC0415
        from ..models.simulation_result_spectral_peaks_hz import SimulationResultSpectralPeaksHz  # noqa: PLC0415
        from ..models.simulation_result_stats import SimulationResultStats  # noqa: PLC0415
        from ..models.span_contact import SpanContact  # noqa: PLC0415
        from ..models.static_state import StaticState  # noqa: PLC0415

        d = dict(src_dict)

        def _parse_bit_force(data: object) -> BitForce | None:
            if data is None:
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                bit_force_type_0 = BitForce.from_dict(data)

                return bit_force_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(BitForce | None, data)

        bit_force = _parse_bit_force(d.pop("bit_force"))

        case = d.pop("case")

        contact = []
        _contact = d.pop("contact")
        for contact_item_data in _contact:
            contact_item = SpanContact.from_dict(contact_item_data)

            contact.append(contact_item)

        def _parse_contact_severity_n(data: object) -> float | None:
            if data is None:
                return data
            return cast(float | None, data)

        contact_severity_n = _parse_contact_severity_n(d.pop("contact_severity_n"))

        critical_weight_on_bit_n = d.pop("critical_weight_on_bit_n")

        input_ = Case.from_dict(d.pop("input"))

        message = d.pop("message")

        mode_shapes = ModeShapes.from_dict(d.pop("mode_shapes"))

        natural_frequencies_hz = NaturalFrequencies.from_dict(d.pop("natural_frequencies_hz"))

        resonance = ResonanceCheck.from_dict(d.pop("resonance"))

        def _parse_series(data: object) -> None | Series:
            if data is None:
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                series_type_0 = Series.from_dict(data)

                return series_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(None | Series, data)

        series = _parse_series(d.pop("series"))

        spectral_peaks_hz = SimulationResultSpectralPeaksHz.from_dict(d.pop("spectral_peaks_hz"))

        stats = SimulationResultStats.from_dict(d.pop("stats"))

        status = d.pop("status")

        success = d.pop("success")

        def _parse_vibration_severity_n(data: object) -> float | None:
            if data is None:
                return data
            return cast(float | None, data)

        vibration_severity_n = _parse_vibration_severity_n(d.pop("vibration_severity_n"))

        kind = cast(Literal["simulation"] | Unset, d.pop("kind", UNSET))
        if kind != "simulation" and not isinstance(kind, Unset):
            raise ValueError(f"kind must match const 'simulation', got '{kind}'")

        def _parse_static(data: object) -> None | StaticState | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                static_type_0 = StaticState.from_dict(data)

                return static_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(None | StaticState | Unset, data)

        static = _parse_static(d.pop("static", UNSET))

        units = cast(Literal["si"] | Unset, d.pop("units", UNSET))
        if units != "si" and not isinstance(units, Unset):
            raise ValueError(f"units must match const 'si', got '{units}'")

        simulation_result = cls(
            bit_force=bit_force,
            case=case,
            contact=contact,
            contact_severity_n=contact_severity_n,
            critical_weight_on_bit_n=critical_weight_on_bit_n,
            input_=input_,
            message=message,
            mode_shapes=mode_shapes,
            natural_frequencies_hz=natural_frequencies_hz,
            resonance=resonance,
            series=series,
            spectral_peaks_hz=spectral_peaks_hz,
            stats=stats,
            status=status,
            success=success,
            vibration_severity_n=vibration_severity_n,
            kind=kind,
            static=static,
            units=units,
        )

        simulation_result.additional_properties = d
        return simulation_result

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
