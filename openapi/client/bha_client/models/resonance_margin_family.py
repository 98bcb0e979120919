from typing import Literal

ResonanceMarginFamily = Literal["axial", "lateral"]

RESONANCE_MARGIN_FAMILY_VALUES: set[ResonanceMarginFamily] = {
    "axial",
    "lateral",
}


def check_resonance_margin_family(value: str) -> ResonanceMarginFamily:
    if value in RESONANCE_MARGIN_FAMILY_VALUES:
        return value
    raise TypeError(f"Unexpected value {value!r}. Expected one of {RESONANCE_MARGIN_FAMILY_VALUES!r}")
