"""Regenerate the committed example reports of the shared case (examples/reports/).

Run: .venv/bin/python scripts/make_example_reports.py [--skip-optimization]
Simulates the shared case, runs its example optimization (about 1.5 minutes alone on
2 cores) and its rpm x WOB map (examples/requests/sweep-vertical-12in-vard-map.json, 32
points, under a minute), then writes each result's HTML and PDF report.
"""

from __future__ import annotations

import argparse
import json
from pathlib import Path

from documents.requests.optimize import OptimizeRequest
from documents.requests.sweep import SweepRequest
from model.analysis import run_simulation
from model.examples import CASES_DIR, example_case
from optimizer.solve import optimize
from reports import render_html, render_pdf
from sweeps.run import run_sweep

OUT = Path(__file__).resolve().parent.parent / "examples" / "reports"
REQUEST = CASES_DIR.parent / "requests" / "optimize-vertical-12in-vard.json"
MAP = CASES_DIR.parent / "requests" / "sweep-vertical-12in-vard-map.json"


def _write(name: str, result: dict) -> None:
    (OUT / f"{name}.html").write_text(render_html(result))
    (OUT / f"{name}.pdf").write_bytes(render_pdf(result))
    sizes = ", ".join(f"{p.name} {p.stat().st_size / 1e3:.0f} kB" for p in OUT.glob(f"{name}.*"))
    print(sizes)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--skip-optimization", action="store_true")
    args = parser.parse_args()
    OUT.mkdir(exist_ok=True)
    result, _ = run_simulation(example_case())
    _write("vertical-12in-vard-simulation", result.to_dict())
    sweep = SweepRequest.model_validate(json.loads(MAP.read_text()))
    _write("vertical-12in-vard-map", run_sweep(sweep).to_dict())
    if not args.skip_optimization:
        request = OptimizeRequest.model_validate(json.loads(REQUEST.read_text()))
        _write("vertical-12in-vard-optimization", optimize(request).to_dict())


if __name__ == "__main__":
    main()
