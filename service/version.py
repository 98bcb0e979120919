"""The version a result is computed by, part of the result cache's key: the code, and the
settings that change a result's numbers."""

from __future__ import annotations

import hashlib
import os
from collections.abc import Mapping
from functools import cache
from pathlib import Path

import documents
import model
import optimizer
import sweeps
from service.processes import BLAS_THREAD_VARIABLES
from service.settings import Settings

PACKAGES = (model, optimizer, sweeps, documents)  # the code that computes a job's result


@cache
def code_version() -> str:
    """'src-' and the first 16 hex digits of the SHA-256 of the Python sources of the
    packages that compute results, read once a process: any change to them (a model
    fix, or only a comment) makes earlier results no cache hits."""
    digest = hashlib.sha256()
    for package in PACKAGES:
        root = Path(package.__file__).parent
        for path in sorted(root.rglob("*.py")):
            digest.update(f"{package.__name__}/{path.relative_to(root).as_posix()}\0".encode())
            digest.update(path.read_bytes())
    return "src-" + digest.hexdigest()[:16]


def blas_threads(environ: Mapping[str, str] = os.environ) -> str:
    """The BLAS threads of the processes the service starts, as the version names them:
    OPENBLAS_NUM_THREADS, OMP_NUM_THREADS and MKL_NUM_THREADS as the environment sets them,
    1 where it does not (service/processes.py sets that default); one count when the three
    agree ('1'), else the three joined by dots ('4.1.1'); values that are no counts, by
    their hash."""
    counts = [environ.get(name, "1").strip() for name in BLAS_THREAD_VARIABLES]
    if all(count.isdigit() and len(count) <= 3 for count in counts):
        counts = [str(int(count)) for count in counts]
        return counts[0] if len(set(counts)) == 1 else ".".join(counts)
    return hashlib.sha256("\0".join(counts).encode()).hexdigest()[:8]


def result_version(settings: Settings) -> str:
    """The code version and the settings that change a result's numbers, as stored with a
    job and matched by the cache ('src-0123456789abcdef+compile-off+blas-1'). Two do:

    - how the model runs, compiled C or interpreted CasADi (the same operations, but not
      the same bits: they agree to 1e-10, tests/model/test_compiled.py), `background`
      running a new structure's first simulations interpreted, and off when there is no C
      compiler;
    - the BLAS threads of the analysis and job processes (`blas_threads`): a product
      split over more threads may add in another order, which moves the eigensolves, the
      static state and IPOPT's steps in their last bits, and a result that hangs on a last
      bit by more (the integration runs on one thread whatever they say: model/analysis.py).

    The others bound or place the work and change no number: limits, deadlines, the
    executor (the serial numbers exactly, tests/sweeps), cache bounds (a rebuilt model is
    the same function), processes, priorities, retention, tokens."""
    runs = settings.compile_options().runs()
    return f"{code_version()}+compile-{runs}+blas-{blas_threads()}"
