from typing import Literal

FieldUnitsResultKind = Literal["modes", "optimization", "simulation", "sweep"]

FIELD_UNITS_RESULT_KIND_VALUES: set[FieldUnitsResultKind] = {
    "modes",
    "optimization",
    "simulation",
    "sweep",
}


def check_field_units_result_kind(value: str) -> FieldUnitsResultKind:
    if value in FIELD_UNITS_RESULT_KIND_VALUES:
        return value
    raise TypeError(f"Unexpected value {value!r}. Expected one of {FIELD_UNITS_RESULT_KIND_VALUES!r}")
