"""Per-span series of a transient and their statistics over the analysis window.

Spans lie between consecutive pins (bit, stabilizer centres). Per step: the span's wall
force F(t) (N, sum of its stations' Hertz forces), its vibration sum of |F_i - F_i,static|
(N), and the largest radial displacement over its FE nodes (m), total (from the hole
axis) and about the static state.
"""

from __future__ import annotations

import numpy as np


class SpanSeries:
    """The per-span series of ``n_steps`` + 1 samples of a transient of ``model``.

    ``xs`` the static state (free DOFs, m) and ``fs`` its station forces (N).
    """

    def __init__(self, model: dict, n_steps: int, xs: np.ndarray, fs: np.ndarray):
        n_span = len(model["pins"]) - 1
        self.model, self.xs, self.fs = model, xs, fs
        self.st_span = model["st_span"]
        self.fs_span = np.zeros(n_span)
        np.add.at(self.fs_span, self.st_span, fs)
        self.force = np.zeros((n_steps + 1, n_span))
        self.vib = np.tile(self.fs_span, (n_steps + 1, 1))  # stations off contribute F_s
        self.rmax = np.zeros((n_steps + 1, n_span))
        self.rdyn = np.zeros((n_steps + 1, n_span))
        self.st_peak = np.zeros(len(fs))

    def start(self, mag0: np.ndarray) -> None:
        """The first sample's contact, every station's |F| (N) at the initial state."""
        np.add.at(self.force[0], self.st_span, mag0)
        self.vib[0] = 0.0
        np.add.at(self.vib[0], self.st_span, np.abs(mag0 - self.fs))
        np.maximum(self.st_peak, mag0, out=self.st_peak)

    def contact(self, i: int, active: np.ndarray, mag: np.ndarray) -> None:
        """Sample i's contact: |F| (N) of the ``active`` stations."""
        span, fs = self.st_span[active], self.fs[active]
        np.add.at(self.force[i], span, mag)
        np.add.at(self.vib[i], span, np.abs(mag - fs) - fs)
        np.maximum.at(self.st_peak, active, mag)

    def radii(self, i: int, x: np.ndarray) -> None:
        """Sample i's largest nodal radius per span, total and about the static state (m)."""
        nrows, nspan, nf = self.model["node_rows"], self.model["node_span"], self.model["nf"]
        r = np.hypot(nrows @ x[:nf], nrows @ x[nf:])
        np.maximum.at(self.rmax[i], nspan, r)
        xd = x - self.xs
        r = np.hypot(nrows @ xd[:nf], nrows @ xd[nf:])
        np.maximum.at(self.rdyn[i], nspan, r)

    def spans(self, times: np.ndarray, window_start: float, dt: float) -> list[dict]:
        """Per-span statistics over the window [window_start, end] (s); see ``_span``."""
        win = times >= window_start - 1e-12
        k10 = max(1, int(round(0.01 / dt)))  # 10 ms moving mean: the force without the chatter
        smooth = np.stack(
            [
                np.convolve(self.force[:, j], np.ones(k10) / k10, mode="same")
                for j in range(self.force.shape[1])
            ],
            axis=1,
        )
        return [self._span(j, win, times[win], smooth) for j in range(self.force.shape[1])]

    def _span(self, j: int, win: np.ndarray, tw: np.ndarray, smooth: np.ndarray) -> dict:
        """Span j: radii (m), static sag and force, vibration severity (window mean of sum
        |F_i - F_i,static|, N), impulse (N s), mean, peak and 10 ms peak force (N), the
        largest station force, contact time fraction and impacts (contact onsets; one held
        at the window's first sample counts in ``impact_count``, not in
        ``impacts_after_window_start``)."""
        model, nf = self.model, self.model["nf"]
        length = tw[-1] - tw[0]
        fj = self.force[win, j]
        touching = fj > 0
        impulse = float(np.trapezoid(fj, tw))
        mine = self.st_span == j
        sag = -(model["node_rows"] @ self.xs[:nf])[model["node_span"] == j].min()
        return {
            "span": j,
            "s0_m": float(model["pins"][j]),
            "s1_m": float(model["pins"][j + 1]),
            "max_r_m": float(self.rmax[win, j].max()),
            "max_r_dynamic_m": float(self.rdyn[win, j].max()),
            "static_max_sag_m": float(max(0.0, sag)),
            "static_force_n": float(self.fs_span[j]),
            "static_stations_in_contact": int(np.count_nonzero(self.fs[mine] > 0)),
            "vibration_severity_n": float(np.trapezoid(self.vib[win, j], tw)) / length,
            "clearance_m": float(model["st_clear"][mine].min()) if mine.any() else None,
            "impulse_n_s": impulse,
            "mean_force_n": impulse / length,
            "peak_force_n": float(fj.max()),
            "peak_force_10ms_mean_n": float(smooth[win, j].max()),
            "peak_station_force_n": float(self.st_peak[mine].max(initial=0.0)),
            "contact_time_fraction": float(touching.mean()),
            "impact_count": int(np.sum(touching[1:] & ~touching[:-1]) + touching[0]),
            "impacts_after_window_start": int(np.sum(touching[1:] & ~touching[:-1])),
        }
