"""Sweep benchmark: an N x N rotary-speed x WOB map of the shared case on each executor.

Serial (this process), the local process pool and Dask distributed with two local
workers (a LocalCluster on loopback), the same points on each; reports points per second,
the parallel efficiency against serial, and that every executor gives the serial results.

Run: .venv/bin/python -m bench.sweep [--size 20] [--workers 2] [--executors serial,pool,dask]
(20 x 20 = 400 simulations of 10 s: about 10 minutes serial on this machine.)
"""

from __future__ import annotations

import argparse

import numpy as np

from documents.requests.sweep import SweepRequest
from model.examples import example_case
from sweeps.executors import DaskCluster, LocalPool, Serial
from sweeps.run import run_sweep


def _request(size: int) -> SweepRequest:
    grid = {
        "rotary_speed_rpm": np.linspace(30.0, 90.0, size).round(3).tolist(),
        "weight_on_bit_n": np.linspace(40e3, 240e3, size).round(1).tolist(),
    }
    return SweepRequest(case=example_case(), grid=grid)


def _numbers(result: dict) -> list:
    return [(p["contact_severity_n"], p["binding_margin"]) for p in result["points"]]


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--size", type=int, default=20, help="grid points per axis")
    parser.add_argument("--workers", type=int, default=2, help="pool and Dask workers")
    parser.add_argument("--executors", default="serial,pool,dask")
    args = parser.parse_args()
    request = _request(args.size)
    names = args.executors.split(",")
    results = {}
    for name in names:
        if name == "serial":
            results[name] = run_sweep(request, Serial()).to_dict()
        elif name == "pool":
            results[name] = run_sweep(request, LocalPool(workers=args.workers)).to_dict()
        else:
            from distributed import LocalCluster

            with LocalCluster(
                n_workers=args.workers,
                threads_per_worker=1,
                host="127.0.0.1",
                dashboard_address=None,
            ) as cluster:
                results[name] = run_sweep(request, DaskCluster(cluster.scheduler_address)).to_dict()
    points = args.size**2
    base = results.get("serial")
    print(f"{args.size} x {args.size} map of the shared case ({points} simulations of 10 s)")
    print("| executor | workers | wall s | points/s | efficiency | same as serial |")
    print("|---|---|---|---|---|---|")
    for name, result in results.items():
        work = result["work"]
        rate = points / work["wall_time_s"]
        if base is None:
            efficiency, same = "n/a", "n/a"
        else:
            speedup = base["work"]["wall_time_s"] / work["wall_time_s"]
            efficiency = f"{speedup / work['workers']:.2f}"
            same = "yes" if _numbers(result) == _numbers(base) else "NO"
        print(
            f"| {name} | {work['workers']} | {work['wall_time_s']:.1f} | {rate:.2f} | "
            f"{efficiency} | {same} |"
        )
    first = next(iter(results.values()))
    severity = np.array([p["contact_severity_n"] or 0.0 for p in first["points"]])
    print(f"points in contact: {(severity > 0).sum()} of {points}; worst {severity.max():.0f} N")


if __name__ == "__main__":
    main()
