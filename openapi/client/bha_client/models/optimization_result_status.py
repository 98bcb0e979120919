from typing import Literal

OptimizationResultStatus = Literal["converged", "failed", "infeasible", "max_evaluations", "optimal", "time_limit"]

OPTIMIZATION_RESULT_STATUS_VALUES: set[OptimizationResultStatus] = {
    "converged",
    "failed",
    "infeasible",
    "max_evaluations",
    "optimal",
    "time_limit",
}


def check_optimization_result_status(value: str) -> OptimizationResultStatus:
    if value in OPTIMIZATION_RESULT_STATUS_VALUES:
        return value
    raise TypeError(f"Unexpected value {value!r}. Expected one of {OPTIMIZATION_RESULT_STATUS_VALUES!r}")
