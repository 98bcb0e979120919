from typing import Literal

SweepRequestUnits = Literal["field", "si"]

SWEEP_REQUEST_UNITS_VALUES: set[SweepRequestUnits] = {
    "field",
    "si",
}


def check_sweep_request_units(value: str) -> SweepRequestUnits:
    if value in SWEEP_REQUEST_UNITS_VALUES:
        return value
    raise TypeError(f"Unexpected value {value!r}. Expected one of {SWEEP_REQUEST_UNITS_VALUES!r}")
