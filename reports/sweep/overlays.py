"""What the sweep map draws over the severity: resonance lines, unmet-margin and invalid
hatching, and the outline of the safe window.

Resonance lines: where rotary speed is a grid axis, rpm = 60 f_n / k for every checked
natural frequency f_n and rotary harmonic k (the rotary excitation k rpm / 60 equals f_n);
where the VARD frequency is an axis, f_V = f_n of the axial modes and f_V = 2 f_n of the
lateral ones (principal parametric resonance). f_n is taken from the points of each row
along the other axis, since it moves with e.g. the weight on bit.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from matplotlib.lines import Line2D
from matplotlib.patches import Patch, PathPatch
from matplotlib.path import Path

from reports.figures.style import AXIAL_COLOUR, LATERAL_COLOUR
from reports.sweep.grid import Axis, Panel
from reports.sweep.source import FAMILIES, SAFE_SEVERITY_N

FAMILY_COLOURS = {"axial": AXIAL_COLOUR, "lateral": LATERAL_COLOUR}
HARMONIC_STYLES = ("-", "--", "-.", ":")
SAFE_COLOUR = "black"
INVALID = {"facecolor": "#d0d0d0", "edgecolor": "#6f6f6f", "hatch": "xx", "linewidth": 0.0}
FAILED = {"facecolor": "#e6e6e6", "edgecolor": "#8f8f8f", "hatch": "\\\\\\", "linewidth": 0.0}
UNMET = {"fill": False, "edgecolor": "#404040", "hatch": "////", "linewidth": 0.0}


@dataclass(frozen=True)
class Line:
    """One resonance line: its place along `axis` ('x' or 'y') for each value of the other
    axis (`across`), or one place (`across` None) on a one-input grid."""

    family: str
    text: str
    harmonic: int | None  # k of a rotary-speed line; None for a VARD line
    style: str
    axis: str
    at: np.ndarray
    across: np.ndarray | None


def harmonic_style(k: int) -> str:
    return HARMONIC_STYLES[min(k, len(HARMONIC_STYLES)) - 1]


def _targets(ax: Axis, harmonics: list[int]):
    """(family, label, harmonic, style, factor from f_n to the place on the axis)."""
    if ax.is_speed:
        for family in FAMILIES:
            for k in harmonics:
                yield family, f"{family[0].upper()}{{n}} {k}×", k, harmonic_style(k), 60.0 / k
    else:
        yield "axial", "A{n}", None, "-", 1.0
        yield "lateral", "2·L{n}", None, ":", 2.0


def _row_frequencies(gps, family: str) -> list[float]:
    rows = [gp.frequencies(family) for gp in gps]
    rows = [r for r in rows if r]
    if not rows:
        return []
    count = min(len(r) for r in rows)
    return [float(np.mean([r[i] for r in rows])) for i in range(count)]


def resonance_lines(panel: Panel, harmonics: list[int]) -> list[Line]:
    """Every resonance line of the panel's rotary-speed and VARD-frequency axes."""
    out = []
    for name, ax, other in (("x", panel.x, panel.y), ("y", panel.y, panel.x)):
        if ax is None or not (ax.is_speed or ax.is_vard):
            continue
        if other is None:
            rows = [(None, panel.grid_points)]
        else:
            along = "y" if name == "x" else "x"
            rows = [(v, panel.row(along, v)) for v in other.values]
        freqs = {f: [(v, _row_frequencies(gps, f)) for v, gps in rows] for f in FAMILIES}
        modes = {f: max((len(fs) for _, fs in freqs[f]), default=0) for f in FAMILIES}
        for family, text, k, style, factor in _targets(ax, harmonics):
            for n in range(modes[family]):
                pairs = [(v, factor * fs[n]) for v, fs in freqs[family] if n < len(fs)]
                if other is None:
                    at, across = np.array([pairs[0][1]]), None
                else:  # to the outer edges of the first and last rows with f_n
                    first = other.values.index(pairs[0][0])
                    last = other.values.index(pairs[-1][0])
                    lo, hi = other.edges[first], other.edges[last + 1]
                    across = np.array([lo] + [v for v, _ in pairs] + [hi])
                    at = np.array([pairs[0][1]] + [a for _, a in pairs] + [pairs[-1][1]])
                out.append(Line(family, text.format(n=n + 1), k, style, name, at, across))
    return out


LABEL_LEVELS = 3  # labels closer than LABEL_GAP of the axis are staggered over these rows
LABEL_GAP = 0.06


def _fraction(value: float, lim: tuple[float, float], log: bool) -> float:
    if log:
        value, lim = np.log(value), (np.log(lim[0]), np.log(lim[1]))
    return (value - lim[0]) / (lim[1] - lim[0])


def draw_lines(ax, lines: list[Line], x: Axis, y: Axis | None) -> list[Line]:
    """The lines, each labelled at its top (or right) end when that end is in view; labels
    that would overlap are staggered. Returns the lines that cross the view."""
    xlim = (x.edges[0], x.edges[-1])
    ylim = ax.get_ylim() if y is None else (y.edges[0], y.edges[-1])
    ends, seen = [], []
    for line in lines:
        lim = xlim if line.axis == "x" else ylim
        if float(np.max(line.at)) >= lim[0] and float(np.min(line.at)) <= lim[1]:
            seen.append(line)  # it crosses the view
        kw = {"color": FAMILY_COLOURS[line.family], "linestyle": line.style, "linewidth": 1.0}
        if line.across is None:
            (ax.axvline if line.axis == "x" else ax.axhline)(float(line.at[0]), **kw)
            top = ylim[1] if line.axis == "x" else xlim[1]
        else:
            xs, ys = (line.at, line.across) if line.axis == "x" else (line.across, line.at)
            ax.plot(xs, ys, **kw)
            top = float(line.across[-1])
        place = float(line.at[-1])
        end = (place, top) if line.axis == "x" else (top, place)
        if xlim[0] <= end[0] <= xlim[1] and ylim[0] <= end[1] <= ylim[1]:
            along = x if line.axis == "x" else y
            log = bool(along and along.log)
            ends.append((line.axis, _fraction(place, lim, log), end, line))
    level, previous = 0, {}
    for axis, frac, end, line in sorted(ends, key=lambda e: (e[0], e[1])):
        close = axis in previous and frac - previous[axis] < LABEL_GAP
        level = (level + 1) % LABEL_LEVELS if close else 0
        previous[axis] = frac
        step = 6.5 * level
        ax.annotate(
            line.text,
            end,
            xytext=(1.5, -2 - step) if axis == "x" else (-2 - 4 * step, 1.5),
            textcoords="offset points",
            ha="left" if axis == "x" else "right",
            va="top" if axis == "x" else "bottom",
            fontsize=5.5,
            color=FAMILY_COLOURS[line.family],
            bbox={"boxstyle": "square,pad=0.05", "fc": "white", "ec": "none", "alpha": 0.75},
        )
    return seen


def cell_box(panel: Panel, key: tuple[float, float]) -> tuple[float, float, float, float]:
    """A cell's edges (x0, x1, y0, y1) in display units."""
    xe, ye = panel.x.edges, panel.y.edges
    i, j = panel.x.values.index(key[0]), panel.y.values.index(key[1])
    return xe[i], xe[i + 1], ye[j], ye[j + 1]


def boxes_patch(boxes: list[tuple[float, float, float, float]], **style) -> PathPatch:
    """Many cells as one patch (one SVG path, however large the grid)."""
    vertices = [
        v for x0, x1, y0, y1 in boxes for v in ((x0, y0), (x1, y0), (x1, y1), (x0, y1), (x0, y0))
    ]
    codes = [Path.MOVETO, Path.LINETO, Path.LINETO, Path.LINETO, Path.CLOSEPOLY] * len(boxes)
    return PathPatch(Path(vertices, codes), **style)


def cell_patches(ax, panel: Panel) -> set[str]:
    """Hatch the invalid, failed and unmet-margin cells; returns the kinds drawn."""
    groups: dict[str, list] = {"invalid": [], "failed": [], "unmet": []}
    for key, gp in panel.cells.items():
        if gp.state in ("invalid", "failed"):
            groups[gp.state].append(cell_box(panel, key))
        elif not gp.margins_met:
            groups["unmet"].append(cell_box(panel, key))
    styles = {"invalid": INVALID, "failed": FAILED, "unmet": UNMET}
    for kind, boxes in groups.items():
        if boxes:
            ax.add_artist(boxes_patch(boxes, **styles[kind]))  # limits: set by the caller
    return {kind for kind, boxes in groups.items() if boxes}


def safe_outline(ax, panel: Panel) -> int:
    """The edge of the safe cells as one line; returns how many cells are safe."""
    xe, ye = panel.x.edges, panel.y.edges
    safe = {
        (panel.x.values.index(xv), panel.y.values.index(yv))
        for (xv, yv), gp in panel.cells.items()
        if gp.safe
    }
    segments = []
    for i, j in sorted(safe):
        for di, dj, seg in (
            (-1, 0, ((xe[i], ye[j]), (xe[i], ye[j + 1]))),
            (1, 0, ((xe[i + 1], ye[j]), (xe[i + 1], ye[j + 1]))),
            (0, -1, ((xe[i], ye[j]), (xe[i + 1], ye[j]))),
            (0, 1, ((xe[i], ye[j + 1]), (xe[i + 1], ye[j + 1]))),
        ):
            if (i + di, j + dj) not in safe:
                segments.append(seg)
    if segments:  # one path of many strokes, however large the grid
        strokes = Path(
            [v for seg in segments for v in seg], [Path.MOVETO, Path.LINETO] * len(segments)
        )
        ax.add_artist(
            PathPatch(
                strokes, fill=False, edgecolor=SAFE_COLOUR, linewidth=2.2, capstyle="projecting"
            )
        )
    return len(safe)


def safe_words(sampled: bool, free: str) -> str:
    every = "every sample " if sampled else ""
    return f"safe window: {every}{free} (< {SAFE_SEVERITY_N:g} N), every margin met"


def legend_handles(lines: list[Line], kinds: set[str], safe: int, sampled: bool, free: str) -> list:
    """Legend entries for what was drawn; the safe window is always named."""
    empty = {"xdata": [], "ydata": []}
    handles = []
    families = dict.fromkeys(line.family for line in lines)
    for family in families:
        handles.append(
            Line2D(**empty, color=FAMILY_COLOURS[family], label=f"{family} resonance line")
        )
    for k in sorted({line.harmonic for line in lines if line.harmonic is not None}):
        style = harmonic_style(k)
        handles.append(
            Line2D(**empty, color="#555555", linestyle=style, label=f"rpm = 60 f_n / {k}")
        )
    if any(line.harmonic is None for line in lines):
        handles.append(Line2D(**empty, color=AXIAL_COLOUR, label="VARD = f_n (axial)"))
        handles.append(
            Line2D(**empty, color=LATERAL_COLOUR, linestyle=":", label="VARD = 2 f_n (lateral)")
        )
    if "unmet" in kinds:
        handles.append(Patch(**UNMET, label="a resonance margin not met"))
    if "invalid" in kinds:
        handles.append(Patch(**INVALID, label="invalid point (not simulated)"))
    if "failed" in kinds:
        handles.append(Patch(**FAILED, label="simulation failed"))
    words = safe_words(sampled, free) + ("" if safe else " (none in this sweep)")
    handles.append(Line2D(**empty, color=SAFE_COLOUR, linewidth=2.2, label=words))
    return handles
