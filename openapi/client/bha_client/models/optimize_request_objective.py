from typing import Literal

OptimizeRequestObjective = Literal["contact_severity", "vibration_severity"]

OPTIMIZE_REQUEST_OBJECTIVE_VALUES: set[OptimizeRequestObjective] = {
    "contact_severity",
    "vibration_severity",
}


def check_optimize_request_objective(value: str) -> OptimizeRequestObjective:
    if value in OPTIMIZE_REQUEST_OBJECTIVE_VALUES:
        return value
    raise TypeError(f"Unexpected value {value!r}. Expected one of {OPTIMIZE_REQUEST_OBJECTIVE_VALUES!r}")
