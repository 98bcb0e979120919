"""Time integration of the reduced model with IDAS."""

from __future__ import annotations

import time
from dataclasses import dataclass

import casadi as ca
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


def evaluate_into_arrays(function: ca.Function, **inputs: np.ndarray) -> tuple[dict, dict]:
    """Outputs of a CasADi function of dense inputs and outputs as numpy arrays (its memory
    buffer interface), and its stats; RuntimeError if it fails (IDAS). A call returning DM
    built the 10001 x 180 trajectory in 0.03 s and converted it in 0.06-0.15 s more: a
    fifth of an integration. Missing inputs are zeros."""
    buffer, run = function.buffer()
    arrays = []  # the buffer holds pointers only: keep the arrays alive
    for i in range(function.n_in()):
        value = inputs.get(function.name_in(i), np.zeros(function.numel_in(i)))
        arrays.append(np.ascontiguousarray(value, dtype=float).reshape(-1, order="F"))
        buffer.set_arg(i, memoryview(arrays[-1]))
    outputs = {}
    for i in range(function.n_out()):
        rows, cols = function.size_out(i)
        outputs[function.name_out(i)] = out = np.zeros((cols, rows))  # column-major storage
        buffer.set_res(i, memoryview(out.reshape(-1)))
    run()
    return {k: v.T for k, v in outputs.items()}, buffer.stats()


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
        out, stats = evaluate_into_arrays(integrator, x0=x0, p=data)
        success, message = True, "integration finished"
        x = out["xf"].T
    except RuntimeError as exc:  # IDAS failure: a status, not an exception
        success, message = False, f"IDAS failed: {str(exc).splitlines()[-1]}"
        x = np.full((samples, 2 * n), np.nan)
        stats = {}
    wall = time.perf_counter() - start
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
