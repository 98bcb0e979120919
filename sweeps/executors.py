"""Where sweep points run, behind one interface: in this process, a local process pool
(default: all cores), or a Dask distributed cluster (`executor_for` a scheduler address:
the service's BHA_DASK_SCHEDULER setting, or the CLI's environment variable).

A local pool's processes run the set-up their caller hands it (the sweeps and the
optimizer hand model.build's `worker_initializer()`: models built with this process's cache
limits and compile options); a Dask worker's come from its own environment.

A run may have a deadline (a `time.monotonic()` value): the tasks finished by then are
yielded, the others cancelled, and the run returns at the deadline without waiting for
those still running (a job's process group ends them, service/worker.py).
"""

from __future__ import annotations

import multiprocessing
import os
import time
from collections.abc import Callable, Iterator, Sequence
from concurrent.futures import ProcessPoolExecutor, as_completed
from dataclasses import dataclass, field
from typing import Any, Protocol

from sweeps.orphans import exit_when_orphaned

Task = tuple[Any, ...]


class Executor(Protocol):
    name: str
    workers: int

    def run(
        self, fn: Callable, tasks: Sequence[Task], deadline: float | None = None
    ) -> Iterator[tuple[int, Any]]:
        """(index, fn(*task)) for every task finished before ``deadline`` (monotonic time,
        None: no deadline), in the order they finish."""

    def __enter__(self) -> Executor:
        """Keep the workers (and the models they built) for several `run` calls."""

    def __exit__(self, *exc) -> None: ...


def remaining_s(deadline: float | None) -> float | None:
    """Seconds left until ``deadline`` (monotonic time), at least 0; None without one."""
    return None if deadline is None else max(0.0, deadline - time.monotonic())


class _Stateless:
    def __enter__(self):
        return self

    def __exit__(self, *exc):
        return None


@dataclass
class Serial(_Stateless):
    """Every point in this process, one after the other."""

    name: str = "serial"
    workers: int = 1

    def run(self, fn, tasks, deadline=None):
        for index, task in enumerate(tasks):
            if remaining_s(deadline) == 0:
                return
            yield index, fn(*task)


def _start_worker(parent_pid: int, initializer: Callable[[], None] | None) -> None:
    """A local pool process: it ends with its parent, and is set up as the caller says."""
    exit_when_orphaned(parent_pid)
    if initializer is not None:
        initializer()


@dataclass
class LocalPool:
    """A pool of ``workers`` spawned processes; each keeps its built models between points,
    and between `run` calls inside a ``with`` block, and exits when this process ends.

    ``initializer()`` (picklable) sets up each process before its first task, e.g.
    model.build's `worker_initializer()`; None: a process reads its own environment."""

    workers: int = os.cpu_count() or 1
    name: str = "process pool"
    initializer: Callable[[], None] | None = field(default=None, repr=False)
    _pool: ProcessPoolExecutor | None = field(default=None, repr=False, compare=False)
    _depth: int = field(default=0, repr=False, compare=False)  # nested `with` blocks

    def __enter__(self):
        if self._pool is None:
            context = multiprocessing.get_context("spawn")
            self._pool = ProcessPoolExecutor(
                self.workers,
                mp_context=context,
                initializer=_start_worker,
                initargs=(os.getpid(), self.initializer),
            )
        self._depth += 1
        return self

    def __exit__(self, *exc):
        self._depth -= 1
        if self._depth == 0 and self._pool is not None:
            self._pool.shutdown(cancel_futures=True)
            self._pool = None

    def run(self, fn, tasks, deadline=None):
        if self._pool is None:
            with self:
                yield from self.run(fn, tasks, deadline)
            return
        futures = {self._pool.submit(fn, *task): index for index, task in enumerate(tasks)}
        try:
            for future in as_completed(futures, timeout=remaining_s(deadline)):
                yield futures[future], future.result()
        except TimeoutError:  # the deadline: drop the pool, not waiting for running tasks
            self._pool.shutdown(wait=False, cancel_futures=True)
            self._pool = None


@dataclass
class DaskCluster(_Stateless):
    """The workers of a Dask distributed scheduler at ``address`` (e.g. tcp://host:8786)."""

    address: str
    name: str = "dask"
    workers: int = 0

    def run(self, fn, tasks, deadline=None):
        from distributed import Client
        from distributed import as_completed as dask_completed

        with Client(self.address, timeout=30) as client:
            self.workers = len(client.scheduler_info()["workers"])
            futures = {
                client.submit(fn, *task, pure=False): index for index, task in enumerate(tasks)
            }
            try:
                for future in dask_completed(futures, timeout=remaining_s(deadline)):
                    yield futures[future], future.result()
            except TimeoutError:
                client.cancel(list(futures))


def executor_for(
    dask_scheduler: str = "", initializer: Callable[[], None] | None = None
) -> Executor:
    """Dask when ``dask_scheduler`` names a scheduler (e.g. tcp://10.0.0.5:8786), else a
    pool of all cores, each process set up by ``initializer`` (LocalPool)."""
    address = dask_scheduler.strip()
    return DaskCluster(address) if address else LocalPool(initializer=initializer)
