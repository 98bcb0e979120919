"""Independent high-order finite element reference model of a drillstring case.

Built directly from MODEL.md and the case JSON read as a plain dict; it imports nothing
of the project's packages (``model``, ``optimizer``, ``service``, ...), so it can check the
assumed-modes model. Units are SI throughout; ``s`` is the distance from the bit face,
upward, in metres.

- Lateral (``beam``, ``lateral``): Euler-Bernoulli (Hermite cubic) beam elements over the
  BHA from the bit to the top stabilizer's centre, pinned at the bit and at every
  stabilizer centre, with consistent mass ``m_lat``, bending stiffness ``EI``, geometric
  stiffness from the static axial force ``N0(s)`` (Gauss quadrature) and optionally the
  driving-torque coupling of the two planes.
- Directional wells (``static``, ``contact``): N0 carries the axial weight w_b cos(alpha);
  ``static_state`` solves the two-plane beam under the lateral weight w_b sin(alpha)
  (toward the low side, -v) with P-Delta geometric stiffness and Hertz point contact at
  every node off the bit and the stabilizers (Newton, exact tangent, line search, load
  ramp); ``static_lateral_frequencies`` linearizes about it.
- Axial (``axial``): linear bar elements over the whole string, fixed at the surface, the
  bit on the formation spring, the shock sub a series spring and dashpot between a double
  node at its centre, mud damping along the whole string.
- Transient (``reference.transient``): the two-plane Newmark transient with contact.
"""

from reference.axial import axial_frequencies, bit_force_amplitude
from reference.case import inclination, layout, stabilizer_centres, static_axial_force
from reference.contact import hertz_force
from reference.lateral import critical_weight_on_bit, lateral_frequencies, lateral_mode_shapes
from reference.static import static_lateral_frequencies, static_state

__all__ = [
    "axial_frequencies",
    "bit_force_amplitude",
    "critical_weight_on_bit",
    "hertz_force",
    "inclination",
    "lateral_frequencies",
    "lateral_mode_shapes",
    "layout",
    "stabilizer_centres",
    "static_axial_force",
    "static_lateral_frequencies",
    "static_state",
]
