"""Static lateral stability of the BHA: the weight on bit that buckles it."""

from __future__ import annotations

import numpy as np
import scipy.linalg

from model.build import BuiltModel
from model.parameters import pack, unpack


def critical_weight_on_bit(model: BuiltModel, p: np.ndarray) -> float:
    """Smallest WOB (N) at which the lowest lateral eigenvalue of the Ritz space is zero.

    Solves (K_E + K_G(WOB = 0)) x = WOB K_1 x, with K_1 = int psi' psi'^T the geometric
    stiffness lost per newton of weight on bit (buoyed weight kept).
    """
    values = unpack(model.layout, p)
    values["weight_on_bit_n"] = np.zeros(1)
    r = model.reducer.ritz(p=pack(model.layout, values))
    k = (r["lateral_bending"] + r["lateral_geometric"]).full()
    k1 = -r["lateral_unit_compression"].full()
    lam = scipy.linalg.eigh(k1, k, eigvals_only=True)  # 1 / WOB_critical, largest first
    return float(1.0 / lam.max())
