"""Small optimize requests: seconds, not minutes (service benchmarks and tests)."""

from __future__ import annotations

from model.examples import short_case


def optimize_request(max_iterations: int = 2, seed: int = 0) -> dict:
    """A shock-sub optimization of a 1 s simulation (6 + 6 modes): seconds, not minutes."""
    return {
        "case": short_case(1.0),
        "variables": {"shock_sub_stiffness_n_m": {"min": 5e5, "max": 5e7}},
        "constraints": {"resonance_modes": 1, "rotary_harmonics": [5]},
        "options": {
            "max_iterations": max_iterations,
            "starts": 1,
            "max_evaluations": 3,
            "seed": seed,
        },
    }
