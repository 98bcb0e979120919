"""The `bha` command line called in this process (service.cli.main), as a subprocess would
see it: exit code, stdout and stderr. tests/test_entry_points.py runs each command once as
the real `python -m service.cli` process."""

from __future__ import annotations

import io
import subprocess
import sys
from contextlib import redirect_stderr, redirect_stdout
from dataclasses import dataclass

from service.cli import main


@dataclass(frozen=True)
class Completed:
    """What a finished `bha` call left: its exit code and what it wrote."""

    returncode: int
    stdout: str
    stderr: str


def bha(*args: str) -> Completed:
    """`bha ARGS` in process: main's return value or SystemExit code, stdout and stderr."""
    out, err = io.StringIO(), io.StringIO()
    with redirect_stdout(out), redirect_stderr(err):
        try:
            code = main(list(args))
        except SystemExit as exc:  # argparse's --help, or a usage error (exit code 2)
            code = exc.code if isinstance(exc.code, int) else 1
    return Completed(code, out.getvalue(), err.getvalue())


def bha_process(*args: str, timeout_s: float = 600) -> subprocess.CompletedProcess:
    """`bha ARGS` as its own process, `python -m service.cli` (the console script's module)."""
    return subprocess.run(
        [sys.executable, "-m", "service.cli", *args],
        capture_output=True,
        text=True,
        timeout=timeout_s,
    )
