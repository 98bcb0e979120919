"""Design reports of result documents: one self-contained HTML file, and a PDF of it.

    render_html(result) -> str     # inline SVG figures, no external reference
    render_pdf(result) -> bytes    # the same HTML through WeasyPrint (A4)

`result` is a `bha simulate`, `bha optimize` or `bha sweep` result: a typed result
(documents/results/) or its JSON document, read once by
documents.results.documents.read_result (older documents upgraded; `job_kind` is a stored
job's kind where the document has none); anything else raises `ReportError` with a one-line
message. Failed or partial results (success false, no series, no optimized simulation, sweep
points all invalid) give a report that says so.
"""

from __future__ import annotations

from documents.results.base import Document
from documents.results.documents import ResultError, read_result
from documents.results.simulation import ModesResult
from documents.results.sweep import SweepResult
from reports.source import ReportError, source_of

__all__ = ["ReportError", "render_html", "render_pdf"]


def _typed(result, job_kind: str | None):
    if isinstance(result, Document):
        return result
    try:
        return read_result(result, job_kind)
    except ResultError as exc:
        raise ReportError(str(exc)) from None


def render_html(result, job_kind: str | None = None, units: str | None = None) -> str:
    """The report of a result as one HTML document (text); its tables in `units` (si, or
    field: the field unit first, SI after it), by default the document's own units."""
    from reports.document import render_document  # matplotlib: imported when a report is drawn
    from reports.sweep import read_sweep, render_sweep

    units = units or (result.get("units") if isinstance(result, dict) else None) or "si"
    typed = _typed(result, job_kind)
    if isinstance(typed, SweepResult):
        return _rendered(render_sweep, read_sweep(typed, units))
    if isinstance(typed, ModesResult):
        raise ReportError(
            "this is a modes result (bha modes): a report needs a simulation, optimization "
            "or sweep result (bha simulate / bha optimize / bha sweep)"
        )
    return _rendered(render_document, source_of(typed, units))


def _rendered(render, source) -> str:
    from reports.document import MALFORMED

    try:
        return render(source)
    except MALFORMED as exc:  # a part of the document the report cannot draw
        raise ReportError(f"malformed result document: {type(exc).__name__}: {exc}") from exc


def render_pdf(result, job_kind: str | None = None, units: str | None = None) -> bytes:
    """The report of a result as PDF bytes (A4, a page per section)."""
    from reports.pdf import html_to_pdf  # WeasyPrint: imported when a PDF is made

    return html_to_pdf(render_html(result, job_kind, units))
