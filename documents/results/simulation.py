"""The simulation and modes results (`bha simulate`, `bha modes`; MODEL.md, 'Outputs').

Each field's description (with its unit) is what the published OpenAPI document says of it.
"""

from __future__ import annotations

from typing import Annotated, Any, Literal

from documents.case import Case
from documents.results.base import KIND, Document, SiUnits
from documents.results.base import described as _


class NaturalFrequencies(Document):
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


class SpanContact(Document):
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


class BitForce(Document):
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


class Excitation(Document):
    """What a natural frequency is held away from."""

    kind: Annotated[
        Literal["rotary", "vard", "vard_parametric"],
        _(
            "rotary: the rotary harmonic k rpm / 60; vard: the VARD frequency; "
            "vard_parametric: the VARD frequency against twice the (lateral) natural "
            "frequency, the principal parametric resonance (text)."
        ),
    ]
    harmonic: Annotated[
        int | None, _("k of a rotary harmonic (count); null for the VARD excitations.")
    ] = None

    @property
    def words(self) -> str:
        """'rotary x3', 'VARD' or 'VARD vs 2 x lateral'."""
        if self.kind == "rotary":
            return f"rotary x{self.harmonic}"
        return "VARD" if self.kind == "vard" else "VARD vs 2 x lateral"


class ResonanceMargin(Document):
    """Relative distance of a natural frequency from an excitation (model/margins.py)."""

    family: Annotated[Literal["axial", "lateral"], _("The mode's family (text).")]
    mode: Annotated[int, _("The mode's number within its family, from 1 (count).")]
    natural_frequency_hz: Annotated[float, _("Its natural frequency, Hz.")]
    excitation: Annotated[Excitation, _("What it is held away from.")]
    excitation_frequency_hz: Annotated[float, _("The excitation frequency, Hz.")]
    margin: Annotated[
        float,
        _(
            "|f_n - f_e| / f_n (ratio); for vard_parametric, the principal parametric "
            "resonance, |2 f_n - f_V| / (2 f_n)."
        ),
    ]
    required: Annotated[float, _("The margin required (ratio).")]
    satisfied: Annotated[bool, _("margin >= required.")]

    @property
    def mode_words(self) -> str:
        """'lateral 2'."""
        return f"{self.family} {self.mode}"


class ResonanceCheck(Document):
    required_margin: Annotated[float, _("Margin required of every pair (ratio).")]
    satisfied: Annotated[bool, _("Every margin is met.")]
    binding: Annotated[ResonanceMargin | None, _("The smallest margin; null: none checked.")]
    margins: Annotated[list[ResonanceMargin], _("Every mode-excitation pair checked.")]


class ModeShapes(Document):
    """Mode shapes normalised to a largest |value| of 1, sampled at heights (m)."""

    lateral_heights_m: Annotated[list[float], _("Heights of the lateral samples above the bit, m.")]
    lateral: Annotated[
        list[list[float]], _("Per lateral mode, its shape at those heights (normalised, 1).")
    ]
    axial_heights_m: Annotated[list[float], _("Heights of the axial samples above the bit, m.")]
    axial: Annotated[
        list[list[float]], _("Per axial mode, its shape at those heights (normalised, 1).")
    ]


class SupportForce(Document):
    """The static side force at one lateral support (the bit or a stabilizer)."""

    height_m: Annotated[float, _("Height of the support above the bit, m.")]
    side_force_n: Annotated[
        float,
        _(
            "Side force the string exerts on the wall there, N, positive toward the high "
            "side (at the bit: positive builds angle, negative drops it)."
        ),
    ]


class SpanStatic(Document):
    """The static state of one span."""

    span: Annotated[int, _("Span index from the bit (0-based).")]
    max_sag_m: Annotated[float, _("Largest low-side displacement of its stations, m.")]
    resting_wall_force_n: Annotated[float, _("Summed static Hertz force of its stations, N.")]


class StaticState(Document):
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
        list[float],
        _(
            "Heights of the supports and contact stations above the bit, m (empty in "
            "documents written before the shape was kept)."
        ),
    ] = []
    shape_high_side_m: Annotated[
        list[float],
        _("Static displacement v there, m, positive toward the high side (sag negative)."),
    ] = []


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


class SpanSeries(Document):
    """One span's histories over the analysis window and its lateral spectrum."""

    span: Annotated[int, _("Span index from the bit (0-based).")]
    clearance_m: Annotated[float | None, _("Smallest radial clearance, m; null: no station.")]
    worst_station_height_m: Annotated[
        float | None, _("Height above the bit of the station of largest radial displacement, m.")
    ]
    max_radial_displacement_m: Annotated[
        list[float], _("Largest radial displacement of the span in each interval, m.")
    ]
    contact_force_n: Annotated[list[float], _("Largest contact force in each interval, N.")]
    orbit_v_m: Annotated[list[float], _("Displacement v of the worst station, m.")]
    orbit_w_m: Annotated[list[float], _("Displacement w of the worst station, m.")]
    lateral_spectrum_m: Annotated[
        list[float], _("Amplitude spectrum of v at the worst station, m, at spectrum_frequency_hz.")
    ]


class Series(Document):
    """What a report draws (model/series.py): the analysis window at sample_rate_hz."""

    sample_rate_hz: Annotated[float, _("Samples per second of the histories, Hz.")]
    time_s: Annotated[list[float], _("Sample times, s.")]
    bit_force_n: Annotated[list[float], _("Bit-formation force k_rock u(0, t), N.")]
    spans: Annotated[list[SpanSeries], _("Per span, bit first.")]
    spectrum_frequency_hz: Annotated[list[float], _("Frequencies of the spectra, Hz.")]
    bit_force_spectrum_n: Annotated[list[float], _("Amplitude spectrum of the bit force, N.")]


class ModesResult(Document):
    kind: Annotated[Literal["modes"], _(KIND)] = "modes"
    units: SiUnits = "si"
    success: Annotated[bool, _SUCCESS]
    status: Annotated[str, _STATUS]
    message: Annotated[str, _MESSAGE]
    case: Annotated[str, _CASE]
    natural_frequencies_hz: Annotated[NaturalFrequencies, _FREQUENCIES]
    critical_weight_on_bit_n: Annotated[float, _CRITICAL]
    static: Annotated[StaticState, _STATIC]
    resonance: Annotated[ResonanceCheck, _RESONANCE]
    mode_shapes: Annotated[ModeShapes, _SHAPES]
    stats: Annotated[dict[str, Any], _STATS]


class SimulationResult(Document):
    kind: Annotated[Literal["simulation"], _(KIND)] = "simulation"
    units: SiUnits = "si"
    success: Annotated[bool, _SUCCESS]
    status: Annotated[str, _STATUS]
    message: Annotated[str, _MESSAGE]
    case: Annotated[str, _CASE]
    input: Annotated[Case, _("The case document as validated (defaults filled in), SI.")]
    natural_frequencies_hz: Annotated[NaturalFrequencies, _FREQUENCIES]
    critical_weight_on_bit_n: Annotated[float, _CRITICAL]
    static: Annotated[
        StaticState | None,
        _(
            "The static state in the hole (all zeros but the hook load if vertical); null "
            "in documents written before inclined holes."
        ),
    ] = None
    mode_shapes: Annotated[ModeShapes, _SHAPES]
    spectral_peaks_hz: Annotated[
        dict[str, Any],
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
        Series | None,
        _("What a report draws; null for a failed integration or a summary simulation."),
    ]
    resonance: Annotated[ResonanceCheck, _RESONANCE]
    stats: Annotated[dict[str, Any], _STATS]
