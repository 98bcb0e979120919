"""Implicit Newmark transient (average acceleration, beta = 1/4, gamma = 1/2) with contact.

The Newmark effective matrix A = K + 4/dt^2 M + 2/dt C is constant and factorized once
(``scipy.sparse.linalg.splu``); the contact of each step is condensed onto the stations
(``reference.transient.stations``). Left out: the axial-lateral coupling, so the lateral
model is linear apart from the contact.
"""

from __future__ import annotations

import time

import numpy as np
import scipy.sparse.linalg as spla

from reference.contact import hertz_force
from reference.transient.model import model_static_state
from reference.transient.record import SpanSeries
from reference.transient.stations import CondensedContact


def _times(model: dict, dt: float, duration, window_start) -> tuple[np.ndarray, float]:
    """Sample times (s) and the window start (s): the case's duration (default 10 s) and
    steady-state start (default the second half) unless given."""
    sim = model["case"].get("simulation", {})
    duration = float(sim.get("duration_s", 10.0)) if duration is None else duration
    if window_start is None:
        window_start = float(sim.get("steady_state_start_s", duration / 2))
    n_steps = int(round(duration / dt))
    return dt * np.arange(n_steps + 1), window_start


def _load(model: dict):
    """The load f(t) (N, N m): the eccentric rotating load plus the lateral gravity load."""
    f1, om = model["f1"], model["omega"]
    fg = model["fg"] if model["alpha"] != 0.0 else None

    def load(t: float) -> np.ndarray:
        ecc = np.concatenate([f1 * np.cos(om * t), f1 * np.sin(om * t)])
        return ecc if fg is None else ecc + fg

    return load


def _initial_state(model: dict, xs, load, cond: CondensedContact, series: SpanSeries | None):
    """The initial state x = static + x0 (m), at rest, and its acceleration a (m/s^2) from
    M a = f(0) - K x - f_c(x); ``series`` (None: contact off) gets the initial contact."""
    x = model["x0"] + xs
    fc0 = np.zeros_like(x)
    if series is not None:
        b, n_st = model["B"], len(model["st_clear"])
        f0, _, mag0 = hertz_force(cond.y(x), model["st_clear"], model["st_kh"], jac=False)
        fc0 = np.concatenate([b.T @ f0[:n_st], b.T @ f0[n_st:]])
        series.start(mag0)
    a = spla.splu(model["M"].tocsc()).solve(load(0.0) - model["K"] @ x - fc0)
    return x, a


def simulate(
    model: dict,
    dt: float = 1e-3,
    duration: float | None = None,
    window_start: float | None = None,
    contact: bool = True,
) -> dict:
    """Newmark average-acceleration transient from the static state; per-span window statistics.

    The state x is the total displacement from the hole axis (m): the static state of this
    model and station set (``model_static_state``; contact off: the linear one) plus the
    initial displacement ``model["x0"]``, at rest. The load is f_g + the eccentric rotating
    load. ``dt``, ``duration`` and ``window_start`` in s. Returns the per-span statistics
    (``SpanSeries``), their sums, the solver's work and the ``series``.
    """
    times, window_start = _times(model, dt, duration, window_start)
    k, m, c, nf = model["K"], model["M"], model["C"], model["nf"]
    clear, kh = model["st_clear"], model["st_kh"]
    n_st = len(clear)
    load = _load(model)
    t0 = time.perf_counter()

    lu = spla.splu((k + 4 / dt**2 * m + 2 / dt * c).tocsc())
    st0 = model_static_state(model, contact)
    xs = st0["x"]
    series = SpanSeries(model, len(times) - 1, xs, st0["F"] if contact else np.zeros(n_st))
    cond = CondensedContact(lu, model["B"], clear, kh, nf)
    x, a = _initial_state(model, xs, load, cond, series if contact else None)
    v = np.zeros_like(x)

    max_active, n_contact_steps = 0, 0
    prev = st0["active"] if contact else np.zeros(0, dtype=int)
    series.radii(0, x)
    for i in range(1, len(times)):
        rhs = load(times[i]) + m @ (4 / dt**2 * x + 4 / dt * v + a) + c @ (2 / dt * x + v)
        x_new = lu.solve(rhs)
        if contact:
            x_new, active, mag = cond.solve(x_new, prev)
            prev = active
            if active.size:
                on = mag > 0
                prev = active[on]
                if on.any():
                    n_contact_steps += 1
                    max_active = max(max_active, int(on.sum()))
                    series.contact(i, active, mag)
        dx = x_new - x
        v_new = 2 / dt * dx - v
        a = 4 / dt**2 * dx - 4 / dt * v - a
        x, v = x_new, v_new
        series.radii(i, x)

    work = {
        "wall_s": time.perf_counter() - t0,
        "newton_iterations": cond.newton_iterations,
        "newton_failures": cond.newton_failures,
        "contact_steps": n_contact_steps,
        "max_active_stations": max_active,
        "static_newton_iterations": st0["iterations"],
        "static_residual_n": st0["residual_n"],
    }
    return _result(model, dt, times, window_start, series, work)


def _result(model, dt, times, window_start, series: SpanSeries, work: dict) -> dict:
    """The transient's result: per-span window statistics, their sums (N), the work done."""
    spans = series.spans(times, window_start, dt)
    tw = times[times >= window_start - 1e-12]
    return {
        "inclination_deg": float(np.degrees(model["alpha"])),
        "dt_s": dt,
        "mesh_m": model["mesh_m"],
        "stations": len(model["st_clear"]),
        "dofs": 2 * model["nf"],
        "wall_s": work["wall_s"],
        "newton_iterations": work["newton_iterations"],
        "newton_failures": work["newton_failures"],
        "window_s": [float(tw[0]), float(tw[-1])],
        "contact_steps": work["contact_steps"],
        "max_active_stations": work["max_active_stations"],
        "spans": spans,
        "contact_severity_n": float(sum(s["mean_force_n"] for s in spans)),
        "static_force_n": float(series.fs_span.sum()),
        "vibration_severity_n": float(sum(s["vibration_severity_n"] for s in spans)),
        "static_newton_iterations": work["static_newton_iterations"],
        "static_residual_n": work["static_residual_n"],
        "series": {
            "t_s": times,
            "span_force_n": series.force,
            "span_vibration_n": series.vib,
            "span_max_r_m": series.rmax,
            "span_max_r_dynamic_m": series.rdyn,
        },
    }
