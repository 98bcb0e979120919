"""The inclined hold request against what a user would do instead: a 1-D grid of stabilizer 1.

`examples/requests/optimize-inclined-12in-hold.json` (the shared BHA at 30 degrees, asked to
hold angle, |bit side force| <= 500 N, while the vibration severity is minimised): every
grid position of stabilizer 1 (shock sub and VARD at the baseline) simulated in full on the
process pool, with its bit side force, vibration and contact severity and its standing
against the request's constraints (the optimizer's own reduced-model check); then, with
`--optimize`, `bha optimize` of the request itself, side by side.

Run: .venv/bin/python -m bench.hold [--step 0.25] [--optimize]
"""

from __future__ import annotations

import argparse
import json

import numpy as np

from documents.requests.optimize import OptimizeRequest
from model.build import built_model
from model.windows import placed_case_parameters
from optimizer.design import design_case, design_variables
from optimizer.evaluate import simulate_design
from optimizer.feasibility import FEASIBLE, standing
from optimizer.problem import build_problem
from optimizer.solve import design_model_case, optimize
from sweeps.executors import LocalPool

REQUEST = "examples/requests/optimize-inclined-12in-hold.json"


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--start", type=float, default=26.0, help="first position, m")
    parser.add_argument("--stop", type=float, default=30.0, help="last position, m")
    parser.add_argument("--step", type=float, default=0.25, help="grid step, m")
    parser.add_argument("--optimize", action="store_true", help="run bha optimize too")
    args = parser.parse_args()
    request = OptimizeRequest.model_validate(json.loads(open(REQUEST).read()))
    model = built_model(design_model_case(request))
    p0 = placed_case_parameters(request.case)
    variables = design_variables(request, model, p0)
    problem = build_problem(model, request, p0, variables)
    baseline = np.array([v.baseline for v in variables])
    positions = np.arange(args.start, args.stop + 1e-9, args.step)
    designs = [np.append(baseline[:-1], position) for position in positions]
    cases = [(design_case(request.case, model, variables, x).model_dump(),) for x in designs]
    runs: list = [None] * len(cases)
    with LocalPool() as pool:
        for index, run in pool.run(simulate_design, cases):
            runs[index] = run
    print("| stabilizer 1 m | bit side force N | vibration N | contact N | constraints met |")
    print("|---|---|---|---|---|")
    best = None
    for x, run in zip(designs, runs, strict=True):
        met = standing(problem, x)[0] >= -FEASIBLE
        side = run.static.supports[0].side_force_n
        print(
            f"| {x[-1]:.2f} | {side:.0f} | {run.vibration_severity_n:.0f} | "
            f"{run.contact_severity_n:.0f} | {met} |"
        )
        if met and (best is None or run.vibration_severity_n < best[1]):
            best = (x[-1], run.vibration_severity_n)
    print(f"grid: {len(designs)} simulations, best meeting the constraints: {best}")
    if args.optimize:
        result = optimize(request)
        print(
            f"optimizer: {result.status}, {result.work.simulations} simulations, "
            f"{result.wall_time_s:.0f} s, design {result.design}, "
            f"vibration {result.optimized.vibration_severity_n:.0f} N"
        )


if __name__ == "__main__":
    main()
