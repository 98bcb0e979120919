"""The soak benchmark (bench/soak.py) for 20 s: four clients, one abusive, on a real
uvicorn. Nothing lost, no unexpected 5xx, no answer across clients, and the figures it
reports: latency percentiles and each kind of process's peak memory.

Memory must plateau over the benchmark's 30 minutes; 20 s hold mostly the start (the models
being built, the first jobs and reports: here about 60 jobs accepted, 37 finished, every
kind of process started), so here each process is only bounded at 2 GiB, and the plateau
left to `python -m bench.soak`."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]


def test_a_short_soak_loses_nothing(tmp_path):
    path = tmp_path / "soak.json"
    run = subprocess.run(
        [sys.executable, "-m", "bench.soak", "--duration-s", "20", "--json", str(path)],
        cwd=ROOT,
        capture_output=True,
        text=True,
        timeout=900,
    )
    code = run.returncode
    assert path.exists(), run.stderr[-4000:]
    summary = json.loads(path.read_text())
    jobs = summary["jobs"]
    assert jobs["accepted"] > 0 and jobs["lost"] == 0, jobs
    assert summary["unexpected_5xx"] == [] and summary["transport_errors"] == []
    assert summary["crossed_clients"] == []
    assert code == 0
    latency = summary["latency_ms"]
    assert {"simulate", "modes", "job"} <= set(latency), latency
    assert all(0 < row["p50_ms"] <= row["p95_ms"] <= row["max_ms"] for row in latency.values())
    rss = summary["rss_mib"]
    assert {"api", "worker", "analysis", "job"} <= set(rss), rss  # the service names them
    assert all(0 < row["peak_mib"] < 2048 for row in rss.values()), rss
