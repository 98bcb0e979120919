from typing import Literal

InfeasibilityFamilyType0 = Literal["axial", "lateral"]

INFEASIBILITY_FAMILY_TYPE_0_VALUES: set[InfeasibilityFamilyType0] = {
    "axial",
    "lateral",
}


def check_infeasibility_family_type_0(value: str) -> InfeasibilityFamilyType0:
    if value in INFEASIBILITY_FAMILY_TYPE_0_VALUES:
        return value
    raise TypeError(f"Unexpected value {value!r}. Expected one of {INFEASIBILITY_FAMILY_TYPE_0_VALUES!r}")
