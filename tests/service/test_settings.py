"""Service settings from BHA_* variables, and `bha serve` refusing bad ones."""

from __future__ import annotations

import os
import re
import subprocess
import sys
import threading
import time

import pytest

from model import build
from model.cache import CacheLimits
from service import analysis, worker
from service.processes import SPAWN
from service.settings import Settings, SettingsError, load_settings


def test_defaults_and_environment(monkeypatch):
    for name in list(os.environ):
        if name.startswith("BHA_"):
            monkeypatch.delenv(name)
    assert load_settings() == Settings()
    assert Settings().database_url == "sqlite:///data/bha.db" and Settings().workers == 1
    for name, value in {
        "BHA_WORKERS": "3",
        "BHA_MAX_DURATION_S": "12.5",
        "BHA_API_TOKENS": " a, b ,,",
        "BHA_DATABASE_URL": "sqlite:///x.db",
    }.items():
        monkeypatch.setenv(name, value)
    settings = load_settings()
    assert settings.workers == 3 and settings.max_duration_s == 12.5
    assert settings.api_tokens == ("a", "b") and settings.database_url == "sqlite:///x.db"


def test_cache_limits_from_the_environment(monkeypatch):
    for name in list(os.environ):
        if name.startswith("BHA_"):
            monkeypatch.delenv(name)
    assert Settings().cache_limits() == CacheLimits()  # the model's defaults
    for name, value in {
        "BHA_MAX_BUILT_MODELS": "2",
        "BHA_MAX_BUILT_MODEL_BYTES": "100000000",
        "BHA_MAX_INTEGRATORS_PER_MODEL": "3",
        "BHA_MAX_INTEGRATOR_BYTES_PER_MODEL": "4000000",
    }.items():
        monkeypatch.setenv(name, value)
    assert load_settings().cache_limits() == CacheLimits(2, 100_000_000, 3, 4_000_000)


def test_the_analysis_pool_gets_the_cache_limits(make_client):
    client = make_client(max_built_models=2, max_integrators_per_model=3)
    limits = client.app.state.analysis.cache_limits
    assert (limits.models, limits.integrators) == (2, 3)


def test_analysis_and_job_processes_bound_their_model_caches(monkeypatch):
    """Each process entry point applies the limits it is given before any request."""
    monkeypatch.setattr(analysis.signal, "signal", lambda *args: None)  # not the main thread
    for module in (analysis, worker):
        monkeypatch.setattr(module, "exit_when_orphaned", lambda pid: None)
    monkeypatch.setattr(worker.os, "setsid", lambda: None)  # keep the test's own session
    try:
        limits = CacheLimits(models=2, integrators=3)
        ours, theirs = SPAWN.Pipe()
        serving = threading.Thread(target=analysis._serve, args=(theirs, 0, limits))
        serving.start()
        assert ours.recv() == ("ready", None)
        ours.close()  # the pipe closes: the analysis process returns
        serving.join(30.0)
        assert not serving.is_alive() and build._BUILT.limits == limits
        limits = CacheLimits(models=4, integrators=5)
        receiver, sender = SPAWN.Pipe(duplex=False)
        deadline = time.monotonic() + 60.0
        worker._execute("sweep", "{}", sender, 0, 0, limits, deadline)  # invalid: an error
        assert receiver.recv()[0] == "error" and build._BUILT.limits == limits
    finally:
        build.limit_caches(CacheLimits())


@pytest.mark.parametrize(
    ("name", "value", "words"),
    [
        ("BHA_WORKERS", "two", "BHA_WORKERS: input should be a valid integer"),
        ("BHA_MAX_MODES", "0", "BHA_MAX_MODES: input should be greater than 0 (got '0')"),
        ("BHA_SIMULATE_TIME_LIMIT_S", "-1", "BHA_SIMULATE_TIME_LIMIT_S: input should be greater"),
    ],
)
def test_bad_variable_names_itself(monkeypatch, name, value, words):
    monkeypatch.setenv(name, value)
    with pytest.raises(SettingsError, match=re.escape(words)):
        load_settings()


def _serve(*args: str, **env: str) -> subprocess.CompletedProcess:
    return subprocess.run(
        [sys.executable, "-m", "service.cli", "serve", *args],
        capture_output=True,
        text=True,
        timeout=60,
        env={**os.environ, **env},
    )


def test_serve_refuses_bad_settings_in_one_line():
    run = _serve("--port", "1", BHA_MAX_BODY_BYTES="big")
    assert run.returncode == 2
    assert run.stderr == (
        "bha: BHA_MAX_BODY_BYTES: input should be a valid integer, unable to parse string as an "
        "integer (got 'big')\n"
    )
    run = _serve("--workers", "-1")
    assert run.returncode == 2 and run.stderr.startswith("bha: argument --workers")


def test_serve_stays_on_loopback_without_tokens():
    run = _serve("--host", "0.0.0.0", "--port", "1")
    assert run.returncode == 2
    assert run.stderr.startswith("bha: --host 0.0.0.0: without BHA_API_TOKENS")
