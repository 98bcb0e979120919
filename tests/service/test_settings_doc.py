"""The committed settings page is the settings class's; every setting is described."""

from __future__ import annotations

from service.settings import Settings
from service.settings_doc import DOCUMENT, document


def test_committed_page_matches_the_settings_class():
    assert DOCUMENT.read_text() == document(), (
        "docs/settings.md is stale: run .venv/bin/python -m service.settings_doc --write"
    )


def test_every_setting_is_described_and_listed():
    page = document()
    undescribed = [name for name, field in Settings.model_fields.items() if not field.description]
    assert not undescribed, undescribed
    missing = [name for name in Settings.model_fields if f"`BHA_{name.upper()}`" not in page]
    assert not missing, missing
