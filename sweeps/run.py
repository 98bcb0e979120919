"""A sweep: every point evaluated on an executor, gathered in order, with the sample's
statistics (contact severity, and vibration severity under `vibration_` keys)."""

from __future__ import annotations

import time
from collections.abc import Callable

import numpy as np

from sweeps.evaluate import evaluate
from sweeps.executors import Executor, executor_from_env
from sweeps.points import grid_axes, points
from sweeps.request import SweepRequest


def statistics(severities: list[float | None]) -> dict:
    """Mean, p50, p90 and worst contact severity (N) of the points that simulated."""
    values = np.array([s for s in severities if s is not None], dtype=float)
    if values.size == 0:
        return {
            "count": 0,
            "failed": len(severities),
            "mean_n": None,
            "p50_n": None,
            "p90_n": None,
            "worst_n": None,
        }
    return {
        "count": int(values.size),
        "failed": len(severities) - int(values.size),
        "mean_n": float(values.mean()),
        "p50_n": float(np.percentile(values, 50)),
        "p90_n": float(np.percentile(values, 90)),
        "worst_n": float(values.max()),
    }


def vibration_statistics(severities: list[float | None]) -> dict:
    """Mean, p50, p90 and worst vibration severity (N), keyed `vibration_mean_n` and so on:
    in an inclined hole the contact severity includes the resting wall force, this does not."""
    stats = statistics(severities)
    return {f"vibration_{k}": stats[k] for k in ("mean_n", "p50_n", "p90_n", "worst_n")}


def run_sweep(
    request: SweepRequest,
    executor: Executor | None = None,
    progress: Callable[[int, int], None] | None = None,
) -> dict:
    """The sweep result: ``points`` in the request's order (grid product, then samples),
    the grid axes, the statistics of the sample (per grid point when both), work counters.

    ``progress(done, total)`` is called as points finish.
    """
    start = time.perf_counter()
    executor = executor_from_env() if executor is None else executor
    case = request.case.model_dump(mode="json")
    inputs = points(request)
    results: list[dict | None] = [None] * len(inputs)
    for done, (index, summary) in enumerate(executor.run(evaluate, [(case, p) for p in inputs])):
        results[index] = summary
        if progress is not None:
            progress(done + 1, len(inputs))
    doc = {
        "kind": "sweep",
        "case": request.case.name,
        "input": case,
        "grid": grid_axes(request),
        "samples": None if request.samples is None else request.samples.model_dump(mode="json"),
        "points": results,
        "statistics": None,
        "work": {
            "points": len(results),
            "invalid_or_failed": sum(not r["success"] for r in results),
            "executor": executor.name,
            "workers": executor.workers,
            "wall_time_s": time.perf_counter() - start,
        },
    }
    if request.samples is not None:
        per = request.samples.count
        groups = [results[i : i + per] for i in range(0, len(results), per)]
        doc["statistics"] = [
            {
                "grid_point": {k: v for k, v in g[0]["inputs"].items() if k in doc["grid"]},
                **statistics([r.get("contact_severity_n") for r in g]),
                **vibration_statistics([r.get("vibration_severity_n") for r in g]),
            }
            for g in groups
        ]
    return doc
