"""Response figures from the stored series: time histories, orbits, contact severity.

The series (model/series.py) hold the analysis window at 200 Hz: the dynamic bit force
k_rock u(0, t) (N), and per span the largest radial displacement and summed contact force
of each interval (so no impact is lost), the orbit of the span's worst station (m).
"""

from __future__ import annotations

import math

import numpy as np
from matplotlib.figure import Figure

from reports.figures.style import CLEARANCE_COLOUR, new_figure, run_style, with_series
from reports.source import Source

ZOOM_S = 0.4  # the bit force's close-up, s (ten periods of a 25 Hz VARD force)


def _span_count(runs) -> int:
    return max(len(r.series["spans"]) for r in runs)


def _span_doc(run, j: int) -> dict | None:
    spans = run.series["spans"]
    return spans[j] if j < len(spans) else None


def _span_title(run, j: int) -> str:
    for c in run.contact:
        if c["span"] == j:
            return f"span {j} ({c['bottom_m']:.1f}–{c['top_m']:.1f} m)"
    return f"span {j}"


def bit_force_figure(source: Source) -> Figure:
    """The dynamic bit-formation force k_rock u(0, t) (kN): the window and its last ZOOM_S."""
    runs = with_series(source.runs)
    fig = new_figure(2.6)
    whole, zoom = fig.subplots(1, 2, sharey=True, width_ratios=(2.2, 1))
    end = max(float(r.series["time_s"][-1]) for r in runs)
    for run in runs:
        s, bit = run.series, run.doc.get("bit_force") or {}
        amp, at = bit.get("dynamic_amplitude_n"), bit.get("amplitude_frequency_hz")
        extra = f": amplitude {amp / 1e3:.3g} kN" if amp is not None else ""
        extra += f" at {at:.3g} Hz" if amp is not None and at else ""
        time, force = np.asarray(s["time_s"]), np.asarray(s["bit_force_n"]) / 1e3
        close = time >= end - ZOOM_S  # only the close-up's samples, not the whole path clipped
        style = run_style(run, source.runs)
        whole.plot(time, force, label=f"{run.label}{extra}", **style)
        zoom.plot(time[close], force[close], **style)
    zoom.set_xlim(max(float(runs[0].series["time_s"][0]), end - ZOOM_S), end)
    zoom.set_title(f"last {ZOOM_S:g} s")
    for ax in (whole, zoom):
        ax.set_xlabel("time (s)")
    whole.set_ylabel("dynamic bit force (kN)")
    wob = float(source.latest.case["operation"]["weight_on_bit_n"]) / 1e3
    whole.set_title("analysis window")
    fig.suptitle(f"Bit force k_rock·u(0, t) about the static weight on bit ({wob:.4g} kN)")
    fig.legend(*whole.get_legend_handles_labels(), loc="outside lower center", ncols=2)
    return fig


def _per_span_figure(source: Source, key: str, scale: float, ylabel: str, title: str):
    """One axes per span, sharing time (s) and scale: the series `key` of every run × `scale`."""
    runs = with_series(source.runs)
    spans = _span_count(runs)
    fig = new_figure(1.25 * spans + 0.9)
    axes = fig.subplots(spans, 1, sharex=True, sharey=True, squeeze=False)[:, 0]
    for j, ax in enumerate(axes):
        for run in runs:
            doc = _span_doc(run, j)
            if doc is not None:
                values = np.asarray(doc[key], dtype=float) * scale
                ax.plot(run.series["time_s"], values, label=run.label, **run_style(run, runs))
        ax.set_title(_span_title(runs[-1], j), loc="left", fontsize=7.5)
        ax.set_ylabel(ylabel)
    axes[-1].set_xlabel("time (s)")
    if len(runs) > 1:
        axes[0].legend(loc="upper right")
    fig.suptitle(title)
    return fig, axes, runs


def displacement_figure(source: Source) -> Figure:
    """Each span's largest radial displacement (mm) against its clearance to the wall."""
    fig, axes, runs = _per_span_figure(
        source,
        "max_radial_displacement_m",
        1e3,
        "radial (mm)",
        "Largest radial displacement of each span, with the clearance to the wall",
    )
    for j, ax in enumerate(axes):
        docs = [_span_doc(r, j) for r in runs]
        for c in sorted({d["clearance_m"] for d in docs if d and d["clearance_m"] is not None}):
            ax.axhline(1e3 * c, color=CLEARANCE_COLOUR, linestyle="--", linewidth=0.8)
            ax.annotate(
                f"clearance {1e3 * c:.3g} mm",
                (1.0, 1e3 * c),
                xycoords=("axes fraction", "data"),
                xytext=(-2, -8),
                textcoords="offset points",
                ha="right",
                fontsize=6.5,
                color=CLEARANCE_COLOUR,
            )
        ax.set_ylim(bottom=0)
    return fig


def contact_force_figure(source: Source) -> Figure:
    """Each span's summed wall contact force (kN), the largest of each 5 ms interval."""
    fig, axes, _ = _per_span_figure(
        source, "contact_force_n", 1e-3, "force (kN)", "Wall contact force of each span"
    )
    for ax in axes:
        ax.set_ylim(bottom=0)
    return fig


def orbits_figure(source: Source) -> Figure:
    """Orbit (v against w, mm, equal aspect) of each span's worst station, in the hole."""
    runs = with_series(source.runs)
    spans = _span_count(runs)
    cols = min(spans, 3)
    rows = math.ceil(spans / cols)
    fig = new_figure(2.45 * rows + 0.6)
    axes = fig.subplots(rows, cols, squeeze=False).ravel()
    circle = np.linspace(0, 2 * np.pi, 121)
    for j, ax in enumerate(axes):
        if j >= spans:
            ax.set_visible(False)
            continue
        reach = 0.0
        for run in runs:
            doc = _span_doc(run, j)
            if doc is None:
                continue
            v, w = (1e3 * np.asarray(doc[k], dtype=float) for k in ("orbit_v_m", "orbit_w_m"))
            ax.plot(w, v, label=run.label, **run_style(run, runs))
            reach = max(reach, float(np.abs(v).max(initial=0)), float(np.abs(w).max(initial=0)))
            if doc.get("clearance_m") is not None:
                c = 1e3 * doc["clearance_m"]
                ax.plot(c * np.cos(circle), c * np.sin(circle), color=CLEARANCE_COLOUR, lw=0.8)
                reach = max(reach, c)
        height = _span_doc(runs[-1], j) or {}
        at = height.get("worst_station_height_m")
        ax.set_title(f"span {j}" + (f", station at {at:.1f} m" if at is not None else ""))
        lim = 1.1 * reach if reach > 0 else 1.0
        ax.set_xlim(-lim, lim)
        ax.set_ylim(-lim, lim)
        ax.set_aspect("equal")
        ax.set_xlabel("w (mm)")
        ax.set_ylabel("v (mm)")
        if j == 0 and len(runs) > 1:
            ax.legend(loc="upper right", fontsize=6)
    fig.suptitle("Orbits of each span's worst station (red: clearance circle, the hole wall)")
    return fig


def contact_severity_figure(source: Source) -> Figure:
    """Per-span contact severity: the window mean of its contact force (N), per run."""
    runs = [r for r in source.runs if r.contact]
    spans = max(len(r.contact) for r in runs)
    fig = new_figure(2.8)
    ax = fig.subplots()
    width = 0.8 / len(runs)
    for i, run in enumerate(runs):
        x = np.array([c["span"] for c in run.contact]) + (i - (len(runs) - 1) / 2) * width
        mean = np.array([float(c["mean_force_n"]) for c in run.contact])
        total = run.doc.get("contact_severity_n")
        label = f"{run.label} (total {total:.4g} N)" if total is not None else run.label
        bars = ax.bar(x, mean, width, color=run_style(run, source.runs)["color"], label=label)
        ax.bar_label(bars, labels=[f"{m:.4g}" for m in mean], fontsize=6.5, padding=1)
    ax.set_xticks(range(spans), [f"span {j}" for j in range(spans)])
    ax.set_xlabel("span (counted from the bit)")
    ax.set_ylabel("mean contact force (N)")
    ax.set_title("Contact severity by span (window mean of the wall contact force)")
    ax.set_ylim(0, max(1.0, ax.get_ylim()[1] * 1.12))
    ax.legend(loc="upper left")
    return fig
