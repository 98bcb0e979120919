"""Service settings from BHA_* variables, and `bha serve` refusing bad ones."""

from __future__ import annotations

import os
import subprocess
import sys

import pytest

from service.settings import Settings, SettingsError


def test_defaults_and_environment():
    assert Settings.from_env({}) == Settings()
    assert Settings().database_url == "sqlite:///data/bha.db" and Settings().workers == 1
    settings = Settings.from_env(
        {
            "BHA_WORKERS": "3",
            "BHA_MAX_DURATION_S": "12.5",
            "BHA_API_TOKENS": " a, b ,,",
            "BHA_DATABASE_URL": "sqlite:///x.db",
        }
    )
    assert settings.workers == 3 and settings.max_duration_s == 12.5
    assert settings.api_tokens == ("a", "b") and settings.database_url == "sqlite:///x.db"


@pytest.mark.parametrize(
    ("env", "words"),
    [
        ({"BHA_WORKERS": "two"}, "BHA_WORKERS: must be an integer"),
        ({"BHA_MAX_MODES": "0"}, "BHA_MAX_MODES: must be greater than 0"),
    ],
)
def test_bad_variable_names_itself(env, words):
    with pytest.raises(SettingsError, match=words):
        Settings.from_env(env)


def test_serve_refuses_bad_settings_in_one_line():
    run = subprocess.run(
        [sys.executable, "-m", "service.cli", "serve", "--port", "1"],
        capture_output=True,
        text=True,
        timeout=60,
        env={**os.environ, "BHA_MAX_BODY_BYTES": "big"},
    )
    assert run.returncode == 2
    assert run.stderr == "bha: BHA_MAX_BODY_BYTES: must be an integer (got 'big')\n"
    run = subprocess.run(
        [sys.executable, "-m", "service.cli", "serve", "--workers", "-1"],
        capture_output=True,
        text=True,
        timeout=60,
    )
    assert run.returncode == 2 and run.stderr.startswith("bha: argument --workers")
