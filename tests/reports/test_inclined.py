"""The report of an inclined hole: the static shape on the BHA, the side forces, the static
table and the tendency in words; vertical and older documents stay as they were."""

from __future__ import annotations

import copy

import pytest

from reports import render_html
from reports.document import figure
from reports.source import HOLD_N
from reports.summary import summary
from tests.reports.documents import optimization_doc, source
from tests.reports.test_html import Report, _figure_texts

VERTICAL = ("simulation", "optimization", "failed")


def _summary(doc: dict) -> str:
    return " ".join(point.text for point in summary(source(doc)))


def _before_inclined_holes(doc: dict) -> dict:
    """The document as the model wrote it before inclined holes: no static state at all."""
    doc = copy.deepcopy(doc)
    del doc["static"], doc["vibration_severity_n"], doc["input"]["wellbore"]["inclination_deg"]
    for span in doc["contact"]:
        del span["static_force_n"], span["vibration_severity_n"]
    return doc


def test_an_inclined_report_draws_the_static_state(pages, inclined):
    report = Report(pages["inclined"])
    side = report.figures["fig-side-force"]
    assert side["svg"] and "+ builds angle, − drops it" in side["caption"]
    texts = _figure_texts(report, "fig-side-force")
    assert any(t.startswith("side force (kN), + high side") for t in texts)
    assert any(t.startswith("simulation: bit side force") for t in texts)
    bha = _figure_texts(report, "fig-bha")
    assert {"low side", "high side", "static centreline"} <= set(bha)
    assert any(t.startswith("BHA to scale, from the bit up, in the hole inclined 30°") for t in bha)
    assert "sag toward the low side" in report.figures["fig-bha"]["caption"]
    assert {"tab-static-simulation", "tab-static-all-simulation"} <= set(report.tables)
    hook_kn = inclined["static"]["hook_load_n"] / 1e3
    assert f"<td>hook load</td><td>{hook_kn:.4g} kN</td>" in pages["inclined"]
    assert "vibration severity (N)" in pages["inclined"]  # the contact table splits the force


def test_the_tendency_of_the_shared_case_at_30_degrees_is_drop(pages, inclined):
    bit = inclined["static"]["supports"][0]["side_force_n"]
    assert -4500 < bit < -2500  # about -3.5 kN (MODEL.md 'Directional wells')
    text = _summary(inclined)
    assert "Directional tendency at 30° inclination: drop." in text
    assert f"build above {HOLD_N / 1e3:g} kN, drop below {-HOLD_N / 1e3:g} kN, hold between" in text
    assert "bit tilt is -" in text and "mrad" in text
    assert "Directional tendency at 30° inclination: drop." in pages["inclined"]


@pytest.mark.parametrize(
    "bit_side_force_n, word", [(2000.0, "build"), (300.0, "hold"), (-300.0, "hold"), (-3e3, "drop")]
)
def test_the_tendency_follows_the_bit_side_force(inclined, bit_side_force_n, word):
    doc = copy.deepcopy(inclined)
    doc["static"]["supports"][0]["side_force_n"] = bit_side_force_n
    assert f"inclination: {word}." in _summary(doc)


def test_resting_and_vibrating_wall_force_in_words(inclined):
    text = _summary(inclined)
    resting = inclined["static"]["resting_wall_force_n"] / 1e3
    vibration = inclined["vibration_severity_n"] / 1e3
    assert f"Resting versus vibrating wall force: {resting:.4g} kN rests statically" in text
    assert "on the low side (spans 2, 3)" in text
    assert "the vibration severity (window mean of |F − F_static|" in text
    assert f"the wall force that changes) is {vibration:.4g} kN" in text


@pytest.mark.parametrize("kind", VERTICAL)
def test_a_vertical_report_has_no_tendency_and_no_static_section(pages, kind):
    text = pages[kind]
    assert "tendency" not in text and 'id="sec-static"' not in text
    assert "fig-side-force" not in text and "low side" not in text
    assert "vibration severity (N)" not in text


def test_the_vertical_bha_figure_is_the_one_drawn_before_inclined_holes(simulation):
    before = _before_inclined_holes(simulation)
    assert figure(source(simulation), "fig-bha") == figure(source(before), "fig-bha")


@pytest.mark.parametrize("kind", ["simulation", "inclined"])
def test_a_document_without_static_still_renders(request, kind):
    doc = _before_inclined_holes(request.getfixturevalue(kind))
    text = render_html(doc)
    report = Report(text)
    assert report.figures["fig-bha"]["svg"] and "fig-side-force" not in report.figures
    assert "tendency" not in text and "Resting versus vibrating" not in text


def test_an_inclined_document_without_the_static_shape(inclined):
    doc = copy.deepcopy(inclined)  # as written before the shape was stored
    del doc["static"]["shape_heights_m"], doc["static"]["shape_high_side_m"]
    view = source(doc)
    report = Report(figure(view, "fig-bha") + figure(view, "fig-side-force"))
    assert "static centreline" not in _figure_texts(report, "fig-bha")
    assert "sag toward the low side" not in report.figures["fig-bha"]["caption"]
    assert report.figures["fig-side-force"]["svg"]


def test_an_inclined_optimization_shows_both_designs_side_forces(inclined):
    view = source(optimization_doc(inclined, inclined))
    texts = " ".join(_figure_texts(Report(figure(view, "fig-side-force")), "fig-side-force"))
    assert "baseline: bit side force" in texts and "optimized: bit side force" in texts
    text = _summary(optimization_doc(inclined, inclined))
    assert "Baseline: directional tendency" in text and "Optimized: directional tendency" in text


def test_the_checked_frequencies_are_the_ones_the_margins_state(inclined):
    run = source(inclined).baseline  # in the inclined hole the two planes differ
    checked = dict(run.checked_modes()["lateral"])
    for m in inclined["resonance"]["margins"]:
        if m["family"] == "lateral":
            assert checked[m["mode"]] == m["natural_frequency_hz"], m["mode"]
