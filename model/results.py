"""Result documents: small frozen dataclasses with to_dict() (MODEL.md, 'Outputs')."""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass


class _Document:
    def to_dict(self) -> dict:
        return dataclasses.asdict(self)


@dataclass(frozen=True)
class NaturalFrequencies(_Document):
    """Of the linearized reduced model about the static state, ascending (Hz).

    `lateral` lists both planes together: each frequency appears once per plane.
    """

    axial: list[float]
    lateral: list[float]


@dataclass(frozen=True)
class SpanContact(_Document):
    """Wellbore contact of one span over the analysis window."""

    span: int
    bottom_m: float
    top_m: float
    clearance_m: float | None  # None: no contact station in the span
    max_radial_displacement_m: float | None
    impulse_n_s: float
    peak_force_n: float
    mean_force_n: float
    contact_time_fraction: float
    impact_count: int


@dataclass(frozen=True)
class BitForce(_Document):
    """Static weight on bit and the dynamic bit-formation force k_rock u(0, t) (N)."""

    weight_on_bit_n: float
    dynamic_amplitude_n: float  # amplitude of the VARD-frequency harmonic (half range if none)
    dynamic_peak_n: float  # largest |k_rock u(0, t)| in the window
    amplitude_frequency_hz: float | None


@dataclass(frozen=True)
class ResonanceMargin(_Document):
    """Relative distance of a natural frequency from an excitation."""

    mode: str
    natural_frequency_hz: float
    excitation: str
    excitation_frequency_hz: float
    margin: float
    required: float
    satisfied: bool


@dataclass(frozen=True)
class Resonance(_Document):
    required_margin: float
    satisfied: bool
    binding: ResonanceMargin | None
    margins: list[ResonanceMargin]


@dataclass(frozen=True)
class ModeShapes(_Document):
    """Mode shapes normalised to a largest |value| of 1, sampled at heights (m)."""

    lateral_heights_m: list[float]
    lateral: list[list[float]]
    axial_heights_m: list[float]
    axial: list[list[float]]


@dataclass(frozen=True)
class ModesResult(_Document):
    success: bool
    status: str
    message: str
    case: str
    natural_frequencies_hz: NaturalFrequencies
    critical_weight_on_bit_n: float
    resonance: Resonance
    mode_shapes: ModeShapes
    stats: dict


@dataclass(frozen=True)
class SimulationResult(_Document):
    success: bool
    status: str
    message: str
    case: str
    input: dict  # the case document as validated (defaults filled in)
    natural_frequencies_hz: NaturalFrequencies
    critical_weight_on_bit_n: float
    mode_shapes: ModeShapes
    spectral_peaks_hz: dict  # empty, and the next four null/empty, if the integration failed
    contact: list[SpanContact]
    contact_severity_n: float | None
    bit_force: BitForce | None
    series: dict | None  # what a report draws (model/series.py)
    resonance: Resonance
    stats: dict
