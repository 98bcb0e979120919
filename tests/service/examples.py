"""Small requests shared by the service tests."""

from __future__ import annotations

from model.examples import short_case


def tiny_sweep(rpm: float) -> dict:
    """A sweep request of one point at ``rpm``: a 0.01 s case of two modes a family."""
    case = short_case(0.01)
    case["simulation"].update(axial_modes=2, lateral_modes=2)
    return {"case": case, "grid": {"rotary_speed_rpm": [rpm]}}
