"""The report's figures: each a function of the checked document returning a Figure.

Every figure is drawn from the document's stored data only (no simulation is run). `SPECS`
lists them in report order with their ids, captions and the data each one needs.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

from matplotlib.figure import Figure

from reports.figures.bha import bha_figure, bha_note
from reports.figures.frequency import (
    axial_modes_figure,
    critical_speed_figure,
    lateral_modes_figure,
)
from reports.figures.response import (
    bit_force_figure,
    contact_force_figure,
    contact_severity_figure,
    displacement_figure,
    orbits_figure,
)
from reports.figures.spectra import spectrum_figure
from reports.figures.static import side_force_figure
from reports.figures.style import STYLE
from reports.source import HOLD_N, Source


@dataclass(frozen=True)
class FigureSpec:
    """One figure: its HTML id, caption, builder, and the data it needs.

    `needs`: "case" (always there), "modes" (mode shapes), "series" (time series of a
    finished integration), "contact" (per-span contact statistics) or "static" (the static
    state in an inclined hole). `note`, if any, gives a caption sentence of the document's own.
    """

    id: str
    caption: str
    build: Callable[..., Figure]
    needs: str
    note: Callable[[Source], str] | None = None


SPECS = {
    spec.id: spec
    for spec in (
        FigureSpec(
            "fig-bha",
            "The string from the bit up, drawn to scale in height with an exaggerated radius: "
            "components coloured by kind, stabilizer blades, the hole wall; labels give heights "
            "above the bit (stabilizers counted from the bit, from 0).",
            bha_figure,
            "case",
            bha_note,
        ),
        FigureSpec(
            "fig-side-force",
            "Static side forces the string exerts on the wall at the bit and at each stabilizer "
            "(narrow bars, kN), positive toward the high side: at the bit + builds angle, − "
            f"drops it (hold below {HOLD_N / 1e3:g} kN in size); and the resting wall force of "
            "each span (wide shaded bars), which presses on the low side and is drawn negative.",
            side_force_figure,
            "static",
        ),
        FigureSpec(
            "fig-critical-speed",
            "Critical-speed chart: the checked natural frequencies (horizontal lines) with their "
            "resonance bands, the rotary harmonics f = k·rpm/60, the VARD frequency and half of "
            "it (parametric resonance of the lateral modes), and the operating speed; unmet "
            "margins are ringed.",
            critical_speed_figure,
            "case",
        ),
        FigureSpec(
            "fig-lateral-modes",
            "Lateral mode shapes of the BHA, normalised to a largest value of 1; they vanish at "
            "the supports (bit face and stabilizer centres).",
            lateral_modes_figure,
            "modes",
        ),
        FigureSpec(
            "fig-axial-modes",
            "Axial mode shapes along the whole string (bit at 0), normalised to a largest value "
            "of 1.",
            axial_modes_figure,
            "modes",
        ),
        FigureSpec(
            "fig-bit-force",
            "Dynamic bit-formation force over the analysis window (sampled at 200 Hz).",
            bit_force_figure,
            "series",
        ),
        FigureSpec(
            "fig-displacement",
            "Largest radial displacement of each span (largest of each 5 ms interval) and the "
            "span's clearance to the wall (dashed).",
            displacement_figure,
            "series",
        ),
        FigureSpec(
            "fig-contact-force",
            "Summed wall contact force of each span (largest of each 5 ms interval).",
            contact_force_figure,
            "series",
        ),
        FigureSpec(
            "fig-orbits",
            "Orbit of the worst station of each span (lateral displacements w, v) over the "
            "analysis window, to scale, inside the clearance circle.",
            orbits_figure,
            "series",
        ),
        FigureSpec(
            "fig-spectrum",
            "Amplitude spectra of the analysis window: bit force, and the lateral displacement "
            "of each span's worst station, with the natural frequencies as dotted lines.",
            spectrum_figure,
            "series",
        ),
        FigureSpec(
            "fig-contact-severity",
            "Contact severity of each span: the window mean of its wall contact force; the "
            "case's contact severity is their sum.",
            contact_severity_figure,
            "contact",
        ),
    )
}

__all__ = ["SPECS", "STYLE", "FigureSpec"]
