"""The sweep report as one self-contained HTML document (the same conventions as
reports/document.py: figure ids, captions, inline SVG, no date, no external reference)."""

from __future__ import annotations

from collections.abc import Callable

import matplotlib
from matplotlib.figure import Figure

from reports import html, tables
from reports.document import MALFORMED, page
from reports.figures import SPECS, STYLE
from reports.figures.bha import bha_figure
from reports.source import HOLD_N, Run, Source
from reports.svg import figure_svg
from reports.sweep.maps import map_figure
from reports.sweep.samples import sample_figure
from reports.sweep.side_force import side_force_figure
from reports.sweep.source import Sweep
from reports.sweep.summary import sweep_summary
from reports.sweep.tables import (
    distributions_table,
    grid_table,
    points_table,
    statistics_table,
    work_table,
)
from reports.units import label, percent


def _figure(fig_id: str, build: Callable[[], Figure], caption: str, reason: str | None) -> str:
    if reason is not None:
        return html.missing_figure(fig_id, caption, reason)
    try:
        with matplotlib.rc_context(STYLE):
            svg = figure_svg(build, fig_id)
    except MALFORMED as exc:  # one figure's data does not fit: the rest of the report stands
        why = " ".join(f"{type(exc).__name__}: {exc}".split())
        return html.missing_figure(fig_id, caption, f"its data cannot be drawn ({why})")
    return html.figure(fig_id, svg, caption)


RESTING = (
    " In an inclined hole the BHA rests on the low side: that resting wall force is left out "
    "of the vibration severity (the contact severity would include it)."
)


def _map_caption(sweep: Sweep) -> str:
    names, measure = sweep.inputs, sweep.measure
    over = " and ".join(label(n) for n in names[:2])
    sampled = f", the p90 over its {sweep.per_grid_point} samples," if sweep.samples else ""
    every = " at every sample" if sweep.samples else ""
    text = (
        f"{measure.words.capitalize()} ({measure.meaning}, N){sampled} at each "
        f"grid point over {over}. Hatched: a resonance margin (required "
        f"{percent(sweep.required_margin)}) not met; grey cross-hatched: invalid points (not "
        f"simulated); the thick black outline is the safe window: {measure.rule(every)} with "
        "every margin met."
    )
    if sweep.shows_vibration:
        text += RESTING
    if "rotary_speed_rpm" in names[:2]:
        text += (
            " Resonance lines rpm = 60 f_n / k for every checked natural frequency f_n (blue "
            "axial, green lateral; "
            + (
                "f_n of each row's points, as it moves with the other input"
                if len(names) > 1
                else "f_n averaged over the points"
            )
            + ") and rotary harmonic k, labelled with family letter, mode number and k."
        )
    if "vard_frequency_hz" in names[:2]:
        text += " VARD lines: f_V = f_n (axial) and f_V = 2 f_n (lateral, parametric)."
    if not {"rotary_speed_rpm", "vard_frequency_hz"} & set(names[:2]):
        text += " No resonance lines: neither rotary speed nor VARD frequency is a drawn axis."
    if len(names) > 2:
        text += " Further grid inputs: one panel per value, or held at their first value."
    return text


def _sample_caption(sweep: Sweep) -> str:
    words = sweep.measure.words
    resting = RESTING if sweep.shows_vibration else ""
    if sweep.inputs:
        return (
            f"{words.capitalize()} of every simulated sample at each grid point (grey dots) with "
            f"its mean, p50, p90 and worst (open markers); the map shows the p90.{resting}"
        )
    return (
        f"Empirical distribution (sorted samples) of {words} over the Monte Carlo "
        "sample, with the mean, p50, p90 (linear interpolation between samples) and worst "
        f"severity as vertical lines.{resting}"
    )


def _side_force_caption(sweep: Sweep) -> str:
    mean = f", the mean over its {sweep.per_grid_point} samples," if sweep.samples else ""
    return (
        f"Static bit side force (kN){mean} at each grid point: the force the bit exerts on the "
        f"wall, positive toward the high side: + builds angle, − drops it; hold within "
        f"±{HOLD_N / 1e3:g} kN (the white bin, or the grey band against one input). Grey "
        "cross-hatched: invalid points (not simulated)."
    )


def _side_force(sweep: Sweep) -> list[str]:
    """fig-side-force-map of an inclined sweep with a grid; nothing otherwise."""
    if not (sweep.shows_vibration and sweep.axes):
        return []
    ran = any(gp.bit_side_force_n is not None for gp in sweep.grid_points)
    reason = None if ran else "no point simulated (every point is invalid or failed)"
    caption = _side_force_caption(sweep)
    return [_figure("fig-side-force-map", lambda: side_force_figure(sweep), caption, reason)]


def _figures(sweep: Sweep) -> tuple[str, str]:
    map_reason = (
        None
        if sweep.inputs
        else (
            "the sweep has no grid (a Monte Carlo sample of the base case only); "
            "the spread is in the distribution figure"
        )
    )
    sample_reason = None
    if not sweep.samples:
        sample_reason = "the sweep has no Monte Carlo sample"
    elif not sweep.simulated:
        sample_reason = "no sample simulated (every point is invalid or failed)"
    return (
        _figure("fig-map", lambda: map_figure(sweep), _map_caption(sweep), map_reason),
        _figure("fig-sample", lambda: sample_figure(sweep), _sample_caption(sweep), sample_reason),
    )


def _base_case(sweep: Sweep) -> list[str]:
    case = sweep.case
    base = Source(
        "simulation", (Run("simulation", None, {"input": case, "case": sweep.name}),), None, None
    )
    caption = (
        SPECS["fig-bha"].caption + " The base case: no grid or sampled input moves a component."
    )
    return [
        html.text(
            "p",
            "Every point starts from this case; its swept and sampled inputs replace "
            "the values given here.",
            class_="note",
        ),
        *(html.table(t) for t in tables.case_settings_tables(case, sweep.units)),
        html.table(
            tables.components_table(
                "tab-components", "Components from the bit up", case, sweep.units
            )
        ),
        _figure("fig-bha", lambda: bha_figure(base), caption, None),
    ]


def render_sweep(sweep: Sweep) -> str:
    """The whole sweep report as HTML text."""
    points = "".join(html.text("li", p.text, class_=p.tone) for p in sweep_summary(sweep))
    fig_map, fig_sample = _figures(sweep)
    side = ", bit side force" if sweep.shows_vibration else ""
    spread = [fig_sample] + ([html.table(statistics_table(sweep))] if sweep.samples else [])
    sections = [
        html.section("sec-summary", "Summary", [html.tag("ul", points, class_="summary")], False),
        html.section(
            "sec-sweep",
            "Sweep definition",
            [html.table(grid_table(sweep)), html.table(distributions_table(sweep))],
            False,
        ),
        html.section(
            "sec-map",
            f"{sweep.measure.words.capitalize()}{side} and resonance over the grid",
            [fig_map, *_side_force(sweep)],
            bool(sweep.axes),
        ),
        html.section(
            "sec-samples", "Spread over the Monte Carlo sample", spread, bool(sweep.samples)
        ),
        html.section("sec-points", "Points", [html.table(points_table(sweep))]),
        html.section("sec-base-case", "Base case", _base_case(sweep)),
        html.section("sec-work", "Work", [html.table(work_table(sweep))]),
    ]
    invalid = sum(not p.get("success") for p in sweep.points)
    header = html.tag(
        "header",
        html.text("h1", f"BHA vibration sweep report: {sweep.name}")
        + html.text(
            "p",
            f"Sweep result: {len(sweep.points)} points, {invalid} invalid or failed.",
            class_="kind",
        )
        + (
            html.text("p", sweep.case["description"], class_="description")
            if sweep.case.get("description")
            else ""
        ),
    )
    return page(f"BHA sweep report: {sweep.name}", header + "".join(sections))
