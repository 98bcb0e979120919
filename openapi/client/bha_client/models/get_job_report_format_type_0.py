from typing import Literal

GetJobReportFormatType0 = Literal["html", "pdf"]

GET_JOB_REPORT_FORMAT_TYPE_0_VALUES: set[GetJobReportFormatType0] = {
    "html",
    "pdf",
}


def check_get_job_report_format_type_0(value: str) -> GetJobReportFormatType0:
    if value in GET_JOB_REPORT_FORMAT_TYPE_0_VALUES:
        return value
    raise TypeError(f"Unexpected value {value!r}. Expected one of {GET_JOB_REPORT_FORMAT_TYPE_0_VALUES!r}")
