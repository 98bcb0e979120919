from typing import Literal

JobDetailKind = Literal["optimize", "simulate", "sweep"]

JOB_DETAIL_KIND_VALUES: set[JobDetailKind] = {
    "optimize",
    "simulate",
    "sweep",
}


def check_job_detail_kind(value: str) -> JobDetailKind:
    if value in JOB_DETAIL_KIND_VALUES:
        return value
    raise TypeError(f"Unexpected value {value!r}. Expected one of {JOB_DETAIL_KIND_VALUES!r}")
