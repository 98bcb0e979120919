"""Hertzian wellbore contact law, shared by the equations (CasADi) and the outputs (numpy)."""

from __future__ import annotations

RADIUS_EPS_M2 = 1e-14  # keeps d r / d v finite at r = 0 (m^2)


def radial_displacement(v, w):
    """r = sqrt(v^2 + w^2) (m), regularised at the axis."""
    return (v**2 + w**2 + RADIUS_EPS_M2) ** 0.5


def hertz_force(radius, clearance, stiffness):
    """F = k_H delta^(3/2) for delta = r - c > 0, else 0 (N), toward the axis (MODEL.md)."""
    delta = radius - clearance
    return stiffness * ((delta + abs(delta)) / 2) ** 1.5
