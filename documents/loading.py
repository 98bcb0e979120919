"""Loading a case or a request: JSON text or a file decoded (duplicate keys refused) and
validated, any bad input a :class:`CaseError` of one line naming the field."""

from __future__ import annotations

import json
import os
import sys
from typing import Any, Self

from pydantic import BaseModel, ValidationError

from documents.base import Loc
from documents.case import Case
from documents.errors import Issue, format_validation_error, validation_issues

__all__ = ["CaseError", "load_case", "parse_case"]


class CaseError(ValueError):
    """Bad case input (missing file, invalid JSON, schema violation); str is one line.

    ``issues`` holds every problem located at a field (empty for file and JSON errors).
    """

    def __init__(self, message: str, issues: tuple[Issue, ...] = ()) -> None:
        super().__init__(" ".join(message.split()))
        self.issues = issues

    @classmethod
    def at(cls, loc: Loc, message: str, kind: str) -> Self:
        """A problem of the field at ``loc``: str 'path: message', one issue."""
        issue = Issue(loc, " ".join(message.split()), kind)
        return cls(str(issue), (issue,))


class _DuplicateKey(ValueError):
    pass


def _no_duplicate_keys(pairs: list[tuple[str, Any]]) -> dict[str, Any]:
    result: dict[str, Any] = {}
    for key, value in pairs:
        if key in result:
            raise _DuplicateKey(key)
        result[key] = value
    return result


def _validate(data: Any, prefix: str, model: type[BaseModel]) -> Any:
    try:
        return model.model_validate(data)
    except ValidationError as exc:
        issues = tuple(validation_issues(exc))
        raise CaseError(prefix + format_validation_error(exc), issues) from exc


def decode_json(text: str | bytes, prefix: str = "") -> Any:
    """JSON text decoded, duplicate keys refused; raises CaseError saying where it breaks."""
    try:
        return json.loads(text, object_pairs_hook=_no_duplicate_keys)
    except json.JSONDecodeError as exc:
        raise CaseError(
            f"{prefix}invalid JSON at line {exc.lineno}, column {exc.colno}: {exc.msg}"
        ) from exc
    except _DuplicateKey as exc:
        raise CaseError(f"{prefix}invalid JSON: duplicate key {exc.args[0]!r}") from exc
    except UnicodeDecodeError as exc:
        raise CaseError(f"{prefix}not UTF-8 text: {exc.reason}") from exc
    except ValueError:  # an integer past Python's int_max_str_digits
        digits = sys.get_int_max_str_digits()
        raise CaseError(f"{prefix}invalid JSON: a number of more than {digits} digits") from None
    except RecursionError:
        raise CaseError(f"{prefix}invalid JSON: arrays and objects nested too deeply") from None


def _parse(data: dict[str, Any] | str | bytes, prefix: str, model: type[BaseModel]) -> Any:
    if isinstance(data, str | bytes | bytearray):
        data = decode_json(data, prefix)
    return _validate(data, prefix, model)


def parse_case(data: dict[str, Any] | str | bytes) -> Case:
    """Validate a case given as a dict or as JSON text; raises CaseError (one line)."""
    return _parse(data, "", Case)


def load_case(path: str | os.PathLike[str]) -> Case:
    """Read and validate a case JSON file; raises CaseError (one line) on any bad input."""
    return load_document(path, Case)


def load_document(path: str | os.PathLike[str], model: type[BaseModel]) -> Any:
    """Read and validate a JSON document of `model`; raises CaseError (one line)."""
    try:
        with open(path, "rb") as handle:
            raw = handle.read()
    except FileNotFoundError as exc:
        raise CaseError(f"file not found: {os.fspath(path)}") from exc
    except OSError as exc:
        raise CaseError(f"cannot read {os.fspath(path)}: {exc.strerror}") from exc
    return _parse(raw, f"{os.fspath(path)}: ", model)
