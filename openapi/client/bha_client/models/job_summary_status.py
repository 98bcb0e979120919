from typing import Literal

JobSummaryStatus = Literal["cancelled", "failed", "queued", "running", "succeeded", "timed_out"]

JOB_SUMMARY_STATUS_VALUES: set[JobSummaryStatus] = {
    "cancelled",
    "failed",
    "queued",
    "running",
    "succeeded",
    "timed_out",
}


def check_job_summary_status(value: str) -> JobSummaryStatus:
    if value in JOB_SUMMARY_STATUS_VALUES:
        return value
    raise TypeError(f"Unexpected value {value!r}. Expected one of {JOB_SUMMARY_STATUS_VALUES!r}")
