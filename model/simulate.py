"""Time integration of the reduced model with IDAS."""

from __future__ import annotations

import time
from dataclasses import dataclass

import numpy as np

from model.build import BuiltModel
from model.parameters import unpack


@dataclass(frozen=True)
class Trajectory:
    """Sampled response: times (s), coordinates q and rates qd (samples x n), solver stats."""

    success: bool
    message: str
    time_s: np.ndarray
    q: np.ndarray
    qd: np.ndarray
    steps: int
    rhs_evaluations: int
    wall_time_s: float
    compiled: bool  # the residual ran as compiled C (model.compiled)


def initial_state(model: BuiltModel, p: np.ndarray, reduced: dict) -> np.ndarray:
    """q(0): each span's first pinned-pinned shape in the v plane; at rest otherwise."""
    eq = model.equations
    x0 = np.zeros(2 * eq.coordinate_count)
    seed = float(unpack(model.layout, p)["initial_lateral_displacement_m"][0])
    start = eq.axial_count
    x0[start : start + eq.lateral_count] = seed * reduced["lateral_seed"].ravel()
    return x0


def integrate(
    model: BuiltModel,
    p: np.ndarray,
    duration_s: float,
    rate_hz: float,
    rtol: float,
    atol: float,
    x0: np.ndarray | None = None,
    max_steps: int = 200_000,
    prepared: tuple[np.ndarray, dict] | None = None,
):
    """Integrate from the static state; returns (Trajectory, packed data, reduced model).

    `prepared`: the (data, reduced) of p when the caller has them (model.data(p)).
    """
    data, reduced = model.data(p) if prepared is None else prepared
    if x0 is None:
        x0 = initial_state(model, p, reduced)
    samples = int(round(duration_s * rate_hz)) + 1
    integrator, compiled = model.integrator(
        float(duration_s), samples, float(rtol), float(atol), max_steps
    )
    n = model.equations.coordinate_count
    start = time.perf_counter()
    try:
        out = integrator(x0=x0, p=data)
        success, message = True, "integration finished"
        x = out["xf"].full().T
    except RuntimeError as exc:  # IDAS failure: a status, not an exception
        success, message = False, f"IDAS failed: {str(exc).splitlines()[-1]}"
        x = np.full((samples, 2 * n), np.nan)
    wall = time.perf_counter() - start
    stats = integrator.stats()
    traj = Trajectory(
        success=success and bool(stats.get("success", True)),
        message=message,
        time_s=np.linspace(0.0, duration_s, samples),
        q=x[:, :n],
        qd=x[:, n:],
        steps=int(stats.get("nsteps", 0)),
        rhs_evaluations=int(stats.get("nfevals", 0)),
        wall_time_s=wall,
        compiled=compiled,
    )
    return traj, data, reduced
