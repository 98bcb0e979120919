from typing import Literal

GetJobUnitsType0 = Literal["field", "si"]

GET_JOB_UNITS_TYPE_0_VALUES: set[GetJobUnitsType0] = {
    "field",
    "si",
}


def check_get_job_units_type_0(value: str) -> GetJobUnitsType0:
    if value in GET_JOB_UNITS_TYPE_0_VALUES:
        return value
    raise TypeError(f"Unexpected value {value!r}. Expected one of {GET_JOB_UNITS_TYPE_0_VALUES!r}")
