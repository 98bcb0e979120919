"""The optimizer against a brute-force grid search over the same variables and constraints.

For each request, one after the other in one run, each on the same process pool of every
core: `optimize`, then every point of a grid of `--points` values per variable (the full
product) that meets the margins and spacing on the reduced model (the optimizer's own
definitions, either side of every excitation), each judged by its own full simulation at
the case's resolution (contact severity, the bit-force amplitude floor). Prints both
severities, their ratio, both wall times, whether the optimizer is within 2 % of the grid's
best, and the rank correlation (Spearman) of the optimizer's final surrogate against the
grid's full simulations over the grid points in contact (held out: the surrogate never saw
them).

The grid is even in the optimizer's unit coordinates (log-spaced for the shock-sub
stiffness). Run: .venv/bin/python -m bench.grid [REQUEST.json ...] [--points N] [-o FILE]
(default: the requests of bench/requests, where no design in the box is free of contact;
`examples/requests/optimize-*.json` are the ones where contact can be removed).
"""

from __future__ import annotations

import argparse
import itertools
import json
import time
from pathlib import Path

import numpy as np
from scipy.stats import spearmanr

from documents.requests.optimize import OptimizeRequest
from model.build import built_model, case_parameters
from model.windows import placed_case_parameters
from optimizer.design import design_case, design_variables, design_vector
from optimizer.evaluate import simulate_design
from optimizer.feasibility import slack
from optimizer.problem import build_problem
from optimizer.search import fit_severities
from optimizer.solve import design_model_case, optimize
from sweeps.executors import LocalPool

REQUESTS = sorted((Path(__file__).parent / "requests").glob("contact-*.json"))
TOLERANCE = 0.02  # the optimizer may trail the grid's best by this fraction


def grid_designs(request: OptimizeRequest, points: int) -> tuple[int, list[dict]]:
    """The full-product grid's size, and its points that meet the margins and spacing on
    the reduced model: unit coordinates `z`, physical design `x` and design case `case`."""
    model = built_model(design_model_case(request))
    p0 = placed_case_parameters(request.case)
    variables = design_variables(request, model, p0)
    problem = build_problem(model, request, p0, variables)
    units = list(itertools.product(*[np.linspace(0, 1, points)] * len(variables)))
    xs = [np.array([v.physical(z) for v, z in zip(variables, u, strict=True)]) for u in units]
    return len(units), [
        {"z": list(u), "x": x, "case": design_case(request.case, model, variables, x)}
        for u, x in zip(units, xs, strict=True)
        if slack(problem, x) >= 0  # margins and spacing
    ]


def grid_search(request: OptimizeRequest, points: int, pool: LocalPool) -> dict:
    """Best feasible design of a full-product grid, each point fully simulated on the pool."""
    start = time.perf_counter()
    size, met = grid_designs(request, points)
    tasks = [(m["case"].model_dump(),) for m in met]
    floor = request.constraints.min_bit_dynamic_amplitude_n or 0.0
    rows = []
    for k, run in pool.run(simulate_design, tasks):
        if isinstance(run, str) or run.contact_severity_n is None:  # buckles, or IDAS failed
            continue
        if run.bit_force.dynamic_amplitude_n < floor:
            continue
        rows.append(
            {"z": met[k]["z"], "x": met[k]["x"].tolist(), "severity_n": run.contact_severity_n}
        )
    best = min(rows, key=lambda r: r["severity_n"], default=None)
    return {
        "size": size,
        "simulated": len(tasks),
        "feasible": len(rows),
        "best": best,
        "points": rows,
        "wall_time_s": time.perf_counter() - start,
    }


def surrogate_ranking(result, grid: dict, request: OptimizeRequest) -> float | None:
    """Spearman of the surrogate fitted to the optimizer's evaluations (as its last round
    fits it) against the grid's full simulations, over the grid points in contact."""
    model = built_model(design_model_case(request))
    variables = design_variables(request, model, case_parameters(request.case, model))
    fitted = [e for e in result.evaluations if e.objective_n is not None and e.in_box]
    designs = [design_vector(variables, e.design) for e in fitted]
    z = [[v.unit(x) for v, x in zip(variables, d, strict=True)] for d in designs]
    gp = fit_severities(np.array(z), np.array([e.objective_n for e in fitted]))  # as the search
    contact = [r for r in grid["points"] if r["severity_n"] > 0]
    if len(contact) < 3:
        return None
    predicted = [gp.predict(np.array(r["z"]))[0] for r in contact]
    return float(spearmanr(predicted, [r["severity_n"] for r in contact]).statistic)


def versus(optimized: float | None, best: float | None) -> dict:
    """The optimizer's severity over the grid's best (1 when both are free of contact) and
    whether it is within TOLERANCE of it; None for each when either is missing."""
    if optimized is None or best is None:
        return {"ratio": None, "within_tolerance": None}
    ratio = optimized / best if best > 0 else (1.0 if optimized == 0 else None)
    return {"ratio": ratio, "within_tolerance": optimized <= best * (1 + TOLERANCE) + 1e-9}


def compare(path: Path, points: int, pool: LocalPool) -> dict:
    request = OptimizeRequest.model_validate(json.loads(path.read_text()))
    result = optimize(request, executor=pool)
    grid = grid_search(request, points, pool)
    baseline = result.baseline.contact_severity_n
    optimized = result.optimized.contact_severity_n
    best = grid["best"]["severity_n"] if grid["best"] else None
    return {
        "request": path.name,
        "status": result.status,
        "message": result.message,
        "binding_margin": min(
            (m.to_dict() for m in result.margins), key=lambda m: m["margin"], default=None
        ),
        "baseline_severity_n": baseline,
        "optimized_severity_n": optimized,
        "design": result.design.to_dict(),
        "optimizer_wall_time_s": result.wall_time_s,
        "work": result.work.to_dict(),
        "grid": grid,
        **versus(optimized, best),
        "surrogate_spearman_in_contact": surrogate_ranking(result, grid, request),
    }


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("requests", nargs="*", type=Path, default=REQUESTS)
    parser.add_argument("--points", type=int, default=5, help="grid values per variable")
    parser.add_argument("-o", "--output", type=Path, help="write every comparison as JSON")
    args = parser.parse_args()
    rows = []
    with LocalPool() as pool:
        for path in args.requests:
            row = compare(path, args.points, pool)
            rows.append(row)
            g = row["grid"]
            best = g["best"]["severity_n"] if g["best"] else float("nan")
            rho = row["surrogate_spearman_in_contact"]
            print(
                f"{row['request']}: {row['status']} ({row['message']}), severity "
                f"{row['baseline_severity_n']:.0f} N -> {row['optimized_severity_n']:.1f} N in "
                f"{row['optimizer_wall_time_s']:.0f} s ({row['work']}); grid {g['size']} points "
                f"({g['simulated']} simulated, {g['feasible']} feasible) best {best:.1f} N in "
                f"{g['wall_time_s']:.0f} s; ratio {row['ratio']}; within 2 %: "
                f"{row['within_tolerance']}; surrogate Spearman in contact {rho}",
                flush=True,
            )
    if args.output:
        args.output.write_text(json.dumps(rows, indent=2))


if __name__ == "__main__":
    main()
