"""Sweep reports from real tiny sweeps (sweeps.run.run_sweep on the serial executor): the
severity map with its labels, colour bar, resonance lines and safe window; the spread over a
Monte Carlo sample; an all-invalid sweep; the PDF; one-line errors for broken documents; and
a vertical sweep's report unchanged by the vibration fields (test_sweep_inclined.py has the
inclined one)."""

from __future__ import annotations

import copy
import io
import itertools
import json
import re

import pytest
from pypdf import PdfReader

from documents.requests.sweep import SweepRequest
from documents.results.documents import read_result
from documents.results.statistics import vibration_statistics
from model.examples import short_case
from reports import render_html, render_pdf
from reports.sweep import read_sweep
from reports.sweep.maps import map_figure
from reports.sweep.tables import points_table
from reports.units import number
from sweeps.executors import Serial
from sweeps.run import run_sweep
from tests.reports.documents import report_error
from tests.reports.test_html import EXTERNAL_TAGS, Report

GRID = {"rotary_speed_rpm": [22.0, 34.0, 100.0], "weight_on_bit_n": [50e3, 150e3]}
SAMPLES = {
    "count": 4,
    "seed": 3,
    "distributions": {
        "formation_axial_stiffness_n_m": {"kind": "lognormal", "mean": 1e8, "std": 3e7},
        "viscous_damping_n_s_m2": {"kind": "uniform", "min": 50.0, "max": 200.0},
    },
}
BUCKLES_N = [5e6, 6e6]  # far above the BHA's critical weight on bit: every point invalid


def _case(rpm: float | None = None) -> dict:
    """The shared case, 0.5 s with 6 + 6 modes, eccentric collars (contact at 100 rpm), and
    two modes and harmonics checked, so that some grid points clear every margin."""
    doc = short_case(0.5, eccentricity_m=0.02)
    doc["resonance"] = {"modes": 2, "rotary_harmonics": [1, 2]}
    if rpm is not None:
        doc["operation"]["rotary_speed_rpm"] = rpm
    return doc


def _sweep(case: dict, **sections) -> dict:
    request = SweepRequest.model_validate({"case": case, **sections})
    return json.loads(json.dumps(run_sweep(request, Serial()).to_dict()))


@pytest.fixture(scope="module")
def docs() -> dict[str, dict]:
    return {
        "grid": _sweep(_case(), grid=GRID),
        "samples": _sweep(_case(rpm=100.0), samples=SAMPLES),
        "both": _sweep(_case(), grid={"rotary_speed_rpm": [34.0, 100.0]}, samples=SAMPLES),
        "invalid": _sweep(_case(), grid={"weight_on_bit_n": BUCKLES_N}),
    }


@pytest.fixture(scope="module")
def pages(docs) -> dict[str, str]:
    return {kind: render_html(doc) for kind, doc in docs.items()}


def _texts(report: Report, fig_id: str) -> list[str]:
    return [" ".join(t.split()) for t in report.figures[fig_id]["texts"]]


def _safe(point: dict) -> bool:
    return point["success"] and point["contact_severity_n"] < 1.0 and point["resonance_satisfied"]


def test_grid_map_has_its_title_axes_colour_bar_and_overlays(pages, docs):
    report = Report(pages["grid"])
    drawn = report.figures["fig-map"]
    assert drawn["svg"] and drawn["class"] is None and "safe window" in drawn["caption"]
    texts = _texts(report, "fig-map")
    assert "Contact severity map over rotary speed and weight on bit" in texts
    for label in ("rotary speed (rpm)", "weight on bit (kN)", "contact severity (N)"):
        assert label in texts, label
    assert "rpm = 60 f_n / 1" in texts and "a resonance margin not met" in texts
    assert "safe window: contact-free (< 1 N), every margin met" in texts
    assert any(re.fullmatch(r"[AL]\d [12]×", t) for t in texts)  # a labelled resonance line
    assert report.figures["fig-sample"]["class"] == "missing"  # no sample
    points = docs["grid"]["points"]
    assert any(_safe(p) for p in points) and not all(_safe(p) for p in points)
    assert any(p["contact_severity_n"] > 1.0 for p in points)  # 100 rpm whirls


def test_safe_window_and_points_are_summarised(pages, docs):
    points = docs["grid"]["points"]
    safe = [p for p in points if _safe(p)]
    summary = pages["grid"].split('id="sec-sweep"')[0]
    assert f"Safe window: {len(safe)} of {len(points)} grid points are contact-free" in summary
    assert f"Sweep of {len(points)} grid points" in summary
    worst = max(p["contact_severity_n"] for p in points)
    assert f"the worst, {number(worst)} N" in summary
    report = Report(pages["grid"])
    for table in ("tab-sweep-grid", "tab-sweep-points", "tab-sweep-work", "tab-components"):
        assert report.tables[table].strip(), table


def test_a_sample_has_its_distribution_figure_and_statistics(pages, docs):
    report = Report(pages["samples"])
    assert report.figures["fig-map"]["class"] == "missing"  # no grid
    assert report.figures["fig-sample"]["svg"]
    texts = _texts(report, "fig-sample")
    assert "Contact severity over 4 Monte Carlo samples" in texts
    assert "contact severity (N)" in texts
    stats = docs["samples"]["statistics"][0]
    for key, words in (
        ("mean_n", "mean"),
        ("p50_n", "p50"),
        ("p90_n", "p90"),
        ("worst_n", "worst"),
    ):
        assert f"{words} {number(stats[key])} N" in texts, words
        assert f"{words} {number(stats[key])} N" in pages["samples"].split('id="sec-sweep"')[0]
    assert "tab-sweep-distributions" in report.tables and "tab-sweep-statistics" in report.tables


def test_grid_with_samples_maps_the_p90(pages):
    report = Report(pages["both"])
    texts = _texts(report, "fig-map")
    assert "Contact severity against rotary speed" in " ".join(texts)
    assert "p90 contact severity over the samples (N)" in texts
    assert "p90" in report.figures["fig-map"]["caption"]
    sample = _texts(report, "fig-sample")
    assert "Contact severity over the 4 samples of each grid point" in sample


def test_an_all_invalid_sweep_says_so(pages, docs):
    text = pages["invalid"]
    assert "All 2 points are invalid or failed" in text and "buckles" in text
    report = Report(text)
    assert report.figures["fig-map"]["svg"]  # the grid is drawn, every point hatched
    assert "invalid point (not simulated)" in _texts(report, "fig-map")
    assert report.figures["fig-sample"]["class"] == "missing"
    assert report.flagged_rows == 2
    count, pdf_text = _pdf(render_pdf(docs["invalid"]))
    assert count >= 4 and "invalid" in pdf_text and "weight on bit (kN)" in pdf_text


def test_no_external_reference_and_the_same_bytes(pages, docs):
    for kind, text in pages.items():
        report = Report(text)
        assert not re.search(r"(?i)\b(https?|ftp|file|data):", text), kind
        assert not (report.tags & EXTERNAL_TAGS), kind  # no raster <image> either
        for tag, name, value in report.attributes:
            assert name not in ("src", "srcset", "xmlns", "xlink:href"), (kind, tag, name)
            if name == "href":
                assert value.startswith("#"), (kind, tag, value)
        assert all(u.startswith("#") for u in re.findall(r"url\(([^)]*)\)", text)), kind
        ids = re.findall(r'\sid="([^"]+)"', text)
        assert len(ids) == len(set(ids)), kind
    assert render_html(docs["grid"]) == pages["grid"]


def _pdf(pdf: bytes) -> tuple[int, str]:
    assert pdf.startswith(b"%PDF-")
    reader = PdfReader(io.BytesIO(pdf))
    return len(reader.pages), "\n".join(page.extract_text() for page in reader.pages)


def test_pdf_has_the_sections_and_figure_text(docs):
    count, text = _pdf(render_pdf(docs["grid"]))
    assert 5 <= count <= 14
    for words in (
        "BHA vibration sweep report",
        "Contact severity and resonance over the grid",
        "Points",
        "Base case",
        "rotary speed (rpm)",
        "contact severity (N)",
        "Safe window",
    ):
        assert words in text, words


def _regrid(doc: dict, axes: dict[str, list[float]]) -> dict:
    """A sweep document over other `axes`, its points cycling through `doc`'s outcomes."""
    out = copy.deepcopy(doc)
    combos = [dict(zip(axes, v, strict=True)) for v in itertools.product(*axes.values())]
    out["grid"], out["points"] = axes, []
    for i, inputs in enumerate(combos):
        point = copy.deepcopy(doc["points"][i % len(doc["points"])])
        out["points"].append(point | {"inputs": inputs})
    out["work"]["points"] = len(combos)
    return out


def test_a_large_sweep_lists_the_worst_and_the_safe(docs):
    axes = {"rotary_speed_rpm": [float(v) for v in range(20, 121)]}
    doc = _regrid(docs["grid"], axes | {"weight_on_bit_n": GRID["weight_on_bit_n"]})
    table = points_table(read_sweep(read_result(doc)))
    assert len(doc["points"]) == 202 and len(table.rows) <= 170
    assert "the 50 worst" in table.caption and "the rest are in the JSON document" in table.caption


def test_a_third_input_gives_a_panel_per_value_and_vard_lines(docs):
    axes = GRID | {"shock_sub_stiffness_n_m": [1e6, 5e6, 2e7]}
    fig = map_figure(read_sweep(read_result(_regrid(docs["grid"], axes))))
    titles = {ax.get_title() for ax in fig.axes if ax.get_visible()}
    assert {"shock-sub stiffness 1 MN/m", "shock-sub stiffness 20 MN/m"} <= titles
    axial_hz = docs["grid"]["points"][0]["natural_frequencies_hz"]["axial"]
    vard = {"rotary_speed_rpm": [22.0, 100.0], "vard_frequency_hz": [1.0, 1.6, 2.2, 2.8]}
    fig = map_figure(read_sweep(read_result(_regrid(docs["grid"], vard))))
    labels = {t.get_text() for t in fig.axes[0].texts}
    assert 1.0 < axial_hz[0] < 2.8 and "A1" in labels  # the line VARD = f_n of axial 1


def _broken(doc: dict, change) -> dict:
    doc = copy.deepcopy(doc)
    change(doc)
    return doc


@pytest.mark.parametrize(
    "change, words",
    [
        (lambda d: d.pop("points"), "sweep result: points: required field is missing"),
        (lambda d: d["points"].pop(), "sweep result: points: 5 points, expected 6 (grid 3 × 2"),
        (lambda d: d["points"][2]["inputs"].update(rotary_speed_rpm=1.0), "points[2].inputs"),
        (
            lambda d: d["points"][1]["natural_frequencies_hz"].update(axial=3),
            "points[1].natural_frequencies_hz.axial: must be a valid list",
        ),
        (lambda d: d["points"][0].pop("status"), "points[0].status: required field is missing"),
        (lambda d: d["grid"].update(weight_on_bit_n=["50 kN"]), "grid.weight_on_bit_n[0]"),
        (lambda d: d["input"].pop("string"), "input.string: required field is missing"),
        (
            lambda d: d.update(statistics=[]),
            "sweep result: statistics: 0 entries, expected one per grid",
        ),
        (lambda d: d["points"][3].update(contact_severity_n="x"), "contact_severity_n: must be"),
    ],
)
def test_a_malformed_sweep_is_a_one_line_report_error(docs, change, words):
    message = report_error(_broken(docs["grid"], change))
    assert words in message and "\n" not in message


def _before_vibration(doc: dict) -> dict:
    """The document as sweeps wrote it before the vibration severity and bit side force."""
    doc = copy.deepcopy(doc)
    for point in doc["points"]:
        point.pop("vibration_severity_n", None), point.pop("bit_side_force_n", None)
        for span in point.get("contact") or []:
            span.pop("static_force_n", None), span.pop("vibration_severity_n", None)
    for s in doc.get("statistics") or []:
        for key in vibration_statistics([]):
            s.pop(key)
    return doc


@pytest.mark.parametrize("kind", ["grid", "samples", "both", "invalid"])
def test_a_vertical_sweep_report_is_the_one_drawn_before_the_vibration_fields(pages, docs, kind):
    """In a vertical well the vibration severity is the contact severity: the same bytes as
    the document without the vibration fields, which the report read before them."""
    assert render_html(_before_vibration(docs[kind])) == pages[kind]
    text = pages[kind]
    assert "vibration severity" not in text.lower() and "vibration-free" not in text
    assert "bit side force" not in text and "fig-side-force-map" not in text
    assert "Contact severity and resonance over the grid" in text
