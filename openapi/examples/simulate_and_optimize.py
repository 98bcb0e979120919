"""Simulate a case, submit an optimization and wait for it, with the generated client.

The client is the `bha_client` package of openapi/client (generated from openapi/openapi.json
by openapi/generate_client.py; `.venv/bin/pip install -e openapi/client` installs it).
With the service running (`.venv/bin/bha serve`):

    .venv/bin/python openapi/examples/simulate_and_optimize.py [--base-url URL] [--token T]

Exits 0 when the optimization job succeeded, 1 with a one-line message otherwise.
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from pathlib import Path
from typing import Any

import httpx
from bha_client import AuthenticatedClient, Client
from bha_client.api.analysis import simulate
from bha_client.api.jobs import cancel_job, get_job, optimize
from bha_client.models import (
    Case,
    Design,
    ErrorBody,
    JobDetail,
    OptimizationResult,
    OptimizeRequest,
    SimulationResult,
)
from bha_client.types import Response

ROOT = Path(__file__).resolve().parents[2]
CASE = Path("examples/cases/vertical-12in-vard.json")
REQUEST = Path("examples/requests/optimize-vertical-12in-vard.json")
FINISHED = ("succeeded", "failed", "cancelled", "timed_out")
POLL_S = 0.5


class Failure(Exception):
    """Why the run stopped: printed as one line, exit status 1."""


def _load(path: Path, model: type[Case] | type[OptimizeRequest]) -> Any:
    """A JSON document as a generated model; a relative path not found here: from the repo."""
    path = path if path.is_absolute() or path.exists() else ROOT / path
    try:
        return model.from_dict(json.loads(path.read_text()))
    except OSError as exc:
        raise Failure(f"cannot read {path}: {exc.strerror}") from None
    except (ValueError, KeyError, TypeError, AttributeError) as exc:  # JSON or model mismatch
        raise Failure(f"{path} is not a {model.__name__} document: {exc!r}") from None


def _parsed(what: str, response: Response, *ok: int) -> Any:
    """The parsed body of an expected status; the service's error message otherwise.

    A status the document does not list leaves ``parsed`` None (``content`` has the body).
    """
    if response.status_code in ok:
        return response.parsed
    if isinstance(response.parsed, ErrorBody) and response.parsed.detail:
        first = response.parsed.detail[0]
        raise Failure(
            f"{what}: HTTP {response.status_code}: {'.'.join(map(str, first.loc))}: {first.msg}"
        )
    raise Failure(f"{what}: HTTP {response.status_code}: {response.content[:200]!r}")


def _progress(job: JobDetail) -> str:
    p = job.progress
    line = f"job {job.id}: {job.status}, {p.unit} {p.done}/{p.total} ({p.fraction:.0%})"
    if isinstance(p.phase, str):  # an optimization says what it is doing
        best = p.best_severity_n
        line += f", {p.phase}" + ("" if not isinstance(best, float) else f", best {best:.0f} N")
    return line


def _severity(run: SimulationResult | None) -> str:
    """The contact severity of a simulation, N; n/a when it has none."""
    value = None if run is None else run.contact_severity_n
    return f"{value:.1f} N" if isinstance(value, float) else "n/a"


def _design(design: Design) -> str:
    """The design variables in words, SI units."""
    parts = []
    if isinstance(design.shock_sub_stiffness_n_m, float):
        parts.append(f"shock sub {design.shock_sub_stiffness_n_m / 1e6:.3g} MN/m")
    if isinstance(design.vard_frequency_hz, float):
        parts.append(f"VARD {design.vard_frequency_hz:.3g} Hz")
    if isinstance(design.stabilizer_positions_m, list):
        parts += [
            f"stabilizer {s.stabilizer} at {s.position_m:.2f} m"
            for s in design.stabilizer_positions_m
        ]
    return ", ".join(parts)


def run(args: argparse.Namespace) -> None:
    case = _load(args.case, Case)
    request = _load(args.request, OptimizeRequest)
    options: dict[str, Any] = {"base_url": args.base_url, "timeout": httpx.Timeout(args.timeout_s)}
    # The generated functions are typed for AuthenticatedClient (every /v1 operation lists
    # the bearer scheme); a plain Client serves a service without BHA_API_TOKENS.
    client = AuthenticatedClient(token=args.token, **options) if args.token else Client(**options)
    deadline = time.monotonic() + args.timeout_s
    with client:
        result = _parsed("simulate", simulate.sync_detailed(client=client, body=case), 200)
        if not result.success:
            raise Failure(f"simulate: {result.status}: {result.message}")
        print(f"simulate {case.name}: contact severity {_severity(result)}")

        # The answer is the job's summary; the job (its progress, then its result) is read
        # at its Location, which an identical request answered from the cache serves at once.
        submitted = _parsed("optimize", optimize.sync_detailed(client=client, body=request), 202)
        cached = f" (the result of job {submitted.cached_from})" if submitted.cached_from else ""
        print(f"submitted job {submitted.id}{cached}")
        last = ""
        while True:
            job = _parsed("get job", get_job.sync_detailed(submitted.id, client=client), 200)
            if _progress(job) != last:
                last = _progress(job)
                print(last)
            if job.status in FINISHED:
                break
            if time.monotonic() > deadline:
                # 200: a queued job, cancelled; 202: a running one, stopping.
                _parsed("cancel", cancel_job.sync_detailed(job.id, client=client), 200, 202)
                raise Failure(
                    f"job {job.id} still {job.status} after {args.timeout_s:g} s; cancelled"
                )
            time.sleep(POLL_S)

    if job.status != "succeeded":
        raise Failure(f"job {job.id} {job.status}: {job.error or 'no reason given'}")
    outcome = job.result
    if not isinstance(outcome, OptimizationResult):
        raise Failure(f"job {job.id}: expected an optimization result, got {type(outcome)}")
    print(
        f"optimization {outcome.status}: {outcome.message} "
        f"({len(outcome.evaluations)} simulations, {outcome.wall_time_s:.1f} s)"
    )
    print(f"design: {_design(outcome.design)}")
    print(
        f"contact severity: baseline {_severity(outcome.baseline)}, "
        f"optimized {_severity(outcome.optimized)}"
    )
    binding = min(outcome.margins, key=lambda m: m.margin, default=None)
    if binding is not None:
        excitation = binding.excitation
        against = f"rotary x{excitation.harmonic}" if excitation.harmonic else excitation.kind
        print(
            f"binding margin: {binding.family} {binding.mode} vs {against}: "
            f"{binding.margin:.1%} (required {binding.required:.0%}, "
            f"{'met' if binding.satisfied else 'NOT met'})"
        )


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--base-url", default="http://127.0.0.1:8000", help="service URL")
    parser.add_argument("--token", help="bearer token (when the service sets BHA_API_TOKENS)")
    parser.add_argument("--case", type=Path, default=CASE, help=f"case to simulate ({CASE})")
    parser.add_argument(
        "--request", type=Path, default=REQUEST, help=f"optimize request ({REQUEST})"
    )
    parser.add_argument(
        "--timeout-s",
        type=float,
        default=3600.0,
        help="seconds for each request and for the whole run; the job is cancelled after it",
    )
    args = parser.parse_args(argv)
    sys.stdout.reconfigure(line_buffering=True)  # progress lines show up as they happen
    try:
        run(args)
    except Failure as exc:
        message = str(exc)
    except httpx.HTTPError as exc:  # cannot connect, timed out, ...
        message = f"{args.base_url}: {type(exc).__name__}: {exc}"
    else:
        return 0
    print("error: " + " ".join(message.split()), file=sys.stderr)  # one line
    return 1


if __name__ == "__main__":
    sys.exit(main())
