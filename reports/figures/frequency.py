"""Frequency figures: the critical-speed chart and the lateral and axial mode shapes."""

from __future__ import annotations

from collections.abc import Callable

import numpy as np
from matplotlib.axes import Axes
from matplotlib.figure import Figure
from matplotlib.lines import Line2D
from matplotlib.patches import Patch
from matplotlib.ticker import FuncFormatter, LogLocator, NullFormatter

from reports.figures.style import (
    AXIAL_COLOUR,
    LATERAL_COLOUR,
    OPERATING_COLOUR,
    VARD_COLOUR,
    new_figure,
)
from reports.source import Run, Source, rotary_orders

FAMILY_COLOURS = {"axial": AXIAL_COLOUR, "lateral": LATERAL_COLOUR}
MAX_SHAPES = 6  # mode shapes drawn per family


def required_margin(source: Source) -> float:
    """The margin the design is held to: the optimizer's request, else the case's."""
    if source.request_margins:
        return source.request_margins[0].required
    return source.latest.required_margin


def harmonics(source: Source) -> list[int]:
    orders = set()
    for run in source.runs:
        orders.update(run.harmonics())
    orders |= rotary_orders(list(source.request_margins))
    return sorted(orders) or [1]


def _rpm_range(rpm: float) -> float:
    return 2.0 * rpm if rpm > 0 else 120.0


def _natural_frequencies(ax, source: Source, margin: float, rpm_max: float) -> list[float]:
    """The checked f_n (Hz) as lines with their bands; the baseline's dashed beside them."""
    checked = source.latest.checked_modes(list(source.request_margins))
    for family, modes in checked.items():
        colour = FAMILY_COLOURS[family]
        for number, f in modes:
            ax.axhspan(f * (1 - margin), f * (1 + margin), color=colour, alpha=0.12, linewidth=0)
            ax.axhline(f, color=colour, linewidth=1.2)
            left = family == "axial"  # axial labels on the left, lateral on the right
            ax.annotate(
                f"{family} {number}  {f:.3g} Hz",
                (0 if left else rpm_max, f),
                xytext=(3 if left else -3, 1.5),
                textcoords="offset points",
                ha="left" if left else "right",
                fontsize=6.5,
                color=colour,
            )
    if source.optimized is not None:
        for family, modes in source.baseline.checked_modes(list(source.request_margins)).items():
            for _, f in modes:
                ax.axhline(f, color=FAMILY_COLOURS[family], linewidth=0.8, linestyle="--")
    return [f for family in checked.values() for _, f in family]


def _vard_lines(ax, source: Source, rpm_max: float) -> list[float]:
    """Each run's VARD frequency and half of it (Hz); the baseline's dashed."""
    vards = [(r.label, r.vard_hz) for r in source.runs if r.vard_hz]
    drawn = []
    for label, f_v in vards:
        style = "--" if label == "baseline" and len(source.runs) > 1 else "-"
        ax.axhline(f_v, color=VARD_COLOUR, linewidth=1.2, linestyle=style)
        ax.axhline(f_v / 2, color=VARD_COLOUR, linewidth=0.7, linestyle=style, alpha=0.6)
        for f, text in ((f_v, "VARD"), (f_v / 2, "VARD / 2")):
            ax.annotate(
                f"{label} {text} {f:.3g} Hz" if len(vards) > 1 else f"{text} {f:.3g} Hz",
                (0.75 * rpm_max, f),
                xytext=(0, 1.5),
                textcoords="offset points",
                ha="center",
                fontsize=6.5,
                color=VARD_COLOUR,
            )
        drawn += [f_v, f_v / 2]
    return drawn


def _legend(fig, source: Source, margin: float, rpm: float, vard: bool) -> None:
    line = {"xdata": [], "ydata": []}
    handles = [
        Line2D(**line, color=AXIAL_COLOUR, linewidth=1.2, label="axial natural frequency"),
        Line2D(**line, color=LATERAL_COLOUR, linewidth=1.2, label="lateral natural frequency"),
        Patch(color="#888888", alpha=0.25, label=f"resonance band (±{100 * margin:.3g} %)"),
        Line2D(**line, color="black", linewidth=0.7, label="rotary harmonic k·rpm/60"),
    ]
    if vard:
        handles += [
            Line2D(**line, color=VARD_COLOUR, linewidth=1.2, label="VARD frequency"),
            Line2D(**line, color=VARD_COLOUR, lw=0.7, alpha=0.6, label="VARD / 2 (parametric)"),
        ]
    operating = f"operating {rpm:g} rpm"
    handles.append(
        Line2D(**line, color=OPERATING_COLOUR, marker="o", ms=4, ls="-.", label=operating)
    )
    if source.optimized is not None:
        handles.append(Line2D(**line, color="#555555", linestyle="--", label="baseline (dashed)"))
    fig.legend(handles=handles, loc="outside lower center", ncols=4)


def critical_speed_figure(source: Source) -> Figure:
    """Natural frequencies (Hz) against rotary speed (rpm), with harmonics, VARD and bands."""
    rpm = source.latest.rpm
    rpm_max, margin, orders = _rpm_range(rpm), required_margin(source), harmonics(source)
    fig = new_figure(5.4)
    ax = fig.subplots()
    freqs = _natural_frequencies(ax, source, margin, rpm_max)
    speeds = np.geomspace(rpm_max / 1e3, rpm_max, 80)  # a straight line, curved on log axes
    for k in orders:
        ax.plot(speeds, k * speeds / 60, color="black", linewidth=0.7)
        ax.annotate(f"{k}×", (rpm_max, k * rpm_max / 60), xytext=(2, 0), textcoords="offset points")
    vards = _vard_lines(ax, source, rpm_max)
    ax.axvline(rpm, color=OPERATING_COLOUR, linewidth=0.8, linestyle="-.")
    ax.plot([rpm] * len(orders), [k * rpm / 60 for k in orders], "o", color=OPERATING_COLOUR, ms=4)
    _mark_unmet(ax, source.latest, rpm, rpm_max)
    every = freqs + vards
    top = max(every + [max(orders) * rpm_max / 60]) * 1.6
    bottom = min([f for f in every + [orders[0] * rpm_max / 240] if f > 0] or [top / 100]) / 1.6
    ax.set_yscale("log")
    ax.yaxis.set_major_locator(LogLocator(subs=(1.0, 2.0, 5.0)))
    ax.yaxis.set_major_formatter(FuncFormatter(lambda v, _: f"{v:g}"))
    ax.yaxis.set_minor_formatter(NullFormatter())
    ax.set_ylim(bottom, top)
    ax.set_xlim(0, rpm_max)
    ax.set_xlabel("rotary speed (rpm)")
    ax.set_ylabel("frequency (Hz, log scale)")
    ax.set_title(f"Critical-speed chart (resonance bands ±{100 * margin:.3g} % of each f_n)")
    _legend(fig, source, margin, rpm, bool(vards))
    return fig


def _mark_unmet(ax, run: Run, rpm: float, rpm_max: float) -> None:
    """Ring and name every unmet margin at its excitation (rotary at the operating speed)."""
    for m in run.margins:
        if m.satisfied:
            continue
        x = rpm if m.excitation.kind == "rotary" else 0.85 * rpm_max
        y = m.excitation_frequency_hz
        y = y / 2 if m.excitation.kind == "vard_parametric" else y  # f_V / 2 against f_n
        ax.plot([x], [y], "o", ms=9, markerfacecolor="none", markeredgecolor=OPERATING_COLOUR)
        ax.annotate(
            f"{m.mode_words} vs {m.excitation.words}: {100 * m.margin:.2g} %",
            (x, y),
            xytext=(7, -3),
            textcoords="offset points",
            color=OPERATING_COLOUR,
            fontsize=6.5,
        )


def _oriented(shape: np.ndarray) -> np.ndarray:
    """A shape signed so that its largest-magnitude value is positive."""
    return shape if shape[np.abs(shape).argmax()] >= 0 else -shape


def _mode_rows(source: Source) -> list[Run]:
    return [r for r in source.runs if r.doc.get("mode_shapes")]


def lateral_modes_figure(source: Source) -> Figure:
    """Lateral mode shapes (normalised) along the BHA; zero at the supports."""
    fig = _mode_shapes_figure(
        source, "lateral", 2.6, _mark_supports, "lateral mode shapes between the supports"
    )
    fig.suptitle("Lateral mode shapes (bit and stabilizer centres are supports)")
    return fig


def axial_modes_figure(source: Source) -> Figure:
    """Axial mode shapes (normalised) along the whole string."""
    fig = _mode_shapes_figure(
        source, "axial", 2.4, _mark_top_stabilizer, "axial mode shapes (dotted: top stabilizer)"
    )
    fig.suptitle("Axial mode shapes along the string")
    return fig


def _mark_supports(ax: Axes, run: Run) -> None:
    """Every lateral support: a marker on the axis and a dotted line."""
    supports = run.supports_m
    ax.plot(supports, np.zeros(len(supports)), "^", color="black", ms=5, label="support")
    for h in supports:
        ax.axvline(h, color="black", linewidth=0.4, linestyle=":")


def _mark_top_stabilizer(ax: Axes, run: Run) -> None:
    """The top stabilizer, a dotted line."""
    ax.axvline(run.supports_m[-1], color="black", linewidth=0.5, linestyle=":")


def _mode_shapes_figure(
    source: Source, family: str, panel_in: float, mark: Callable[[Axes, Run], None], title: str
) -> Figure:
    """A panel ``panel_in`` inches high per run with mode shapes: the first shapes of
    ``family`` against height, the string's supports as ``mark`` draws them, ``title``."""
    runs = _mode_rows(source)
    fig = new_figure(panel_in * len(runs) + 0.6)
    axes = fig.subplots(len(runs), 1, squeeze=False, sharex=True)[:, 0]
    for ax, run in zip(axes, runs, strict=True):
        shapes = run.doc["mode_shapes"]
        heights = np.asarray(shapes[f"{family}_heights_m"])
        count = min(MAX_SHAPES, len(shapes[family]), max(1, len(run.checked_modes()[family])))
        frequencies = run.family_hz(family)
        for i in range(count):
            f = frequencies[i] if i < len(frequencies) else float("nan")
            shape = _oriented(np.asarray(shapes[family][i]))
            ax.plot(heights, shape, label=f"{family} {i + 1} ({f:.3g} Hz)")
        mark(ax, run)
        ax.set_ylabel("shape (normalised)")
        ax.set_title(f"{run.label}: {title}")
        ax.legend(loc="upper left", bbox_to_anchor=(1.01, 1.0), fontsize=6.5)
        ax.set_ylim(-1.1, 1.1)
    axes[-1].set_xlabel("height above bit (m)")
    return fig
