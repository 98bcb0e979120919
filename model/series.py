"""Time histories of a simulation: the full-rate series file and the result's own series.

The full series (`bha simulate --series`) holds every sample and the generalized
coordinates. The result's `series` is what a report draws, small enough to keep with
every result: the analysis window at ``REPORT_RATE_HZ`` (contact force and radial
displacement as the largest value of each interval, so no impact peak is lost; bit force
and orbits sampled), and amplitude spectra of the full-rate window.
"""

from __future__ import annotations

import numpy as np

from model import outputs
from model.equations import Equations

REPORT_RATE_HZ = 200.0
SPECTRUM_MAX_HZ = 60.0


def worst_stations(eq: Equations, radius: np.ndarray, spans: int) -> list[int | None]:
    """Per span, the station of largest radial displacement (None: a span without one)."""
    worst = []
    for j in range(spans):
        in_span = np.flatnonzero(eq.station_span == j)
        worst.append(int(in_span[radius[in_span].max(axis=1).argmax()]) if in_span.size else None)
    return worst


def orbits(eq: Equations, q: np.ndarray, station_shapes: np.ndarray, stations: list) -> tuple:
    """Displacements v and w (m, samples) at each of ``stations`` (zeros for None)."""
    na, nl = eq.axial_count, eq.lateral_count
    shapes = np.column_stack(
        [station_shapes[:, k] if k is not None else np.zeros(nl) for k in stations]
    )
    return q[:, na : na + nl] @ shapes, q[:, na + nl :] @ shapes


def full_series(eq, traj, obs, k_rock, station_shapes, spans) -> dict:
    """Every sample of the run (`bha simulate --series`: docs/service.md)."""
    r_span, f_span = outputs.span_series(eq, obs["radius"], obs["force"], spans)
    na, nl = eq.axial_count, eq.lateral_count
    v, w = orbits(eq, traj.q, station_shapes, worst_stations(eq, obs["radius"], spans))
    names = (
        [f"a{i}" for i in range(na)] + [f"b{i}" for i in range(nl)] + [f"c{i}" for i in range(nl)]
    )
    return {
        "time_s": traj.time_s.tolist(),
        "bit_force_n": (k_rock * obs["bit"].ravel()).tolist(),
        "span_max_radial_displacement_m": r_span.tolist(),
        "span_contact_force_n": f_span.tolist(),
        "span_clearance_m": [outputs.span_clearance(eq, obs["clearance"], j) for j in range(spans)],
        "worst_station_orbit_v_m": v.T.tolist(),
        "worst_station_orbit_w_m": w.T.tolist(),
        "generalized_coordinates": {"names": names, "values": traj.q.T.tolist()},
    }


def _amplitude(signal: np.ndarray, dt: float) -> tuple[np.ndarray, np.ndarray]:
    """One-sided amplitude spectrum (same unit as the signal) of a mean-removed signal."""
    n = len(signal)
    amplitude = 2.0 * np.abs(np.fft.rfft(signal - signal.mean())) / n
    return np.fft.rfftfreq(n, dt), amplitude


def _rounded(values: np.ndarray) -> list[float]:
    return [float(f"{v:.5g}") for v in np.asarray(values, dtype=float)]


def report_series(eq, traj, obs, k_rock, station_shapes, station_heights_m, spans, start_s):
    """The result's `series`: analysis window at REPORT_RATE_HZ, spectra up to SPECTRUM_MAX_HZ."""
    window = np.flatnonzero(outputs.analysis_window(traj.time_s, start_s))
    dt = float(traj.time_s[1] - traj.time_s[0])
    stride = max(1, int(round(1.0 / (REPORT_RATE_HZ * dt))))
    count = len(window) // stride
    window = window[: count * stride]
    picked = window[::stride]

    def interval_max(rows: np.ndarray) -> np.ndarray:
        return rows[..., window].reshape(*rows.shape[:-1], count, stride).max(axis=-1)

    r_span, f_span = outputs.span_series(eq, obs["radius"], obs["force"], spans)
    worst = worst_stations(eq, obs["radius"], spans)
    v, w = orbits(eq, traj.q, station_shapes, worst)
    bit = k_rock * obs["bit"].ravel()
    frequency, bit_amplitude = _amplitude(bit[window], dt)
    band = frequency <= SPECTRUM_MAX_HZ
    span_docs = []
    for j, k in enumerate(worst):
        _, lateral = _amplitude(v[window, j], dt)
        span_docs.append(
            {
                "span": j,
                "clearance_m": outputs.span_clearance(eq, obs["clearance"], j),
                "worst_station_height_m": None if k is None else float(station_heights_m[k]),
                "max_radial_displacement_m": _rounded(interval_max(r_span[j])),
                "contact_force_n": _rounded(interval_max(f_span[j])),
                "orbit_v_m": _rounded(v[picked, j]),
                "orbit_w_m": _rounded(w[picked, j]),
                "lateral_spectrum_m": _rounded(lateral[band]),
            }
        )
    return {
        "sample_rate_hz": 1.0 / (stride * dt),
        "time_s": _rounded(traj.time_s[picked]),
        "bit_force_n": _rounded(bit[picked]),
        "spans": span_docs,
        "spectrum_frequency_hz": _rounded(frequency[band]),
        "bit_force_spectrum_n": _rounded(bit_amplitude[band]),
    }
