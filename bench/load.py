"""Load benchmark of the HTTP service: concurrent simulations while optimizations queue.

A real uvicorn on loopback (fresh SQLite file). It submits ``--jobs`` distinct optimization
requests (they queue behind the job workers), then fires ``--calls`` simulate requests of
the shared case at once, and waits for every job. Reports simulate throughput and latency
percentiles, and every job's queue wait, run time and final status.

Run: .venv/bin/python -m bench.load [--calls 50] [--jobs 10] [--analysis-processes 2]
     [--job-workers 1] [--full-optimizations]
(default optimizations: the 1 s shock-sub request of the service tests, seconds each;
--full-optimizations uses the example request, minutes each.)
"""

from __future__ import annotations

import argparse
import asyncio
import json
import tempfile
import time
from datetime import datetime
from pathlib import Path

import httpx
import numpy as np

from model.examples import CASES_DIR
from optimizer.examples import optimize_request
from service.local import Server

SHARED_CASE = CASES_DIR / "vertical-12in-vard.json"
FULL_REQUEST = CASES_DIR.parent / "requests" / "optimize-vertical-12in-vard.json"


def _optimizations(count: int, full: bool) -> list[dict]:
    """``count`` distinct requests (the seed differs, so none is answered from the cache)."""
    docs = []
    for seed in range(count):
        doc = json.loads(FULL_REQUEST.read_text()) if full else optimize_request(2, seed)
        doc["options"]["seed"] = seed
        docs.append(doc)
    return docs


async def _simulate_all(base: str, case: dict, calls: int) -> tuple[list[float], list[int], float]:
    async with httpx.AsyncClient(base_url=base, timeout=600.0) as client:

        async def one() -> tuple[float, int]:
            start = time.perf_counter()
            response = await client.post("/v1/simulate", json=case)
            return time.perf_counter() - start, response.status_code

        start = time.perf_counter()
        outcomes = await asyncio.gather(*(one() for _ in range(calls)))
        wall = time.perf_counter() - start
    return [o[0] for o in outcomes], [o[1] for o in outcomes], wall


def _seconds(later: str, earlier: str) -> float:
    parse = datetime.fromisoformat
    return (parse(later) - parse(earlier)).total_seconds()


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--calls", type=int, default=50, help="concurrent simulate requests")
    parser.add_argument("--jobs", type=int, default=10, help="queued optimizations")
    parser.add_argument("--analysis-processes", type=int, default=2)
    parser.add_argument("--job-workers", type=int, default=1)
    parser.add_argument("--full-optimizations", action="store_true")
    args = parser.parse_args()
    with tempfile.TemporaryDirectory() as tmp:
        server = Server(
            Path(tmp) / "bha.db",
            Path(tmp) / "server.log",
            BHA_WORKERS=str(args.job_workers),
            BHA_ANALYSIS_PROCESSES=str(args.analysis_processes),
            BHA_MAX_QUEUED_JOBS=str(max(100, args.jobs)),
        )
        try:
            submitted = time.perf_counter()
            job_ids = []
            for doc in _optimizations(args.jobs, args.full_optimizations):
                status, _, job = server.call("POST", "/v1/optimize", doc)
                assert status == 202, job
                job_ids.append(job["id"])
            case = json.loads(SHARED_CASE.read_text())
            latencies, codes, wall = asyncio.run(_simulate_all(server.base, case, args.calls))
            finished = ("succeeded", "failed", "cancelled")
            jobs = [server.wait(i, set(finished), timeout_s=7200) for i in job_ids]
            jobs_wall = time.perf_counter() - submitted
        finally:
            server.stop()
    lat = np.array(latencies)
    ok = codes.count(200)
    print(
        f"simulate: {args.calls} concurrent calls of the shared case, "
        f"{args.analysis_processes} analysis processes, {args.jobs} optimizations queued"
    )
    print(
        f"  {ok}/{args.calls} answered 200 in {wall:.1f} s: {ok / wall:.2f} simulations/s; "
        f"latency p50 {np.percentile(lat, 50):.1f} s, p95 {np.percentile(lat, 95):.1f} s, "
        f"max {lat.max():.1f} s"
    )
    if not jobs:
        return
    statuses = [j["status"] for j in jobs]
    waits = [_seconds(j["started_at"], j["created_at"]) for j in jobs if j["started_at"]]
    runs = [_seconds(j["finished_at"], j["started_at"]) for j in jobs if j["started_at"]]
    print(
        f"optimizations: {statuses.count('succeeded')}/{len(jobs)} succeeded "
        f"({', '.join(sorted(set(statuses)))}), all finished in {jobs_wall:.1f} s "
        f"with {args.job_workers} job worker(s): {60 * len(jobs) / jobs_wall:.1f} jobs/min; "
        f"queue wait max {max(waits):.1f} s, run time median {np.median(runs):.1f} s"
    )


if __name__ == "__main__":
    main()
