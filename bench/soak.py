"""Soak benchmark of the HTTP service: four named clients for a long while, one abusive.

A real uvicorn on loopback (fresh SQLite file, tokens for alice, bob, carol and mallory).
Three well-behaved clients mix simulate, modes, optimize, sweep, job polls, listings,
reports and cancels of small requests, with a short pause between calls; mallory reposts
identical requests in a loop, sends requests over the service's limits, bodies too big or
nested too deep, wrong content types and bad tokens, cancel storms, other clients' job
ids, the biggest sweeps allowed (ended at the deadline) and their reports.

Reports: jobs accepted (202) against jobs their owner finds at the end, finished or still
queued or running (a job missing unless its owner deleted it is lost: must be 0); 5xx
answers other than 503 backpressure with Retry-After (must be 0, each listed); answers to
one client about another's job (must be 0); the well-behaved clients' latency per route
kind; the peak RSS of each kind of process of the service (API, worker, analysis, job,
sweep pool, report; other: resource trackers and processes still starting), sampled
every second from /proc, and whether it plateaus (the peak of the last third of the run
within 20 % of the middle third's).

Run: .venv/bin/python -m bench.soak [--duration-s 1800] [--json PATH] [--seed 0]
Exit status 1 when a job was lost, a 5xx was unexpected, a request got no answer or an
answer crossed clients.
"""

from __future__ import annotations

import argparse
import json
import random
import secrets
import sys
import tempfile
import threading
import time
from collections import defaultdict
from dataclasses import dataclass, field
from pathlib import Path

import httpx
import numpy as np

from model.examples import short_case
from optimizer.examples import optimize_request
from service.local import Server

WELL_BEHAVED = ("alice", "bob", "carol")
ABUSIVE = "mallory"
JOB_LIMIT_S = 30  # the soak server's optimize and sweep deadline
SERVER_ENV = {
    "BHA_WORKERS": "1",
    "BHA_ANALYSIS_PROCESSES": "2",
    "BHA_OPTIMIZE_TIME_LIMIT_S": str(JOB_LIMIT_S),
    "BHA_SWEEP_TIME_LIMIT_S": str(JOB_LIMIT_S),
    "BHA_DEADLINE_GRACE_S": "10",
    "BHA_MAX_QUEUED_JOBS_PER_OWNER": "5",
    "BHA_SIMULATION_RETENTION_DAYS": str(300 / 86400),  # kept simulations: 5 min
    "BHA_PURGE_INTERVAL_S": "10",
}
PLATEAU_RATIO = 1.2
REQUEST_TIMEOUT_S = 180.0
KINDS = ("api", "worker", "analysis", "job", "sweep-pool", "report", "other")


# The service's processes and their memory.


def _status(pid: int) -> dict[str, str]:
    try:
        text = Path(f"/proc/{pid}/status").read_text()
    except OSError:
        return {}
    return dict(line.split(":\t", 1) for line in text.splitlines() if ":\t" in line)


def rss_kib(pid: int) -> int | None:
    """The resident memory of a process (VmRSS), KiB; None when it has gone."""
    value = _status(pid).get("VmRSS")
    return None if value is None else int(value.split()[0])


def _kind(pid: int, parent_kind: str) -> str:
    """A process's kind: the name the service gives it (service/processes.py
    name_process), else by its parent (a job process still starting below a worker, a
    sweep pool's process below a job), else other (resource trackers, a process still
    starting)."""
    name = _status(pid).get("Name", "").strip()
    if name.startswith("bha-"):
        return name.removeprefix("bha-")
    try:
        tracker = b"resource_tracker" in Path(f"/proc/{pid}/cmdline").read_bytes()
    except OSError:
        tracker = False
    if not tracker and parent_kind in ("worker", "job", "sweep-pool"):
        return "job" if parent_kind == "worker" else "sweep-pool"
    return "other"


def descendants(root: int) -> dict[int, str]:
    """``root`` (the API process) and every process below it, each with its kind."""
    children: dict[int, list[int]] = defaultdict(list)
    for entry in Path("/proc").iterdir():
        if entry.name.isdigit():
            parent = _status(int(entry.name)).get("PPid")
            if parent is not None:
                children[int(parent)].append(int(entry.name))
    kinds, stack = {root: "api"}, [root]
    while stack:
        parent = stack.pop()
        for pid in children[parent]:
            kinds[pid] = _kind(pid, kinds[parent])
            stack.append(pid)
    return kinds


class RssSampler(threading.Thread):
    """Every second: the RSS of each process below the API process, by kind."""

    def __init__(self, root: int, interval_s: float = 1.0) -> None:
        super().__init__(daemon=True)
        self.root, self.interval_s = root, interval_s
        self.samples: list[tuple[float, str, int, int]] = []  # (t, kind, pid, KiB)
        self.done = threading.Event()

    def run(self) -> None:
        while not self.done.wait(self.interval_s):
            now = time.monotonic()
            for pid, kind in descendants(self.root).items():
                kib = rss_kib(pid)
                if kib is not None:
                    self.samples.append((now, kind, pid, kib))

    def summary(self, start: float, end: float, buckets: int = 30) -> dict[str, dict]:
        """Per kind: the peak RSS of one process (MiB), its peaks in the middle and last
        thirds of [start, end], whether it plateaus, how many processes were seen, and
        the peak of each of ``buckets`` equal spans of the run (its timeline)."""
        third, span = (end - start) / 3, (end - start) / buckets
        out = {}
        for kind in KINDS:
            rows = [(t, pid, kib / 1024) for t, k, pid, kib in self.samples if k == kind]
            if not rows:
                continue
            timeline = [0.0] * buckets
            for t, _, mib in rows:
                n = min(max(int((t - start) / span), 0), buckets - 1)
                timeline[n] = max(timeline[n], round(mib, 1))
            middle = [m for t, _, m in rows if start + third <= t < start + 2 * third]
            last = [m for t, _, m in rows if t >= start + 2 * third]
            middle_peak = max(middle, default=None)
            last_peak = max(last, default=None)
            plateau = None
            if middle_peak is not None and last_peak is not None:
                plateau = last_peak <= PLATEAU_RATIO * middle_peak
            out[kind] = {
                "peak_mib": round(max(m for _, _, m in rows), 1),
                "middle_third_peak_mib": None if middle_peak is None else round(middle_peak, 1),
                "last_third_peak_mib": None if last_peak is None else round(last_peak, 1),
                "plateau": plateau,
                "processes": len({pid for _, pid, _ in rows}),
                "timeline_mib": timeline,
            }
        return out


# Clients.


@dataclass
class Call:
    client: str
    kind: str
    method: str
    path: str
    status: int | None  # None: no answer (a transport error)
    latency_s: float
    retry_after: bool = False
    note: str = ""


@dataclass
class Client:
    """One named client: its HTTP connection, its calls, the jobs it was given (202) and
    those it deleted."""

    name: str
    base: str
    rng: random.Random
    calls: list[Call] = field(default_factory=list)
    accepted: list[str] = field(default_factory=list)
    deleted: set[str] = field(default_factory=set)
    kept: list[str] = field(default_factory=list)  # kept simulations' Content-Location

    def __post_init__(self) -> None:
        self.http = httpx.Client(
            base_url=self.base,
            headers={"Authorization": f"Bearer {self.name}-token"},
            timeout=REQUEST_TIMEOUT_S,
        )

    def call(self, kind: str, method: str, path: str, **kwargs) -> httpx.Response | None:
        start = time.perf_counter()
        try:
            response = self.http.request(method, path, **kwargs)
        except httpx.HTTPError as exc:
            elapsed = time.perf_counter() - start
            self.calls.append(Call(self.name, kind, method, path, None, elapsed, note=repr(exc)))
            return None
        elapsed = time.perf_counter() - start
        note = response.text[:300] if response.status_code >= 500 else ""
        retry = "retry-after" in response.headers
        call = Call(self.name, kind, method, path, response.status_code, elapsed, retry, note)
        self.calls.append(call)
        if response.status_code == 202 and method == "POST":
            self.accepted.append(response.json()["id"])
        if response.status_code == 200 and kind == "simulate":
            self.kept.append(response.headers["content-location"])
        return response

    def delete(self, job_id: str) -> httpx.Response | None:
        """DELETE one of its jobs; a 200 after which the job is gone counts as deleted."""
        response = self.call("cancel", "DELETE", f"/v1/jobs/{job_id}")
        if response is not None and response.status_code == 200:
            after = self.call("job", "GET", f"/v1/jobs/{job_id}")
            if after is not None and after.status_code == 404:
                self.deleted.add(job_id)
        return response

    def close(self) -> None:
        self.http.close()


def tiny_case(rng: random.Random) -> dict:
    """The shared case with a few modes over tens of milliseconds."""
    case = short_case(rng.choice((0.01, 0.02, 0.05)))
    modes = rng.choice((2, 3))
    case["simulation"].update(axial_modes=modes, lateral_modes=modes)
    return case


def tiny_sweep(rng: random.Random) -> dict:
    rpm = sorted(rng.sample(range(40, 120, 5), rng.randint(2, 5)))
    return {"case": tiny_case(rng), "grid": {"rotary_speed_rpm": [float(r) for r in rpm]}}


def small_optimization(rng: random.Random) -> dict:
    return optimize_request(2, rng.randint(0, 20))  # repeats: some answered by the cache


def _own_job(client: Client) -> str | None:
    live = [j for j in client.accepted if j not in client.deleted]
    return client.rng.choice(live) if live else None


def well_behaved_step(client: Client) -> None:
    """One call of a well-behaved client, chosen by weight."""
    rng = client.rng
    action = rng.choices(
        ("simulate", "modes", "optimize", "sweep", "job", "list", "report", "cancel"),
        weights=(30, 15, 3, 6, 20, 8, 10, 8),
    )[0]
    if action == "simulate":
        client.call("simulate", "POST", "/v1/simulate", json=tiny_case(rng))
    elif action == "modes":
        client.call("modes", "POST", "/v1/modes", json=tiny_case(rng))
    elif action == "optimize":
        client.call("optimize", "POST", "/v1/optimize", json=small_optimization(rng))
    elif action == "sweep":
        client.call("sweep", "POST", "/v1/sweeps", json=tiny_sweep(rng))
    elif action == "list":
        client.call("list", "GET", "/v1/jobs?limit=50")
    elif action == "job" and (job_id := _own_job(client)):
        client.call("job", "GET", f"/v1/jobs/{job_id}")
    elif action == "report" and client.kept:
        client.call("report", "GET", client.kept[-1] + "/report")
    elif action == "cancel" and (job_id := _own_job(client)):
        client.delete(job_id)


def _huge_sweep(n: int) -> dict:
    """The biggest sweep the service takes (10 000 points): ended at its deadline."""
    grid = {
        "rotary_speed_rpm": [40.0 + 0.5 * i + 0.001 * n for i in range(100)],
        "weight_on_bit_n": [50e3 + 1e3 * i for i in range(100)],
    }
    return {"case": short_case(0.01), "grid": grid}


def abusive_step(client: Client, everyone: list[Client]) -> None:
    """One attack of the abusive client, chosen at random."""
    rng = client.rng
    attack = rng.choice(
        (
            "repost",
            "over_limit",
            "huge_body",
            "deep_nesting",
            "content_type",
            "bad_token",
            "cancel_storm",
            "other_ids",
            "huge_job",
            "big_report",
        )
    )
    if attack == "repost":  # identical requests in a loop: queued once, then cached or 429
        sweep = tiny_sweep(random.Random(0))
        for _ in range(20):
            client.call("sweep", "POST", "/v1/sweeps", json=sweep)
    elif attack == "over_limit":
        case = tiny_case(rng)
        case["simulation"][rng.choice(("absolute_tolerance", "relative_tolerance"))] = 1e-300
        client.call("simulate", "POST", "/v1/simulate", json=case)
        case = tiny_case(rng)
        case["simulation"]["max_steps_per_sample"] = 10_000_000
        client.call("sweep", "POST", "/v1/sweeps", json={**tiny_sweep(rng), "case": case})
        doc = small_optimization(rng)
        doc["options"].update(starts=64, max_iterations=1000)
        client.call("optimize", "POST", "/v1/optimize", json=doc)
        case = tiny_case(rng)
        case["simulation"]["duration_s"] = 3600.0
        client.call("simulate", "POST", "/v1/simulate", json=case)
    elif attack == "huge_body":
        body = b'{"name": "' + b"x" * (3 * 1024 * 1024) + b'"}'
        client.call("simulate", "POST", "/v1/simulate", content=body)
    elif attack == "deep_nesting":
        for body in (b"[" * 100_000 + b"]" * 100_000, b'{"a": ' + b"9" * 10_000 + b"}"):
            client.call("modes", "POST", "/v1/modes", content=body)
    elif attack == "content_type":
        for content_type in ("text/plain", "application/x-www-form-urlencoded", "image/png"):
            headers = {"Content-Type": content_type}
            body = json.dumps(tiny_sweep(rng))
            client.call("sweep", "POST", "/v1/sweeps", content=body, headers=headers)
        client.call("import", "POST", "/v1/cases/import", content=b"<x", headers={})
    elif attack == "bad_token":
        for value in ("Bearer mallory", "Bearer " + secrets.token_hex(16), "Basic bWFsbG9yeQ=="):
            client.call("list", "GET", "/v1/jobs", headers={"Authorization": value})
    elif attack == "cancel_storm":
        for job_id in list(client.accepted[-5:]):
            for _ in range(5):
                client.delete(job_id)
    elif attack == "other_ids":
        others = [j for c in everyone if c is not client for j in c.accepted[-20:]]
        for job_id in rng.sample(others, min(5, len(others))):
            for method, path in (
                ("GET", f"/v1/jobs/{job_id}"),
                ("GET", f"/v1/jobs/{job_id}/report"),
                ("DELETE", f"/v1/jobs/{job_id}"),
            ):
                client.call("other_ids", method, path)
    elif attack == "huge_job":
        client.call("sweep", "POST", "/v1/sweeps", json=_huge_sweep(rng.randint(0, 10**6)))
    elif attack == "big_report":
        for job_id in client.accepted[-3:]:
            client.call("report", "GET", f"/v1/jobs/{job_id}/report?format=pdf")


def run_client(client: Client, until: float, everyone: list[Client]) -> None:
    while time.monotonic() < until:
        if client.name == ABUSIVE:
            abusive_step(client, everyone)
            time.sleep(client.rng.uniform(0.0, 0.2))
        else:
            well_behaved_step(client)
            time.sleep(client.rng.uniform(0.1, 0.5))


# The outcome.


def job_census(clients: list[Client]) -> dict:
    """Every accepted job, read by its owner: found in a final state, queued or running,
    deleted by its owner, or lost."""
    found: dict[str, int] = defaultdict(int)
    lost = []
    for client in clients:
        for job_id in dict.fromkeys(client.accepted):  # a cached answer is its own job
            if job_id in client.deleted:
                found["deleted_by_owner"] += 1
                continue
            response = client.http.get(f"/v1/jobs/{job_id}")
            if response.status_code == 200:
                found[response.json()["status"]] += 1
            else:
                lost.append({"owner": client.name, "id": job_id, "status": response.status_code})
    accepted = sum(len(set(c.accepted)) for c in clients)
    return {"accepted": accepted, "found": dict(found), "lost": len(lost), "lost_jobs": lost}


def _latency(calls: list[Call]) -> dict[str, dict]:
    by_kind: dict[str, list[float]] = defaultdict(list)
    for call in calls:
        if call.client in WELL_BEHAVED and call.status is not None:
            by_kind[call.kind].append(call.latency_s * 1000)
    return {
        kind: {
            "count": len(ms),
            "p50_ms": round(float(np.percentile(ms, 50)), 1),
            "p95_ms": round(float(np.percentile(ms, 95)), 1),
            "max_ms": round(max(ms), 1),
        }
        for kind, ms in sorted(by_kind.items())
    }


def _crossed(calls: list[Call]) -> list[dict]:
    """Answers to a client about another's job other than 404: ownership broken."""
    return [
        {"client": c.client, "method": c.method, "path": c.path, "status": c.status}
        for c in calls
        if c.kind == "other_ids" and c.status != 404
    ]


def summarize(clients: list[Client], census: dict, rss: dict, duration_s: float, log: str) -> dict:
    calls = [call for client in clients for call in client.calls]
    statuses: dict[str, int] = defaultdict(int)
    by_client: dict[str, dict[str, int]] = {client.name: defaultdict(int) for client in clients}
    for call in calls:
        statuses[str(call.status)] += 1
        by_client[call.client][str(call.status)] += 1
    unexpected = [
        vars(c)
        for c in calls
        if c.status is not None and c.status >= 500 and not (c.status == 503 and c.retry_after)
    ]
    return {
        "duration_s": duration_s,
        "clients": {"well_behaved": list(WELL_BEHAVED), "abusive": ABUSIVE},
        "requests": {
            "total": len(calls),
            "by_status": dict(sorted(statuses.items())),
            "by_client": {name: dict(sorted(s.items())) for name, s in by_client.items()},
        },
        "jobs": census,
        "unexpected_5xx": unexpected,
        "backpressure_503": sum(c.status == 503 and c.retry_after for c in calls),
        "transport_errors": [vars(c) for c in calls if c.status is None],
        "crossed_clients": _crossed(calls),
        "latency_ms": _latency(calls),
        "rss_mib": rss,
        "server_log_errors": sum(" ERROR " in line for line in log.splitlines()),
    }


def print_table(summary: dict) -> None:
    jobs = summary["jobs"]
    print(f"soak: {summary['duration_s']:g} s, clients {', '.join(WELL_BEHAVED)} + {ABUSIVE}")
    print(f"  requests {summary['requests']['total']}: {summary['requests']['by_status']}")
    for name, statuses in summary["requests"]["by_client"].items():
        print(f"    {name:8} {statuses}")
    found = ", ".join(f"{k} {v}" for k, v in sorted(jobs["found"].items()))
    print(f"  jobs accepted {jobs['accepted']}, lost {jobs['lost']} ({found})")
    print(
        f"  unexpected 5xx {len(summary['unexpected_5xx'])}, 503 backpressure "
        f"{summary['backpressure_503']}, transport errors {len(summary['transport_errors'])}, "
        f"answers across clients {len(summary['crossed_clients'])}, "
        f"server log errors {summary['server_log_errors']}"
    )
    for call in summary["unexpected_5xx"] + summary["transport_errors"]:
        print(
            f"    {call['client']} {call['method']} {call['path']}: {call['status']} {call['note']}"
        )
    print("  well-behaved latency, ms     count      p50      p95      max")
    for kind, row in summary["latency_ms"].items():
        print(
            f"    {kind:24} {row['count']:8d} {row['p50_ms']:8.1f} {row['p95_ms']:8.1f} "
            f"{row['max_ms']:8.1f}"
        )
    print("  peak RSS, MiB         peak   middle    last  plateau  processes")
    for kind, row in summary["rss_mib"].items():
        middle, last = row["middle_third_peak_mib"], row["last_third_peak_mib"]
        print(
            f"    {kind:14} {row['peak_mib']:9.1f} {middle or float('nan'):8.1f} "
            f"{last or float('nan'):7.1f}  {str(row['plateau']):7}  {row['processes']:9d}"
        )


def failed(summary: dict) -> bool:
    """A lost job, an unexpected 5xx or an answer across clients."""
    return bool(summary["jobs"]["lost"] or summary["unexpected_5xx"] or summary["crossed_clients"])


def soak(duration_s: float, seed: int) -> dict:
    """Run the soak on a fresh server in a temporary directory; its summary."""
    names = (*WELL_BEHAVED, ABUSIVE)
    tokens = ",".join(f"{name}:{name}-token" for name in names)
    with tempfile.TemporaryDirectory() as tmp:
        log = Path(tmp) / "server.log"
        server = Server(Path(tmp) / "bha.db", log, BHA_API_TOKENS=tokens, **SERVER_ENV)
        sampler = RssSampler(server.process.pid)
        clients = [Client(n, server.base, random.Random(f"{seed}-{n}")) for n in names]
        try:
            sampler.start()
            start = time.monotonic()
            threads = [
                threading.Thread(target=run_client, args=(c, start + duration_s, clients))
                for c in clients
            ]
            for thread in threads:
                thread.start()
            for thread in threads:
                thread.join()
            end = time.monotonic()
            sampler.done.set()
            sampler.join()
            census = job_census(clients)
        finally:
            for client in clients:
                client.close()
            server.stop()
        return summarize(clients, census, sampler.summary(start, end), duration_s, log.read_text())


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--duration-s", type=float, default=1800.0, help="soak length, s")
    parser.add_argument("--json", type=Path, help="write the summary here")
    parser.add_argument("--seed", type=int, default=0, help="seed of the clients' choices")
    args = parser.parse_args(argv)
    summary = soak(args.duration_s, args.seed)
    print_table(summary)
    if args.json is not None:
        args.json.write_text(json.dumps(summary, indent=2))
    return 1 if failed(summary) else 0


if __name__ == "__main__":
    sys.exit(main())
