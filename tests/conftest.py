"""Every test runs the interpreted model unless it asks for the compiled one
(tests/model/test_compiled.py): a compile per structure would cost CI minutes. The cache
directory is a temporary one, removed when the test session ends.

Property-based tests (tests/service/test_fuzz.py) take their example counts from a
Hypothesis profile: `ci` (the default, 25 fuzzed requests per operation besides the coverage
phase's boundary values) or `thorough` (300), chosen with HYPOTHESIS_PROFILE."""

from __future__ import annotations

import atexit
import os
import shutil
import tempfile

import pytest
from hypothesis import settings

settings.register_profile("ci", max_examples=25)
settings.register_profile("thorough", max_examples=300)
settings.load_profile(os.environ.get("HYPOTHESIS_PROFILE", "ci"))

os.environ["BHA_COMPILE"] = "off"
os.environ["BHA_CACHE_DIR"] = tempfile.mkdtemp(prefix="bha-test-cache-")
atexit.register(shutil.rmtree, os.environ["BHA_CACHE_DIR"], ignore_errors=True)


@pytest.fixture(scope="session")
def dask_scheduler():
    """A real Dask scheduler with two single-threaded worker processes on loopback, one per
    test process for every test that runs work on Dask: its address."""
    from distributed import LocalCluster

    with LocalCluster(
        n_workers=2, threads_per_worker=1, host="127.0.0.1", dashboard_address=None
    ) as cluster:
        yield cluster.scheduler_address
