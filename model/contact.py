"""Hertzian wellbore contact law, shared by the equations (CasADi) and the outputs (numpy)."""

from __future__ import annotations

import numpy as np

RADIUS_EPS_M2 = 1e-14  # keeps d r / d v finite at r = 0 (m^2)


def radial_displacement(v, w, sqrt=np.sqrt):
    """r = sqrt(v^2 + w^2) (m), regularised at the axis (`sqrt`: np.sqrt or casadi.sqrt)."""
    return sqrt(v**2 + w**2 + RADIUS_EPS_M2)


def hertz_force(radius, clearance, stiffness, where=np.where, maximum=np.maximum, sqrt=np.sqrt):
    """F = k_H delta^(3/2) for delta = r - c > 0, else 0 (N), toward the axis (MODEL.md).

    Written as a branch (`where`: np.where, or casadi.if_else for expressions) so that
    every derivative is exactly zero out of contact: the second derivative of delta^(3/2)
    is infinite at delta = 0. delta^(3/2) is delta sqrt(delta): a square root costs a
    fraction of a general power, and this runs at every contact station of every step.
    """
    delta = radius - clearance
    penetration = maximum(delta, 0)
    return where(delta > 0, stiffness * penetration * sqrt(penetration), 0)


def hertz_energy(radius, clearance, stiffness, where=np.where, maximum=np.maximum, sqrt=np.sqrt):
    """The contact's potential 2/5 k_H delta^(5/2) for delta > 0, else 0 (J): its derivative
    in r is `hertz_force`, its second the contact's tangent stiffness 3/2 k_H delta^(1/2)."""
    delta = radius - clearance
    penetration = maximum(delta, 0)
    return where(delta > 0, 0.4 * stiffness * penetration**2 * sqrt(penetration), 0)
