"""The published OpenAPI document: `python -m service.openapi` writes openapi/openapi.json.

tests/service/test_openapi.py fails when the committed document drifts from the app.
"""

from __future__ import annotations

import json
from pathlib import Path

from service.app import create_app
from service.settings import Settings

DOCUMENT = Path(__file__).resolve().parent.parent / "openapi" / "openapi.json"


def document() -> str:
    """The app's OpenAPI document as stable, indented JSON text."""
    return json.dumps(create_app(Settings()).openapi(), indent=2, sort_keys=True) + "\n"


def main() -> None:
    DOCUMENT.write_text(document())
    print(f"wrote {DOCUMENT}")


if __name__ == "__main__":
    main()
