"""The BHA drawn to scale from the bit up, in the hole (baseline and optimized side by side).

In an inclined hole the static shape is drawn over it: the sagged centreline and outline,
v (positive toward the high side, on the right) at the same exaggerated radial scale.
"""

from __future__ import annotations

from matplotlib.figure import Figure
from matplotlib.lines import Line2D
from matplotlib.patches import Patch, Rectangle
from matplotlib.transforms import blended_transform_factory

from reports.figures.style import (
    BLADE_COLOUR,
    KIND_COLOURS,
    STATIC_COLOUR,
    WALL_COLOUR,
    new_figure,
)
from reports.source import Component, Run, Source, components
from reports.units import kind_name

BLADE_FRACTION = 0.6  # share of a stabilizer's length drawn as blades
PIPE_KINDS = ("drill_pipe", "hwdp")
LABELLED = ("bit", "vard_tool", "shock_sub", "stabilizer")


def drawn_height_m(parts: list[Component]) -> float:
    """Height drawn (m): the laterally modelled BHA (bit to top stabilizer) and a little more."""
    supports = [c.centre_m for c in parts if c.kind == "stabilizer"] or [parts[-1].top_m]
    top = max(supports)
    return min(parts[-1].top_m, top + max(3.0, 0.12 * top))


def _spread(heights: list[float], gap: float) -> list[float]:
    """Label heights (m) at least `gap` apart, each as close above its mark as it can be."""
    out: list[float] = []
    for h in heights:
        out.append(max(h, out[-1] + gap) if out else h)
    return out


def _label(comp: Component, stabilizer: int, was_m: float | None) -> str:
    if comp.kind == "stabilizer":
        moved = f" (was {was_m:.2f})" if was_m is not None else ""
        return f"stabilizer {stabilizer} at {comp.centre_m:.2f} m{moved}"
    return f"{kind_name(comp.kind)} {comp.bottom_m:.2f}–{comp.top_m:.2f} m"


def _ghost(ax, comp: Component, centre_m: float) -> None:
    """A stabilizer's outline where it was in the baseline (dashed)."""
    r = 500.0 * float(comp.doc.get("blade_diameter_m", comp.doc["outer_diameter_m"]))
    length = comp.top_m - comp.bottom_m
    ax.add_patch(
        Rectangle(
            (-r, centre_m - length / 2),
            2 * r,
            length,
            fill=False,
            edgecolor=BLADE_COLOUR,
            linestyle="--",
            linewidth=0.7,
        )
    )


def _outer_radius_mm(parts: list[Component], height_m: float) -> float:
    """The body radius (mm) of the component at a height above the bit (m)."""
    comp = next((c for c in parts if c.bottom_m <= height_m < c.top_m), parts[-1])
    return 500.0 * float(comp.doc["outer_diameter_m"])


def draw_static(ax, case: dict, static: dict, half_width_mm: float) -> None:
    """The sagged static centreline and outline (mm across, m up), and which side is low."""
    parts = components(case)
    heights = [float(h) for h in static["shape_heights_m"]]
    centre = [1e3 * float(v) for v in static["shape_high_side_m"]]
    radius = [_outer_radius_mm(parts, h) for h in heights]
    style = {"color": STATIC_COLOUR, "linewidth": 0.6, "linestyle": "--"}
    for side in (-1, 1):
        ax.plot([c + side * r for c, r in zip(centre, radius, strict=True)], heights, **style)
    ax.plot(centre, heights, color=STATIC_COLOUR, linewidth=1.0)
    hole_r = 500.0 * float(case["wellbore"]["hole_diameter_m"])
    band = blended_transform_factory(ax.transData, ax.transAxes)
    for x, words in ((-1, "low side"), (1, "high side")):
        ax.text(
            x * 0.5 * (hole_r + half_width_mm),
            0.5,
            words,
            transform=band,
            rotation=90,
            ha="center",
            va="center",
            fontsize=7,
            color=WALL_COLOUR,
        )


def _shape(run: Run | None) -> dict | None:
    """A run's static state if it has a shape to draw in an inclined hole."""
    if run is None or not run.inclined or not run.static["shape_heights_m"]:
        return None
    return run.static


def _shapes(source: Source) -> list[dict | None]:
    """The static state to draw in each panel (baseline, and optimized if drawn)."""
    shapes = [_shape(source.baseline)]
    if source.optimized_case is not None:
        shapes.append(_shape(source.optimized))
    return shapes


def bha_note(source: Source) -> str:
    """The caption's sentence on the static shape, if one is drawn ('' if not)."""
    if not any(_shapes(source)):
        return ""
    return (
        " In the inclined hole, the string's static shape at the same exaggerated radial scale: "
        "its centreline (solid) and outline (dashed) sag toward the low side (left); where the "
        "outline meets the wall, the span rests on it."
    )


def draw_string(
    ax, case: dict, top_m: float, half_width_mm: float, gap_m: float, baseline: dict | None
) -> set[str]:
    """Components as rectangles (mm across, m up), blades, hole wall; returns the kinds drawn.

    The bit, VARD tool, shock sub and stabilizers are labelled on the right, `gap_m` apart.
    With a `baseline` case, a stabilizer that moved is also outlined where it was.
    """
    before = (
        [c.centre_m for c in components(baseline) if c.kind == "stabilizer"] if baseline else []
    )
    hole_r = 500.0 * float(case["wellbore"]["hole_diameter_m"])
    parts = components(case)
    kinds, stabilizer, labels = set(), 0, []
    for comp in parts:
        if comp.bottom_m >= top_m:
            break
        top = min(comp.top_m, top_m)
        r_out = 500.0 * float(comp.doc["outer_diameter_m"])
        colour = KIND_COLOURS.get(comp.kind, "#cccccc")
        ax.add_patch(
            Rectangle(
                (-r_out, comp.bottom_m),
                2 * r_out,
                top - comp.bottom_m,
                facecolor=colour,
                edgecolor="#333333",
                linewidth=0.4,
            )
        )
        kinds.add(comp.kind)
        if comp.kind == "stabilizer":
            r_blade = 500.0 * float(comp.doc.get("blade_diameter_m", comp.doc["outer_diameter_m"]))
            blade = BLADE_FRACTION * (comp.top_m - comp.bottom_m)
            for x0 in (-r_blade, r_out):
                ax.add_patch(
                    Rectangle(
                        (x0, comp.centre_m - blade / 2), r_blade - r_out, blade, color=BLADE_COLOUR
                    )
                )
            ax.axhline(comp.centre_m, color=BLADE_COLOUR, linewidth=0.5, linestyle=":")
        was = before[stabilizer] if comp.kind == "stabilizer" and stabilizer < len(before) else None
        if was is not None and abs(was - comp.centre_m) > 1e-3:
            _ghost(ax, comp, was)
        else:
            was = None
        if comp.kind in LABELLED:
            labels.append((comp.centre_m, _label(comp, stabilizer, was)))
        stabilizer += comp.kind == "stabilizer"
    side = blended_transform_factory(ax.transAxes, ax.transData)
    for (mark, text), y in zip(labels, _spread([m for m, _ in labels], gap_m), strict=True):
        ax.annotate(
            text,
            (hole_r, mark),
            xytext=(1.03, y),
            textcoords=side,
            va="center",
            arrowprops={"arrowstyle": "-", "linewidth": 0.4, "color": "#555555"},
        )
    for x in (-hole_r, hole_r):
        ax.axvline(x, color=WALL_COLOUR, linewidth=1.4)
    ax.axvspan(hole_r, half_width_mm, color=WALL_COLOUR, alpha=0.15, linewidth=0)
    ax.axvspan(-half_width_mm, -hole_r, color=WALL_COLOUR, alpha=0.15, linewidth=0)
    above = [c for c in parts if c.top_m > top_m]
    if above:
        note = "\n".join(f"{kind_name(c.kind)} to {c.top_m:.1f} m" for c in above[:3])
        ax.text(0, 0.99 * top_m, f"continues above:\n{note}", ha="center", va="top", fontsize=6.5)
    ax.set_xlim(-half_width_mm, half_width_mm)
    ax.set_ylim(0, top_m)
    ax.grid(False)
    return kinds


def bha_figure(source: Source) -> Figure:
    """Baseline (and optimized) strings to scale vertically; the radius exaggerated."""
    cases = [("baseline" if source.optimized_case else source.name, source.baseline.case)]
    if source.optimized_case is not None:
        cases.append(("optimized", source.optimized_case))
    shapes = _shapes(source)
    hole_r = max(500.0 * float(c["wellbore"]["hole_diameter_m"]) for _, c in cases)
    half_width = 1.3 * hole_r
    top = max(drawn_height_m(components(c)) for _, c in cases)
    height_in = 8.2
    gap = top * (9 / 72) / (height_in - 1.6)  # 9 pt between labels, in metres of the drawing
    fig = new_figure(height_in)
    axes = fig.subplots(1, len(cases), sharey=True, squeeze=False)[0]
    kinds: set[str] = set()
    for ax, (title, case), static in zip(axes, cases, shapes, strict=True):
        baseline = source.baseline.case if title == "optimized" else None
        kinds |= draw_string(ax, case, top, half_width, gap, baseline)
        if static is not None:
            draw_static(ax, case, static, half_width)
        ax.set_title(title, parse_math=False)  # the case name: the user's text, as it is
    axes[0].set_ylabel("height above bit (m)")
    drawn = [s for s in shapes if s is not None]
    where = f" inclined {drawn[0]['inclination_deg']:g}°, with its static sag" if drawn else ""
    fig.suptitle(f"BHA to scale, from the bit up, in the hole{where}")
    handles = [
        Patch(facecolor=KIND_COLOURS[k], edgecolor="#333333", label=kind_name(k))
        for k in KIND_COLOURS
        if k in kinds
    ]
    handles += [
        Patch(color=BLADE_COLOUR, label="stabilizer blades"),
        Patch(color=WALL_COLOUR, alpha=0.4, label="hole wall / formation"),
        Line2D([], [], color=BLADE_COLOUR, linewidth=0.5, linestyle=":", label="lateral support"),
    ]
    if len(cases) > 1:
        handles.append(
            Patch(fill=False, edgecolor=BLADE_COLOUR, linestyle="--", label="baseline place")
        )
    if drawn:
        handles += [
            Line2D([], [], color=STATIC_COLOUR, linewidth=1.0, label="static centreline"),
            Line2D(
                [], [], color=STATIC_COLOUR, linewidth=0.6, linestyle="--", label="static outline"
            ),
        ]
    fig.legend(handles=handles, loc="outside lower center", ncols=4)
    fig.draw_without_rendering()  # the layout, to state the true exaggeration
    box = axes[0].get_position()
    width_in, height_in = fig.get_size_inches()
    m_per_in_up = top / (box.height * height_in)
    m_per_in_across = 2 * half_width / 1e3 / (box.width * width_in)
    factor = m_per_in_up / m_per_in_across
    for ax in axes:
        ax.set_xlabel(f"radius (mm); horizontal scale ×{factor:.0f}")
    return fig
