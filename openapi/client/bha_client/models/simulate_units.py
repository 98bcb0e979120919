from typing import Literal

SimulateUnits = Literal["field", "si"]

SIMULATE_UNITS_VALUES: set[SimulateUnits] = {
    "field",
    "si",
}


def check_simulate_units(value: str) -> SimulateUnits:
    if value in SIMULATE_UNITS_VALUES:
        return value
    raise TypeError(f"Unexpected value {value!r}. Expected one of {SIMULATE_UNITS_VALUES!r}")
