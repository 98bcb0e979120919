from typing import Literal

UncertaintyStatistic = Literal["mean", "p90"]

UNCERTAINTY_STATISTIC_VALUES: set[UncertaintyStatistic] = {
    "mean",
    "p90",
}


def check_uncertainty_statistic(value: str) -> UncertaintyStatistic:
    if value in UNCERTAINTY_STATISTIC_VALUES:
        return value
    raise TypeError(f"Unexpected value {value!r}. Expected one of {UNCERTAINTY_STATISTIC_VALUES!r}")
