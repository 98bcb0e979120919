"""The static side forces in an inclined hole: at the bit and each stabilizer, per run.

Sign as in the document (documents/results/simulation.py StaticState): a side force is the force the
string exerts on the wall, positive toward the high side; a span's resting wall force
presses on the low side, so it is drawn negative.
"""

from __future__ import annotations

from matplotlib.figure import Figure

from reports.figures.style import BLADE_COLOUR, WALL_COLOUR, new_figure
from reports.source import Run, Source, tendency


def _draw(ax, run: Run) -> list[float]:
    """Bars (kN) over height above the bit (m): supports narrow, spans across their length.

    Returns the values drawn (kN)."""
    static = run.static
    heights = [float(s["height_m"]) for s in static["supports"]]
    forces = [float(s["side_force_n"]) / 1e3 for s in static["supports"]]
    width = 0.015 * max(heights[-1], 1.0)
    drawn = list(forces)
    for span in static["spans"]:
        j = int(span["span"])
        bottom, top = heights[j], heights[j + 1]
        drawn.append(-float(span["resting_wall_force_n"]) / 1e3)
        resting = ax.bar(
            0.5 * (bottom + top),
            drawn[-1],
            width=top - bottom,
            color=WALL_COLOUR,
            alpha=0.3,
            label="resting wall force of a span (on the low side)" if j == 0 else None,
        )
        if span["resting_wall_force_n"] > 0:
            ax.bar_label(resting, fmt="%.3g", fontsize=6.5, label_type="center")
    bars = ax.bar(heights, forces, width=width, color=BLADE_COLOUR, label="side force at a support")
    ax.bar_label(bars, fmt="%.3g", fontsize=6.5, padding=2)
    ax.axhline(0, color="#333333", linewidth=0.6)
    ax.set_title(
        f"{run.label}: bit side force {forces[0]:.3g} kN, tendency: {tendency(forces[0] * 1e3)}",
        loc="left",
        fontsize=7.5,
    )
    ax.set_ylabel("side force (kN), + high side")
    return drawn


def side_force_figure(source: Source) -> Figure:
    """Static side forces (kN) at the supports and resting wall forces of the spans, per run."""
    runs = [r for r in source.runs if r.inclined]
    fig = new_figure(2.2 * len(runs) + 0.9)
    axes = fig.subplots(len(runs), 1, sharex=True, sharey=True, squeeze=False)[:, 0]
    drawn = [0.0]
    for ax, run in zip(axes, runs, strict=True):
        drawn += _draw(ax, run)
    axes[0].set_ylim(min(1.25 * min(drawn), -1.0), max(1.25 * max(drawn), 1.0))  # room for labels
    axes[-1].set_xlabel("height above bit (m)")
    degrees = float(runs[0].static["inclination_deg"])
    fig.suptitle(f"Static side forces on the wall in the hole inclined {degrees:g}°")
    fig.legend(*axes[0].get_legend_handles_labels(), loc="outside lower center", ncols=2)
    return fig
