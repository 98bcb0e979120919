from typing import Literal

OptimizeRequestUnits = Literal["field", "si"]

OPTIMIZE_REQUEST_UNITS_VALUES: set[OptimizeRequestUnits] = {
    "field",
    "si",
}


def check_optimize_request_units(value: str) -> OptimizeRequestUnits:
    if value in OPTIMIZE_REQUEST_UNITS_VALUES:
        return value
    raise TypeError(f"Unexpected value {value!r}. Expected one of {OPTIMIZE_REQUEST_UNITS_VALUES!r}")
