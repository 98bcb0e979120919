from typing import Literal

DistributionKind = Literal["lognormal", "normal", "uniform"]

DISTRIBUTION_KIND_VALUES: set[DistributionKind] = {
    "lognormal",
    "normal",
    "uniform",
}


def check_distribution_kind(value: str) -> DistributionKind:
    if value in DISTRIBUTION_KIND_VALUES:
        return value
    raise TypeError(f"Unexpected value {value!r}. Expected one of {DISTRIBUTION_KIND_VALUES!r}")
