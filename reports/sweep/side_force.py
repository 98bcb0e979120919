"""fig-side-force-map: the static bit side force over the grid of an inclined sweep (kN,
positive toward the high side: + builds angle, − drops it; the mean over the samples of a
grid point). A heatmap over the first two grid inputs (panels as fig-map), or the force
against the one input with the hold band (|F| < HOLD_N) shaded."""

from __future__ import annotations

import math

from matplotlib import colormaps
from matplotlib.cm import ScalarMappable
from matplotlib.colors import BoundaryNorm, to_hex
from matplotlib.figure import Figure
from matplotlib.lines import Line2D
from matplotlib.patches import Patch
from matplotlib.ticker import MaxNLocator

from reports.figures.style import OPERATING_COLOUR, new_figure
from reports.source import HOLD_N
from reports.sweep.grid import Panel, panels
from reports.sweep.maps import MAX_WRITTEN, axis_ticks, panel_axes
from reports.sweep.overlays import FAILED, INVALID, boxes_patch, cell_box
from reports.sweep.source import GridPoint, Sweep
from reports.units import label, number

CMAP = colormaps["RdBu"]  # red drops, blue builds
HOLD_KN = HOLD_N / 1e3
BAR_LABEL = "static bit side force (kN), + builds, − drops"
UNUSABLE = {"invalid": INVALID, "failed": FAILED}
WORDS = {"invalid": "invalid point (not simulated)", "failed": "simulation failed"}


def _kn(gp: GridPoint) -> float | None:
    force = gp.bit_side_force_n
    return None if force is None else force / 1e3


def _norm(values: list[float]) -> BoundaryNorm:
    """Colour bins (kN) symmetric about 0, the middle (white) one the hold band."""
    top = max([abs(v) for v in values] + [2 * HOLD_KN])
    outer = [v for v in MaxNLocator(nbins=5).tick_values(0.0, top) if v > HOLD_KN]
    if outer[-1] < top:
        outer.append(top)
    return BoundaryNorm([-v for v in reversed(outer)] + [-HOLD_KN, HOLD_KN] + outer, CMAP.N)


def _panel(ax, panel: Panel, norm: BoundaryNorm) -> set[str]:
    """Cells coloured by their force, values written in (if they fit), unusable hatched."""
    bins: dict[str, list] = {}
    kinds: dict[str, list] = {kind: [] for kind in UNUSABLE}
    for key, gp in panel.cells.items():
        force = _kn(gp)
        if force is None:
            if gp.state in kinds:
                kinds[gp.state].append(cell_box(panel, key))
            continue
        r, g, b, _ = CMAP(norm(force))
        bins.setdefault(to_hex((r, g, b)), []).append(cell_box(panel, key))
        if len(panel.cells) <= MAX_WRITTEN:
            dark = 0.299 * r + 0.587 * g + 0.114 * b < 0.5
            ax.annotate(
                number(force, 3),
                key,
                ha="center",
                va="center",
                fontsize=6,
                color="white" if dark else "black",
            )
    for colour, boxes in sorted(bins.items()):
        ax.add_artist(boxes_patch(boxes, facecolor=colour, edgecolor="white", linewidth=0.3))
    for kind, boxes in kinds.items():
        if boxes:
            ax.add_artist(boxes_patch(boxes, **UNUSABLE[kind]))
    x, y = panel.x, panel.y
    axis_ticks(ax, x, y)
    ax.set_xlim(x.edges[0], x.edges[-1])
    ax.set_ylim(y.edges[0], y.edges[-1])
    ax.set_xlabel(x.label)
    ax.set_ylabel(y.label)
    ax.grid(False)
    if panel.title:
        ax.set_title(panel.title)
    return {kind for kind, boxes in kinds.items() if boxes}


def _title(sweep: Sweep, over: str, note: str) -> str:
    text = f"Static bit side force {over}"
    if sweep.samples:
        text += f": mean over {sweep.per_grid_point} samples per grid point"
    return text + (f"\n{note[0].upper()}{note[1:]}" if note else "")


def _heatmap(sweep: Sweep) -> Figure:
    chosen, note = panels(sweep)
    count = len(chosen)
    fig, axes, _ = panel_axes(count, 5.0, 1.4, 3.2)
    values = [_kn(gp) for p in chosen for gp in p.grid_points if _kn(gp) is not None]
    norm = _norm(values)
    kinds = set()
    for ax, panel in zip(axes, chosen, strict=False):
        kinds |= _panel(ax, panel, norm)
    for ax in axes[count:]:
        ax.set_visible(False)
    bar = fig.colorbar(ScalarMappable(norm=norm, cmap=CMAP), ax=fig.axes[:count], label=BAR_LABEL)
    bar.solids.set_rasterized(False)
    bar.set_ticks(list(norm.boundaries), labels=[number(v) for v in norm.boundaries])
    over = f"over {label(chosen[0].x.name)} and {label(chosen[0].y.name)}"
    fig.suptitle(_title(sweep, over, note))
    handles = [Patch(**UNUSABLE[k], label=WORDS[k]) for k in UNUSABLE if k in kinds]
    if handles:
        fig.legend(handles=handles, loc="outside lower center", ncols=2)
    return fig


def _line(sweep: Sweep) -> Figure:
    panel = panels(sweep)[0][0]
    x, edges = panel.x, panel.x.edges
    gps = [panel.cells[(v, None)] for v in x.values]
    forces = [math.nan if _kn(gp) is None else _kn(gp) for gp in gps]
    fig = new_figure(4.0)
    ax = fig.subplots()
    kinds = {gp.state for gp in gps if gp.state in UNUSABLE}
    for i, gp in enumerate(gps):
        if gp.state in UNUSABLE:
            ax.axvspan(edges[i], edges[i + 1], **UNUSABLE[gp.state])
    ax.axhspan(-HOLD_KN, HOLD_KN, color="#9a9a9a", alpha=0.25, linewidth=0)
    ax.axhline(0, color="#333333", linewidth=0.6)
    ax.plot(x.values, forces, "o-", color=OPERATING_COLOUR, ms=3.5)
    axis_ticks(ax, x, None)
    ax.set_xlim(x.edges[0], x.edges[-1])
    top = max([abs(f) for f in forces if not math.isnan(f)] + [2 * HOLD_KN])
    ax.set_ylim(-1.15 * top, 1.15 * top)
    ax.set_xlabel(x.label)
    ax.set_ylabel(BAR_LABEL)
    ax.set_title(_title(sweep, f"against {label(x.name)}", ""))
    handles = [
        Line2D([], [], color=OPERATING_COLOUR, marker="o", ms=3.5, label="bit side force"),
        Patch(color="#9a9a9a", alpha=0.25, label=f"hold (within ±{number(HOLD_KN)} kN)"),
        *(Patch(**UNUSABLE[k], label=WORDS[k]) for k in UNUSABLE if k in kinds),
    ]
    fig.legend(handles=handles, loc="outside lower center", ncols=2)
    return fig


def side_force_figure(sweep: Sweep) -> Figure:
    return _heatmap(sweep) if len(sweep.inputs) >= 2 else _line(sweep)
