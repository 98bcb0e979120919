"""The assumed-modes model against the independent finite element model (reference/)."""

from __future__ import annotations

import json

import numpy as np
import pytest

import reference as fe
from documents.loading import parse_case
from model.analysis import run_modes, run_simulation
from model.examples import CASES_DIR, example_case, example_names, with_simulation

CASES = [name for name in example_names() if name.startswith("vertical-")]  # FE: vertical


def _document(name: str) -> dict:
    return json.loads((CASES_DIR / f"{name}.json").read_text())


@pytest.fixture(scope="module", params=CASES)
def modes(request):
    return request.param, run_modes(example_case(request.param))


def test_there_are_three_bhas():
    assert len(CASES) >= 3


def test_lateral_frequencies_within_1_percent(modes):
    name, result = modes
    ours = result.natural_frequencies_hz.lateral[0:8:2]  # one per plane pair
    theirs = fe.lateral_frequencies(_document(name), mesh_m=0.1, torque=True, count=8)[0::2]
    np.testing.assert_allclose(ours, theirs, rtol=0.01)


def test_axial_frequencies_within_half_percent(modes):
    name, result = modes
    theirs = fe.axial_frequencies(_document(name), mesh_m=2.0, count=6)
    np.testing.assert_allclose(result.natural_frequencies_hz.axial[:6], theirs, rtol=0.005)


def test_critical_weight_on_bit_within_1_percent(modes):
    name, result = modes
    theirs = fe.critical_weight_on_bit(_document(name), mesh_m=0.1)
    assert result.critical_weight_on_bit_n == pytest.approx(theirs, rel=0.01)


@pytest.mark.parametrize("name", CASES)
def test_bit_force_amplitude_within_5_percent_of_frequency_response(name):
    """Transient with all effects on, 4 s, analysis from 2 s: the VARD harmonic at the bit."""
    case = with_simulation(example_case(name), duration_s=4.0, steady_state_start_s=2.0)
    result, _ = run_simulation(case)
    assert result.success
    theirs = fe.bit_force_amplitude(_document(name), mesh_m=2.0)
    assert result.bit_force.dynamic_amplitude_n == pytest.approx(theirs, rel=0.05)


INCLINED = [
    ("vertical-12in-vard", 10.0),
    ("vertical-12in-vard", 30.0),
    ("vertical-12in-vard", 60.0),
]
INCLINED += [(name, 30.0) for name in CASES if name != "vertical-12in-vard"]


def _inclined(name: str, degrees: float, **simulation) -> dict:
    doc = _document(name)
    doc["wellbore"]["inclination_deg"] = degrees
    doc["simulation"] = {**doc.get("simulation", {}), **simulation}
    return doc


@pytest.mark.parametrize(("name", "degrees"), INCLINED)
def test_static_state_in_an_inclined_hole_against_fe(name, degrees):
    """Side forces within 2 % of the BHA's largest, each span's sag within 2 % or 0.5 mm,
    resting wall force within 5 %, hook load; default resolution (the bit tilt: the test
    below). (The FE static state leaves the driving torque out; it moves these by < 0.1 %.)"""
    doc = _inclined(name, degrees)
    ours = run_modes(parse_case(doc)).static
    theirs = fe.static_state(doc, mesh_m=0.1)
    forces = np.array([s.side_force_n for s in ours.supports])
    expected = np.array([s["side_force_n"] for s in theirs["supports"]])
    assert np.abs(forces - expected).max() <= 0.02 * np.abs(expected).max()
    for span, other in zip(ours.spans, theirs["spans"], strict=True):
        assert span.max_sag_m == pytest.approx(other["max_sag_m"], rel=0.02, abs=5e-4)
    assert ours.resting_wall_force_n == pytest.approx(
        theirs["resting_wall_force_n"], rel=0.05, abs=0.01 * np.abs(expected).max()
    )
    assert ours.hook_load_n == pytest.approx(theirs["hook_load_n"], rel=1e-9)
    assert ours.resting_wall_force_n > 0  # every case rests a span on the low side


@pytest.mark.parametrize(("name", "degrees"), INCLINED)
def test_bit_tilt_in_an_inclined_hole_within_2_percent_of_fe(name, degrees):
    """At the default resolution: the slope of the first span in local equilibrium with the
    bit side force and loads of the static state (model.tilt; within 0.2-1.3 % with the
    window modes; read off the 16-mode shape the five-span BHA's was 2.2 % off)."""
    doc = _inclined(name, degrees)
    ours = run_modes(parse_case(doc)).static
    theirs = fe.static_state(doc, mesh_m=0.1)
    assert ours.bit_tilt_rad == pytest.approx(theirs["bit_tilt_rad"], rel=0.02)


@pytest.mark.parametrize(("name", "degrees"), INCLINED)
def test_frequencies_about_the_resting_state_within_1_percent_of_fe(name, degrees):
    """Torque off: the lowest four of each plane within 1 % of the FE model's (every node a
    station), at the default resolution: the regular stations and, where a span rests, its
    window stations (model.windows), and the window correction modes of every span that may
    rest (model.resting: without them the shared case at 60 degrees, on the wall over 2.4
    and 4.6 m, was 4.6 % off)."""
    doc = _inclined(name, degrees)
    doc["operation"]["torque_on_bit_n_m"] = 0.0
    ours = np.array(run_modes(parse_case(doc)).natural_frequencies_hz.lateral)
    for plane in ("v", "w"):
        theirs = fe.static_lateral_frequencies(doc, mesh_m=0.1, count=4, plane=plane)
        nearest = [ours[np.abs(ours - f).argmin()] for f in theirs]
        np.testing.assert_allclose(nearest, theirs, rtol=0.01)


def test_a_sagging_span_clear_of_the_wall_keeps_its_frequencies():
    """The shared case at 10 degrees in a hole wide enough that no span touches: the sag
    plane's frequencies equal the plane across's and the FE model's (P-Delta) to 0.1 %. A
    lateral motion of a sagged span stretches it and the axial coordinates follow
    (condensed: model.outputs.lateral_stiffness); held fixed they put the sag plane's
    lowest 20 % high."""
    doc = _inclined("vertical-12in-vard", 10.0)
    doc["wellbore"]["hole_diameter_m"] = 0.5
    doc["operation"]["torque_on_bit_n_m"] = 0.0
    result = run_modes(parse_case(doc))
    assert all(s.resting_wall_force_n == 0 for s in result.static.spans)
    assert max(s.max_sag_m for s in result.static.spans) > 0.03
    ours = np.array(result.natural_frequencies_hz.lateral[:8])
    theirs = fe.static_lateral_frequencies(doc, mesh_m=0.1, count=4, plane="v")
    np.testing.assert_allclose(ours[0::2], theirs, rtol=1e-3)
    np.testing.assert_allclose(ours[1::2], theirs, rtol=1e-3)
