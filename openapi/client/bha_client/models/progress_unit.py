from typing import Literal

ProgressUnit = Literal["evaluations", "points", "runs"]

PROGRESS_UNIT_VALUES: set[ProgressUnit] = {
    "evaluations",
    "points",
    "runs",
}


def check_progress_unit(value: str) -> ProgressUnit:
    if value in PROGRESS_UNIT_VALUES:
        return value
    raise TypeError(f"Unexpected value {value!r}. Expected one of {PROGRESS_UNIT_VALUES!r}")
