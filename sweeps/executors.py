"""Where sweep points run, behind one interface: in this process, a local process pool
(default: all cores), or a Dask distributed cluster (``BHA_DASK_SCHEDULER``)."""

from __future__ import annotations

import multiprocessing
import os
from collections.abc import Callable, Iterator, Sequence
from concurrent.futures import ProcessPoolExecutor, as_completed
from dataclasses import dataclass, field
from typing import Any, Protocol

from sweeps.orphans import exit_when_orphaned

Task = tuple[Any, ...]


class Executor(Protocol):
    name: str
    workers: int

    def run(self, fn: Callable, tasks: Sequence[Task]) -> Iterator[tuple[int, Any]]:
        """(index, fn(*task)) for every task, in the order they finish."""

    def __enter__(self) -> Executor:
        """Keep the workers (and the models they built) for several `run` calls."""

    def __exit__(self, *exc) -> None: ...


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

    def run(self, fn, tasks):
        for index, task in enumerate(tasks):
            yield index, fn(*task)


@dataclass
class LocalPool:
    """A pool of ``workers`` spawned processes; each keeps its built models between points,
    and between `run` calls inside a ``with`` block, and exits when this process ends."""

    workers: int = os.cpu_count() or 1
    name: str = "process pool"
    _pool: ProcessPoolExecutor | None = field(default=None, repr=False, compare=False)
    _depth: int = field(default=0, repr=False, compare=False)  # nested `with` blocks

    def __enter__(self):
        if self._pool is None:
            context = multiprocessing.get_context("spawn")
            self._pool = ProcessPoolExecutor(
                self.workers,
                mp_context=context,
                initializer=exit_when_orphaned,
                initargs=(os.getpid(),),
            )
        self._depth += 1
        return self

    def __exit__(self, *exc):
        self._depth -= 1
        if self._depth == 0:
            self._pool.shutdown(cancel_futures=True)
            self._pool = None

    def run(self, fn, tasks):
        if self._pool is None:
            with self:
                yield from self.run(fn, tasks)
            return
        futures = {self._pool.submit(fn, *task): index for index, task in enumerate(tasks)}
        for future in as_completed(futures):
            yield futures[future], future.result()


@dataclass
class DaskCluster(_Stateless):
    """The workers of a Dask distributed scheduler at ``address`` (e.g. tcp://host:8786)."""

    address: str
    name: str = "dask"
    workers: int = 0

    def run(self, fn, tasks):
        from distributed import Client
        from distributed import as_completed as dask_completed

        with Client(self.address, timeout=30) as client:
            self.workers = len(client.scheduler_info()["workers"])
            futures = {
                client.submit(fn, *task, pure=False): index for index, task in enumerate(tasks)
            }
            for future in dask_completed(futures):
                yield futures[future], future.result()


def executor_from_env() -> Executor:
    """Dask when BHA_DASK_SCHEDULER names a scheduler, else a pool of all cores."""
    address = os.environ.get("BHA_DASK_SCHEDULER", "").strip()
    return DaskCluster(address) if address else LocalPool()
