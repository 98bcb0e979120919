"""Benchmark of `bha optimize` on the shared case: wall time, simulations, gradients.

Run: .venv/bin/python -m bench.optimize [--iterations N] [--starts N]
(default: the example request's own options, 4 starts of up to 100 iterations).
"""

from __future__ import annotations

import argparse
import json

from model.examples import CASES_DIR
from optimizer.request import OptimizeRequest
from optimizer.solve import optimize

REQUEST = CASES_DIR.parent / "requests" / "optimize-vertical-12in-vard.json"


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--iterations", type=int, help="override the request's max_iterations")
    parser.add_argument("--starts", type=int, help="override the request's starts")
    args = parser.parse_args()
    doc = json.loads(REQUEST.read_text())
    if args.iterations:
        doc["options"]["max_iterations"] = args.iterations
    if args.starts:
        doc["options"]["starts"] = args.starts
    result = optimize(OptimizeRequest.model_validate(doc))
    w = result.work
    print(
        f"status {result.status} ({result.ipopt_status}), {result.iterations} iterations, "
        f"wall {result.wall_time_s:.1f} s"
    )
    print(
        f"objective evaluations {w['objective']}, gradients {w['gradient']}, "
        f"constraint evaluations {w['constraints']}, constraint Jacobians "
        f"{w['constraint_jacobian']}, full simulations {w['simulations']}"
    )
    print(
        f"severity baseline {result.baseline['contact_severity_n']:.0f} N -> optimized "
        f"{result.optimized['contact_severity_n']:.0f} N; design {result.design}"
    )
    if result.margins:
        binding = min(result.margins, key=lambda m: m["margin"])
        print(f"binding margin of the request {binding}")


if __name__ == "__main__":
    main()
