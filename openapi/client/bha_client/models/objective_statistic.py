from typing import Literal

ObjectiveStatistic = Literal["mean", "nominal", "p90"]

OBJECTIVE_STATISTIC_VALUES: set[ObjectiveStatistic] = {
    "mean",
    "nominal",
    "p90",
}


def check_objective_statistic(value: str) -> ObjectiveStatistic:
    if value in OBJECTIVE_STATISTIC_VALUES:
        return value
    raise TypeError(f"Unexpected value {value!r}. Expected one of {OBJECTIVE_STATISTIC_VALUES!r}")
