"""fig-map: the shown severity (contact, or vibration in an inclined hole) over the grid,
with resonance lines and the safe window.

Two or more grid inputs: a heatmap over the first two (one panel per value of a third with
few values); one input: severity against it. With samples each grid point shows the p90.
"""

from __future__ import annotations

import math

import numpy as np
from matplotlib import colormaps
from matplotlib.cm import ScalarMappable
from matplotlib.colors import BoundaryNorm, to_hex
from matplotlib.figure import Figure
from matplotlib.lines import Line2D
from matplotlib.ticker import FixedLocator, MaxNLocator, NullFormatter, NullLocator

from reports.figures.style import OPERATING_COLOUR, WIDTH_IN, new_figure
from reports.sweep.grid import Axis, Panel, panels
from reports.sweep.overlays import (
    FAILED,
    INVALID,
    SAFE_COLOUR,
    UNMET,
    boxes_patch,
    cell_box,
    cell_patches,
    draw_lines,
    legend_handles,
    resonance_lines,
    safe_outline,
)
from reports.sweep.source import SAFE_SEVERITY_N, Sweep
from reports.units import label, number

CMAP = colormaps["YlOrRd"]
SAFE_FILL = "#27ae60"  # the safe spans of a one-input plot, lightly filled
MAX_TICKS = 12  # an axis with at most this many values is ticked at every value
MAX_WRITTEN = 48  # a panel with at most this many cells has each cell's value written in


def _norm(values: list[float]) -> BoundaryNorm:
    """Colour bins from 0 N to at least the largest value (at least 1 N)."""
    top = max([*values, SAFE_SEVERITY_N])
    levels = MaxNLocator(nbins=8, steps=[1, 2, 2.5, 5, 10], min_n_ticks=3).tick_values(0.0, top)
    levels = levels[levels >= 0]
    if levels[-1] < top:
        levels = np.append(levels, top)
    return BoundaryNorm(levels, CMAP.N)


def axis_ticks(ax, x: Axis | None, y: Axis | None) -> None:
    for axis, spec in ((ax.xaxis, x), (ax.yaxis, y)):
        if spec is None:
            continue
        if spec.log:
            (ax.set_xscale if axis is ax.xaxis else ax.set_yscale)("log")
            axis.set_minor_locator(NullLocator())
            axis.set_minor_formatter(NullFormatter())
        if len(spec.values) <= MAX_TICKS:
            axis.set_major_locator(FixedLocator(spec.values))
            axis.set_major_formatter(lambda v, _: number(v))


def _write_values(ax, panel: Panel, norm: BoundaryNorm, cols: int) -> None:
    """Each cell's value (N), or what kept it from simulating, in its centre (if it fits)."""
    x, edges = panel.x, panel.x.edges
    span = np.log(edges[-1] / edges[0]) if x.log else edges[-1] - edges[0]
    width_pt = 72 * 0.7 * WIDTH_IN / cols  # the panel's width, about
    for (xv, yv), gp in panel.cells.items():
        i = x.values.index(xv)
        cell = np.log(edges[i + 1] / edges[i]) if x.log else edges[i + 1] - edges[i]
        value = gp.severity
        if value is None:
            text, colour = gp.state, "black"
        else:
            r, g, b, _ = CMAP(norm(value))
            text = number(value, 3)
            colour = "white" if 0.299 * r + 0.587 * g + 0.114 * b < 0.5 else "black"
        if cell / span * width_pt > 4.0 * len(text) + 2:  # 6 pt text: about 4 pt a character
            ax.annotate(text, (xv, yv), ha="center", va="center", fontsize=6, color=colour)


def _heatmap_panel(ax, panel: Panel, norm: BoundaryNorm, sweep: Sweep, cols: int):
    x, y = panel.x, panel.y
    bins: dict[str, list] = {}  # one patch per colour bin: a small SVG for any grid
    for key, gp in panel.cells.items():
        if gp.severity is not None:
            bins.setdefault(to_hex(CMAP(norm(gp.severity))), []).append(cell_box(panel, key))
    edge = 0.3 if len(panel.cells) <= MAX_WRITTEN else 0.0
    for colour, boxes in sorted(bins.items()):
        patch = boxes_patch(boxes, facecolor=colour, edgecolor="white", linewidth=edge)
        ax.add_artist(patch)  # add_patch would walk every vertex for the data limits
    kinds = cell_patches(ax, panel)
    axis_ticks(ax, x, y)
    ax.set_xlim(x.edges[0], x.edges[-1])
    ax.set_ylim(y.edges[0], y.edges[-1])
    if len(panel.cells) <= MAX_WRITTEN:
        _write_values(ax, panel, norm, cols)
    safe = safe_outline(ax, panel)
    lines = draw_lines(ax, resonance_lines(panel, sweep.harmonics), x, y)
    ax.set_xlabel(x.label)
    ax.set_ylabel(y.label)
    ax.grid(False)
    if panel.title:
        ax.set_title(panel.title)
    return kinds, safe, lines


def _title(sweep: Sweep, over: str, note: str, values: list[float]) -> str:
    text = f"{sweep.measure.words.capitalize()} {over}"
    if sweep.samples:
        text += f": p90 over {sweep.per_grid_point} samples per grid point"
    if not values:
        text += ": no point simulated"
    return text + (f"\n{note[0].upper()}{note[1:]}" if note else "")


def panel_axes(count: int, single_in: float, base_in: float, row_in: float):
    """A figure of `count` map panels, two to a row (one alone is `single_in` tall, else
    `base_in` plus `row_in` a row, inches), its axes in reading order, and the columns."""
    cols = 1 if count == 1 else 2
    rows = math.ceil(count / cols)
    fig = new_figure(single_in if count == 1 else base_in + row_in * rows)
    return fig, list(fig.subplots(rows, cols, squeeze=False).flat), cols


def heatmap_figure(sweep: Sweep) -> Figure:
    """Severity (N) over the first two grid inputs, one panel per value of a third."""
    chosen, note = panels(sweep)
    count = len(chosen)
    fig, axes, cols = panel_axes(count, 5.6, 1.6, 3.4)
    values = [gp.severity for p in chosen for gp in p.grid_points if gp.severity is not None]
    norm = _norm(values)
    kinds, safe, lines = set(), 0, []
    for ax, panel in zip(axes, chosen, strict=False):
        k, s, drawn = _heatmap_panel(ax, panel, norm, sweep, cols)
        kinds, safe, lines = kinds | k, safe + s, lines + drawn
    for ax in axes[count:]:
        ax.set_visible(False)
    if values:
        mappable = ScalarMappable(norm=norm, cmap=CMAP)
        bar = fig.colorbar(mappable, ax=fig.axes[:count], label=f"{sweep.value_label()} (N)")
        bar.solids.set_rasterized(False)  # vector, like the rest of the figure
    over = f"map over {label(chosen[0].x.name)} and {label(chosen[0].y.name)}"
    fig.suptitle(_title(sweep, over, note, values))
    handles = legend_handles(lines, kinds, safe, bool(sweep.samples), sweep.measure.free)
    fig.legend(handles=handles, loc="outside lower center", ncols=2)
    return fig


def _spans(ax, panel: Panel) -> tuple[set[str], int]:
    """Hatch invalid, failed and unmet-margin points; outline each run of safe points."""
    edges, kinds = panel.x.edges, set()
    gps = [panel.cells[(v, None)] for v in panel.x.values]
    for i, gp in enumerate(gps):
        if gp.state in ("invalid", "failed"):
            ax.axvspan(edges[i], edges[i + 1], **(INVALID if gp.state == "invalid" else FAILED))
            kinds.add(gp.state)
        elif not gp.margins_met:
            ax.axvspan(edges[i], edges[i + 1], **UNMET)
            kinds.add("unmet")
    safe = [gp.safe for gp in gps]
    i = 0
    while i < len(safe):
        if not safe[i]:
            i += 1
            continue
        j = i
        while j + 1 < len(safe) and safe[j + 1]:
            j += 1
        ax.axvspan(edges[i], edges[j + 1], color=SAFE_FILL, alpha=0.15, linewidth=0)
        ax.axvspan(edges[i], edges[j + 1], fill=False, edgecolor=SAFE_COLOUR, linewidth=2.2)
        i = j + 1
    return kinds, sum(safe)


def line_figure(sweep: Sweep) -> Figure:
    """Severity (N) against the one grid input; p50 and worst beside the p90 with samples."""
    panel = panels(sweep)[0][0]
    x = panel.x
    gps = [panel.cells[(v, None)] for v in x.values]
    fig = new_figure(4.6)
    ax = fig.subplots()

    def series(key: str | None) -> list[float]:
        pick = (lambda gp: gp.severity) if key is None else (lambda gp: gp.statistics.get(key))
        return [math.nan if pick(gp) is None else pick(gp) for gp in gps]

    main = series(None)
    ax.plot(x.values, main, "o-", color=OPERATING_COLOUR, ms=3.5)
    extra = []
    if sweep.samples:
        for key, words, style in (("p50_n", "p50", "--"), ("worst_n", "worst", ":")):
            ax.plot(x.values, series(key), marker=".", color="#7b241c", linestyle=style)
            extra.append(Line2D([], [], color="#7b241c", linestyle=style, label=words))
    kinds, safe = _spans(ax, panel)
    top = max([v for v in main + [SAFE_SEVERITY_N] if not math.isnan(v)])
    if sweep.samples:
        top = max([top] + [v for v in series("worst_n") if not math.isnan(v)])
    ax.set_ylim(0, 1.15 * top)
    axis_ticks(ax, x, None)
    ax.set_xlim(x.edges[0], x.edges[-1])
    lines = draw_lines(ax, resonance_lines(panel, sweep.harmonics), x, None)
    ax.set_xlabel(x.label)
    ax.set_ylabel(f"{sweep.value_label()} (N)")
    values = [v for v in main if not math.isnan(v)]
    ax.set_title(_title(sweep, f"against {label(x.name)}", "", values))
    shown_as = "p90" if sweep.samples else sweep.measure.words
    handles = [Line2D([], [], color=OPERATING_COLOUR, marker="o", ms=3.5, label=shown_as), *extra]
    handles += legend_handles(lines, kinds, safe, bool(sweep.samples), sweep.measure.free)
    fig.legend(handles=handles, loc="outside lower center", ncols=2)
    return fig


def map_figure(sweep: Sweep) -> Figure:
    return heatmap_figure(sweep) if len(sweep.inputs) >= 2 else line_figure(sweep)
