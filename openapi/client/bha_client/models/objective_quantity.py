from typing import Literal

ObjectiveQuantity = Literal["contact_severity_n", "vibration_severity_n"]

OBJECTIVE_QUANTITY_VALUES: set[ObjectiveQuantity] = {
    "contact_severity_n",
    "vibration_severity_n",
}


def check_objective_quantity(value: str) -> ObjectiveQuantity:
    if value in OBJECTIVE_QUANTITY_VALUES:
        return value
    raise TypeError(f"Unexpected value {value!r}. Expected one of {OBJECTIVE_QUANTITY_VALUES!r}")
