"""Design reports of result documents: one self-contained HTML file, and a PDF of it.

    render_html(result) -> str     # inline SVG figures, no external reference
    render_pdf(result) -> bytes    # the same HTML through WeasyPrint (A4)

`result` is a `bha simulate`, `bha optimize` or `bha sweep` result document (a dict loaded
from JSON); anything else raises `ReportError` with a one-line message. Failed or partial
results (success false, no series, no optimized simulation, sweep points all invalid) give
a report that says so.
"""

from __future__ import annotations

from reports.document import MALFORMED, render_document
from reports.pdf import html_to_pdf
from reports.source import ReportError, read_result
from reports.sweep import is_sweep, read_sweep, render_sweep

__all__ = ["ReportError", "render_html", "render_pdf"]


def render_html(result: dict) -> str:
    """The report of a result document as one HTML document (text)."""
    if is_sweep(result):
        return _rendered(render_sweep, read_sweep(result))
    return _rendered(render_document, read_result(result))


def _rendered(render, source) -> str:
    try:
        return render(source)
    except MALFORMED as exc:  # a part the checks let through, of the wrong shape
        raise ReportError(f"malformed result document: {type(exc).__name__}: {exc}") from exc


def render_pdf(result: dict) -> bytes:
    """The report of a result document as PDF bytes (A4, a page per section)."""
    return html_to_pdf(render_html(result))
