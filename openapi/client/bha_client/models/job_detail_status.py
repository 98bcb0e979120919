from typing import Literal

JobDetailStatus = Literal["cancelled", "failed", "queued", "running", "succeeded", "timed_out"]

JOB_DETAIL_STATUS_VALUES: set[JobDetailStatus] = {
    "cancelled",
    "failed",
    "queued",
    "running",
    "succeeded",
    "timed_out",
}


def check_job_detail_status(value: str) -> JobDetailStatus:
    if value in JOB_DETAIL_STATUS_VALUES:
        return value
    raise TypeError(f"Unexpected value {value!r}. Expected one of {JOB_DETAIL_STATUS_VALUES!r}")
