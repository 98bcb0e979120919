"""The report as one self-contained HTML document: summary, sections, figures, tables.

No date, no external reference: the same result document gives the same bytes.
"""

from __future__ import annotations

import matplotlib

from reports import html, tables
from reports.css import CSS
from reports.figures import SPECS, STYLE
from reports.source import Source
from reports.summary import summary
from reports.svg import figure_svg

GENERATOR = "bha-design reports"
MALFORMED = (KeyError, IndexError, TypeError, ValueError)  # a document part of the wrong shape
RESPONSE_FIGURES = (
    "fig-bit-force",
    "fig-displacement",
    "fig-contact-force",
    "fig-orbits",
    "fig-spectrum",
)


def _why(exc: Exception) -> str:
    return " ".join(f"{type(exc).__name__}: {exc}".split())


def _missing(source: Source, needs: str) -> str | None:
    """Why no run of `source` has the data a figure needs (None: at least one has)."""
    runs = source.runs
    if needs == "case":
        return None
    if needs == "modes" and any(r.doc.get("mode_shapes") for r in runs):
        return None
    if needs == "series" and any(r.series is not None for r in runs):
        return None
    if needs == "contact" and any(r.contact for r in runs):
        return None
    if needs == "static" and source.inclined:
        return None
    failed = [r for r in runs if not r.success]
    if failed:
        return "; ".join(f"the {r.name} failed ({r.doc.get('message', '')})" for r in failed)
    if source.optimized is None and source.kind == "optimization":
        return "the optimized design was not simulated"
    return f"the document holds no {needs} data"


def _partial(source: Source, needs: str) -> str:
    """A note for a figure drawn for some runs only."""
    if needs not in ("series", "contact") or source.kind != "optimization":
        return ""
    has = {"series": lambda r: r.series is not None, "contact": lambda r: bool(r.contact)}[needs]
    if source.optimized is None:
        return " The optimized design was not simulated: baseline only."
    lacking = [r.label for r in source.runs if not has(r)]
    return f" Not available for: {', '.join(lacking)}." if lacking else ""


def figure(source: Source, fig_id: str) -> str:
    """One figure as HTML, or its place saying why it cannot be drawn."""
    spec = SPECS[fig_id]
    caption = spec.caption + (spec.note(source) if spec.note else "")
    if source.kind == "optimization":
        caption += " Baseline grey or dashed, optimized blue or solid."
    reason = _missing(source, spec.needs)
    if reason is not None:
        return html.missing_figure(fig_id, caption, reason)
    try:
        with matplotlib.rc_context(STYLE):
            svg = figure_svg(lambda: spec.build(source), fig_id)
    except MALFORMED as exc:  # one figure's data does not fit: the rest of the report stands
        return html.missing_figure(fig_id, caption, f"its data cannot be drawn ({_why(exc)})")
    return html.figure(fig_id, svg, caption + _partial(source, spec.needs))


def _inputs(source: Source) -> list[str]:
    case = source.baseline.case
    out = [html.table(t) for t in tables.case_settings_tables(case, source.units)]
    if source.kind == "optimization":
        out.append(html.table(tables.design_table(source.optimization, source.units)))
    title = "Components from the bit up" + (" (baseline)" if source.kind == "optimization" else "")
    out.append(html.table(tables.components_table("tab-components", title, case, source.units)))
    if source.optimized_case is not None:
        title = "Components from the bit up (optimized)"
        optimized = tables.components_table(
            "tab-components-optimized", title, source.optimized_case, source.units
        )
        out.append(html.table(optimized))
    out.append(figure(source, "fig-bha"))
    return out


def _static(source: Source) -> list[str]:
    """The static state in the inclined hole: side forces, and a table per run."""
    out = [figure(source, "fig-side-force")]
    for run in (r for r in source.runs if r.inclined):
        static = tables.static_table(run, f"tab-static-{run.label}")
        totals = tables.static_totals_table(run, f"tab-static-all-{run.label}", source.units)
        out += [html.table(static), html.table(totals)]
    return out


def _resonance(source: Source) -> list[str]:
    out = [figure(source, "fig-critical-speed"), html.table(tables.frequencies_table(source))]
    if source.request_margins:
        out.append(html.table(tables.request_margins_table(source.request_margins)))
    out.append(html.table(tables.margins_table(source)))
    return out


def _contact(source: Source) -> list[str]:
    out = [figure(source, "fig-contact-severity")]
    out += [
        html.table(tables.contact_table(run, f"tab-contact-{run.label}"))
        for run in source.runs
        if run.contact
    ]
    return out


def _solver(source: Source) -> list[str]:
    out = []
    if source.kind == "optimization":
        out += [
            html.table(tables.optimizer_table(source.optimization, source.units)),
            html.table(tables.evaluations_table(source.optimization, source.units)),
        ]
    out.append(html.table(tables.stats_table(source)))
    return out


def _header(source: Source) -> str:
    case = source.baseline.case
    kind = "Optimization result" if source.kind == "optimization" else "Simulation result"
    status = (source.optimization or source.baseline.doc)["status"]
    parts = [
        html.text("h1", f"BHA vibration design report: {source.name}"),
        html.text("p", f"{kind}, status {status}.", class_="kind"),
    ]
    if case.get("description"):
        parts.append(html.text("p", case["description"], class_="description"))
    return html.tag("header", "".join(parts))


def render_document(source: Source) -> str:
    """The whole report as HTML text."""
    points = "".join(html.text("li", p.text, class_=p.tone) for p in summary(source))
    sections = [
        html.section(
            "sec-summary", "Summary", [html.tag("ul", points, class_="summary")], chapter=False
        ),
        html.section("sec-design", "Design and inputs", _inputs(source)),
    ]
    if source.inclined:
        sections.append(html.section("sec-static", "Static state in the hole", _static(source)))
    sections += [
        html.section("sec-resonance", "Natural frequencies and resonance", _resonance(source)),
        html.section(
            "sec-modes",
            "Mode shapes",
            [figure(source, "fig-lateral-modes"), figure(source, "fig-axial-modes")],
        ),
        html.section(
            "sec-response",
            "Response over the analysis window",
            [figure(source, f) for f in RESPONSE_FIGURES],
        ),
        html.section("sec-contact", "Contact severity", _contact(source)),
        html.section("sec-solver", "Solver statistics", _solver(source)),
    ]
    return page(f"BHA report: {source.name}", _header(source) + "".join(sections))


def page(title: str, body: str) -> str:
    """The HTML document around a report's body: title, generator, inline style, footer."""
    head = (
        '<meta charset="utf-8">'
        + html.text("title", title)
        + f'<meta name="generator" content="{GENERATOR}">'
        + html.tag("style", CSS)
    )
    body += html.text("footer", f"Made by {GENERATOR} from the stored result document only.")
    return f'<!DOCTYPE html>\n<html lang="en">\n<head>{head}</head>\n<body>{body}</body>\n</html>\n'
