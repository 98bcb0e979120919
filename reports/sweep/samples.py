"""fig-sample: the spread of the shown severity (contact, or vibration in an inclined hole)
over a Monte Carlo sample.

A sample only: the empirical CDF of severity with the mean, p50, p90 and worst marked. A
grid with samples: every sample's severity at each grid point with its summary values.
"""

from __future__ import annotations

import numpy as np
from matplotlib.figure import Figure
from matplotlib.lines import Line2D

from reports.figures.style import new_figure
from reports.sweep.grid import shown
from reports.sweep.source import SAFE_SEVERITY_N, Sweep
from reports.units import number

MARKS = (  # statistic, words, colour, line style, marker
    ("mean_n", "mean", "#1f77b4", "-", "D"),
    ("p50_n", "p50", "#2ca02c", "--", "s"),
    ("p90_n", "p90", "#c0392b", "-.", "^"),
    ("worst_n", "worst", "#4a235a", ":", "v"),
)
MAX_LABELLED = 16  # grid points labelled by their inputs; more are labelled by number


def _ecdf(sweep: Sweep) -> Figure:
    gp = sweep.grid_points[0]
    values = np.sort(gp.severities)
    count = values.size
    fig = new_figure(4.2)
    ax = fig.subplots()
    share = np.arange(1, count + 1) / count
    ax.step(np.r_[values[0], values], np.r_[0.0, share], where="post", color="#333333")
    ax.plot(values, share, "o", color="#333333", ms=3)
    handles = [Line2D([], [], color="#333333", marker="o", ms=3, label="empirical CDF")]
    for key, words, colour, style, _ in MARKS:
        value = gp.statistics.get(key)
        if value is None:
            continue
        ax.axvline(value, color=colour, linestyle=style, linewidth=1.1)
        handles.append(
            Line2D([], [], color=colour, linestyle=style, label=f"{words} {number(value)} N")
        )
    low, high = min(0.0, float(values[0])), max(float(values[-1]), SAFE_SEVERITY_N)
    ax.set_xlim(low - 0.04 * (high - low), high + 0.04 * (high - low))
    ax.set_ylim(0, 1.05)
    ax.set_xlabel(f"{sweep.measure.words} (N)")
    ax.set_ylabel("share of samples at or below (–)")
    missing = len(gp.points) - count
    title = f"{sweep.measure.words.capitalize()} over {len(gp.points)} Monte Carlo samples"
    ax.set_title(title + (f" ({missing} not simulated)" if missing else ""))
    fig.legend(handles=handles, loc="outside lower center", ncols=5)
    return fig


def _point_label(sweep: Sweep, index: int) -> str:
    gp = sweep.grid_points[index]
    return f"{index}\n" + "\n".join(shown(n, v) for n, v in gp.inputs.items())


def _per_grid_point(sweep: Sweep) -> Figure:
    gps = sweep.grid_points
    fig = new_figure(4.8)
    ax = fig.subplots()
    for gp in gps:
        dots = gp.severities
        ax.plot([gp.index] * len(dots), dots, "o", color="#9a9a9a", ms=2.5, alpha=0.8)
        if not dots:
            ax.plot([gp.index], [0.0], "x", color="#6f6f6f", ms=5)
        for key, _, colour, _, marker in MARKS:
            value = gp.statistics.get(key)
            if value is not None:
                ax.plot([gp.index], [value], marker, color=colour, ms=4, mfc="none")
    handles = [Line2D([], [], color="#9a9a9a", marker="o", ls="", ms=2.5, label="sample")]
    handles += [
        Line2D([], [], color=c, marker=m, ls="", ms=4, mfc="none", label=w)
        for _, w, c, _, m in MARKS
    ]
    if any(not gp.severities for gp in gps):
        handles.append(
            Line2D([], [], color="#6f6f6f", marker="x", ls="", ms=5, label="no sample simulated")
        )
    ax.set_xticks([gp.index for gp in gps])
    if len(gps) <= MAX_LABELLED:
        ax.set_xticklabels([_point_label(sweep, gp.index) for gp in gps], fontsize=5.5)
    ax.set_xlim(-0.6, len(gps) - 0.4)
    top = max([SAFE_SEVERITY_N] + [v for gp in gps for v in gp.severities])
    ax.set_ylim(0, 1.08 * top)
    ax.set_xlabel("grid point (number as in the statistics table, and its inputs)")
    words = sweep.measure.words
    ax.set_ylabel(f"{words} (N)")
    ax.set_title(f"{words.capitalize()} over the {sweep.per_grid_point} samples of each grid point")
    fig.legend(handles=handles, loc="outside lower center", ncols=6)
    return fig


def sample_figure(sweep: Sweep) -> Figure:
    return _per_grid_point(sweep) if sweep.inputs else _ecdf(sweep)
