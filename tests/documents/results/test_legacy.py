"""Result documents written by earlier versions (tests/results/documents.py) read as the
current typed results, and give reports.

The upgrade is checked against the current model itself: the same case simulated now gives
the structured margins, per-mode frequencies and span figures the upgrade inferred.
"""

from __future__ import annotations

import pytest

from documents.loading import parse_case
from documents.results.documents import ResultError, read_result
from documents.results.optimization import OptimizationResult
from documents.results.simulation import SimulationResult
from documents.results.sweep import SweepResult
from model.analysis import run_simulation
from reports import render_html
from tests.documents.results.documents import legacy_document


@pytest.fixture(scope="module")
def resimulated() -> SimulationResult:
    """The legacy documents' case simulated by the current model."""
    return run_simulation(parse_case(legacy_document("67b7cac-simulation")["input"]))[0]


def _label(m) -> tuple[str, str]:
    """A structured margin as the old documents named it."""
    words = {"vard": "vard", "vard_parametric": "vard vs 2 x lateral"}
    excitation = words.get(m.excitation.kind) or f"rotary x{m.excitation.harmonic}"
    return f"{m.family} {m.mode}", excitation


@pytest.mark.parametrize("name", ["67b7cac-simulation", "e08eba8-simulation"])
def test_an_older_simulation_reads_as_the_model_gives_it_now(name, resimulated):
    old = legacy_document(name)
    assert "kind" not in old  # written before results had one
    result = read_result(old)
    assert isinstance(result, SimulationResult)
    assert [_label(m) for m in result.resonance.margins] == [
        (m["mode"], m["excitation"]) for m in old["resonance"]["margins"]
    ]
    now = resimulated.resonance.margins
    assert [(m.family, m.mode, m.excitation) for m in result.resonance.margins] == [
        (m.family, m.mode, m.excitation) for m in now
    ]
    for got, want in zip(result.resonance.margins, now, strict=True):
        assert got.excitation_frequency_hz == pytest.approx(want.excitation_frequency_hz)
        assert got.natural_frequency_hz == pytest.approx(want.natural_frequency_hz, rel=1e-4)
    freqs = result.natural_frequencies_hz
    assert freqs.lateral_per_mode == pytest.approx(
        resimulated.natural_frequencies_hz.lateral_per_mode, rel=1e-4
    )
    for span, span_now in zip(result.contact, resimulated.contact, strict=True):
        assert span.static_force_n == span_now.static_force_n == 0.0  # a vertical hole
        assert span.vibration_severity_n == pytest.approx(span.mean_force_n)
    assert result.vibration_severity_n == pytest.approx(result.contact_severity_n)
    assert (result.static is None) == (name == "e08eba8-simulation")
    assert "vertical-12in-vard" in render_html(old)


def test_an_older_optimization_states_its_margins_excitation_frequencies():
    old = legacy_document("67b7cac-optimization")
    result = read_result(old)
    assert isinstance(result, OptimizationResult) and result.optimized is not None
    assert [_label(m) for m in result.margins] == [
        (m["mode"], m["excitation"]) for m in old["margins"]
    ]
    simulated = {(m.family, m.mode, m.excitation): m for m in result.optimized.resonance.margins}
    for m in result.margins:  # from the case; the optimized simulation computed its own
        twin = simulated[(m.family, m.mode, m.excitation)]
        assert m.excitation_frequency_hz == pytest.approx(twin.excitation_frequency_hz)
    assert result.design.to_dict() == {"stabilizer_positions_m": [], **old["design"]}
    assert "Optimization status: optimal" in render_html(old)


def test_an_older_sweep_reads_and_reports():
    old = legacy_document("67b7cac-sweep")
    result = read_result(old)
    assert isinstance(result, SweepResult) and len(result.points) == 2
    for point, was in zip(result.points, old["points"], strict=True):
        assert _label(point.binding_margin) == (
            was["binding_margin"]["mode"],
            was["binding_margin"]["excitation"],
        )
    assert "sec-map" in render_html(old)


def test_a_stored_job_s_kind_names_a_document_without_one():
    old = legacy_document("67b7cac-simulation")
    assert isinstance(read_result(old, job_kind="simulate"), SimulationResult)
    with pytest.raises(ResultError, match=r"^optimization result: "):
        read_result(old, job_kind="optimize")  # the store's kind is believed, and checked
