"""Service settings from BHA_* variables, and `bha serve` refusing bad ones."""

from __future__ import annotations

import os
import re
import subprocess
import sys
import threading
import time
from pathlib import Path

import pytest

from model import build
from model.cache import CacheLimits
from model.compile_options import CompileOptions
from service import analysis, worker
from service.processes import SPAWN
from service.settings import Settings, SettingsError, load_settings
from service.tokens import token_hash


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
    assert [t.name for t in settings.api_tokens] == [f"token-{token_hash(t)[:12]}" for t in "ab"]
    assert settings.database_url == "sqlite:///x.db"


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


def test_analysis_and_job_processes_build_models_as_the_settings_say(monkeypatch, tmp_path):
    """Each process entry point applies the cache limits and compile options it is given
    before any request."""
    monkeypatch.setattr(analysis.signal, "signal", lambda *args: None)  # not the main thread
    for module in (analysis, worker):
        monkeypatch.setattr(module, "exit_when_orphaned", lambda pid: None)
    monkeypatch.setattr(worker.os, "setsid", lambda: None)  # keep the test's own session
    before = build.process_settings()
    try:
        limits, options = CacheLimits(models=2, integrators=3), CompileOptions("wait", tmp_path)
        ours, theirs = SPAWN.Pipe()
        serving = threading.Thread(target=analysis._serve, args=(theirs, 0, limits, options))
        serving.start()
        assert ours.recv() == ("ready", None)
        ours.close()  # the pipe closes: the analysis process returns
        serving.join(30.0)
        assert not serving.is_alive() and build.process_settings() == (limits, options)
        settings = Settings(
            job_niceness=0, max_built_models=4, max_integrators_per_model=5, cache_dir="/x"
        )
        receiver, sender = SPAWN.Pipe(duplex=False)
        deadline = time.monotonic() + 60.0
        worker._execute("sweep", "{}", sender, 0, settings, deadline)  # invalid: an error
        assert receiver.recv()[0] == "error"
        expected = (settings.cache_limits(), CompileOptions("off", Path("/x")))  # tests/conftest.py
        assert build.process_settings() == expected
    finally:
        build.limit_caches(before[0])
        build.compile_models(before[1])


@pytest.mark.parametrize(
    ("name", "value", "words"),
    [
        ("BHA_WORKERS", "two", "BHA_WORKERS: input should be a valid integer"),
        ("BHA_MAX_MODES", "0", "BHA_MAX_MODES: input should be greater than 0 (got '0')"),
        ("BHA_SIMULATE_TIME_LIMIT_S", "-1", "BHA_SIMULATE_TIME_LIMIT_S: input should be greater"),
        ("BHA_DATABASE_URL", "data/bha.db", "BHA_DATABASE_URL: a SQLite (sqlite:///path) or"),
        ("BHA_DATABASE_URL", "mysql://db/bha", "PostgreSQL (postgresql://user@host/database) "
         "URL, not mysql (got 'mysql://db/bha')"),
    ],
)  # fmt: skip
def test_bad_variable_names_itself(monkeypatch, name, value, words):
    monkeypatch.setenv(name, value)
    with pytest.raises(SettingsError, match=re.escape(words)):
        load_settings()


def test_a_postgresql_url_takes_the_psycopg_driver(monkeypatch):
    monkeypatch.setenv("BHA_DATABASE_URL", "postgresql://bha:s%40cret@db-host:5433/bha")
    assert load_settings().database_url == "postgresql+psycopg://bha:s%40cret@db-host:5433/bha"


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


@pytest.mark.parametrize("value", [",", " , ,", ""])
def test_tokens_of_blanks_only_are_an_error_not_auth_off(monkeypatch, value):
    monkeypatch.setenv("BHA_API_TOKENS", value)
    with pytest.raises(SettingsError) as caught:
        load_settings()
    assert str(caught.value) == (
        "BHA_API_TOKENS: no token, only blank entries; unset it to run without tokens"
    )


def test_an_unknown_variable_names_the_closest_setting(monkeypatch):
    monkeypatch.setenv("BHA_API_TOKEN", "s3cret")
    with pytest.raises(SettingsError) as caught:
        load_settings()
    assert str(caught.value) == (
        "BHA_API_TOKEN: not a setting of this service; did you mean BHA_API_TOKENS?"
    )
    monkeypatch.delenv("BHA_API_TOKEN")
    monkeypatch.setenv("BHA_DASK_SCHEDULER", "tcp://127.0.0.1:8786")
    assert load_settings().dask_scheduler == "tcp://127.0.0.1:8786"


def test_tokens_are_kept_as_hashes_only(tmp_path):
    secrets = ("first-secret", "second-secret", "third-secret")
    path = tmp_path / "tokens"
    path.write_text(f"# comment\ncarol:{secrets[2]}:admin\n")
    settings = Settings(api_tokens=f"alice:{secrets[0]}, {secrets[1]}", api_tokens_file=str(path))
    assert [(t.name, t.role) for t in settings.tokens()] == [
        ("alice", "client"),
        (f"token-{token_hash(secrets[1])[:12]}", "client"),
        ("carol", "admin"),
    ]
    assert [t.sha256 for t in settings.tokens()] == [token_hash(s) for s in secrets]
    seen = repr(settings) + repr(settings.model_dump()) + repr(vars(settings))
    seen += repr([vars(t) for t in settings.tokens()])
    assert not any(secret in seen for secret in secrets)


@pytest.mark.parametrize(
    ("text", "words"),
    [
        ("", "BHA_API_TOKENS_FILE: no token in the file"),
        ("# only a comment\n", "BHA_API_TOKENS_FILE: no token in the file"),
        ("a:ok\nb:the secret\n", "BHA_API_TOKENS_FILE: line 2: an empty token, or one with white"),
        ("a:the-secret:root\n", "BHA_API_TOKENS_FILE: line 1: role 'root': client or admin"),
        ("a:the-secret\nb:the-secret\n", "BHA_API_TOKENS_FILE: line 2: the token of 'a' again"),
        ("anonymous:the-secret\n", "BHA_API_TOKENS_FILE: line 1: client name 'anonymous'"),
    ],
)
def test_a_bad_tokens_file_names_its_line_not_the_token(monkeypatch, tmp_path, text, words):
    path = tmp_path / "tokens"
    path.write_text(text)
    monkeypatch.setenv("BHA_API_TOKENS_FILE", str(path))
    with pytest.raises(SettingsError, match=re.escape(words)) as caught:
        load_settings()
    assert "secret" not in str(caught.value)


def test_a_bad_token_entry_is_not_echoed(monkeypatch, tmp_path):
    monkeypatch.setenv("BHA_API_TOKENS", "alice:the-secret:superuser")
    with pytest.raises(SettingsError) as caught:
        load_settings()
    assert str(caught.value) == "BHA_API_TOKENS: entry 1: role 'superuser': client or admin"
    monkeypatch.setenv("BHA_API_TOKENS", "alice:ok")
    monkeypatch.setenv("BHA_API_TOKENS_FILE", str(tmp_path / "absent"))
    with pytest.raises(SettingsError, match="BHA_API_TOKENS_FILE: cannot read it: No such file"):
        load_settings()


def test_serve_refuses_a_misspelt_variable_in_one_line():
    run = _serve("--port", "1", BHA_API_TOKEN="s3cret")
    assert run.returncode == 2
    assert run.stderr == (
        "bha: BHA_API_TOKEN: not a setting of this service; did you mean BHA_API_TOKENS?\n"
    )
    run = _serve("--port", "1", BHA_API_TOKENS=",")
    assert run.returncode == 2 and run.stderr.startswith("bha: BHA_API_TOKENS: no token")
