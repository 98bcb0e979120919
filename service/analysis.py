"""Simulate and modes requests in a pool of analysis processes, each under a time limit.

The API process validates the case; one of ``size`` spawned processes runs it, keeping
its built models cached between requests (model/build.py, within ``cache_limits``,
compiled per ``compile_options``), so
the event loop never waits on CasADi and ``size`` requests run side by side. IDAS has no
wall-clock stop, so a request over the time limit ends its integration by ending that
process; the slot is refilled by a fresh process and the caller gets TimeLimitExceeded.
At most ``max_waiting`` requests wait for a process; one more gets PoolBusy at once.
"""

from __future__ import annotations

import json
import signal
from dataclasses import dataclass, field
from multiprocessing.connection import Connection

from documents.case import Case
from documents.loading import CaseError
from model.cache import CacheLimits
from model.compile_options import CompileOptions, options_from_environ
from service.processes import ChildEnded, ChildPool, PipeChild, name_process
from sweeps.orphans import exit_when_orphaned


class TimeLimitExceeded(Exception):
    """The request ran longer than the limit (args[0], s) and was stopped."""


class PoolBusy(Exception):
    """Every analysis process is busy and the most requests (args[0]) wait already."""


class AnalysisFailed(Exception):
    """The analysis process ended or failed without a result; str says why."""


@dataclass
class AnalysisPool:
    """``size`` analysis processes; ``run`` waits for a free one, behind at most
    ``max_waiting`` other requests."""

    size: int
    time_limit_s: float
    cache_limits: CacheLimits = field(default_factory=CacheLimits)
    max_waiting: int = 16
    compile_options: CompileOptions = field(default_factory=options_from_environ)
    children: ChildPool = field(init=False)
    waiting: int = field(init=False, default=0)  # requests waiting for a process (count)

    def __post_init__(self) -> None:
        args = (self.cache_limits, self.compile_options)
        self.children = ChildPool(
            [PipeChild(_serve, args, "bha-analysis") for _ in range(self.size)]
        )

    async def run(self, kind: str, case: Case) -> dict:
        """The result document of ``kind`` ('simulate', 'modes', or 'buckling': {} when
        the case does not buckle) for a validated case; CaseError when the model refuses it,
        PoolBusy when no process is free and ``max_waiting`` requests wait already."""
        if self.children.free.empty() and self.waiting >= self.max_waiting:
            raise PoolBusy(self.waiting)
        self.waiting += 1
        try:
            child = await self.children.take()
        finally:
            self.waiting -= 1
        try:
            outcome, payload = await self.children.ask(
                child, (kind, case.model_dump_json()), self.time_limit_s
            )
        except TimeoutError:
            raise TimeLimitExceeded(self.time_limit_s) from None
        except ChildEnded as exc:
            raise AnalysisFailed(f"the analysis process ended (exit code {exc.args[0]})") from None
        if outcome == "case_error":
            raise CaseError(*payload)
        if outcome == "error":
            raise AnalysisFailed(payload)
        return payload

    def stop(self) -> None:
        self.children.stop()


def _serve(
    connection: Connection,
    parent_pid: int,
    cache_limits: CacheLimits,
    compile_options: CompileOptions,
) -> None:
    """The analysis process: answer (kind, case JSON) with ('ok', result document),
    ('case_error', (message, issues)) or ('error', why), until the pipe closes."""
    name_process("bha-analysis")
    signal.signal(signal.SIGINT, signal.SIG_IGN)  # the service stops us
    exit_when_orphaned(parent_pid)
    from documents.loading import parse_case
    from model.analysis import check_buckling, run_modes, run_simulation
    from model.build import compile_models, limit_caches

    limit_caches(cache_limits)
    compile_models(compile_options)

    connection.send(("ready", None))
    while True:
        try:
            kind, case_json = connection.recv()
        except EOFError:
            return
        try:
            case = parse_case(json.loads(case_json))
            if kind == "modes":
                reply = ("ok", run_modes(case).to_dict())
            elif kind == "buckling":
                check_buckling(case)
                reply = ("ok", {})
            else:
                reply = ("ok", run_simulation(case)[0].to_dict())
        except CaseError as exc:
            reply = ("case_error", (str(exc), exc.issues))
        except Exception as exc:  # a model failure is this request's, not the process's
            reply = ("error", f"internal error: {type(exc).__name__}: {exc}")
        connection.send(reply)
