"""Which spans of an inclined hole may rest on the wall: a closed-form upper bound.

A span of a continuous beam under a downward load on every span sags no more than the
same span pinned at both ends (the supports' moments hog), and its axial compression
amplifies the sag no more than the pinned span's Euler load would. So a span whose
pinned-pinned beam-column sag, with its softest section, heaviest weight and the largest
compression it carries (at its bottom), stays inside its clearance cannot rest on the
low side. On the three example BHAs at 2-90 degrees a resting span's bound is at least
2.3 times its clearance. The spans it flags are given a contact window when the structure is built,
before any static solve: its stations (model.windows) and its lateral correction modes
(model.reduction).
"""

from __future__ import annotations

import math
from typing import TYPE_CHECKING

import numpy as np

from documents.heights import boundaries, support_heights

if TYPE_CHECKING:  # model.layout asks this module which spans get a window
    from model.layout import Layout


def spans_that_may_rest(case, layout: Layout) -> tuple[int, ...]:
    """The spans whose pinned-pinned beam-column sag under the lateral weight
    `w_b sin(alpha)` (5 q L^4 / 384 EI over 1 - P / P_Euler) reaches their clearance."""
    alpha = math.radians(case.wellbore.inclination_deg)
    if alpha == 0:
        return ()
    rho_m = case.wellbore.mud_density_kg_m3
    lengths = np.array([c.length_m for c in case.string])
    bounds = np.array(boundaries(lengths))
    weights = np.array([s.buoyed_weight_n_m(rho_m) for s in layout.sections])
    supports = support_heights(layout.stabilizers, lengths)
    flagged = []
    for j, segments in enumerate(layout.spans):
        touchable = [
            s for s in segments if layout.sections[s.component].kind not in ("bit", "stabilizer")
        ]
        if not touchable:
            continue
        span = supports[j + 1] - supports[j]
        sections = [layout.sections[s.component] for s in segments]
        ei = min(s.bending_stiffness_n_m2 for s in sections)
        q = max(weights[s.component] for s in segments) * math.sin(alpha)
        below = np.clip(supports[j] - bounds[:-1], 0.0, lengths)  # of each component
        compression = max(
            0.0, case.operation.weight_on_bit_n - math.cos(alpha) * float(weights @ below)
        )  # a span in tension: its sag bounded by the linear one
        euler = math.pi**2 * ei / span**2
        clearance = min(
            (layout.hole_diameter_m - layout.sections[s.component].outer_diameter_m) / 2
            for s in touchable
        )
        if compression >= euler or 5 * q * span**4 / (384 * ei) >= clearance * (
            1 - compression / euler
        ):
            flagged.append(j)
    return tuple(flagged)
