"""Heights along the string: `s`, the distance from the bit face upward (m, MODEL.md).

Component i occupies [s_i, s_i+1) with s_i+1 = s_i + length_i. The model's and the
optimizer's heights are computed here from the component lengths, numbers and CasADi
expressions alike, so the built model's symbolic heights and the numeric ones of a layout
or a design are the same sums; a report's component table too (reports/source.py).
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np


def boundaries(lengths) -> list:
    """Heights of the component boundaries above the bit, [0, s_1, ..., L] (m), summed from
    the bit up; `lengths` (m) a numpy array or a CasADi column."""
    out = [0 * lengths[0]]
    for i in range(lengths.shape[0]):
        out.append(out[-1] + lengths[i])
    return out


def height(lengths, bounds, component: int, fraction: float):
    """Height above the bit of a (component, fraction) point, m (`bounds`: `boundaries`)."""
    return bounds[component] + fraction * lengths[component]


def support_heights(stabilizers: Sequence[int], lengths) -> list:
    """Lateral supports: the bit face and every stabilizer's centre (component indices), m."""
    bounds = boundaries(lengths)
    return [0 * lengths[0]] + [height(lengths, bounds, i, 0.5) for i in stabilizers]


def component_at(lengths, s: float) -> int:
    """Index of the component holding height s (m; [s0, s1), the top one's top included)."""
    tops = boundaries(np.asarray(lengths, dtype=float))[1:]
    return int(min(np.searchsorted(tops, s, side="right"), len(tops) - 1))
