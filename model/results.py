"""Result documents: small frozen dataclasses with to_dict() (MODEL.md, 'Outputs').

Each field's description (with its unit) is what the published OpenAPI document says of it.
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass
from typing import Annotated, Any

from pydantic import Field


def _(text: str) -> Any:
    return Field(description=text)


class _Document:
    def to_dict(self) -> dict:
        return dataclasses.asdict(self)


@dataclass(frozen=True)
class NaturalFrequencies(_Document):
    """Of the linearized reduced model about the static state, ascending (Hz).

    `lateral` lists both planes together: each frequency appears once per plane.
    """

    axial: Annotated[list[float], _("Axial natural frequencies, ascending, Hz.")]
    lateral: Annotated[
        list[float], _("Lateral natural frequencies, ascending, each once per plane, Hz.")
    ]
    lateral_per_mode: Annotated[
        list[float],
        _(
            "One lateral frequency per mode, ascending, Hz: about the hole's axis the two "
            "planes' twins count once; about a state resting on the wall the planes differ "
            "and each is a mode of its own (the modes the resonance margins number)."
        ),
    ]


@dataclass(frozen=True)
class SpanContact(_Document):
    """Wellbore contact of one span over the analysis window."""

    span: Annotated[int, _("Span index from the bit (0-based).")]
    bottom_m: Annotated[float, _("Height of the span's lower support above the bit, m.")]
    top_m: Annotated[float, _("Height of the span's upper support above the bit, m.")]
    clearance_m: Annotated[
        float | None, _("Smallest radial clearance of its stations, m; null: no station.")
    ]
    max_radial_displacement_m: Annotated[
        float | None, _("Largest radial displacement in the window, m; null: no station.")
    ]
    impulse_n_s: Annotated[float, _("Time integral of the contact force in the window, N s.")]
    peak_force_n: Annotated[float, _("Largest total contact force of the span, N.")]
    mean_force_n: Annotated[float, _("Window mean of the span's contact force, N.")]
    static_force_n: Annotated[float, _("Summed static (resting) Hertz force of its stations, N.")]
    vibration_severity_n: Annotated[
        float, _("Window mean of the summed |F(t) - F_static| over its stations, N.")
    ]
    contact_time_fraction: Annotated[float, _("Share of the window in contact (ratio, 0-1).")]
    impact_count: Annotated[int, _("Contacts that start in the window (count).")]


@dataclass(frozen=True)
class BitForce(_Document):
    """Static weight on bit and the dynamic bit-formation force k_rock u(0, t) (N)."""

    weight_on_bit_n: Annotated[float, _("Static weight on bit, N.")]
    dynamic_amplitude_n: Annotated[
        float,
        _(
            "Amplitude of the VARD-frequency harmonic of the bit force (half range "
            "without VARD), N."
        ),
    ]
    dynamic_peak_n: Annotated[float, _("Largest |k_rock u(0, t)| in the window, N.")]
    amplitude_frequency_hz: Annotated[
        float | None, _("Frequency of that harmonic (the VARD frequency), Hz; null: none.")
    ]


@dataclass(frozen=True)
class ResonanceMargin(_Document):
    """Relative distance of a natural frequency from an excitation."""

    mode: Annotated[str, _("The mode, e.g. 'lateral 2' (text).")]
    natural_frequency_hz: Annotated[float, _("Its natural frequency, Hz.")]
    excitation: Annotated[str, _("The excitation, e.g. 'rotary x3' or 'vard' (text).")]
    excitation_frequency_hz: Annotated[float, _("The excitation frequency, Hz.")]
    margin: Annotated[
        float,
        _(
            "|f_n - f_e| / f_n (ratio); for 'vard vs 2 x lateral', the principal parametric "
            "resonance, |2 f_n - f_V| / (2 f_n)."
        ),
    ]
    required: Annotated[float, _("The margin required (ratio).")]
    satisfied: Annotated[bool, _("margin >= required.")]


@dataclass(frozen=True)
class ResonanceCheck(_Document):
    required_margin: Annotated[float, _("Margin required of every pair (ratio).")]
    satisfied: Annotated[bool, _("Every margin is met.")]
    binding: Annotated[ResonanceMargin | None, _("The smallest margin; null: none checked.")]
    margins: Annotated[list[ResonanceMargin], _("Every mode-excitation pair checked.")]


@dataclass(frozen=True)
class ModeShapes(_Document):
    """Mode shapes normalised to a largest |value| of 1, sampled at heights (m)."""

    lateral_heights_m: Annotated[list[float], _("Heights of the lateral samples above the bit, m.")]
    lateral: Annotated[
        list[list[float]], _("Per lateral mode, its shape at those heights (normalised, 1).")
    ]
    axial_heights_m: Annotated[list[float], _("Heights of the axial samples above the bit, m.")]
    axial: Annotated[
        list[list[float]], _("Per axial mode, its shape at those heights (normalised, 1).")
    ]


@dataclass(frozen=True)
class SupportForce(_Document):
    """The static side force at one lateral support (the bit or a stabilizer)."""

    height_m: Annotated[float, _("Height of the support above the bit, m.")]
    side_force_n: Annotated[
        float,
        _(
            "Side force the string exerts on the wall there, N, positive toward the high "
            "side (at the bit: positive builds angle, negative drops it)."
        ),
    ]


@dataclass(frozen=True)
class SpanStatic(_Document):
    """The static state of one span."""

    span: Annotated[int, _("Span index from the bit (0-based).")]
    max_sag_m: Annotated[float, _("Largest low-side displacement of its stations, m.")]
    resting_wall_force_n: Annotated[float, _("Summed static Hertz force of its stations, N.")]


@dataclass(frozen=True)
class StaticState(_Document):
    """The equilibrium under gravity in the inclined hole (MODEL.md, 'Directional wells')."""

    inclination_deg: Annotated[float, _("Inclination of the hole from vertical, degrees.")]
    supports: Annotated[list[SupportForce], _("Bit first, then every stabilizer upward.")]
    bit_tilt_rad: Annotated[float, _("Slope v_s at the bit, rad, positive toward the high side.")]
    spans: Annotated[list[SpanStatic], _("Sag and resting wall force of each span.")]
    resting_wall_force_n: Annotated[float, _("Sum of the spans' resting wall force, N.")]
    hook_load_n: Annotated[
        float, _("Axial force at the top of the string: its weight along the hole less WOB, N.")
    ]
    newton_iterations: Annotated[int, _("Newton iterations of the static solve (count).")]
    shape_heights_m: Annotated[
        list[float], _("Heights of the supports and contact stations above the bit, m.")
    ]
    shape_high_side_m: Annotated[
        list[float],
        _("Static displacement v there, m, positive toward the high side (sag negative)."),
    ]


_SUCCESS = _("The analysis finished.")
_STATUS = _("ok, or why not (e.g. integration_failed) (text).")
_MESSAGE = _("What happened, in words (text).")
_CASE = _("The case name (text).")
_FREQUENCIES = _("Natural frequencies of the linearized model, Hz.")
_CRITICAL = _("Weight on bit that buckles the BHA, N.")
_RESONANCE = _("Every resonance margin and the binding one.")
_SHAPES = _("Lateral and axial mode shapes.")
_STATS = _("Solver statistics: build, reduce and integrate times (s), steps, counts.")
_STATIC = _("The static state in the inclined hole (all zeros but the hook load if vertical).")


@dataclass(frozen=True)
class ModesResult(_Document):
    success: Annotated[bool, _SUCCESS]
    status: Annotated[str, _STATUS]
    message: Annotated[str, _MESSAGE]
    case: Annotated[str, _CASE]
    natural_frequencies_hz: Annotated[NaturalFrequencies, _FREQUENCIES]
    critical_weight_on_bit_n: Annotated[float, _CRITICAL]
    static: Annotated[StaticState, _STATIC]
    resonance: Annotated[ResonanceCheck, _RESONANCE]
    mode_shapes: Annotated[ModeShapes, _SHAPES]
    stats: Annotated[dict, _STATS]


@dataclass(frozen=True)
class SimulationResult(_Document):
    success: Annotated[bool, _SUCCESS]
    status: Annotated[str, _STATUS]
    message: Annotated[str, _MESSAGE]
    case: Annotated[str, _CASE]
    input: Annotated[dict, _("The case document as validated (defaults filled in).")]
    natural_frequencies_hz: Annotated[NaturalFrequencies, _FREQUENCIES]
    critical_weight_on_bit_n: Annotated[float, _CRITICAL]
    static: Annotated[StaticState, _STATIC]
    mode_shapes: Annotated[ModeShapes, _SHAPES]
    spectral_peaks_hz: Annotated[
        dict,
        _(
            "FFT peaks of every generalized coordinate per family, Hz; empty, and the "
            "next four null or empty, if the integration failed."
        ),
    ]
    contact: Annotated[list[SpanContact], _("Wellbore contact of each span.")]
    contact_severity_n: Annotated[float | None, _("Sum of the spans' mean contact force, N.")]
    vibration_severity_n: Annotated[
        float | None,
        _(
            "Sum of the spans' vibration severity: the wall force that changes, N (equals "
            "contact_severity_n in a vertical well)."
        ),
    ]
    bit_force: Annotated[BitForce | None, _("Static and dynamic bit force, N.")]
    series: Annotated[
        dict | None,
        _(
            "What a report draws (model/series.py): the analysis window at 200 Hz, "
            "spectra; forces N, displacements m, times s, frequencies Hz."
        ),
    ]
    resonance: Annotated[ResonanceCheck, _RESONANCE]
    stats: Annotated[dict, _STATS]
