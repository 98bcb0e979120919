"""A validation error in words: :func:`format_validation_error` renders every error of a
pydantic ``ValidationError`` as one line such as
``string[3].inner_diameter_m: must be smaller than outer_diameter_m (0.25 m >= 0.2032 m)``.
"""

from __future__ import annotations

import difflib
import json
from dataclasses import dataclass
from typing import Any

from pydantic import BaseModel, ValidationError

from documents.base import Loc, _fmt
from documents.case import Case, Operation, Resonance, Simulation, Wellbore
from documents.components import _KIND_MODELS, COMPONENT_KINDS

__all__ = [
    "Issue",
    "field_path",
    "format_loc",
    "format_validation_error",
    "validation_issues",
    "without_union_tags",
]


@dataclass(frozen=True)
class Issue:
    """One validation problem: where (the field path, list indices as integers), a message
    in words, and the error type (pydantic's, or ours)."""

    loc: Loc
    message: str
    type: str

    @property
    def field(self) -> str:
        """The field path as text, for one-line messages: 'string[3].length_m'."""
        return field_path(self.loc)

    def __str__(self) -> str:
        return f"{self.field}: {self.message}"


def without_union_tags(loc: Loc) -> Loc:
    """A pydantic loc less the discriminator tag it inserts after a string component's
    index: ('string', 3, 'stabilizer', 'x') -> ('string', 3, 'x')."""
    return tuple(
        part
        for i, part in enumerate(loc)
        if not (
            i >= 2
            and loc[i - 2] == "string"
            and isinstance(loc[i - 1], int)
            and part in _KIND_MODELS
        )
    )


def field_path(loc: Loc) -> str:
    """A field path as text: ('string', 3, 'x') -> 'string[3].x'; a key that is no
    identifier quoted (wellbore["a: b"]), so that the text reads one way only."""
    path = ""
    for part in loc:
        if isinstance(part, int):
            path += f"[{part}]"
        elif not part.isidentifier():
            path += f"[{json.dumps(part)}]"
        else:
            path += f".{part}" if path else part
    return path or "case"


def format_loc(loc: Loc) -> str:
    """A pydantic loc as a field path: ('string', 3, 'stabilizer', 'x') -> 'string[3].x'.

    The discriminator tag that pydantic inserts after a list index is dropped.
    """
    return field_path(without_union_tags(loc))


_SECTION_MODELS: dict[str, type[BaseModel]] = {
    "wellbore": Wellbore,
    "operation": Operation,
    "simulation": Simulation,
    "resonance": Resonance,
}


def _fields_at(title: str, parent: tuple[str | int, ...]) -> list[str]:
    """Field names of the model at ``parent`` (best effort), for 'did you mean' hints."""
    model: type[BaseModel] | None = None
    if not parent:
        model = Case if title == "Case" else None
    elif isinstance(parent[-1], str):
        last = parent[-1]
        model = _KIND_MODELS.get(last) or _SECTION_MODELS.get(last)
    return list(model.model_fields) if model is not None else []


_OWN_ERROR_TYPES = frozenset(
    {
        "inner_diameter_too_large",
        "blade_smaller_than_body",
        "window_start_after_end",
        "bit_not_first",
        "extra_bit",
        "duplicate_component",
        "wider_than_hole",
        "not_heavier_than_mud",
        "no_stabilizer",
    }
)


def _got(value: Any) -> str:
    if isinstance(value, bool) or value is None:
        text = repr(value)
    elif isinstance(value, float):
        text = _fmt(value)
    elif isinstance(value, int | str):
        text = repr(value)
    else:
        return ""
    if len(text) > 40:
        text = text[:37] + "..."
    return f" (got {text})"


def _issue(title: str, err: Any) -> Issue:
    kind: str = err["type"]
    loc: tuple[str | int, ...] = tuple(err["loc"])
    message: str = err["msg"]
    ctx = err.get("ctx") or {}
    if kind == "extra_forbidden":
        message = "unknown field"
        name = loc[-1] if loc else ""
        close = difflib.get_close_matches(str(name), _fields_at(title, loc[:-1]), n=1, cutoff=0.8)
        if close:
            message += f" (did you mean {close[0]!r}?)"
    elif kind == "union_tag_invalid":
        allowed = str(ctx.get("expected_tags", "")).replace("'", "")
        message = f"unknown component kind {ctx.get('tag')!r} (allowed: {allowed})"
        loc += ("kind",)
    elif kind == "union_tag_not_found":
        message = f"required field is missing (one of: {', '.join(COMPONENT_KINDS)})"
        loc += ("kind",)
    elif kind == "missing":
        message = "required field is missing"
    else:
        message = message.removeprefix("Value error, ")
        if message.startswith("Input should be "):
            message = "must be " + message.removeprefix("Input should be ")
        if kind not in _OWN_ERROR_TYPES:  # ours already quote the values
            message += _got(err.get("input"))
    message = " ".join(message.split())  # one line, whatever the input held
    return Issue(loc=without_union_tags(loc), message=message, type=kind)


def validation_issues(error: ValidationError) -> list[Issue]:
    """Every error of ``error`` as an :class:`Issue` with a field path and a plain message."""
    return [_issue(error.title, err) for err in error.errors(include_url=False)]


def format_validation_error(error: ValidationError, limit: int = 3) -> str:
    """One line: the first ``limit`` errors as 'path: message' joined by '; '."""
    issues = [str(issue) for issue in validation_issues(error)]
    line = "; ".join(issues[:limit])
    if len(issues) > limit:
        line += f" (and {len(issues) - limit} more)"
    return line
