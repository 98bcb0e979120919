"""Quantities with units on input: one pint registry with the oilfield units, and the
conversion of a quantity to the SI number a field is named for.

A dimensional field's name ends with its SI unit (`_m`, `_n`, `_pa`, `_kg_m3`, `_n_m`
torque, `_stiffness_n_m` N/m, ...: `SUFFIX_UNITS`). It takes that number, or a quantity:
`{"value": 8, "unit": "in"}` or the string `"8 in"` (one number, then a unit that pint
reads: `in`, `ft`, `lbf`, `klbf`, `ft*lbf` or `ft·lbf`, `ppg`, `lbf/in`, `rpm`, `deg`).
A value is checked for its dimension; frequencies and rotary speeds count cycles (60 rpm
is 1 Hz; 1 rad/s is 1/(2 pi) Hz), the one place pint's dimensionless radian would give
a wrong answer silently.
"""

from __future__ import annotations

import math
import re
from functools import cache, lru_cache
from typing import TYPE_CHECKING, Annotated, Any

from pydantic import BaseModel, BeforeValidator, ConfigDict, Field, ValidationError, ValidationInfo
from pydantic_core import InitErrorDetails, PydanticCustomError

if TYPE_CHECKING:
    import pint


@cache
def registry() -> pint.UnitRegistry:
    """The one pint registry, with the oilfield units, made at its first use: importing pint
    and reading its definitions would add a second to the start of every process, most of
    which never meet a unit (an SI case, a worker, a pool process)."""
    import pint

    units = pint.UnitRegistry()
    units.define("ppg = pound / gallon")  # mud weight, pounds per US gallon
    units.define("klbf = 1000 * force_pound")
    return units


# Field-name suffix -> SI unit, longest suffix first (the first match wins).
SUFFIX_UNITS = (
    ("_stiffness_n_m", "N/m"),
    ("_n_m1_5", "N/m**1.5"),
    ("_n_s_m2", "N*s/m**2"),
    ("_n_s_m", "N*s/m"),
    ("_n_s", "N*s"),
    ("_kg_m3", "kg/m**3"),
    ("_n_m", "N*m"),
    ("_pa", "Pa"),
    ("_hz", "Hz"),
    ("_rpm", "rpm"),
    ("_deg", "degree"),
    ("_s", "s"),
    ("_m", "m"),
    ("_n", "N"),
)
BOUND_KEYS = ("min", "max", "mean", "std")  # fields in the unit of the field that holds them
CYCLIC = {"Hz": 1.0, "rpm": 60.0}  # SI number per cycle per second
_QUANTITY_TEXT = re.compile(r"\s*([-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?)\s*(.*?)\s*")
MAX_TEXT = 64

_DIMENSIONS = (  # (an SI unit, the name of its dimension in a message)
    ("m", "a length"),
    ("N", "a force"),
    ("N*m", "a torque"),
    ("Pa", "a pressure"),
    ("kg/m**3", "a density"),
    ("N/m", "a stiffness (force per length)"),
    ("N/m**1.5", "a Hertz stiffness (force per length^1.5)"),
    ("N*s/m", "a damping (force per speed)"),
    ("N*s/m**2", "a damping per length"),
    ("Hz", "a frequency"),
    ("s", "a time"),
    ("kg", "a mass"),
    ("degree", "an angle or a plain number"),
)


@cache
def _dimension_names() -> dict:
    return {registry().parse_units(unit).dimensionality: name for unit, name in _DIMENSIONS}


class Quantity(BaseModel):
    """A number with its unit, e.g. {"value": 8, "unit": "in"}."""

    model_config = ConfigDict(extra="forbid", allow_inf_nan=False, frozen=True)

    value: float = Field(description="The number, in `unit`.")
    unit: str = Field(
        min_length=1, max_length=MAX_TEXT, description="A unit pint reads: in, ft, lbf, ppg."
    )


QUANTITY_INPUT = float | Quantity | str  # what a dimensional field accepts (its schema)


def si_unit(field: str) -> str | None:
    """The SI unit a field is named for, or None for a dimensionless field."""
    for suffix, unit in SUFFIX_UNITS:
        if field.endswith(suffix):
            return unit
    return None


def _error(kind: str, message: str) -> PydanticCustomError:
    return PydanticCustomError(kind, message)


def _dimension(quantity: pint.Quantity) -> str:
    dimensionality = quantity.dimensionality
    return _dimension_names().get(dimensionality, str(dimensionality))


@lru_cache(maxsize=256)
def _unit(text: str) -> pint.Unit:
    units = registry()
    import pint  # imported by registry()

    try:
        return units.parse_units(text.replace("·", "*"))
    except (pint.errors.UndefinedUnitError, pint.errors.DefinitionSyntaxError, ValueError) as exc:
        raise _error("unknown_unit", f"unknown unit {text!r}") from exc
    except Exception as exc:  # pint's parser on arbitrary text: any failure is a bad unit
        raise _error("unknown_unit", f"cannot read the unit {text!r}") from exc


def _parse(value: Quantity | str) -> tuple[float, str]:
    """(number, unit text) of a quantity or its string form."""
    if isinstance(value, Quantity):
        return value.value, value.unit
    if len(value) > MAX_TEXT:
        raise _error("quantity_text", f"a quantity string is at most {MAX_TEXT} characters")
    match = _QUANTITY_TEXT.fullmatch(value)
    if match is None:
        raise _error("quantity_text", f"{value!r} is not one number and a unit, e.g. '8 in'")
    return float(match.group(1)), match.group(2)


def to_si(value: Quantity | str, unit: str) -> float:
    """The SI number (`unit`) of a quantity; PydanticCustomError naming both dimensions."""
    number, text = _parse(value)
    if not math.isfinite(number):
        raise _error("finite_number", "must be a finite number")
    if not text:
        return number  # a bare number in a string: the field's own SI unit
    given = registry().Quantity(number, _unit(text))
    target = registry().Quantity(1.0, _unit(unit))
    if given.dimensionality != target.dimensionality:
        raise _error(
            "wrong_dimension",
            f"{number:g} {text} is {_dimension(given)}, the field is {_dimension(target)} ({unit})",
        )
    if unit in CYCLIC:
        root = given.to_root_units()
        per_cycle = 2 * math.pi if root.units._units.get("radian", 0) == 1 else 1.0
        result = root.magnitude / per_cycle * CYCLIC[unit]
    else:
        result = given.to(unit).magnitude
    if not math.isfinite(result):
        raise _error("finite_number", "must be a finite number")
    return float(result)


def _convert(value: Any, unit: str) -> Any:
    """A field's input with its quantities converted: a quantity, a list of them, or the
    bound keys (min, max, mean, std) of a nested object."""
    if isinstance(value, dict) and ("unit" in value or "value" in value):
        return to_si(Quantity.model_validate(value), unit)
    if isinstance(value, str):
        return to_si(value, unit)
    if isinstance(value, list):
        return [_convert_at(i, item, unit) for i, item in enumerate(value)]
    if isinstance(value, dict):
        return {k: _convert_at(k, v, unit) if k in BOUND_KEYS else v for k, v in value.items()}
    return value


def _convert_at(key: str | int, value: Any, unit: str) -> Any:
    """`_convert` of an item or a bound, its errors located there."""
    try:
        return _convert(value, unit)
    except PydanticCustomError as exc:
        errors = [InitErrorDetails(type=exc, loc=(key,), input=value)]
    except ValidationError as exc:
        errors = [
            InitErrorDetails(
                type=PydanticCustomError(e["type"], e["msg"].replace("{", "(").replace("}", ")")),
                loc=(key, *e["loc"]),
                input=e["input"],
            )
            for e in exc.errors()
        ]
    raise ValidationError.from_exception_data("quantity", errors)


def field_to_si(value: Any, info: ValidationInfo) -> Any:
    """BeforeValidator of a dimensional field: its quantities as SI numbers."""
    unit = si_unit(info.field_name or "")
    return value if unit is None else _convert(value, unit)


def _already_si(value: Any) -> Any:
    """A bound inside a dimensional field is converted by that field (`field_to_si`)."""
    if isinstance(value, str | dict):
        raise _error("quantity_outside_field", "give a quantity in the field that holds it")
    return value


# A dimensional number field: SI number or quantity on input, SI float once validated.
Measure = Annotated[float, BeforeValidator(field_to_si)]
# A bound (min, max, mean, std) in the unit of the dimensional field holding it.
Bound = Annotated[float, BeforeValidator(_already_si)]
# Marks a dimensional field of a nested type (bounds, lists): converts what it holds.
InUnits = BeforeValidator(field_to_si)


_JSON_BOUNDS = {
    "gt": "exclusiveMinimum",
    "ge": "minimum",
    "lt": "exclusiveMaximum",
    "le": "maximum",
}


def _alternatives(schema: dict, quantity: dict) -> list[dict]:
    """The JSON schemas a number's schema widens to: the number (its bounds in JSON
    Schema's words: pydantic leaves `gt` and the like as they are on an optional field
    with a validator), a quantity object and a quantity string."""
    number = {_JSON_BOUNDS.get(k, k): v for k, v in schema.items()}
    return [number, quantity, {"type": "string", "maxLength": MAX_TEXT}]


def _accepts_quantity(schema: dict, quantity: dict) -> dict:
    """A number's (or a list of numbers') JSON schema, widened to take a quantity too."""
    if schema.get("type") == "number":
        kept = {k: v for k, v in schema.items() if k in ("title", "description", "default")}
        number = {k: v for k, v in schema.items() if k not in kept}
        return {"anyOf": _alternatives(number, quantity), **kept}
    if schema.get("type") == "array":
        return {**schema, "items": _accepts_quantity(schema["items"], quantity)}
    if "anyOf" in schema:
        options = []
        for option in schema["anyOf"]:
            is_number = option.get("type") == "number"
            options += (
                _alternatives(option, quantity)
                if is_number
                else [_accepts_quantity(option, quantity)]
            )
        return {**schema, "anyOf": options}
    return schema


def quantity_json_schema(cls, core_schema, handler) -> dict:
    """`__get_pydantic_json_schema__` of a schema base class: the document's dimensional
    fields (and the bounds inside them) publish that they take a quantity."""
    schema = handler(core_schema)
    target = handler.resolve_ref_schema(schema)
    quantity = handler.generate_json_schema.generate_inner(Quantity.__pydantic_core_schema__)
    for name, prop in target.get("properties", {}).items():
        if si_unit(name) is not None or name in BOUND_KEYS:
            target["properties"][name] = _accepts_quantity(prop, quantity)
    return schema


# ------------------------------------------------------------------------ field units out

FIELD_UNITS = {  # SI unit -> the unit a planner reads it in (units: "field")
    "m": "ft",
    "N": "lbf",
    "N*m": "ft*lbf",
    "N*s": "lbf*s",
    "Pa": "psi",
    "kg/m**3": "ppg",
    "N/m": "lbf/in",
    "N*s/m": "lbf*s/in",
    "N*s/m**2": "lbf*s/ft**2",
    "N/m**1.5": "lbf/in**1.5",
}  # Hz, rpm, s and degrees are the field units too: those figures stay plain numbers
SMALL_LENGTH_WORDS = (  # a length in inches, not feet
    "diameter",
    "clearance",
    "displacement",
    "sag",
    "eccentricity",
    "radial",
    "deflection",
    "penetration",
    "radius",
)


def field_unit(key: str, unit: str) -> str | None:
    """The field unit of a figure named `key` in SI `unit`, None where it stays as it is."""
    if unit == "m" and any(word in key for word in SMALL_LENGTH_WORDS):
        return "in"
    return FIELD_UNITS.get(unit)


def _scaled(value: Any, factor: float) -> Any:
    if isinstance(value, list):
        return [_scaled(v, factor) for v in value]
    if isinstance(value, bool) or not isinstance(value, int | float):
        return value
    return value * factor


def _factor(source: str, target: str) -> float:
    return float(registry().Quantity(1.0, _unit(source)).to(_unit(target)).magnitude)


def to_field_units(document: Any, key: str = "", unit: str | None = None) -> Any:
    """A result (or request) document with every figure in a unit field units change as a
    quantity {"value": v, "unit": u} in its field unit (v a number or a list of them); the
    keys, and the figures in Hz, rpm, s and degrees, as they are. `from_field_units` undoes it."""
    if isinstance(document, dict):
        return {
            k: to_field_units(v, k, si_unit(k) or (unit if k in BOUND_KEYS else None))
            for k, v in document.items()
        }
    target = field_unit(key, unit) if unit else None
    if isinstance(document, list) and not any(isinstance(v, dict) for v in document):
        return (
            document
            if target is None
            else {"value": _scaled(document, _factor(unit, target)), "unit": target}
        )
    if isinstance(document, list):
        return [to_field_units(v, key, unit) for v in document]
    if target is None or isinstance(document, bool) or not isinstance(document, int | float):
        return document
    return {"value": document * _factor(unit, target), "unit": target}


def from_field_units(document: Any, unit: str | None = None) -> Any:
    """The SI document of a `to_field_units` one."""
    if isinstance(document, dict) and set(document) == {"value", "unit"} and unit:
        return _scaled(document["value"], _factor(document["unit"], unit))
    if isinstance(document, dict):
        return {
            k: from_field_units(v, si_unit(k) or (unit if k in BOUND_KEYS else None))
            for k, v in document.items()
        }
    if isinstance(document, list):
        return [from_field_units(v, unit) for v in document]
    return document
