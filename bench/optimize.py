"""Benchmark of `bha optimize` on the shared case: wall time, designs simulated, IPOPT work.

Run: .venv/bin/python -m bench.optimize [REQUEST.json] [--evaluations N]
(default: the shared case's example request with its own options).
"""

from __future__ import annotations

import argparse
import json
from pathlib import Path

from documents.requests.optimize import OptimizeRequest
from model.examples import CASES_DIR
from optimizer.solve import optimize

REQUEST = CASES_DIR.parent / "requests" / "optimize-vertical-12in-vard.json"


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("request", nargs="?", type=Path, default=REQUEST)
    parser.add_argument("--evaluations", type=int, help="override options.max_evaluations")
    args = parser.parse_args()
    doc = json.loads(args.request.read_text())
    if args.evaluations:
        doc["options"]["max_evaluations"] = args.evaluations
    result = optimize(OptimizeRequest.model_validate(doc))
    print(f"status {result.status} ({result.message}), wall {result.wall_time_s:.1f} s")
    print(f"work {result.work}, IPOPT {result.iterations} iterations")
    print(
        f"severity baseline {result.baseline.contact_severity_n:.0f} N -> optimized "
        f"{result.optimized.contact_severity_n:.0f} N; objective {result.objective}; "
        f"design {result.design}"
    )
    if result.margins:
        binding = min(result.margins, key=lambda m: m.margin)
        print(f"binding margin of the request {binding}")


if __name__ == "__main__":  # the search's process pool spawns: guard the entry
    main()
