from typing import Literal

InfeasibilityConstraint = Literal[
    "bit_side_force_n", "min_bit_dynamic_amplitude_n", "min_stabilizer_spacing_m", "resonance_margin"
]

INFEASIBILITY_CONSTRAINT_VALUES: set[InfeasibilityConstraint] = {
    "bit_side_force_n",
    "min_bit_dynamic_amplitude_n",
    "min_stabilizer_spacing_m",
    "resonance_margin",
}


def check_infeasibility_constraint(value: str) -> InfeasibilityConstraint:
    if value in INFEASIBILITY_CONSTRAINT_VALUES:
        return value
    raise TypeError(f"Unexpected value {value!r}. Expected one of {INFEASIBILITY_CONSTRAINT_VALUES!r}")
