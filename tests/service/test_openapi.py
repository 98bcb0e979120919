"""The committed OpenAPI document is the app's; every schema property is described."""

from __future__ import annotations

import json

from service.openapi import DOCUMENT, document


def test_committed_document_matches_the_app():
    assert DOCUMENT.read_text() == document(), (
        "openapi/openapi.json is stale: run .venv/bin/python -m service.openapi"
    )


def test_every_schema_property_has_a_description():
    schemas = json.loads(document())["components"]["schemas"]
    missing = [
        f"{name}.{prop}"
        for name, schema in schemas.items()
        for prop, spec in schema.get("properties", {}).items()
        if not spec.get("description")
    ]
    assert not missing, missing
