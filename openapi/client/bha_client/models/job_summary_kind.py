from typing import Literal

JobSummaryKind = Literal["optimize", "simulate", "sweep"]

JOB_SUMMARY_KIND_VALUES: set[JobSummaryKind] = {
    "optimize",
    "simulate",
    "sweep",
}


def check_job_summary_kind(value: str) -> JobSummaryKind:
    if value in JOB_SUMMARY_KIND_VALUES:
        return value
    raise TypeError(f"Unexpected value {value!r}. Expected one of {JOB_SUMMARY_KIND_VALUES!r}")
