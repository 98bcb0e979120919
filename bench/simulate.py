"""Benchmark of `bha simulate`: symbolic build versus integration (10 s simulated).

Run: .venv/bin/python -m bench.simulate  (prints a table; --repeat N for more runs)
"""

from __future__ import annotations

import argparse
import time

from model.analysis import run_simulation
from model.build import built_model
from model.examples import example_case, with_simulation


def _row(label: str, case, repeat: int) -> str:
    start = time.perf_counter()
    built_model(case)  # first use builds the symbolic model (cached afterwards)
    build = time.perf_counter() - start
    best = None
    for _ in range(repeat):
        start = time.perf_counter()
        result, _ = run_simulation(case)
        total = time.perf_counter() - start
        if best is None or total < best[0]:
            best = (total, result)
    total, result = best
    s = result.stats
    return (
        f"| {label} | {s['generalized_coordinates']} | {build:.2f} | {s['reduce_s']:.3f} | "
        f"{s['integrate_s']:.2f} | {s['steps']} | {s['residual_evaluations']} | {total:.2f} | "
        f"{result.contact_severity_n:.0f} |"
    )


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--repeat", type=int, default=3)
    args = parser.parse_args()
    case = example_case()
    print(
        "| case | coordinates | build s | reduce s | integrate s | steps | residuals | "
        "simulate s (warm) | severity N |"
    )
    print("|---|---|---|---|---|---|---|---|---|")
    print(_row("reference, defaults", case, args.repeat))
    print(
        _row(
            "reference, 4 + 4 modes",
            with_simulation(case, axial_modes=4, lateral_modes=4),
            args.repeat,
        )
    )


if __name__ == "__main__":
    main()
