"""The assumed-modes model against the independent finite element model (tests/fe_reference)."""

from __future__ import annotations

import json

import numpy as np
import pytest

from model.analysis import run_modes, run_simulation
from model.examples import CASES_DIR, example_case, example_names, with_simulation
from tests import fe_reference as fe

CASES = example_names()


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
