"""Benchmark of `bha simulate`: interpreted against compiled model, side by side (10 s simulated).

In this process: the symbolic build, the one-time compile, the static solve, the static
block after it (the bit tilt's state in the whole Ritz space and span 0's solve) and the best
of `--repeat` warm simulations per case and model, for the shared case vertical and at
30 degrees (with and without the initial displacement). Then the whole `bha simulate`
process of the shared case: interpreted (BHA_COMPILE=off), on a warm compiled cache, and
as a new structure (an empty cache: the build, the compile and the simulation in one run).

Run: .venv/bin/python -m bench.simulate  (prints two tables; --repeat N for more runs)
"""

from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path

from model import build
from model.analysis import run_simulation
from model.compile_options import CompileOptions
from model.examples import example_case, with_simulation

ROOT = Path(__file__).resolve().parents[1]
CASE = ROOT / "examples" / "cases" / "vertical-12in-vard.json"


def _row(label: str, case, mode: str, repeat: int, cache: Path) -> str:
    build.compile_models(CompileOptions(mode, cache))
    build._BUILT.clear()  # a model of its own per mode
    start = time.perf_counter()
    model = build.built_model(case)
    built = time.perf_counter() - start
    start = time.perf_counter()
    model.compiled_residual()  # mode wait: compiles (or loads) here
    compile_s = time.perf_counter() - start
    best = None
    for _ in range(repeat):
        start = time.perf_counter()
        result, _ = run_simulation(case)
        total = time.perf_counter() - start
        if best is None or total < best[0]:
            best = (total, result)
    total, result = best
    s = result.stats
    kind = "compiled" if s["compiled"] else "interpreted"
    return (
        f"| {label} | {kind} | {s['generalized_coordinates']} | {built:.2f} | "
        f"{compile_s:.2f} | {s['static_s']:.3f} | {s['static_outputs_s']:.3f} | "
        f"{s['integrate_s']:.3f} | {s['steps']} | "
        f"{total:.3f} | {result.contact_severity_n:.1f} | {result.vibration_severity_n:.1f} |"
    )


def _process_s(env: dict, repeat: int) -> tuple[float, bool]:
    """Best wall time of a whole `bha simulate` process of the shared case, and whether
    its simulation ran compiled."""
    best = float("inf")
    with tempfile.TemporaryDirectory() as tmp:
        for _ in range(repeat):
            start = time.perf_counter()
            subprocess.run(
                [sys.executable, "-m", "service.cli", "simulate", str(CASE), "-o", f"{tmp}/r.json"],
                check=True,
                env={**os.environ, **env},
                cwd=ROOT,
            )
            best = min(best, time.perf_counter() - start)
            compiled = json.loads(Path(tmp, "r.json").read_text())["stats"]["compiled"]
    return best, compiled


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--repeat", type=int, default=3)
    args = parser.parse_args()
    with tempfile.TemporaryDirectory() as cache:
        os.environ["BHA_CACHE_DIR"] = cache  # the `bha simulate` processes' below
        case = example_case()
        inclined = example_case("inclined-12in-30deg")
        cases = (
            ("reference, defaults (8 + 16)", case),
            ("reference, 4 + 4", with_simulation(case, axial_modes=4, lateral_modes=4)),
            ("inclined 30 deg (examples/cases)", inclined),
            (
                "inclined 30 deg, explicit 1 mm initial displacement",
                with_simulation(inclined, initial_lateral_displacement_m=0.001),
            ),
        )
        print(
            "| case | model | coordinates | build s | compile s | static s | static block s | "
            "integrate s | steps | simulate s (warm) | contact severity N | vibration severity N |"
        )
        print("|---|---|---|---|---|---|---|---|---|---|---|---|")
        for label, c in cases:
            for mode in ("off", "wait"):
                print(_row(label, c, mode, args.repeat, Path(cache)), flush=True)
        print("\n| `bha simulate` process, shared case | wall s | ran compiled |\n|---|---|---|")
        interpreted = _process_s({"BHA_COMPILE": "off"}, args.repeat)
        print("| interpreted (BHA_COMPILE=off) | {:.2f} | {} |".format(*interpreted), flush=True)
        warm = _process_s({"BHA_COMPILE": "background"}, args.repeat)  # the entry is cached
        print("| compiled, warm cache | {:.2f} | {} |".format(*warm), flush=True)
    fresh = []
    for _ in range(args.repeat):
        with tempfile.TemporaryDirectory() as empty:
            fresh.append(_process_s({"BHA_COMPILE": "wait", "BHA_CACHE_DIR": empty}, 1))
    print(
        "| new structure (empty cache: build, compile, simulate) | {:.2f} | {} |".format(
            *min(fresh)
        )
    )


if __name__ == "__main__":
    main()
