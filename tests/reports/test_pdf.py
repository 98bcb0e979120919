"""The PDF report: WeasyPrint's rendering of the same HTML, read back with pypdf."""

from __future__ import annotations

import io

from pypdf import PdfReader

from reports import render_pdf
from reports.pdf import html_to_pdf

HEADINGS = (
    "Summary",
    "Design and inputs",
    "Natural frequencies and resonance",
    "Mode shapes",
    "Response over the analysis window",
    "Contact severity",
    "Solver statistics",
)
FIGURE_TEXT = ("rotary speed (rpm)", "height above bit (m)", "mean contact force (N)")


def _read(pdf: bytes) -> tuple[int, str]:
    assert pdf.startswith(b"%PDF-")
    reader = PdfReader(io.BytesIO(pdf))
    return len(reader.pages), "\n".join(page.extract_text() for page in reader.pages)


def test_optimization_pdf_has_the_sections_tables_and_figure_text(pages, optimization):
    count, text = _read(html_to_pdf(pages["optimization"]))
    assert 10 <= count <= 24  # a page per section; long tables and tall figures spill over
    assert optimization["baseline"]["case"] in text
    for heading in (*HEADINGS, "Design changes", "Optimizer statistics"):
        assert heading in text, heading
    for label in (*FIGURE_TEXT, "Contact severity by span"):
        assert label in text, label  # SVG text stays text in the PDF


def test_failed_simulation_pdf_says_so(failed):
    count, text = _read(render_pdf(failed))  # the public path: document -> HTML -> PDF
    assert 6 <= count <= 16
    assert failed["case"] in text and "failed" in text and "Not available" in text
    for heading in HEADINGS:
        assert heading in text, heading
    assert "rotary speed (rpm)" in text  # the frequency figures need no time series


def test_inclined_pdf_has_the_static_section(pages):
    _, text = _read(html_to_pdf(pages["inclined"]))
    for words in ("Static state in the hole", "Static side forces", "side force (kN)"):
        assert words in text, words
