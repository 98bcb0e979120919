from typing import Literal

ModesUnits = Literal["field", "si"]

MODES_UNITS_VALUES: set[ModesUnits] = {
    "field",
    "si",
}


def check_modes_units(value: str) -> ModesUnits:
    if value in MODES_UNITS_VALUES:
        return value
    raise TypeError(f"Unexpected value {value!r}. Expected one of {MODES_UNITS_VALUES!r}")
