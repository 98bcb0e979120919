from typing import Literal

HealthSpool = Literal["not_writable", "ok"]

HEALTH_SPOOL_VALUES: set[HealthSpool] = {
    "not_writable",
    "ok",
}


def check_health_spool(value: str) -> HealthSpool:
    if value in HEALTH_SPOOL_VALUES:
        return value
    raise TypeError(f"Unexpected value {value!r}. Expected one of {HEALTH_SPOOL_VALUES!r}")
