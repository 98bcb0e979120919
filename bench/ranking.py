"""How the optimizer's free-path severity ranks designs against the full simulation's severity.

Sweeps one stabilizer of the shared case through its design range and prints, per
position, the free-path severity S (the objective's quantity, optimizer/problem.py) and the
contact severity of the full simulation; then whether both find the same contact-free
designs, and Spearman's rank correlation over all positions and over the contact ones.

Run: .venv/bin/python -m bench.ranking [--stabilizer I] [--positions 13,15,...]
"""

from __future__ import annotations

import argparse
import json

import numpy as np
from scipy.stats import spearmanr

from bench.optimize import REQUEST
from model.analysis import run_simulation
from model.build import built_model, case_parameters
from optimizer.design import design_case, design_variables
from optimizer.problem import build_problem
from optimizer.request import OptimizeRequest
from optimizer.solve import design_model_case

POSITIONS = "13,15,16,16.5,17,17.6,18,18.5,19,20,22"


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--stabilizer", type=int, default=1)
    parser.add_argument("--positions", default=POSITIONS, help="centre heights, m")
    args = parser.parse_args()
    doc = json.loads(REQUEST.read_text())
    doc["variables"] = {
        "stabilizer_positions_m": [{"stabilizer": args.stabilizer, "min": 1, "max": 100}]
    }
    request = OptimizeRequest.model_validate(doc)
    model = built_model(design_model_case(request))
    p0 = case_parameters(request.case, model)
    variables = design_variables(request, model, p0)
    problem = build_problem(model, request, p0, variables)
    free, true = [], []
    print("position_m  free_path_severity_n  contact_severity_n")
    for position in (float(s) for s in args.positions.split(",")):
        free.append(float(problem.response(x=[position])["severity"]))
        run, _ = run_simulation(design_case(request.case, model, variables, [position]))
        true.append(run.contact_severity_n)
        print(f"{position:10.2f}  {free[-1]:20.4g}  {true[-1]:18.1f}", flush=True)
    free_a, true_a = np.array(free), np.array(true)
    same = bool(np.array_equal(free_a > 0, true_a > 0))
    contact = true_a > 0
    print(f"same contact-free designs: {same}")
    print(f"Spearman, all positions: {spearmanr(free_a, true_a).statistic:.2f}")
    if contact.sum() > 2:
        rho = spearmanr(free_a[contact], true_a[contact]).statistic
        print(f"Spearman, contact only: {rho:.2f}")


if __name__ == "__main__":
    main()
