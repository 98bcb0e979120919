"""The model against closed forms (MODEL.md, 'Accuracy the project must show')."""

from __future__ import annotations

import math

import numpy as np
import pytest

from model.analysis import run_modes
from model.layout import G, Section, build_layout
from model.parameters import case_values, pack, unpack
from model.tilt import bit_tilt
from tests.model.synthetic import ID, OD, STEEL, inclined_spans, uniform_bar, uniform_span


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


def _span_load_and_stiffness(case) -> tuple[float, float]:
    sec = Section("collar", OD, ID, 2.1e11, STEEL, 0.0)
    return sec.buoyed_weight_n_m(case.wellbore.mud_density_kg_m3), sec.bending_stiffness_n_m2


def test_a_pinned_span_under_a_uniform_lateral_load():
    """Reactions q L / 2 toward the low side, midspan deflection 5 q L^4 / (384 EI)."""
    length = 10.0
    case = inclined_spans(length, 1)
    q, ei = _span_load_and_stiffness(case)
    static = run_modes(case).static
    assert [s.height_m for s in static.supports] == pytest.approx([0.0, length])
    for support in static.supports:
        assert support.side_force_n == pytest.approx(-q * length / 2, rel=1e-6)
    assert static.spans[0].max_sag_m == pytest.approx(5 * q * length**4 / (384 * ei), rel=1e-6)
    assert static.resting_wall_force_n == 0.0
    assert static.bit_tilt_rad == pytest.approx(-q * length**3 / (24 * ei), rel=1e-6)


@pytest.mark.parametrize("share", [0.3, 0.7])
def test_a_beam_column_amplifies_the_deflection_as_timoshenko(share):
    """Under axial compression P the midspan deflection is 5 q L^4 / (384 EI) times
    12 (2 sec u - 2 - u^2) / (5 u^4), u = (L / 2) sqrt(P / EI) (Timoshenko & Gere)."""
    length = 10.0
    ei = _span_load_and_stiffness(inclined_spans(length, 1))[1]
    compression = share * math.pi**2 * ei / length**2
    case = inclined_spans(length, 1, weight_on_bit_n=compression)
    q = _span_load_and_stiffness(case)[0]
    u = length / 2 * math.sqrt(compression / ei)
    factor = 12 * (2 / math.cos(u) - 2 - u**2) / (5 * u**4)
    expected = 5 * q * length**4 / (384 * ei) * factor
    assert factor > 1.4  # the amplification is far from negligible
    static = run_modes(case).static
    assert static.spans[0].max_sag_m == pytest.approx(expected, rel=1e-4)
    slope = q * length**3 / (24 * ei) * 3 * (math.tan(u) - u) / u**3  # the end slope, same
    assert static.bit_tilt_rad == pytest.approx(-slope, rel=1e-6)


def test_two_equal_continuous_spans_put_five_quarters_on_the_middle_support():
    """Three-moment equation: end supports 3 q L / 8, the middle one 5 q L / 4 (to the
    truncation of the static state to 16 modes: 2e-4 here, 3e-5 with 32)."""
    length = 10.0
    case = inclined_spans(length, 2)
    q, _ = _span_load_and_stiffness(case)
    static = run_modes(case).static
    forces = [s.side_force_n for s in static.supports]
    expected = [-3 / 8 * q * length, -5 / 4 * q * length, -3 / 8 * q * length]
    np.testing.assert_allclose(forces, expected, rtol=5e-4)
    # the end slope of a span continuous over the middle support: q L^3 / (48 EI)
    ei = _span_load_and_stiffness(case)[1]
    assert static.bit_tilt_rad == pytest.approx(-q * length**3 / (48 * ei), rel=1e-6)


def _first_span(length: float, weight_on_bit_n: float = 0.0):
    """Layout, parameter values, load q (N/m) and EI of a uniform span in a horizontal hole."""
    case = inclined_spans(length, 1, weight_on_bit_n=weight_on_bit_n)
    layout = build_layout(case)
    values = unpack(layout, pack(layout, case_values(case, layout)))
    return layout, values, *_span_load_and_stiffness(case)


NONE = np.zeros(0)


def test_the_bit_tilt_from_the_first_spans_equilibrium_is_the_pinned_spans():
    """model.tilt on its own: a pinned-pinned span under a uniform load q carries q L / 2 at
    each end and turns q L^3 / (24 EI) there; a point force P at midspan adds P / 2 and
    P L^2 / (16 EI); the same span clamped at the far end (a propped cantilever) carries
    3 q L / 8 at the pin and turns q L^3 / (48 EI) (Timoshenko & Gere)."""
    length = 10.0
    layout, values, q, ei = _first_span(length)
    tilt = bit_tilt(layout, values, -q * length / 2, 0.0, NONE, NONE)
    assert tilt == pytest.approx(-q * length**3 / (24 * ei), rel=1e-8)
    push = 3.0 * q * length  # the wall's force on the string, toward the high side
    side = -q * length / 2 + push / 2
    tilt = bit_tilt(layout, values, side, 0.0, np.array([length / 2]), np.array([push]))
    assert tilt == pytest.approx((-q * length / 6 + push / 4) * length**2 / (4 * ei), rel=1e-8)
    tilt = bit_tilt(layout, values, -3 / 8 * q * length, 0.0, NONE, NONE)
    assert tilt == pytest.approx(-q * length**3 / (48 * ei), rel=1e-8)


@pytest.mark.parametrize("share", [0.3, 0.7])
def test_the_bit_tilt_of_a_beam_column_is_timoshenkos(share):
    """The pinned-pinned span under a uniform load q and an axial compression P turns
    q L^3 / (24 EI) 3 (tan u - u) / u^3 at its ends, u = (L / 2) sqrt(P / EI) (Timoshenko &
    Gere); the same P as N0 = -WOB or as the coupling's axial force of the span."""
    length = 10.0
    ei = _first_span(length)[3]
    compression = share * math.pi**2 * ei / length**2
    u = length / 2 * math.sqrt(compression / ei)
    layout, values, q, _ = _first_span(length, weight_on_bit_n=compression)
    expected = -q * length**3 / (24 * ei) * 3 * (math.tan(u) - u) / u**3
    tilt = bit_tilt(layout, values, -q * length / 2, 0.0, NONE, NONE)
    assert tilt == pytest.approx(expected, rel=1e-7)  # Hermite elements of 0.05 m
    layout, values, q, _ = _first_span(length)
    tilt = bit_tilt(layout, values, -q * length / 2, -compression, NONE, NONE)
    assert tilt == pytest.approx(expected, rel=1e-7)
