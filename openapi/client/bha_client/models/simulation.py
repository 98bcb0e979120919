from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar, cast

from attrs import define as _attrs_define

from ..types import UNSET, Unset

if TYPE_CHECKING:
    from ..models.quantity import Quantity


T = TypeVar("T", bound="Simulation")


@_attrs_define
class Simulation:
    """Transient simulation settings; every field has a default.

    Attributes:
        absolute_tolerance (float | Unset): Integrator absolute tolerance, in the units of the generalized coordinates.
            Default: 1e-06.
        axial_modes (int | Unset): Number of axial assumed modes (count). Default: 8.
        contact_stations_per_span (int | Unset): Wall-contact check stations per span (count). Default: 24.
        contact_window_stations (int | None | Unset): Extra wall-contact stations of each span that may rest on the wall
            (its pinned-pinned sag under the lateral weight reaches its clearance), spread over the stretch where it rests
            in the static state (with one regular spacing either side); the regular stations in that window are off (count).
            Default (null): 0 in a vertical well, 32 in an inclined hole, where a span lying on the wall over a metre needs
            stations about 0.1 m apart to be held as the wall holds it.
        duration_s (float | Quantity | str | Unset): Simulated time, s (at most 3600). Default: 10.0.
        initial_lateral_displacement_m (float | None | Quantity | str | Unset): Initial displacement of each span's
            first lateral mode (v plane), m. Default (null): 0.001 in a vertical well, 0 in an inclined hole (there the sag
            already couples the axial force into the lateral motion, and a seed's ring-down on the resting spans would
            dominate the analysis window).
        lateral_modes (int | Unset): Number of lateral assumed modes per plane (count): eigenmodes, and in an inclined
            hole 3 correction modes over the contact window of each span that may rest on the wall, which take the place of
            eigenmodes down to half this number; an inclined hole adds its gravity sag mode. Default: 16.
        max_steps_per_sample (int | Unset): IDAS steps allowed between two output samples, else it fails (count).
            Default: 200000.
        output_sample_rate_hz (float | Quantity | str | Unset): Rate at which the response is sampled for output, Hz (at
            most 20000). Default: 1000.0.
        relative_tolerance (float | Unset): Integrator relative tolerance, dimensionless. Default: 1e-06.
        steady_state_start_s (float | None | Quantity | str | Unset): Start of the analysis window, s; before
            duration_s. Default (null): half the duration.
    """

    absolute_tolerance: float | Unset = 1e-06
    axial_modes: int | Unset = 8
    contact_stations_per_span: int | Unset = 24
    contact_window_stations: int | None | Unset = UNSET
    duration_s: float | Quantity | str | Unset = 10.0
    initial_lateral_displacement_m: float | None | Quantity | str | Unset = UNSET
    lateral_modes: int | Unset = 16
    max_steps_per_sample: int | Unset = 200000
    output_sample_rate_hz: float | Quantity | str | Unset = 1000.0
    relative_tolerance: float | Unset = 1e-06
    steady_state_start_s: float | None | Quantity | str | Unset = UNSET

    def to_dict(self) -> dict[str, Any]:
        from ..models.quantity import Quantity  # noqa: PLC0415

        absolute_tolerance = self.absolute_tolerance

        axial_modes = self.axial_modes

        contact_stations_per_span = self.contact_stations_per_span

        contact_window_stations: int | None | Unset
        if isinstance(self.contact_window_stations, Unset):
            contact_window_stations = UNSET
        else:
            contact_window_stations = self.contact_window_stations

        duration_s: dict[str, Any] | float | str | Unset
        if isinstance(self.duration_s, Unset):
            duration_s = UNSET
        elif isinstance(self.duration_s, Quantity):
            duration_s = self.duration_s.to_dict()
        else:
            duration_s = self.duration_s

        initial_lateral_displacement_m: dict[str, Any] | float | None | str | Unset
        if isinstance(self.initial_lateral_displacement_m, Unset):
            initial_lateral_displacement_m = UNSET
        elif isinstance(self.initial_lateral_displacement_m, Quantity):
            initial_lateral_displacement_m = self.initial_lateral_displacement_m.to_dict()
        else:
            initial_lateral_displacement_m = self.initial_lateral_displacement_m

        lateral_modes = self.lateral_modes

        max_steps_per_sample = self.max_steps_per_sample

        output_sample_rate_hz: dict[str, Any] | float | str | Unset
        if isinstance(self.output_sample_rate_hz, Unset):
            output_sample_rate_hz = UNSET
        elif isinstance(self.output_sample_rate_hz, Quantity):
            output_sample_rate_hz = self.output_sample_rate_hz.to_dict()
        else:
            output_sample_rate_hz = self.output_sample_rate_hz

        relative_tolerance = self.relative_tolerance

        steady_state_start_s: dict[str, Any] | float | None | str | Unset
        if isinstance(self.steady_state_start_s, Unset):
            steady_state_start_s = UNSET
        elif isinstance(self.steady_state_start_s, Quantity):
            steady_state_start_s = self.steady_state_start_s.to_dict()
        else:
            steady_state_start_s = self.steady_state_start_s

        field_dict: dict[str, Any] = {}

        field_dict.update({})
        if absolute_tolerance is not UNSET:
            field_dict["absolute_tolerance"] = absolute_tolerance
        if axial_modes is not UNSET:
            field_dict["axial_modes"] = axial_modes
        if contact_stations_per_span is not UNSET:
            field_dict["contact_stations_per_span"] = contact_stations_per_span
        if contact_window_stations is not UNSET:
            field_dict["contact_window_stations"] = contact_window_stations
        if duration_s is not UNSET:
            field_dict["duration_s"] = duration_s
        if initial_lateral_displacement_m is not UNSET:
            field_dict["initial_lateral_displacement_m"] = initial_lateral_displacement_m
        if lateral_modes is not UNSET:
            field_dict["lateral_modes"] = lateral_modes
        if max_steps_per_sample is not UNSET:
            field_dict["max_steps_per_sample"] = max_steps_per_sample
        if output_sample_rate_hz is not UNSET:
            field_dict["output_sample_rate_hz"] = output_sample_rate_hz
        if relative_tolerance is not UNSET:
            field_dict["relative_tolerance"] = relative_tolerance
        if steady_state_start_s is not UNSET:
            field_dict["steady_state_start_s"] = steady_state_start_s

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.quantity import Quantity  # noqa: PLC0415

        d = dict(src_dict)
        absolute_tolerance = d.pop("absolute_tolerance", UNSET)

        axial_modes = d.pop("axial_modes", UNSET)

        contact_stations_per_span = d.pop("contact_stations_per_span", UNSET)

        def _parse_contact_window_stations(data: object) -> int | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(int | None | Unset, data)

        contact_window_stations = _parse_contact_window_stations(d.pop("contact_window_stations", UNSET))

        def _parse_duration_s(data: object) -> float | Quantity | str | Unset:
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                duration_s_type_1 = Quantity.from_dict(data)

                return duration_s_type_1
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(float | Quantity | str | Unset, data)

        duration_s = _parse_duration_s(d.pop("duration_s", UNSET))

        def _parse_initial_lateral_displacement_m(data: object) -> float | None | Quantity | str | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                initial_lateral_displacement_m_type_1 = Quantity.from_dict(data)

                return initial_lateral_displacement_m_type_1
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(float | None | Quantity | str | Unset, data)

        initial_lateral_displacement_m = _parse_initial_lateral_displacement_m(
            d.pop("initial_lateral_displacement_m", UNSET)
        )

        lateral_modes = d.pop("lateral_modes", UNSET)

        max_steps_per_sample = d.pop("max_steps_per_sample", UNSET)

        def _parse_output_sample_rate_hz(data: object) -> float | Quantity | str | Unset:
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                output_sample_rate_hz_type_1 = Quantity.from_dict(data)

                return output_sample_rate_hz_type_1
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(float | Quantity | str | Unset, data)

        output_sample_rate_hz = _parse_output_sample_rate_hz(d.pop("output_sample_rate_hz", UNSET))

        relative_tolerance = d.pop("relative_tolerance", UNSET)

        def _parse_steady_state_start_s(data: object) -> float | None | Quantity | str | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                steady_state_start_s_type_1 = Quantity.from_dict(data)

                return steady_state_start_s_type_1
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(float | None | Quantity | str | Unset, data)

        steady_state_start_s = _parse_steady_state_start_s(d.pop("steady_state_start_s", UNSET))

        simulation = cls(
            absolute_tolerance=absolute_tolerance,
            axial_modes=axial_modes,
            contact_stations_per_span=contact_stations_per_span,
            contact_window_stations=contact_window_stations,
            duration_s=duration_s,
            initial_lateral_displacement_m=initial_lateral_displacement_m,
            lateral_modes=lateral_modes,
            max_steps_per_sample=max_steps_per_sample,
            output_sample_rate_hz=output_sample_rate_hz,
            relative_tolerance=relative_tolerance,
            steady_state_start_s=steady_state_start_s,
        )

        return simulation
