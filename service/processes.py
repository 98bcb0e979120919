"""Child processes of the service: spawned clean, stopped firmly, gone when orphaned."""

from __future__ import annotations

import asyncio
import contextlib
import multiprocessing
import os
import signal
import time
from collections.abc import Callable
from concurrent.futures import Future, ThreadPoolExecutor
from dataclasses import dataclass
from multiprocessing.connection import Connection
from pathlib import Path
from typing import Any

SPAWN = multiprocessing.get_context("spawn")
BLAS_THREAD_VARIABLES = ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS")


def one_blas_thread_per_child() -> None:
    """Children spawned from now on use one BLAS thread each (unless the environment says
    otherwise): the service runs one request per process, and BLAS threads of several
    processes competing for the cores made the model's eigensolves 5-50x slower."""
    for name in BLAS_THREAD_VARIABLES:
        os.environ.setdefault(name, "1")


def name_process(name: str) -> None:
    """Show the calling thread, the main one of a child process, as ``name`` (at most 15
    characters) in ps, top and /proc/<pid>/comm: an operator tells the service's
    processes apart (Linux only)."""
    with contextlib.suppress(OSError):
        Path("/proc/thread-self/comm").write_text(name[:15])


class ChildEnded(Exception):
    """The child process ended without a reply; args[0] is its exit code (None: unknown)."""


@dataclass
class PipeChild:
    """A spawned process answering messages over a pipe, one at a time, started on first use
    and again after it ended or was stopped: ``target(connection, parent_pid, *args)`` sends
    ('ready', None) once it has imported what it needs, then one reply per message until
    the pipe closes."""

    target: Callable[..., None]
    args: tuple = ()
    name: str = "bha-child"
    process: Any = None
    connection: Connection | None = None
    ready: bool = False

    def ask(self, message: Any, time_limit_s: float | None) -> Any:
        """The child's reply to ``message``; TimeoutError past ``time_limit_s`` (its start
        and imports not counted), when the child is stopped (the next message starts a fresh
        one: only ending the process stops a CasADi or matplotlib call); ChildEnded when it
        died."""
        if self.process is None or not self.process.is_alive():
            self.close()
            self._start()
        try:
            if not self.ready:
                self.connection.recv()
                self.ready = True
            self.connection.send(message)
            answered = self.connection.poll(time_limit_s)
            reply = self.connection.recv() if answered else None
        except (EOFError, OSError):
            code = self.process.exitcode if self.process is not None else None
            self.close()
            raise ChildEnded(code) from None
        if not answered:
            self.close()
            raise TimeoutError(time_limit_s)
        return reply

    def _start(self) -> None:
        one_blas_thread_per_child()
        parent_end, child_end = SPAWN.Pipe()
        self.process = SPAWN.Process(
            target=self.target,
            args=(child_end, os.getpid(), *self.args),
            name=self.name,
            daemon=True,
        )
        self.process.start()
        child_end.close()
        self.connection, self.ready = parent_end, False

    def close(self) -> None:
        """Close the pipe and stop the process (it starts again on the next message)."""
        if self.connection is not None:
            self.connection.close()
        if self.process is not None and self.process.is_alive():
            stop(self.process)
        self.process, self.connection, self.ready = None, None, False


class ChildPool:
    """PipeChild processes asked one message at a time each, from the event loop: ``take``
    waits for a free one; ``ask`` asks it in a thread and gives it back when that call
    ends, not when the awaiting request does: a request cancelled mid-call leaves its
    child busy until the reply, so no other message goes down the same pipe meanwhile
    (it would read the first one's reply)."""

    def __init__(self, children: list[PipeChild]) -> None:
        self.free: asyncio.Queue[PipeChild] = asyncio.Queue()
        for child in children:
            self.free.put_nowait(child)
        self._threads = ThreadPoolExecutor(len(children), thread_name_prefix="bha-ask")

    async def take(self) -> PipeChild:
        return await self.free.get()

    async def ask(self, child: PipeChild, message: Any, time_limit_s: float | None) -> Any:
        """``child.ask(message, time_limit_s)`` of a child from ``take``, in a thread."""
        loop = asyncio.get_running_loop()
        call = self._threads.submit(child.ask, message, time_limit_s)

        def give_back(_call: Future) -> None:
            if not loop.is_closed():
                loop.call_soon_threadsafe(self.free.put_nowait, child)

        call.add_done_callback(give_back)
        return await asyncio.wrap_future(call)

    def stop(self) -> None:
        """Stop the free children (a busy one is stopped by its call's end or its
        orphan watch) and the threads."""
        self._threads.shutdown(wait=False, cancel_futures=True)
        while not self.free.empty():
            self.free.get_nowait().close()


def stop(child: Any) -> None:
    """Terminate a child process, kill it if it does not end within 5 s."""
    child.terminate()
    child.join(5.0)
    if child.is_alive():
        child.kill()
        child.join(5.0)


def stop_group(child: Any, grace_s: float = 5.0) -> None:
    """End a child that leads its own process group (os.setsid) and every process of the
    group: SIGTERM to the group, SIGKILL to what is left of it after ``grace_s``."""
    pgid = child.pid
    if not _signal_group(pgid, signal.SIGTERM):  # not yet leading its group
        child.terminate()
    deadline = time.monotonic() + grace_s
    child.join(grace_s)
    while group_members(pgid) and time.monotonic() < deadline:
        time.sleep(0.05)
    _signal_group(pgid, signal.SIGKILL)
    if child.is_alive():
        child.kill()
    child.join(5.0)


def _signal_group(pgid: int, signum: int) -> bool:
    with contextlib.suppress(ProcessLookupError):
        os.killpg(pgid, signum)
        return True
    return False


def group_members(pgid: int) -> list[int]:
    """The pids of the live processes of group ``pgid`` (zombies, which have ended and
    only wait for their parent to read their exit code, are not counted)."""
    proc = Path("/proc")
    if not proc.is_dir():  # not Linux: only whether the group has any process at all
        return [pgid] if _signal_group(pgid, 0) else []
    members = []
    for entry in proc.iterdir():
        if not entry.name.isdigit():
            continue
        try:
            stat = (entry / "stat").read_text()
        except OSError:  # ended meanwhile
            continue
        state, _ppid, group = stat.rpartition(")")[2].split()[:3]
        if int(group) == pgid and state not in "ZX":
            members.append(int(entry.name))
    return members
