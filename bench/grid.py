"""The optimizer against a coarse grid search over the same variables and constraints.

For each request: `optimize` (its result verified by a full simulation), then every point
of a grid of `--points` values per variable (the full product), each judged by its own
full simulation at the case's resolution: contact severity, the resonance margins and
support spacing (the design problem's own definitions, either side of every excitation),
and the bit-force amplitude floor. Prints the grid's best feasible severity against the
optimizer's, and whether the optimizer is within 2 % of it.

The grid is even in the optimizer's unit coordinates (log-spaced for the shock-sub
stiffness). Run: .venv/bin/python -m bench.grid [REQUEST.json ...] [--points N] [--starts N]
     [--iterations N] [-o FILE]   (default: the three requests in examples/requests)
"""

from __future__ import annotations

import argparse
import itertools
import json
import time
from pathlib import Path

import numpy as np

from model.analysis import run_simulation
from model.build import built_model, case_parameters
from model.examples import CASES_DIR
from model.schema import CaseError
from optimizer.design import design_case, design_variables
from optimizer.problem import build_problem
from optimizer.request import OptimizeRequest
from optimizer.solve import constraint_slack, design_model_case, optimize

REQUESTS = sorted((CASES_DIR.parent / "requests").glob("optimize-*.json"))
TOLERANCE = 0.02  # the optimizer may trail the grid's best by this fraction


def grid_search(request: OptimizeRequest, points: int) -> dict:
    """Best feasible design of a full-product grid, each point fully simulated."""
    model = built_model(design_model_case(request))
    p0 = case_parameters(request.case, model)
    variables = design_variables(request, model, p0)
    problem = build_problem(model, request, p0, variables)
    cons = request.constraints
    axes = [[v.physical(z) for z in np.linspace(0, 1, points)] for v in variables]
    best, feasible, start = None, 0, time.perf_counter()
    for x in itertools.product(*axes):
        if constraint_slack(problem, np.array(x), cons) < 0:  # margins or spacing missed
            continue
        try:
            run, _ = run_simulation(design_case(request.case, model, variables, x))
        except CaseError:  # a design that buckles under the weight on bit
            continue
        if run.contact_severity_n is None:
            continue
        floor = cons.min_bit_dynamic_amplitude_n or 0.0
        if run.bit_force.dynamic_amplitude_n < floor:
            continue
        feasible += 1
        if best is None or run.contact_severity_n < best["severity_n"]:
            best = {"x": [float(v) for v in x], "severity_n": run.contact_severity_n}
    return {
        "size": points ** len(variables),
        "feasible": feasible,
        "best": best,
        "wall_time_s": time.perf_counter() - start,
    }


def compare(path: Path, points: int, starts: int | None, iterations: int | None) -> dict:
    doc = json.loads(path.read_text())
    if starts:
        doc["options"]["starts"] = starts
    if iterations:
        doc["options"]["max_iterations"] = iterations
    request = OptimizeRequest.model_validate(doc)
    result = optimize(request)
    grid = grid_search(request, points)
    baseline = result.baseline["contact_severity_n"]
    optimized = result.optimized["contact_severity_n"]
    best = grid["best"]["severity_n"] if grid["best"] else None
    return {
        "request": path.name,
        "status": result.status,
        "message": result.message,
        "binding_margin": min(result.margins, key=lambda m: m["margin"], default=None),
        "baseline_severity_n": baseline,
        "optimized_severity_n": optimized,
        "design": result.design,
        "optimizer_wall_time_s": result.wall_time_s,
        "work": result.work,
        "grid": grid,
        "within_tolerance": best is None or optimized <= best * (1 + TOLERANCE) + 1e-9,
    }


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("requests", nargs="*", type=Path, default=REQUESTS)
    parser.add_argument("--points", type=int, default=5, help="grid values per variable")
    parser.add_argument("--starts", type=int, help="override the request's starts")
    parser.add_argument("--iterations", type=int, help="override the request's max_iterations")
    parser.add_argument("-o", "--output", type=Path, help="write every comparison as JSON")
    args = parser.parse_args()
    rows = []
    for path in args.requests:
        row = compare(path, args.points, args.starts, args.iterations)
        rows.append(row)
        g = row["grid"]
        best = g["best"]["severity_n"] if g["best"] else float("nan")
        print(
            f"{row['request']}: {row['status']} ({row['message']}), severity "
            f"{row['baseline_severity_n']:.0f} N "
            f"-> {row['optimized_severity_n']:.1f} N in {row['optimizer_wall_time_s']:.0f} s "
            f"({row['work']}); grid {g['size']} points ({g['feasible']} feasible) best "
            f"{best:.1f} N in {g['wall_time_s']:.0f} s; within 2 %: {row['within_tolerance']}",
            flush=True,
        )
    if args.output:
        args.output.write_text(json.dumps(rows, indent=2))


if __name__ == "__main__":
    main()
