from typing import Literal

ExcitationKind = Literal["rotary", "vard", "vard_parametric"]

EXCITATION_KIND_VALUES: set[ExcitationKind] = {
    "rotary",
    "vard",
    "vard_parametric",
}


def check_excitation_kind(value: str) -> ExcitationKind:
    if value in EXCITATION_KIND_VALUES:
        return value
    raise TypeError(f"Unexpected value {value!r}. Expected one of {EXCITATION_KIND_VALUES!r}")
