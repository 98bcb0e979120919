"""Amplitude spectra of the analysis window with the natural frequencies marked."""

from __future__ import annotations

import numpy as np
from matplotlib.figure import Figure
from matplotlib.lines import Line2D

from reports.figures.style import (
    AXIAL_COLOUR,
    LATERAL_COLOUR,
    new_figure,
    run_style,
    span_colour,
    with_series,
)
from reports.source import Run, Source

FLOOR = 1e-5  # lowest amplitude drawn, relative to the largest (log axes)


def _mark(ax, freqs: list[float], top_hz: float, colour: str) -> None:
    for f in freqs:
        if 0 < f <= top_hz:
            ax.axvline(f, color=colour, linewidth=0.6, linestyle=":")


def _floor(ax, values: list[np.ndarray]) -> None:
    peak = max((float(v.max(initial=0)) for v in values), default=0.0)
    if peak > 0:
        ax.set_ylim(peak * FLOOR, peak * 3)


def _lateral_panel(ax, run: Run, top_hz: float) -> list[np.ndarray]:
    s = run.series
    freq = np.asarray(s["spectrum_frequency_hz"])
    drawn = []
    for doc in s["spans"]:
        amp = 1e3 * np.asarray(doc["lateral_spectrum_m"], dtype=float)
        ax.plot(
            freq[1:], amp[1:], color=span_colour(doc["span"]), lw=0.8, label=f"span {doc['span']}"
        )
        drawn.append(amp[1:])
    _mark(ax, run.lateral_hz, top_hz, LATERAL_COLOUR)
    ax.set_yscale("log")
    ax.set_ylabel("lateral v amplitude (mm)")
    ax.set_title(f"{run.label}: lateral spectra at each span's worst station", loc="left")
    handles, _ = ax.get_legend_handles_labels()
    handles.append(Line2D([], [], color=LATERAL_COLOUR, lw=0.6, ls=":", label="lateral f_n"))
    ax.legend(handles=handles, loc="upper right", ncols=2, fontsize=6)
    return drawn


def spectrum_figure(source: Source) -> Figure:
    """Bit-force (kN) and lateral (mm) amplitude spectra, natural frequencies as lines."""
    runs = with_series(source.runs)
    fig = new_figure(2.3 * (1 + len(runs)) + 0.5)
    axes = fig.subplots(1 + len(runs), 1, sharex=True, squeeze=False)[:, 0]
    top_hz = max(float(r.series["spectrum_frequency_hz"][-1]) for r in runs)
    bit_values = []
    for run in runs:
        freq = np.asarray(run.series["spectrum_frequency_hz"])
        amp = np.asarray(run.series["bit_force_spectrum_n"], dtype=float) / 1e3
        axes[0].plot(freq[1:], amp[1:], label=f"{run.label} bit force", **run_style(run, runs))
        bit_values.append(amp[1:])
    _mark(axes[0], source.latest.axial_hz, top_hz, AXIAL_COLOUR)
    axes[0].set_yscale("log")
    _floor(axes[0], bit_values)
    axes[0].set_ylabel("bit force amplitude (kN)")
    axes[0].set_title("Bit force spectrum (axial natural frequencies dotted)", loc="left")
    handles, _ = axes[0].get_legend_handles_labels()
    handles.append(Line2D([], [], color=AXIAL_COLOUR, lw=0.6, ls=":", label="axial f_n"))
    axes[0].legend(handles=handles, loc="upper right", fontsize=6)
    for ax, run in zip(axes[1:], runs, strict=True):
        _floor(ax, _lateral_panel(ax, run, top_hz))
    axes[-1].set_xlabel("frequency (Hz)")
    axes[-1].set_xlim(0, top_hz)
    fig.suptitle("Amplitude spectra of the analysis window")
    return fig
