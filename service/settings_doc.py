"""The settings page, docs/settings.md, written from the fields of `service.settings.Settings`.

`python -m service.settings_doc` prints it; `--write` writes docs/settings.md.
tests/service/test_settings_doc.py fails when the committed page drifts from the class.
"""

from __future__ import annotations

import argparse
import typing
from pathlib import Path

from annotated_types import Ge, Gt, Le, Lt
from pydantic.fields import FieldInfo

from service.settings import Settings

DOCUMENT = Path(__file__).resolve().parent.parent / "docs" / "settings.md"

# What the environment variable holds where it is not the field's type: the file's path,
# read into tokens by the field's validator.
_ENVIRONMENT_FORM = {"api_tokens_file": "path"}
_BOUNDS = ((Ge, "ge", ">="), (Gt, "gt", ">"), (Le, "le", "<="), (Lt, "lt", "<"))
_BINARY = ((1024**3, "GiB"), (1024**2, "MiB"), (1024, "KiB"))

_INTRODUCTION = """\
# Settings

<!-- Written by `python -m service.settings_doc --write` from service/settings.py; edit the
field descriptions there. tests/service/test_settings_doc.py fails when this page drifts. -->

The service (`bha serve`, `uvicorn service.app:app`) reads its settings once at start from
`BHA_*` environment variables (`service.settings.Settings`, pydantic-settings).
`bha serve --workers N` and `--allow-anonymous` take precedence over `BHA_WORKERS` and
`BHA_ALLOW_ANONYMOUS`. A value that cannot be read, or a `BHA_*` variable that is no
setting, stops the service with one line naming it (`BHA_API_TOKEN: not a setting of this
service; did you mean BHA_API_TOKENS?`); the value of `BHA_API_TOKENS` is never echoed. The
service hands its settings to the processes it starts (analysis, worker and job processes
and their pools) as arguments, not through the environment.

The command line (`bha simulate`, `modes`, `optimize`, `sweep`) reads only `BHA_COMPILE`,
`BHA_CACHE_DIR` and `BHA_DASK_SCHEDULER`.

What each setting does in context: [the service](service.md). Booleans take `true`/`false`
(or `1`/`0`); lists are comma-separated.

"""


def _type(name: str, field: FieldInfo) -> str:
    """The variable's form in words, with the field's bounds."""
    if name in _ENVIRONMENT_FORM:
        return _ENVIRONMENT_FORM[name]
    annotation = field.annotation
    if typing.get_origin(annotation) is typing.Literal:
        values = [f"`{value}`" for value in typing.get_args(annotation)]
        return ", ".join(values[:-1]) + " or " + values[-1]
    if typing.get_origin(annotation) is tuple:
        return "list"
    text = {bool: "boolean", int: "integer", float: "number", str: "text"}[annotation]
    bounds = [
        f"{sign} {getattr(rule, attribute)}"
        for rule in field.metadata
        for kind, attribute, sign in _BOUNDS
        if isinstance(rule, kind)
    ]
    return ", ".join([text, *bounds])


def _default(name: str, field: FieldInfo) -> str:
    """The default as the variable would be written; a computed default in words."""
    if field.default_factory is not None:
        return "computed at start"
    value = field.default
    if isinstance(value, bool):
        return f"`{str(value).lower()}`"
    if value in ("", ()):
        return "empty"
    if isinstance(value, float):
        return f"`{value:g}`"
    if isinstance(value, int) and "_bytes" in name:
        unit = next(((size, u) for size, u in _BINARY if value >= size and value % size == 0), None)
        return f"`{value}`" + (f" ({value // unit[0]} {unit[1]})" if unit else "")
    return f"`{value}`"


def _cell(text: str) -> str:
    return " ".join(text.split()).replace("|", "\\|")


def document() -> str:
    """docs/settings.md: an introduction and a table of every setting of the class."""
    rows = [
        "| variable | type | default | description |",
        "|---|---|---|---|",
    ]
    for name, field in Settings.model_fields.items():
        cells = (
            f"`BHA_{name.upper()}`",
            _type(name, field),
            _default(name, field),
            field.description or "",
        )
        rows.append("| " + " | ".join(_cell(cell) for cell in cells) + " |")
    return _INTRODUCTION + "\n".join(rows) + "\n"


def main(argv: list[str] | None = None) -> None:
    parser = argparse.ArgumentParser(
        prog="python -m service.settings_doc", description=__doc__.splitlines()[0]
    )
    parser.add_argument("--write", action="store_true", help=f"write {DOCUMENT.name}")
    if parser.parse_args(argv).write:
        DOCUMENT.write_text(document())
        print(f"wrote {DOCUMENT}")
    else:
        print(document(), end="")


if __name__ == "__main__":
    main()
