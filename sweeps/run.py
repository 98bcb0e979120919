"""A sweep: every point evaluated on an executor, gathered in order, with the sample's
statistics (documents/results/statistics.py: contact severity, vibration severity under
`vibration_`)."""

from __future__ import annotations

import time
from collections.abc import Callable

from documents.requests.sweep import SweepRequest
from documents.results.statistics import grid_statistics
from documents.results.sweep import SweepResult
from model.build import worker_initializer
from sweeps.evaluate import evaluate
from sweeps.executors import Executor, LocalPool
from sweeps.points import grid_axes, points


def run_sweep(
    request: SweepRequest,
    executor: Executor | None = None,
    progress: Callable[[int, int], None] | None = None,
    deadline: float | None = None,
) -> SweepResult:
    """The sweep result: ``points`` in the request's order (grid product, then samples),
    the grid axes, the statistics of the sample (per grid point when both), work counters.

    The points run on ``executor``, by default a process pool of every core.
    ``progress(done, total)`` is called as points finish. The points not finished by
    ``deadline`` (time.monotonic(); default: the request's options.time_limit_s from now)
    are not run: status not_run, counted in work.not_run.
    """
    start = time.perf_counter()
    limit_s = request.options.time_limit_s
    if deadline is None and limit_s is not None:
        deadline = time.monotonic() + limit_s
    executor = LocalPool(initializer=worker_initializer()) if executor is None else executor
    case = request.case.model_dump(mode="json")
    inputs = points(request)
    results: list[dict | None] = [None] * len(inputs)
    tasks = [(case, p) for p in inputs]
    for done, (index, summary) in enumerate(executor.run(evaluate, tasks, deadline)):
        results[index] = summary
        if progress is not None:
            progress(done + 1, len(inputs))
    not_run = [i for i, r in enumerate(results) if r is None]
    for i in not_run:
        results[i] = _not_run(inputs[i])
    grid = grid_axes(request)
    samples = request.samples
    stats = None if samples is None else grid_statistics(grid, results, samples.count)
    return SweepResult(
        case=request.case.name,
        input=request.case,
        grid=grid,
        samples=request.samples,
        points=results,
        statistics=stats,
        work={
            "points": len(results),
            "invalid_or_failed": sum(not r["success"] for r in results),
            "not_run": len(not_run),
            "executor": executor.name,
            "workers": executor.workers,
            "wall_time_s": time.perf_counter() - start,
        },
    )


def _not_run(inputs: dict[str, float]) -> dict:
    """A point the sweep's time limit left out."""
    return {
        "inputs": inputs,
        "success": False,
        "status": "not_run",
        "error": "not run: the sweep reached its time limit first",
    }
