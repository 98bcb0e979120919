from typing import Literal

UncertaintyMargins = Literal["every_sample", "nominal"]

UNCERTAINTY_MARGINS_VALUES: set[UncertaintyMargins] = {
    "every_sample",
    "nominal",
}


def check_uncertainty_margins(value: str) -> UncertaintyMargins:
    if value in UNCERTAINTY_MARGINS_VALUES:
        return value
    raise TypeError(f"Unexpected value {value!r}. Expected one of {UNCERTAINTY_MARGINS_VALUES!r}")
