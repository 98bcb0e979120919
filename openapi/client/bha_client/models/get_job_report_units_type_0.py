from typing import Literal

GetJobReportUnitsType0 = Literal["field", "si"]

GET_JOB_REPORT_UNITS_TYPE_0_VALUES: set[GetJobReportUnitsType0] = {
    "field",
    "si",
}


def check_get_job_report_units_type_0(value: str) -> GetJobReportUnitsType0:
    if value in GET_JOB_REPORT_UNITS_TYPE_0_VALUES:
        return value
    raise TypeError(f"Unexpected value {value!r}. Expected one of {GET_JOB_REPORT_UNITS_TYPE_0_VALUES!r}")
