"""The sweep report of an inclined hole: the maps and the points table show the vibration
severity (the resting wall force left out), a map and a column of the bit side force, the
summary speaks of vibration and tendency; a document from before these fields still renders."""

from __future__ import annotations

import copy

import pytest

from documents.results.documents import read_result
from documents.results.statistics import statistics, vibration_statistics
from model.examples import short_case
from reports import ReportError, render_html
from reports.sweep import read_sweep
from reports.sweep.maps import map_figure
from reports.sweep.tables import points_table
from reports.units import number
from tests.reports.test_html import Report
from tests.reports.test_sweep_report import _before_vibration, _sweep, _texts

GRID = {"inclination_deg": [0.0, 30.0], "rotary_speed_rpm": [50.0, 60.0]}
SAMPLES = {  # a sample of 2 per grid point, assembled from the grid's points
    "count": 2,
    "seed": 0,
    "distributions": {"mud_density_kg_m3": {"kind": "uniform", "min": 1100.0, "max": 1300.0}},
}
RESTING = "that resting wall force is left out of the vibration severity"


@pytest.fixture(scope="module")
def doc() -> dict:
    """Inclination x rpm on the shared case, 1 s each (the 30 degree points rest and drop)."""
    return _sweep(short_case(1.0), grid=GRID)


@pytest.fixture(scope="module")
def page(doc) -> str:
    return render_html(doc)


def _sampled(doc: dict) -> dict:
    """The sweep over inclination only, each grid point's two rpm points as its samples, with
    the statistics sweeps/run.py writes."""
    out = copy.deepcopy(doc) | {"grid": {"inclination_deg": [0.0, 30.0]}, "samples": SAMPLES}
    by = {0.0: [], 30.0: []}
    for p in out["points"]:
        by[p["inputs"]["inclination_deg"]].append(p)
    out["points"] = by[0.0] + by[30.0]
    out["statistics"] = [
        {"grid_point": {"inclination_deg": a}}
        | statistics([p["contact_severity_n"] for p in g])
        | vibration_statistics([p["vibration_severity_n"] for p in g])
        for a, g in by.items()
    ]
    return out


def test_the_points_rest_in_the_inclined_hole(doc):
    inclined = [p for p in doc["points"] if p["inputs"]["inclination_deg"] == 30.0]
    assert all(p["bit_side_force_n"] < -1e3 for p in inclined)  # drops, about -3.3 kN
    assert all(sum(c["static_force_n"] for c in p["contact"]) > 1e3 for p in inclined)


def test_the_map_shows_the_vibration_severity(page):
    report = Report(page)
    drawn = report.figures["fig-map"]
    texts = _texts(report, "fig-map")
    assert "Vibration severity map over rotary speed and hole inclination" in texts
    assert "vibration severity (N)" in texts and "contact severity (N)" not in texts
    assert "safe window: vibration-free (< 1 N), every margin met (none in this sweep)" in texts
    assert drawn["caption"].startswith("Vibration severity (window mean of the summed |F − F")
    assert RESTING in " ".join(drawn["caption"].split())
    assert "Vibration severity, bit side force and resonance over the grid" in page


def test_the_bit_side_force_map(page, doc):
    report = Report(page)
    drawn = report.figures["fig-side-force-map"]
    assert drawn["svg"] and "+ builds angle, − drops it" in drawn["caption"]
    texts = _texts(report, "fig-side-force-map")
    assert "Static bit side force over rotary speed and hole inclination" in texts
    assert "static bit side force (kN), + builds, − drops" in texts
    forces = {number(p["bit_side_force_n"] / 1e3, 3) for p in doc["points"]}
    assert forces <= set(texts) and len(forces) == 2  # 0 and about -3.27 kN, in the cells


def test_the_points_table_and_summary_speak_of_vibration(page, doc):
    table = points_table(read_sweep(read_result(doc)))
    assert table.head[3:5] == ("vibration severity (N)", "bit side force (kN)")
    for row, p in zip(table.rows, doc["points"], strict=True):
        assert row[3:5] == (number(p["vibration_severity_n"]), number(p["bit_side_force_n"] / 1e3))
    assert "resting wall force" in table.caption and "+ builds angle" in table.caption
    summary = page.split('id="sec-summary"')[1].split('id="sec-sweep"')[0]
    worst = max(p["vibration_severity_n"] for p in doc["points"])
    assert "2 of 4 simulated points are vibration-free (vibration severity below 1 N)" in summary
    assert f"the worst, {number(worst)} N" in summary
    assert "Directional tendency of the 4 simulated points:" in summary
    assert "drop at 2 points" in summary and "hold at 2 points" in summary
    assert "No safe window: no grid point is vibration-free" in summary
    assert "contact" not in summary


def test_samples_of_an_inclined_hole_show_the_vibration_statistics(doc):
    sampled = _sampled(doc)
    sweep = read_sweep(read_result(sampled))
    for gp, s in zip(sweep.grid_points, sampled["statistics"], strict=True):
        assert gp.statistics["p90_n"] == s["vibration_p90_n"]
    assert sampled["statistics"][1]["vibration_p90_n"] != sampled["statistics"][1]["p90_n"]
    older = copy.deepcopy(sampled)  # as sweeps/run.py wrote it before vibration statistics
    for s in older["statistics"]:
        for key in vibration_statistics([]):
            del s[key]
    computed = [
        gp.statistics for gp in read_sweep(read_result(older)).grid_points
    ]  # from the points
    assert computed == [gp.statistics for gp in sweep.grid_points]
    assert map_figure(sweep).axes[0].get_ylabel() == "p90 vibration severity over the samples (N)"
    page = render_html(sampled)
    assert "The p90 vibration severity over the samples ranges from" in page
    assert "Vibration severity over the samples of each grid point" in page
    assert RESTING in " ".join(Report(page).figures["fig-sample"]["caption"].split())


def test_a_document_from_before_the_vibration_fields_renders(doc):
    page = render_html(_before_vibration(doc))
    report = Report(page)
    assert report.figures["fig-map"]["svg"] and "fig-side-force-map" not in report.figures
    assert "Contact severity map over rotary speed and hole inclination" in _texts(
        report, "fig-map"
    )
    assert "vibration severity (N)" not in page and "Directional tendency" not in page


def test_a_malformed_vibration_severity_is_a_one_line_report_error(doc):
    bad = copy.deepcopy(doc)
    bad["points"][1]["vibration_severity_n"] = "x"
    with pytest.raises(
        ReportError, match=r"points\[1\]\.vibration_severity_n: must be a valid number"
    ):
        render_html(bad)
