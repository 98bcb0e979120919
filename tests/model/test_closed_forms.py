"""The model against closed forms (MODEL.md, 'Accuracy the project must show')."""

from __future__ import annotations

import math

import numpy as np
import pytest

from model.analysis import run_modes
from model.layout import G, Section
from tests.model.synthetic import ID, OD, STEEL, uniform_bar, uniform_span


def pinned_span_hz(n: int, length: float, ei: float, m: float, tension: float) -> float:
    """omega_n = (n pi / L)^2 sqrt(EI / m) sqrt(1 + N L^2 / (n^2 pi^2 EI)), in Hz."""
    k = n * math.pi / length
    return k**2 * math.sqrt(ei / m) * math.sqrt(1 + tension / (k**2 * ei)) / (2 * math.pi)


@pytest.mark.parametrize("wob", [0.0, 5e4, 1.5e5])
def test_pinned_span_under_axial_load(wob):
    length = 20.0
    case = uniform_span(length, wob)
    result = run_modes(case)
    sec = Section("collar", OD, ID, 2.1e11, STEEL, 0.0)
    m = sec.lateral_mass_kg_m(case.wellbore.mud_density_kg_m3, 1.0)
    # buoyed weight is 1e-6 kg/m3 * g * A: N0 is -WOB to 1e-8 N
    assert sec.buoyed_weight_n_m(case.wellbore.mud_density_kg_m3) * length < 1e-6 * G
    expected = [
        pinned_span_hz(n, length, sec.bending_stiffness_n_m2, m, -wob) for n in (1, 2, 3, 4)
    ]
    got = result.natural_frequencies_hz.lateral[0:8:2]
    np.testing.assert_allclose(got, expected, rtol=1e-4)  # polynomial Ritz space vs sines


def test_fixed_free_bar():
    length = 1000.0
    result = run_modes(uniform_bar(length))
    c = math.sqrt(2.1e11 / STEEL)
    expected = [(2 * n - 1) * c / (4 * length) for n in range(1, 7)]
    np.testing.assert_allclose(result.natural_frequencies_hz.axial[:6], expected, rtol=5e-4)


def test_critical_weight_on_bit_of_a_uniform_span_is_euler():
    length = 20.0
    result = run_modes(uniform_span(length, 0.0))
    ei = Section("collar", OD, ID, 2.1e11, STEEL, 0.0).bending_stiffness_n_m2
    assert result.critical_weight_on_bit_n == pytest.approx(math.pi**2 * ei / length**2, rel=1e-6)
