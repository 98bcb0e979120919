from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, cast

from attrs import define as _attrs_define

from ..types import UNSET, Unset

T = TypeVar("T", bound="Simulation")


@_attrs_define
class Simulation:
    """Transient simulation settings; every field has a default.

    Attributes:
        absolute_tolerance (float | Unset): Integrator absolute tolerance, in the units of the generalized coordinates.
            Default: 1e-06.
        axial_modes (int | Unset): Number of axial assumed modes (count). Default: 8.
        contact_stations_per_span (int | Unset): Wall-contact check stations per span (count). Default: 24.
        duration_s (float | Unset): Simulated time, s (at most 3600). Default: 10.0.
        initial_lateral_displacement_m (float | Unset): Initial displacement of each span's first lateral mode (v
            plane), m. Default: 0.001.
        lateral_modes (int | Unset): Number of lateral assumed modes per plane (count). Default: 16.
        max_steps_per_sample (int | Unset): IDAS steps allowed between two output samples, else it fails (count).
            Default: 200000.
        output_sample_rate_hz (float | Unset): Rate at which the response is sampled for output, Hz (at most 20000).
            Default: 1000.0.
        relative_tolerance (float | Unset): Integrator relative tolerance, dimensionless. Default: 1e-06.
        steady_state_start_s (float | None | Unset): Start of the analysis window, s; before duration_s. Default (null):
            half the duration.
    """

    absolute_tolerance: float | Unset = 1e-06
    axial_modes: int | Unset = 8
    contact_stations_per_span: int | Unset = 24
    duration_s: float | Unset = 10.0
    initial_lateral_displacement_m: float | Unset = 0.001
    lateral_modes: int | Unset = 16
    max_steps_per_sample: int | Unset = 200000
    output_sample_rate_hz: float | Unset = 1000.0
    relative_tolerance: float | Unset = 1e-06
    steady_state_start_s: float | None | Unset = UNSET

    def to_dict(self) -> dict[str, Any]:
        absolute_tolerance = self.absolute_tolerance

        axial_modes = self.axial_modes

        contact_stations_per_span = self.contact_stations_per_span

        duration_s = self.duration_s

        initial_lateral_displacement_m = self.initial_lateral_displacement_m

        lateral_modes = self.lateral_modes

        max_steps_per_sample = self.max_steps_per_sample

        output_sample_rate_hz = self.output_sample_rate_hz

        relative_tolerance = self.relative_tolerance

        steady_state_start_s: float | None | Unset
        if isinstance(self.steady_state_start_s, Unset):
            steady_state_start_s = UNSET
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
        d = dict(src_dict)
        absolute_tolerance = d.pop("absolute_tolerance", UNSET)

        axial_modes = d.pop("axial_modes", UNSET)

        contact_stations_per_span = d.pop("contact_stations_per_span", UNSET)

        duration_s = d.pop("duration_s", UNSET)

        initial_lateral_displacement_m = d.pop("initial_lateral_displacement_m", UNSET)

        lateral_modes = d.pop("lateral_modes", UNSET)

        max_steps_per_sample = d.pop("max_steps_per_sample", UNSET)

        output_sample_rate_hz = d.pop("output_sample_rate_hz", UNSET)

        relative_tolerance = d.pop("relative_tolerance", UNSET)

        def _parse_steady_state_start_s(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        steady_state_start_s = _parse_steady_state_start_s(d.pop("steady_state_start_s", UNSET))

        simulation = cls(
            absolute_tolerance=absolute_tolerance,
            axial_modes=axial_modes,
            contact_stations_per_span=contact_stations_per_span,
            duration_s=duration_s,
            initial_lateral_displacement_m=initial_lateral_displacement_m,
            lateral_modes=lateral_modes,
            max_steps_per_sample=max_steps_per_sample,
            output_sample_rate_hz=output_sample_rate_hz,
            relative_tolerance=relative_tolerance,
            steady_state_start_s=steady_state_start_s,
        )

        return simulation
