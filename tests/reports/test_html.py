"""The HTML report: every figure with its title and axis labels as text, tables with
captions, no external reference of any kind, and the same bytes for the same document."""

from __future__ import annotations

import copy
import re
from html.parser import HTMLParser

import pytest

from documents.results.units import in_units
from reports import render_html
from reports.document import figure
from reports.figures import SPECS
from reports.summary import summary
from tests.reports.documents import optimization_doc, report_error, source

# Per figure: its title (start of) and the axis labels, each with its unit.
LABELS = {
    "fig-bha": ("BHA to scale", ["height above bit (m)", "radius (mm)"]),
    "fig-critical-speed": ("Critical-speed chart", ["rotary speed (rpm)", "frequency (Hz"]),
    "fig-lateral-modes": ("Lateral mode shapes", ["height above bit (m)", "shape (normalised)"]),
    "fig-axial-modes": ("Axial mode shapes", ["height above bit (m)", "shape (normalised)"]),
    "fig-bit-force": ("Bit force", ["time (s)", "dynamic bit force (kN)"]),
    "fig-displacement": ("Largest radial displacement", ["time (s)", "radial (mm)"]),
    "fig-contact-force": ("Wall contact force", ["time (s)", "force (kN)"]),
    "fig-orbits": ("Orbits of each span", ["w (mm)", "v (mm)"]),
    "fig-spectrum": (
        "Amplitude spectra",
        ["frequency (Hz)", "bit force amplitude (kN)", "lateral v amplitude (mm)"],
    ),
    "fig-contact-severity": ("Contact severity by span", ["mean contact force (N)", "span"]),
    "fig-side-force": ("Static side forces", ["height above bit (m)", "side force (kN)"]),
}
INCLINED_FIGURES = {"fig-side-force"}  # drawn only for a hole inclined from vertical
SERIES_FIGURES = {"fig-bit-force", "fig-displacement", "fig-contact-force", "fig-orbits"}
SERIES_FIGURES |= {"fig-spectrum", "fig-contact-severity"}
EXTERNAL_TAGS = {"link", "script", "img", "iframe", "object", "embed", "base", "image", "audio"}


class Report(HTMLParser):
    """What the tests read from a report: figures, their SVG texts, tables, every attribute."""

    def __init__(self, text: str) -> None:
        super().__init__(convert_charrefs=True)
        self.figures: dict[str, dict] = {}
        self.tables: dict[str, str] = {}
        self.attributes: list[tuple[str, str, str]] = []
        self.tags: set[str] = set()
        self.flagged_rows = 0
        self._figure: dict | None = None
        self._table: str | None = None
        self._into: list[str] | None = None
        self.feed(text)

    def handle_starttag(self, tag, attrs):
        self.tags.add(tag)
        attrs = dict(attrs)
        self.attributes += [(tag, k, v or "") for k, v in attrs.items()]
        if tag == "figure":
            self._figure = {"svg": False, "texts": [], "caption": "", "class": attrs.get("class")}
            self.figures[attrs["id"]] = self._figure
        elif tag == "svg" and self._figure is not None:
            self._figure["svg"] = True
        elif tag == "text" and self._figure is not None:
            self._figure["texts"].append("")
            self._into = self._figure["texts"]
        elif tag == "table":
            self._table = attrs.get("id", "")
            self.tables[self._table] = ""
        elif tag == "tr" and attrs.get("class") == "flagged":
            self.flagged_rows += 1

    def handle_endtag(self, tag):
        if tag == "figure":
            self._figure = None
        elif tag == "text":
            self._into = None
        elif tag == "table":
            self._table = None
        elif tag in ("figcaption", "caption"):
            self._into = None

    def handle_data(self, data):
        if self._into is not None:
            self._into[-1] += data
        elif self._figure is not None and self.lasttag == "figcaption":
            self._figure["caption"] += data
        elif self._table is not None and self.lasttag == "caption":
            self.tables[self._table] += data


def _figure_texts(report: Report, fig_id: str) -> list[str]:
    return [" ".join(t.split()) for t in report.figures[fig_id]["texts"]]


@pytest.mark.parametrize("kind", ["simulation", "optimization", "inclined"])
def test_every_figure_has_its_title_and_axis_labels_as_text(pages, kind):
    report = Report(pages[kind])
    expected = set(SPECS) if kind == "inclined" else set(SPECS) - INCLINED_FIGURES
    assert set(report.figures) == expected
    for fig_id in sorted(expected):
        title, labels = LABELS[fig_id]
        figure = report.figures[fig_id]
        assert figure["svg"] and figure["class"] is None, fig_id
        assert figure["caption"].strip(), fig_id
        texts = _figure_texts(report, fig_id)
        assert any(t.startswith(title) for t in texts), (fig_id, title)
        for label in labels:
            assert any(t.startswith(label) for t in texts), (fig_id, label)


def test_an_optimization_compares_baseline_and_optimized(pages, optimization):
    report = Report(pages["optimization"])
    for fig_id in ("fig-bha", "fig-lateral-modes", "fig-contact-severity", "fig-displacement"):
        texts = " ".join(_figure_texts(report, fig_id))
        assert "baseline" in texts and "optimized" in texts, fig_id
    bha = " ".join(_figure_texts(report, "fig-bha"))
    assert "(was 17.60)" in bha  # the moved stabilizer, with where it was
    assert "tab-design" in report.tables and "tab-request-margins" in report.tables
    assert "tab-components-optimized" in report.tables and "tab-evaluations" in report.tables


def test_no_external_reference_anywhere(pages):
    for kind, text in pages.items():
        report = Report(text)
        assert not re.search(r"(?i)\b(https?|ftp|file):", text), kind
        assert not (report.tags & EXTERNAL_TAGS), kind
        for tag, name, value in report.attributes:
            assert name not in ("src", "srcset", "xmlns", "xlink:href"), (kind, tag, name)
            if name == "href":
                assert value.startswith("#"), (kind, tag, value)
        assert "@import" not in text and "@font-face" not in text, kind
        assert all(u.startswith("#") for u in re.findall(r"url\(([^)]*)\)", text)), kind


def test_ids_are_unique_and_every_table_has_a_caption(pages):
    for kind, text in pages.items():
        ids = re.findall(r'\sid="([^"]+)"', text)
        assert len(ids) == len(set(ids)), kind
        report = Report(text)
        assert report.tables and all(c.strip() for c in report.tables.values()), kind


def test_unmet_margins_are_highlighted_and_summarised(pages, simulation):
    unmet = [m for m in simulation["resonance"]["margins"] if not m["satisfied"]]
    assert unmet  # 53 rpm sits next to the second lateral critical speed
    report = Report(pages["simulation"])
    assert report.flagged_rows >= len(unmet)
    summary = pages["simulation"].split('id="sec-design"')[0]
    count = len(simulation["resonance"]["margins"])
    assert f"{len(unmet)} of {count} resonance margins are not met" in summary


def test_a_failed_simulation_says_so_and_draws_what_it_has(pages, failed):
    report = Report(pages["failed"])
    assert set(report.figures) == set(SPECS) - INCLINED_FIGURES
    for fig_id in SERIES_FIGURES:
        assert report.figures[fig_id]["class"] == "missing", fig_id
        assert not report.figures[fig_id]["svg"]
    for fig_id in ("fig-bha", "fig-critical-speed", "fig-lateral-modes", "fig-axial-modes"):
        assert report.figures[fig_id]["svg"], fig_id
    text = pages["failed"]
    assert "failed" in text and "integration_failed" in text and "Not available" in text


def test_an_optimization_without_an_optimized_simulation(simulation):
    doc = optimization_doc(simulation, None)
    text = render_html(doc)
    assert "could not be simulated" in text
    report = Report(text)
    assert report.figures["fig-bha"]["svg"]  # the optimized case is drawn all the same
    assert "tab-components-optimized" in report.tables


def test_a_baseline_without_series(optimization):
    doc = copy.deepcopy(optimization)
    doc["baseline"]["series"] = None
    report = Report(figure(source(doc), "fig-bit-force"))
    drawn = report.figures["fig-bit-force"]
    assert drawn["svg"] and "Not available for: baseline" in drawn["caption"]


def test_contact_is_summarised_in_words(simulation):
    doc = copy.deepcopy(simulation)
    span = doc["contact"][2]
    span.update(mean_force_n=1500.0, peak_force_n=11700.0, contact_time_fraction=0.36)
    span["impact_count"] = 11
    doc["contact_severity_n"] = 1500.0
    text = " ".join(point.text for point in summary(source(doc)))
    assert "Contact severity 1500 N. The worst span is span 2" in text
    assert "11 impacts" in text


def test_same_document_same_bytes_and_small(pages, failed):
    assert render_html(failed) == pages["failed"]
    assert len(pages["optimization"].encode()) < 1_500_000


def test_a_figure_whose_data_does_not_fit_says_so(simulation):
    doc = copy.deepcopy(simulation)
    doc["series"]["spans"][0]["orbit_v_m"] = doc["series"]["spans"][0]["orbit_v_m"][:3]
    report = Report(figure(source(doc), "fig-orbits"))
    assert report.figures["fig-orbits"]["class"] == "missing"


def test_a_malformed_part_is_a_one_line_report_error_naming_it(simulation):
    doc = copy.deepcopy(simulation)
    doc["contact"] = [{"span": 0}]
    pattern = r"simulation result: contact\[0\]\.bottom_m: required field is missing \(and 9"
    assert re.match(pattern, report_error(doc))


def test_a_robust_design_states_its_sample_statistics(optimization):
    doc = copy.deepcopy(optimization)
    doc["objective"]["statistic"] = "p90"
    spread = {"count": 8, "failed": 0, "mean_n": 900.0, "p50_n": 850.0, "worst_n": 1500.0}
    doc["evaluations"][0]["sample"] = spread | {"p90_n": 1400.0}
    doc["evaluations"][1]["sample"] = spread | {"p90_n": 1100.0, "worst_n": 1200.0}
    text = render_html(doc)
    assert "Robust design, over 8 samples" in text
    assert "p90 1400 N → 1100 N" in text and "worst 1500 N → 1200 N" in text


def test_a_report_in_field_units_puts_the_planner_s_unit_first(simulation):
    """units="field": the case's tables in field units with SI after them; a result
    written in field units (documents/results/units.py) reports the same, by default in field
    units."""
    si, field = render_html(simulation), render_html(simulation, units="field")
    assert "311.2 mm (12.25 in)" in si and "<td>100 kN</td>" in si
    assert "12.252 in (311.2 mm)" in field and "22.48 klbf (100 kN)" in field
    assert "10.01 ppg (1200 kg/m³)" in field
    written = render_html(in_units(simulation, "field"))
    assert written == render_html(simulation, units="field")
