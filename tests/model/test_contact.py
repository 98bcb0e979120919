"""Wellbore contact in the shared case, and its statistics against the time histories."""

from __future__ import annotations

import numpy as np
import pytest

from model.analysis import run_simulation
from model.examples import example_case


@pytest.fixture(scope="module")
def reference_run():
    return run_simulation(example_case(), with_series=True)


def test_eccentric_collars_drive_span_2_onto_the_wall(reference_run):
    result, _ = reference_run
    assert result.success
    touching = [c.span for c in result.contact if c.impulse_n_s > 0]
    assert touching == [2]  # MODEL.md: only span 2 (17.6-46.1 m) touches
    span2 = result.contact[2]
    assert (span2.bottom_m, span2.top_m) == pytest.approx((17.6, 46.1))
    assert span2.max_radial_displacement_m > span2.clearance_m
    for c in result.contact:
        if c.span != 2:
            assert c.max_radial_displacement_m < c.clearance_m


def test_contact_statistics_match_the_series(reference_run):
    result, series = reference_run
    t = np.array(series["time_s"])
    window = t >= example_case().simulation.analysis_start_s
    for c in result.contact:
        force = np.array(series["span_contact_force_n"][c.span])[window]
        radius = np.array(series["span_max_radial_displacement_m"][c.span])[window]
        impulse = np.trapezoid(force, t[window])
        assert c.impulse_n_s == pytest.approx(impulse, rel=1e-12, abs=1e-12)
        assert c.mean_force_n == pytest.approx(impulse / (t[window][-1] - t[window][0]), abs=1e-9)
        assert c.peak_force_n == pytest.approx(force.max(), abs=1e-9)
        assert c.contact_time_fraction == pytest.approx(np.mean(force > 0))
        # force only where the span reaches the wall, and then the wall pushes back
        clearance = series["span_clearance_m"][c.span]
        assert np.all(radius[force > 0] > clearance)
        assert c.impact_count == np.count_nonzero((force[1:] > 0) & (force[:-1] <= 0))
    assert result.contact_severity_n == pytest.approx(sum(c.mean_force_n for c in result.contact))


def test_orbit_of_the_worst_station_is_its_radius(reference_run):
    _, series = reference_run
    v = np.array(series["worst_station_orbit_v_m"][2])
    w = np.array(series["worst_station_orbit_w_m"][2])
    assert np.hypot(v, w).max() == pytest.approx(
        max(series["span_max_radial_displacement_m"][2]), rel=1e-6
    )


def test_spectral_peaks_show_the_excitations(reference_run):
    """The VARD frequency in the axial coordinates, the rotary speed in the lateral ones."""
    result, _ = reference_run
    axial = [f for peaks in result.spectral_peaks_hz["axial"] for f in peaks]
    assert min(abs(f - 25.0) for f in axial) < 0.05
    lateral = [f for peaks in result.spectral_peaks_hz["lateral_v"] for f in peaks]
    assert min(abs(f - 53 / 60) for f in lateral) < 0.05


def test_report_series_keeps_every_peak_of_the_full_series(reference_run):
    result, series = reference_run
    report = result.series.to_dict()
    t = np.array(series["time_s"])
    window = t >= example_case().simulation.analysis_start_s
    assert report["sample_rate_hz"] == pytest.approx(200.0)
    assert report["time_s"][0] == pytest.approx(t[window][0])
    for span in report["spans"]:
        j = span["span"]
        for name, full in (
            ("contact_force_n", "span_contact_force_n"),
            ("max_radial_displacement_m", "span_max_radial_displacement_m"),
        ):
            peak = np.array(series[full][j])[window].max()
            assert max(span[name]) == pytest.approx(peak, rel=1e-4, abs=1e-12)
        stride = int(round(1000.0 / report["sample_rate_hz"]))
        v = np.array(series["worst_station_orbit_v_m"][j])[window][::stride]
        assert span["orbit_v_m"] == pytest.approx(v[: len(span["orbit_v_m"])], rel=1e-4, abs=1e-9)


def test_bit_force_spectrum_peaks_at_the_vard_frequency_with_the_harmonic_amplitude(
    reference_run,
):
    result, _ = reference_run
    report, bit = result.series, result.bit_force
    frequency = np.array(report.spectrum_frequency_hz)
    amplitude = np.array(report.bit_force_spectrum_n)
    assert frequency[amplitude.argmax()] == pytest.approx(bit.amplitude_frequency_hz, abs=0.2)
    assert amplitude.max() == pytest.approx(bit.dynamic_amplitude_n, rel=0.02)


def test_amplitude_spectrum_of_a_sinusoid_is_its_amplitude():
    from model.series import _amplitude

    dt, n = 1e-3, 5000
    t = np.arange(n) * dt
    frequency, amplitude = _amplitude(3.0 + 2.5 * np.sin(2 * np.pi * 12.4 * t), dt)
    assert frequency[amplitude.argmax()] == pytest.approx(12.4)
    assert amplitude.max() == pytest.approx(2.5, rel=1e-9)
