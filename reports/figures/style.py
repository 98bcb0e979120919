"""Shared look of the report's figures: sizes, colours, and a Figure made without pyplot."""

from __future__ import annotations

from matplotlib.figure import Figure

from reports.source import Run

WIDTH_IN = 7.0  # A4 text width (180 mm) less a little
STYLE = {
    "font.size": 8,
    "axes.titlesize": 9,
    "axes.labelsize": 8,
    "legend.fontsize": 7,
    "xtick.labelsize": 7,
    "ytick.labelsize": 7,
    "lines.linewidth": 1.0,
    "axes.grid": True,
    "grid.linewidth": 0.4,
    "grid.alpha": 0.5,
    "legend.framealpha": 0.85,
}

KIND_COLOURS = {
    "bit": "#5a5a5a",
    "vard_tool": "#8e44ad",
    "shock_sub": "#e67e22",
    "stabilizer": "#2e86c1",
    "collar": "#a9b4bd",
    "hwdp": "#c8ced3",
    "drill_pipe": "#dfe3e6",
}
BLADE_COLOUR = "#1b4f72"
WALL_COLOUR = "#6e4b2a"
CLEARANCE_COLOUR = "#c0392b"
STATIC_COLOUR = "#d35400"  # the static (resting) state in an inclined hole
AXIAL_COLOUR = "#1f77b4"
LATERAL_COLOUR = "#2ca02c"
VARD_COLOUR = "#8e44ad"
OPERATING_COLOUR = "#c0392b"  # the operating speed, and unmet margins
RUN_COLOURS = {"simulation": "#1f77b4", "baseline": "#7f7f7f", "optimized": "#1f77b4"}
SPAN_COLOURS = ("#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd", "#8c564b", "#e377c2")


def new_figure(height_in: float, width_in: float = WIDTH_IN) -> Figure:
    """A Figure with constrained layout, made with the object API (no pyplot state)."""
    return Figure(figsize=(width_in, height_in), layout="constrained")


def run_style(run: Run, runs: tuple[Run, ...]) -> dict:
    """Line keywords of a run: the baseline thin and grey beside an optimized design."""
    if len(runs) > 1 and run.label == "baseline":
        return {"color": RUN_COLOURS["baseline"], "linewidth": 0.7, "alpha": 0.9}
    return {"color": RUN_COLOURS[run.label], "linewidth": 0.9}


def span_colour(span: int) -> str:
    return SPAN_COLOURS[span % len(SPAN_COLOURS)]


def with_series(runs: tuple[Run, ...]) -> tuple[Run, ...]:
    """The runs that carry time series (a failed integration has none)."""
    return tuple(r for r in runs if r.series is not None)
